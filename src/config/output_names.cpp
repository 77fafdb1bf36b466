// Output names derived from configured levels (include/dustflow/config/output_names.h).
#include "dustflow/config/output_names.h"

#include <cstdio>

namespace dustflow {
namespace {

/// `level` to 10 significant digits ("%.10g").
std::string digits(double level) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", level);
  return buffer;
}

}  // namespace

std::string timeAboveName(double level_k) {
  std::string name = "time_above_";
  for (char c : digits(level_k)) name += c == '.' ? 'p' : c;
  return name + "K";
}

std::string tauLevelWord(double level) {
  std::string word = "tau_";
  for (char c : digits(level)) {
    if (c == '.') {
      word += 'p';
    } else if (c == '-') {
      word += 'm';
    } else if (c != '+') {
      word += c;
    }
  }
  return word;
}

}  // namespace dustflow
