// The configuration reference from the key tables (include/dustflow/config/key_reference.h).
#include "dustflow/config/key_reference.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dustflow {
namespace {

std::string numberText(double v) {
  std::ostringstream s;
  s << std::setprecision(15) << v;
  return s.str();
}

std::string quotedText(const std::string& s) { return "\"" + s + "\""; }

const char* kindText(KeyKind k) {
  switch (k) {
    case KeyKind::Number: return "number";
    case KeyKind::Positive: return "positive number";
    case KeyKind::NonNegative: return "non-negative number";
    case KeyKind::Integer:
    case KeyKind::Count: return "integer";
    case KeyKind::Bool: return "boolean";
    case KeyKind::String: return "string";
    case KeyKind::Choice: return "choice";
    case KeyKind::NumberList: return "list of numbers";
    case KeyKind::StringList: return "list of strings";
    case KeyKind::Custom: return "special";
  }
  return "special";
}

/// The kind's own bound combined with the range: "> 0", ">= 1", "[0, 1)", "< 0.5".
std::string boundsText(KeyKind kind, const Range& r) {
  double lo = r.min, hi = r.max;
  bool lo_open = r.min_open, hi_open = r.max_open;
  if (kind == KeyKind::Positive && !(lo > 0)) lo = 0, lo_open = true;
  if (kind == KeyKind::NonNegative && !(lo >= 0)) lo = 0, lo_open = false;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string(lo_open ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + numberText(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + numberText(hi);
  return "";
}

/// Markdown table cell text: the table's separator, emphasis, code and HTML characters escaped.
std::string cellText(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|' || c == '*' || c == '_' || c == '<' || c == '`' || c == '\\')
      out += '\\';
    out += c;
  }
  return out;
}

std::string jsonString(const std::string& s) {
  std::ostringstream o;
  o << '"';
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o << '\\' << c;
    } else if (c < 0x20) {
      o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
    } else {
      o << c;
    }
  }
  o << '"';
  return o.str();
}

/// A double as a JSON number that reads back as a float ("700.0", "1e-08"); null if not finite.
std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  std::string t = numberText(v);
  if (t.find_first_of(".e") == std::string::npos) t += ".0";
  return t;
}

std::string jsonValue(const KeyValue& v) {
  if (const auto* x = std::get_if<double>(&v)) return jsonNumber(*x);
  if (const auto* x = std::get_if<long>(&v)) return std::to_string(*x);
  if (const auto* x = std::get_if<bool>(&v)) return *x ? "true" : "false";
  if (const auto* x = std::get_if<std::string>(&v)) return jsonString(*x);
  std::string out = "[";
  if (const auto* x = std::get_if<std::vector<double>>(&v))
    for (size_t i = 0; i < x->size(); ++i) out += (i ? ", " : "") + jsonNumber((*x)[i]);
  if (const auto* x = std::get_if<std::vector<std::string>>(&v))
    for (size_t i = 0; i < x->size(); ++i) out += (i ? ", " : "") + jsonString((*x)[i]);
  return std::holds_alternative<std::monostate>(v) ? "null" : out + "]";
}

std::string jsonObject(const KeyInfo& k) {
  std::ostringstream o;
  o << "{\"section\": " << jsonString(k.section) << ", \"key\": " << jsonString(k.name)
    << ", \"kind\": " << jsonString(kindText(k.kind))
    << ", \"default\": " << jsonValue(k.default_value) << ", \"unit\": " << jsonString(k.unit)
    << ", \"range\": {\"min\": " << jsonNumber(k.range.min)
    << ", \"max\": " << jsonNumber(k.range.max)
    << ", \"min_open\": " << (k.range.min_open ? "true" : "false")
    << ", \"max_open\": " << (k.range.max_open ? "true" : "false")
    << ", \"text\": " << jsonString(keyRangeText(k)) << "}, \"choices\": [";
  for (size_t i = 0; i < k.choices.size(); ++i) o << (i ? ", " : "") << jsonString(k.choices[i]);
  o << "], \"doc\": " << jsonString(k.doc) << "}";
  return o.str();
}

}  // namespace

std::string keyValueText(const KeyValue& v) {
  if (const auto* x = std::get_if<double>(&v)) return numberText(*x);
  if (const auto* x = std::get_if<long>(&v)) return std::to_string(*x);
  if (const auto* x = std::get_if<bool>(&v)) return *x ? "true" : "false";
  if (const auto* x = std::get_if<std::string>(&v)) return quotedText(*x);
  std::string out = "[";
  if (const auto* x = std::get_if<std::vector<double>>(&v))
    for (size_t i = 0; i < x->size(); ++i) out += (i ? ", " : "") + numberText((*x)[i]);
  if (const auto* x = std::get_if<std::vector<std::string>>(&v))
    for (size_t i = 0; i < x->size(); ++i) out += (i ? ", " : "") + quotedText((*x)[i]);
  return std::holds_alternative<std::monostate>(v) ? "" : out + "]";
}

std::string keyRangeText(const KeyInfo& k) {
  if (k.kind == KeyKind::Choice) {
    std::string out;
    for (size_t i = 0; i < k.choices.size(); ++i)
      out += (i ? ", " : "") + quotedText(k.choices[i]);
    return out;
  }
  if (k.kind == KeyKind::Bool || k.kind == KeyKind::String || k.kind == KeyKind::StringList ||
      k.kind == KeyKind::Custom)
    return "";
  return boundsText(k.kind, k.range);
}

std::string keyReferenceMarkdown() {
  std::ostringstream o;
  std::string section;
  for (const KeyInfo& k : allKeys()) {
    if (k.section != section) {
      section = k.section;
      o << (o.tellp() > 0 ? "\n" : "") << "### `[" << section << "]`\n\n"
        << "| key | default | unit | accepted | meaning |\n|---|---|---|---|---|\n";
    }
    const std::string value = keyValueText(k.default_value);
    std::string range = cellText(keyRangeText(k));
    if (k.kind == KeyKind::Choice) {  // the words as code: `"a"`, `"b"`
      range.clear();
      for (size_t i = 0; i < k.choices.size(); ++i)
        range += (i ? ", `\"" : "`\"") + k.choices[i] + "\"`";
    }
    o << "| `" << section << "." << k.name << "` | "
      << (value.empty() ? "—" : "`" + value + "`") << " | "
      << (k.unit.empty() ? "" : cellText(k.unit)) << " | "
      << (range.empty() ? cellText(kindText(k.kind)) : range) << " | "
      << cellText(k.doc) << " |\n";
  }
  return o.str();
}

std::string keyReferenceJson() {
  std::ostringstream o;
  o << "[\n";
  const std::vector<KeyInfo> keys = allKeys();
  for (size_t i = 0; i < keys.size(); ++i)
    o << "  " << jsonObject(keys[i]) << (i + 1 < keys.size() ? ",\n" : "\n");
  o << "]\n";
  return o.str();
}

}  // namespace dustflow
