// The key tables (include/dustflow/config/config_keys.h) against the documentation: the
// configuration page (docs/configuration.md) includes the reference generated from the tables
// (`dustflow check --keys`, key_reference.h), whose every default is the struct's default; every
// key of every table is there, and every key the effective configuration writes (also the
// hand-read ones) is in the generated reference, the page's own table or the docs/ tables of
// [radfield], [wind], [mhd], [analytic]; wherever a hand-written row gives a default, it is the
// struct's default. And the tables against the parser: a value of the wrong type or just
// outside a key's range is an input error naming `section.key` and line.
#include "dustflow/config/config_keys.h"
#include "dustflow/config/key_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/test_paths.h"
#include "dustflow/config/config.h"

namespace dustflow {
namespace {

/// The cells of a Markdown table row (an escaped \| stays inside its cell).
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|' && row[i - 1] != '\\') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return out;
}

/// The `...` names of a cell.
std::vector<std::string> ticked(const std::string& cell) {
  std::vector<std::string> out;
  const std::regex name("`([^`]*)`");
  for (std::sregex_iterator it(cell.begin(), cell.end(), name), end; it != end; ++it)
    out.push_back((*it)[1]);
  return out;
}

/// "section.key" -> default text, from every row whose first cell names keys; bare names take
/// the section of the row's first `section.key`, or `section` (a docs/ table of one section;
/// a "| `[mhd]` key |" header row switches it).
/// A multi-key row gives one comma-separated default per key (or none when they do not match).
void collectDefaults(const std::string& text, std::string section, size_t column,
                     std::map<std::string, std::string>& out, std::set<std::string>& rows) {
  std::istringstream in(text);
  std::string row;
  while (std::getline(in, row)) {
    if (row.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> c = cells(row);
    if (c.size() <= column) continue;
    std::vector<std::string> names = ticked(c[0]);
    if (names.size() == 1 && names[0].size() > 2 && names[0].front() == '[' &&
        c[0].find("` key") != std::string::npos) {
      section = names[0].substr(1, names[0].size() - 2);  // "| `[mhd]` key | default |" header
      continue;
    }
    std::vector<std::string> values;
    std::stringstream vs(c[column]);
    for (std::string v; std::getline(vs, v, ',');) values.push_back(v);
    if (names.size() == 1 || values.size() != names.size()) values = {c[column]};
    std::string sec = section;
    for (size_t k = 0; k < names.size(); ++k) {
      const auto dot = names[k].find('.');
      if (dot != std::string::npos) sec = names[k].substr(0, dot);
      if (sec.empty()) continue;
      const std::string name = sec + "." + names[k].substr(dot == std::string::npos ? 0 : dot + 1);
      rows.insert(name);
      if (k < values.size()) out[name] = values[k];
    }
  }
}

/// The default text without markup and remarks: `"auto"` (1 R*) -> auto; "x": why -> x.
std::string plain(std::string t) {
  t = std::regex_replace(t, std::regex(R"(\([^)]*\))"), "");
  t = std::regex_replace(t, std::regex(R"([`\\"°])"), "");
  t = t.substr(0, t.find(':'));  // "default": the model's own
  const auto b = t.find_first_not_of(' '), e = t.find_last_not_of(' ');
  return b == std::string::npos ? "" : t.substr(b, e - b + 1);
}

/// The numbers of "[0.1, 1]" or "44.28 R*".
std::vector<double> numbers(const std::string& t) {
  std::vector<double> out;
  const char* p = t.c_str();
  if (*p == '[') ++p;
  while (*p && *p != ']') {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) break;
    out.push_back(v);
    p = end;
    while (*p == ',' || *p == ' ') ++p;
    if (t[0] != '[') break;  // a scalar: the unit follows
  }
  return out;
}

bool sameNumbers(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-12 * std::abs(b[i])) return false;
  return true;
}

/// Whether the documented default text agrees with the table's default value ("—": none given).
bool agrees(const std::string& text, const KeyValue& value) {
  const std::string t = plain(text);
  if (t.empty() || t == "—" || std::holds_alternative<std::monostate>(value)) return true;
  if (const auto* v = std::get_if<double>(&value)) return sameNumbers(numbers(t), {*v});
  if (const auto* v = std::get_if<long>(&value)) return sameNumbers(numbers(t), {double(*v)});
  if (const auto* v = std::get_if<bool>(&value)) return t == (*v ? "true" : "false");
  if (const auto* v = std::get_if<std::string>(&value)) return t == *v;
  if (const auto* v = std::get_if<std::vector<double>>(&value)) return sameNumbers(numbers(t), *v);
  return true;
}

/// In `text` as `section.key` or in its section's own row, or in a docs/ table row.
bool documented(const std::string& text, const std::set<std::string>& rows,
                const std::string& section, const std::string& key) {
  if (text.find("`" + section + "." + key + "`") != std::string::npos) return true;
  std::istringstream in(text);
  std::string row;
  while (std::getline(in, row)) {
    const bool own =
        row.rfind("| `" + section + ".", 0) == 0 || row.rfind("| `[" + section + "]`", 0) == 0;
    if (own && row.find("`" + key + "`") != std::string::npos) return true;
  }
  return rows.count(section + "." + key) > 0;
}

/// The marker of docs/configuration.md that the documentation build (docs/conf.py) replaces by
/// `dustflow check --keys --format markdown`.
constexpr const char* kKeysMarker = "<!-- generated: dustflow check --keys -->";

struct Documentation {
  std::string page;       // docs/configuration.md with the generated reference in place
  bool includes_reference = false;
  std::set<std::string> rows;                    // section.key named by a table row
  std::map<std::string, std::string> defaults;   // hand-written rows: section.key -> default
  std::map<std::string, std::string> generated;  // the generated reference's defaults
};

Documentation readDocumentation() {
  const std::string root = test::sourceDir();
  Documentation d;
  d.page = test::fileText(root + "/docs/configuration.md");
  const std::string reference = keyReferenceMarkdown();
  const auto marker = d.page.find(kKeysMarker);
  d.includes_reference = marker != std::string::npos;
  collectDefaults(d.page, "", 1, d.defaults, d.rows);  // the page's own rows, before the insert
  if (d.includes_reference) d.page.replace(marker, std::string(kKeysMarker).size(), reference);
  collectDefaults(reference, "", 1, d.generated, d.rows);
  collectDefaults(test::fileText(root + "/docs/radiation_field.md"), "radfield", 1, d.defaults,
                  d.rows);
  collectDefaults(test::fileText(root + "/docs/ttau_wind.md"), "wind", 1, d.defaults,
                  d.rows);  // + [mhd]
  collectDefaults(test::fileText(root + "/docs/validation.md"), "analytic", 2, d.defaults, d.rows);
  return d;
}

TEST(ConfigKeys, EveryTableKeyIsDocumentedWithItsDefault) {
  const Documentation d = readDocumentation();
  EXPECT_TRUE(d.includes_reference) << "docs/configuration.md lacks " << kKeysMarker;
  const std::vector<KeyInfo> keys = allKeys();
  EXPECT_GT(keys.size(), 150u);
  int compared = 0;
  for (const KeyInfo& k : keys) {
    const std::string name = k.section + "." + k.name;
    if (d.includes_reference)
      EXPECT_TRUE(documented(d.page, d.rows, k.section, k.name)) << name;
    EXPECT_FALSE(k.doc.empty()) << name;
    const auto gen = d.generated.find(name);
    ASSERT_NE(gen, d.generated.end()) << name << " is not in the generated reference";
    EXPECT_TRUE(agrees(gen->second, k.default_value))
        << name << ": generated default '" << gen->second << "'";
    const auto it = d.defaults.find(name);
    if (it == d.defaults.end()) continue;
    ++compared;
    EXPECT_TRUE(agrees(it->second, k.default_value))
        << name << ": documented default '" << it->second << "'";
  }
  EXPECT_GT(compared, 120);  // most keys have a hand-written row with its default too
}

/// (section, key) of every `key = value` line under a plain [section] header of a dump.
std::set<std::pair<std::string, std::string>> dumpedKeys(const std::string& dump) {
  std::set<std::pair<std::string, std::string>> keys;
  const std::regex header(R"(^\[([a-z_]+)\]\s*$)"), entry(R"(^([a-z_0-9]+) = )");
  std::istringstream in(dump);
  std::string line, section;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, header)) {
      section = m[1];
    } else if (line.rfind("[[", 0) == 0) {
      section.clear();
    } else if (!section.empty() && std::regex_search(line, m, entry)) {
      keys.insert({section, m[1]});
    }
  }
  return keys;
}

// Every key the effective configuration writes (a Herbig Ae, an MHD-wind and an analytic
// input), also the hand-read ones outside the tables, is documented.
TEST(ConfigKeys, EveryEffectiveConfigurationKeyIsDocumented) {
  const Documentation d = readDocumentation();
  const std::string root = test::sourceDir();
  std::set<std::pair<std::string, std::string>> keys;
  for (const char* input : {"/inputs/herbig_ae_rim.toml", "/inputs/ttau_inner_edge_norad.toml",
                            "/validation/03_stratified_settling/input.toml"}) {
    const auto k = dumpedKeys(effectiveToml(loadConfig(root + input)));
    keys.insert(k.begin(), k.end());
  }
  EXPECT_GT(keys.size(), 100u);
  for (const auto& [section, key] : keys)
    EXPECT_TRUE(documented(d.page, d.rows, section, key)) << section << "." << key;
}

TEST(ConfigKeys, TheDefaultComparisonCanFail) {
  EXPECT_TRUE(agrees(" 44.28 R\\* ", KeyValue(44.28)));
  EXPECT_TRUE(agrees(" `\"herbig_ae\"` ", KeyValue(std::string("herbig_ae"))));
  EXPECT_TRUE(agrees(" [0.1, 1] ", KeyValue(std::vector<double>{0.1, 1.0})));
  EXPECT_TRUE(agrees(" 0 (off) ", KeyValue(0L)));
  EXPECT_FALSE(agrees(" 45 ", KeyValue(44.28)));
  // The generated reference's default cells as keyReferenceMarkdown writes them.
  EXPECT_TRUE(agrees(" `1e-08` ", KeyValue(1e-8)));
  EXPECT_FALSE(agrees(" `1e-07` ", KeyValue(1e-8)));
  EXPECT_TRUE(agrees(" `\"auto\"` ", KeyValue(std::string("auto"))));
  EXPECT_FALSE(agrees(" `\"bdf\"` ", KeyValue(std::string("auto"))));
  // A key in no row and no `section.key` is not documented.
  EXPECT_FALSE(documented("| `integrator.rtol` | 1e-8 |", {}, "integrator", "no_such_key"));
  EXPECT_TRUE(documented("| `integrator.rtol` | 1e-8 |", {}, "integrator", "rtol"));
  EXPECT_FALSE(agrees(" [0.1] ", KeyValue(std::vector<double>{0.1, 1.0})));
  EXPECT_FALSE(agrees(" true ", KeyValue(false)));
}

/// The error parseConfig gives for `section.key = value` ("" when it is accepted). [analytic]
/// and [mhd] come with the disc.model that reads them.
std::string errorFor(const KeyInfo& k, const std::string& value) {
  const bool array = k.section == "radfield.species";  // an array of tables, read as [[...]]
  std::string text = (array ? "[[" + k.section + "]]\n" : "[" + k.section + "]\n") + k.name +
                     " = " + value + "\n";
  if (array) text += "[radfield]\nspectral = \"bands\"\n";
  if (k.section == "analytic") text += "[disc]\nmodel = \"uniform\"\n";
  if (k.section == "mhd") text += "[disc]\nmodel = \"mhd_wind\"\n";
  text += "[[grains]]\nrho_rstar = 50.0\nz_rstar = 1.0\n";
  try {
    parseConfig(text, "cfg.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// How an error names the key: section.key, for an array of tables its first entry's.
std::string errorName(const KeyInfo& k) {
  return k.section + (k.section == "radfield.species" ? "[0]." : ".") + k.name;
}

bool numeric(KeyKind kind) {
  return kind == KeyKind::Number || kind == KeyKind::Positive || kind == KeyKind::NonNegative ||
         kind == KeyKind::Integer || kind == KeyKind::Count;
}

TEST(ConfigKeys, EachKeyIsCheckedByItsKind) {
  // A string where a number, integer, bool or list is expected, a word not among the choices:
  // the error names section.key and its line.
  int checked = 0;
  for (const KeyInfo& k : allKeys()) {
    if (k.kind == KeyKind::String || k.kind == KeyKind::Custom) continue;
    const std::string e = errorFor(k, "\"no_such_word\"");
    EXPECT_NE(e.find("cfg.toml: " + errorName(k) + " (line 2): expected"),
              std::string::npos)
        << k.section << "." << k.name << ": " << e;
    if (k.kind == KeyKind::Choice)
      EXPECT_NE(e.find("expected one of \"" + k.choices[0]), std::string::npos) << e;
    ++checked;
  }
  EXPECT_GT(checked, 130);
}

/// A value just outside `r`, within the kind's own check (e.g. > 0 for a positive key).
double outsideValue(const KeyInfo& k) {
  const Range& r = k.range;
  const bool integer = k.kind == KeyKind::Integer || k.kind == KeyKind::Count;
  if (std::isfinite(r.max)) return r.max_open ? r.max : r.max + 1.0;
  if (integer || r.min <= 0.0) return r.min_open ? r.min : r.min - 1.0;
  return r.min_open ? r.min : 0.5 * r.min;
}

TEST(ConfigKeys, EachRangeIsCheckedWithItsMessage) {
  // A value just outside each key's range is an input error naming section.key, with the
  // range's own message (integers: the kind's "expected an integer >= min" below the range).
  int checked = 0;
  for (const KeyInfo& k : allKeys()) {
    const Range& r = k.range;
    if (!(numeric(k.kind) || k.kind == KeyKind::NumberList)) continue;
    if (!std::isfinite(r.min) && !std::isfinite(r.max)) continue;
    const bool integer = k.kind == KeyKind::Integer || k.kind == KeyKind::Count;
    std::ostringstream v;
    v << std::setprecision(17) << outsideValue(k);
    std::string value = v.str();
    if (integer) {
      value = std::to_string(static_cast<long>(outsideValue(k)));
    } else if (value.find_first_of(".e") == std::string::npos) {
      value += ".0";
    }
    if (k.kind == KeyKind::NumberList) value = "[" + value + "]";
    const std::string e = errorFor(k, value);
    EXPECT_NE(e.find(errorName(k) + " (line 2): "), std::string::npos)
        << k.section << "." << k.name << " = " << value << ": " << e;
    if (r.message && (!integer || std::isfinite(r.max)))
      EXPECT_NE(e.find(r.message), std::string::npos) << value << ": " << e;
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

}  // namespace
}  // namespace dustflow
