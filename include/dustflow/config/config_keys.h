#pragma once
// One declarative key table per configuration section (docs/architecture.md "Key tables"):
// each plain key's name, kind, access into the section struct, unit, range and one-line doc.
// The parser, the effective-configuration dump, the generated reference (key_reference.h,
// `dustflow check --keys`) and the key test all loop over these tables; the default of every
// key is the struct's own default initialiser.
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "dustflow/config/config.h"

namespace dustflow {

/// How a key is read: its TOML type and the check that comes with the kind.
enum class KeyKind {
  Number,       // finite number
  Positive,     // finite number > 0
  NonNegative,  // finite number >= 0
  Integer,      // 64-bit integer >= range.min (stored as long)
  Count,        // integer in [range.min, range.max] stored as int
  Bool,
  String,
  Choice,      // one of `choices`
  NumberList,  // array of finite numbers
  StringList,  // array of strings
  Custom       // read by the section's own code (number-or-word keys, lengths in R* or au)
};

/// A limit beyond the kind's own check: min/max (inclusive unless *_open), applied to a number
/// or to each element of a number list. `message` replaces the generated "expected ..." text.
/// Integer and Count: min is the kind's own bound ("expected an integer >= min") and `message`
/// is the text for a value above max.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  const char* message = nullptr;
};

/// A key's value as the dump writes it; monostate = not written (an unset optional, an empty
/// optional path).
using KeyValue = std::variant<std::monostate, double, long, bool, std::string, std::vector<double>,
                              std::vector<std::string>>;

template <class S>
struct KeySpec {
  const char* name;
  KeyKind kind;
  std::function<KeyValue(const S&)> get;         // the value, for the dump and the default
  std::function<void(S&, const KeyValue&)> set;  // the value read (of the kind's type)
  const char* unit;                              // "" when dimensionless
  Range range;
  const char* doc;
  std::vector<std::string> choices = {};  // KeyKind::Choice: the allowed words
};

const std::vector<KeySpec<StarConfig>>& starKeys();
const std::vector<KeySpec<DiscConfig>>& discKeys();
const std::vector<KeySpec<AnalyticConfig>>& analyticKeys();
const std::vector<KeySpec<GrainConfig>>& grainKeys();
const std::vector<KeySpec<RadiationConfig>>& radiationKeys();
const std::vector<KeySpec<IntegratorConfig>>& integratorKeys();
const std::vector<KeySpec<EventsConfig>>& eventsKeys();
const std::vector<KeySpec<AnalysisConfig>>& analysisKeys();
const std::vector<KeySpec<OutputConfig>>& outputKeys();
const std::vector<KeySpec<LimitsConfig>>& limitsKeys();
const std::vector<KeySpec<FieldsConfig>>& fieldsKeys();
const std::vector<KeySpec<MhdConfig>>& mhdKeys();
const std::vector<KeySpec<WindConfig>>& windKeys();
const std::vector<KeySpec<RadfieldConfig>>& radfieldKeys();
const std::vector<KeySpec<RadfieldSpecies>>& radfieldSpeciesKeys();

/// One row of the key reference (docs/configuration.md).
struct KeyInfo {
  std::string section;
  std::string name;
  KeyKind kind;
  KeyValue default_value;  // from the section struct's default initialiser
  std::string unit;
  std::string doc;
  Range range;
  std::vector<std::string> choices;
};

/// Every key of every table, section by section in the dump's order.
std::vector<KeyInfo> allKeys();

}  // namespace dustflow
