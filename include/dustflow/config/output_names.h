#pragma once
// Output names derived from configured levels. The configuration checks that no two levels
// give one name, so a run never fails on a name clash after it has integrated its grains.
#include <string>

namespace dustflow {

/// "time_above_<level>K", the residence-time variable of analysis.temperature_levels_k [K]:
/// the level to 10 significant digits, '.' written 'p' (e.g. time_above_1000K).
std::string timeAboveName(double level_k);

/// "tau_<level>", the event kind of an events.tau_levels entry as one CF flag_meanings word:
/// the level to 10 significant digits, '.' written 'p', '-' written 'm', '+' dropped.
std::string tauLevelWord(double level);

}  // namespace dustflow
