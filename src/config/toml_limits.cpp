#include "dustflow/config/toml_limits.h"

#include <vector>

#include "dustflow/core/input_error.h"

namespace dustflow {

namespace {

/// A scan of TOML text that tracks strings and comments well enough to count nesting.
class NestingScan {
 public:
  explicit NestingScan(const std::string& text) : s_(text) {}

  /// The 1-based line where the nesting first exceeds `limit`, or 0.
  int run(int limit) {
    for (i_ = 0; i_ < s_.size(); ++i_) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
        key_parts_ = 1;
        at_key_ = open_.empty();
        header_ = false;
      } else if (c == '#') {
        skipComment();
      } else if (c == '"' || c == '\'') {
        skipString(c);
      } else if (c == '=') {
        at_key_ = false;
      } else if (c == ',' && !open_.empty() && open_.back() == '{') {
        at_key_ = true;  // the next key of an inline table
        key_parts_ = 1;
      } else if (c == '.' && (at_key_ || header_)) {
        ++key_parts_;
      } else if (c == '[' && open_.empty() && at_key_ && !header_) {
        header_ = true;  // a [table] or [[array]] header
        at_key_ = false;
      } else if (c == '[' || c == '{') {
        open_.push_back(c);
        at_key_ = c == '{';
      } else if ((c == ']' || c == '}') && !open_.empty()) {
        open_.pop_back();
        at_key_ = false;
      } else if (c == ']' && header_ && open_.empty()) {
        header_ = false;
      }
      if (key_parts_ + static_cast<int>(open_.size()) > limit) return line_;
    }
    return 0;
  }

 private:
  void skipComment() {
    while (i_ + 1 < s_.size() && s_[i_ + 1] != '\n') ++i_;
  }
  void skipString(char q) {
    const bool multi = s_.compare(i_, 3, std::string(3, q)) == 0;
    i_ += multi ? 3 : 1;
    for (; i_ < s_.size(); ++i_) {
      if (s_[i_] == '\n') {
        ++line_;
        if (!multi) return;  // an unterminated string: the parser reports it
      }
      if (q == '"' && s_[i_] == '\\') {
        ++i_;
        continue;
      }
      if (s_[i_] == q && (!multi || s_.compare(i_, 3, std::string(3, q)) == 0)) {
        if (multi) i_ += 2;
        return;
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
  int line_ = 1, key_parts_ = 1;
  std::vector<char> open_;  // the [ and { of values still open
  bool at_key_ = true, header_ = false;
};

}  // namespace

void checkTomlLimits(const std::string& text, const std::string& origin) {
  if (text.size() > kMaxConfigBytes) {
    throw InputError(origin + ": the configuration is " + std::to_string(text.size() >> 20) +
                     " MiB; expected a TOML file of at most " + std::to_string(kMaxConfigBytes >> 20) +
                     " MiB");
  }
  const int line = NestingScan(text).run(kMaxTomlNesting);
  if (line > 0) {
    throw InputError(origin + ":" + std::to_string(line) + ": keys, tables or arrays nested deeper than " +
                     std::to_string(kMaxTomlNesting) + " levels; expected a dustflow configuration " +
                     "(sections with keys, at most a few levels deep)");
  }
}

}  // namespace dustflow
