// Configuration loader: TOML -> plain structs, with unknown-key, type and range checks that
// name the file, the section.key and the line (docs/configuration.md).
#include "dustflow/config/config.h"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "dustflow/config/choice_words.h"
#include "dustflow/config/config_keys.h"
#include "dustflow/config/data_files.h"
#include "dustflow/config/output_names.h"
#include "dustflow/config/toml_limits.h"
#include "dustflow/core/units.h"

namespace dustflow {
namespace {

std::string lineOf(const toml::node& node) {
  const auto& src = node.source();
  if (src.begin.line == 0) return " (from --set)";  // only overrides insert nodes without a line
  return " (line " + std::to_string(src.begin.line) + ")";
}

/// Reads keys of one TOML table, remembering which were used so that the rest can be
/// rejected as unknown.
class TableReader {
 public:
  TableReader(const toml::table* table, std::string section, std::string origin)
      : table_(table), section_(std::move(section)), origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    std::string where = origin_ + ": " + qualified(key);
    if (table_) {
      if (const toml::node* n = table_->get(key)) where += lineOf(*n);
    }
    throw InputError(where + ": " + what);
  }

  bool has(const std::string& key) const { return table_ && table_->contains(key); }

  double number(const std::string& key, double fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<double>()) {
      // TOML allows nan and inf literals; no dustflow setting accepts them.
      if (!std::isfinite(*v)) fail(key, "expected a finite number, got " + fmt(*v));
      return *v;
    }
    if (auto v = n->value_exact<int64_t>()) return static_cast<double>(*v);
    fail(key, "expected a number, got " + typeName(*n));
  }
  double positive(const std::string& key, double fallback) {
    double v = number(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v)) fail(key, "expected a finite number > 0, got " + fmt(v));
    return v;
  }
  double nonNegative(const std::string& key, double fallback) {
    double v = number(key, fallback);
    if (!(v >= 0.0) || !std::isfinite(v)) fail(key, "expected a finite number >= 0, got " + fmt(v));
    return v;
  }
  long integer(const std::string& key, long fallback, long min_value) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    auto v = n->value_exact<int64_t>();
    if (!v) fail(key, "expected an integer, got " + typeName(*n));
    if (*v < min_value) fail(key, "expected an integer >= " + std::to_string(min_value));
    return static_cast<long>(*v);
  }
  /// An integer that is stored as int: also bounded above, so that no value wraps around.
  int count(const std::string& key, int fallback, int min_value,
            int max_value = std::numeric_limits<int>::max()) {
    const long v = integer(key, fallback, min_value);
    if (v > max_value) fail(key, "expected an integer <= " + std::to_string(max_value));
    return static_cast<int>(v);
  }
  bool boolean(const std::string& key, bool fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<bool>()) return *v;
    fail(key, "expected true or false, got " + typeName(*n));
  }
  std::string string(const std::string& key, const std::string& fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<std::string>()) return *v;
    fail(key, "expected a string, got " + typeName(*n));
  }
  template <typename E>
  E choice(const std::string& key, E fallback, const std::vector<std::pair<std::string, E>>& map) {
    if (!has(key)) {
      use(key);
      return fallback;
    }
    std::vector<std::string> words;
    for (const auto& entry : map) words.push_back(entry.first);
    const std::string s = word(key, words);
    for (const auto& [name, value] : map)
      if (name == s) return value;
    return fallback;  // not reached: word() accepts only the listed words
  }
  /// A string that must be one of `words` (the key must be present).
  std::string word(const std::string& key, const std::vector<std::string>& words) {
    const std::string s = string(key, "");
    std::string allowed;
    for (const std::string& name : words) {
      if (name == s) return s;
      allowed += (allowed.empty() ? "" : ", ") + ("\"" + name + "\"");
    }
    fail(key, "expected one of " + allowed + ", got \"" + s + "\"");
  }
  /// The node of `key` (null if absent), marked as read: for keys with structure.
  const toml::node* take(const std::string& key) { return use(key); }
  const std::string& origin() const { return origin_; }
  /// Marks an absent key as known (it keeps its default).
  void known(const std::string& key) { use(key); }
  std::vector<double> numberList(const std::string& key, const std::vector<double>& fallback) {
    const toml::node* n = use(key);
    if (!n) return fallback;
    const toml::array* arr = n->as_array();
    if (!arr) fail(key, "expected an array of numbers, got " + typeName(*n));
    std::vector<double> out;
    for (const auto& el : *arr) {
      if (auto v = el.value<double>()) {
        if (!std::isfinite(*v)) fail(key, "expected finite numbers, found " + fmt(*v));
        out.push_back(*v);
      } else {
        fail(key, "expected an array of numbers, found " + typeName(el));
      }
    }
    return out;
  }
  std::vector<std::string> stringList(const std::string& key) {
    const toml::node* n = use(key);
    if (!n) return {};
    const toml::array* arr = n->as_array();
    if (!arr) fail(key, "expected an array of strings, got " + typeName(*n));
    std::vector<std::string> out;
    for (const auto& el : *arr) {
      if (auto v = el.value<std::string>()) {
        out.push_back(*v);
      } else {
        fail(key, "expected an array of strings, found " + typeName(el));
      }
    }
    return out;
  }
  /// Rejects every key that was not read.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, node] : *table_) {
      std::string key(k.str());
      if (!used_.count(key)) {
        throw InputError(origin_ + ": unknown key '" + qualified(key) + "'" + lineOf(node) +
                         " in section [" + section_ + "]");
      }
    }
  }
  std::string qualified(const std::string& key) const {
    return section_.empty() ? key : section_ + "." + key;
  }

 private:
  const toml::node* use(const std::string& key) {
    used_.insert(key);
    return table_ ? table_->get(key) : nullptr;
  }
  static std::string typeName(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a number";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date/time";
    }
  }
  static std::string fmt(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

  const toml::table* table_;
  std::string section_;
  std::string origin_;
  std::set<std::string> used_;
};

/// True when `v` lies outside `range`.
bool outside(double v, const Range& range) {
  const bool low = range.min_open ? !(v > range.min) : !(v >= range.min);
  const bool high = range.max_open ? !(v < range.max) : !(v <= range.max);
  return low || high;
}

/// "expected 1 <= value < 2": the generated text of a range without its own message.
std::string rangeText(const Range& range) {
  std::ostringstream os;
  os << "expected ";
  if (std::isfinite(range.min)) os << range.min << (range.min_open ? " < " : " <= ");
  os << "value";
  if (std::isfinite(range.max)) os << (range.max_open ? " < " : " <= ") << range.max;
  return os.str();
}

void checkRange(TableReader& r, const char* name, double v, const Range& range) {
  if (outside(v, range)) r.fail(name, range.message ? range.message : rangeText(range));
}

/// An integer key: the kind's lower bound range.min, then range.max with the range's message.
long readInteger(TableReader& r, const char* name, KeyKind kind, const Range& range) {
  const long min =
      std::isfinite(range.min) ? static_cast<long>(range.min) : std::numeric_limits<long>::min();
  const long v =
      kind == KeyKind::Count ? r.count(name, 0, static_cast<int>(min)) : r.integer(name, 0, min);
  if (static_cast<double>(v) > range.max)
    r.fail(name, range.message ? range.message
                               : "expected an integer <= " + std::to_string(long(range.max)));
  return v;
}

/// One present key, read and checked as its kind and range say.
KeyValue readKey(TableReader& r, const char* name, KeyKind kind, const Range& range,
                 const std::vector<std::string>& choices) {
  switch (kind) {
    case KeyKind::Number:
    case KeyKind::Positive:
    case KeyKind::NonNegative: {
      const double v = kind == KeyKind::Number     ? r.number(name, 0.0)
                       : kind == KeyKind::Positive ? r.positive(name, 0.0)
                                                   : r.nonNegative(name, 0.0);
      checkRange(r, name, v, range);
      return v;
    }
    case KeyKind::Integer:
    case KeyKind::Count:
      return readInteger(r, name, kind, range);
    case KeyKind::Bool:
      return r.boolean(name, false);
    case KeyKind::String:
      return r.string(name, "");
    case KeyKind::Choice:
      return r.word(name, choices);
    case KeyKind::NumberList: {
      std::vector<double> v = r.numberList(name, {});
      for (double x : v) checkRange(r, name, x, range);
      return v;
    }
    case KeyKind::StringList:
      return r.stringList(name);
    case KeyKind::Custom:
      break;
  }
  return {};
}

/// Reads every table key of a section that is given; absent keys keep the struct's default.
/// Custom keys are left to the section's own code.
template <class S>
void readKeys(TableReader& r, const std::vector<KeySpec<S>>& keys, S& s) {
  for (const KeySpec<S>& k : keys) {
    if (k.kind == KeyKind::Custom) continue;
    if (!r.has(k.name)) {
      r.known(k.name);
      continue;
    }
    k.set(s, readKey(r, k.name, k.kind, k.range, k.choices));
  }
}

const toml::table* sectionTable(const toml::table& root, const std::string& name,
                                const std::string& origin) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table()) {
    throw InputError(origin + ": '" + name + "'" + lineOf(*n) + " must be a table [" + name + "]");
  }
  return n->as_table();
}

void readStar(TableReader& r, StarConfig& s) {
  readKeys(r, starKeys(), s);
  r.finish();
}

/// [disc]: the table keys, the inner rim in R* or au, and the τ grid's rules.
void readDisc(TableReader& r, DiscConfig& d, const UnitSystem& units) {
  readKeys(r, discKeys(), d);
  if (r.has("r_in_rstar") && r.has("r_in_au"))
    r.fail("r_in_au", "give r_in_rstar or r_in_au, not both");
  if (r.has("r_in_au")) {
    d.r_in_rstar = units.auToScaled(r.positive("r_in_au", 0.0));
  } else {
    r.positive("r_in_au", 1.0);  // marks the key as known
    d.r_in_rstar = r.positive("r_in_rstar", d.r_in_rstar);
  }
  if (!(d.r_in_rstar > 1.0))
    r.fail("r_in_rstar", "the inner rim must lie outside the star (> 1 R*)");
  if (d.tau_substeps % 2) r.fail("tau_substeps", "expected an even number (Simpson's rule)");
  if (d.tau_grid_nr != 0 && d.tau_grid_nr < 16) r.fail("tau_grid_nr", "expected 0 (auto) or >= 16");
  r.finish();
}

/// A key given that the analytic model `model` does not use is an input error with its line.
void rejectUnused(TableReader& r, const std::string& key, DiscModel model, const std::string& why) {
  if (r.has(key))
    r.fail(key, "not used by disc.model = \"" + std::string(toString(model)) + "\"" + why);
}

/// The [analytic] keys, each checked for its own range, then the rules between them.
void readAnalyticKeys(TableReader& r, AnalyticConfig& a) {
  if (r.has("mu_per_t0") && r.has("stokes")) r.fail("stokes", "give mu_per_t0 or stokes, not both");
  readKeys(r, analyticKeys(), a);
  if (a.gas_velocity_rstar_per_t0.size() != 3) {
    r.fail("gas_velocity_rstar_per_t0", "expected three components [u_rho, u_phi, u_z] in R*/t0");
  }
}

void applyUniform(TableReader& r, AnalyticConfig& a, AnalyticGravity given) {
  const DiscModel m = DiscModel::Uniform;
  rejectUnused(r, "stokes", m, ": uniform gas has no orbital frequency; give mu_per_t0");
  rejectUnused(r, "scale_height_rstar", m, "");
  rejectUnused(r, "eta", m, "");
  if (given == AnalyticGravity::Default) a.gravity = AnalyticGravity::None;
  if (a.gravity != AnalyticGravity::Vertical) {
    rejectUnused(r, "omega_per_t0", m,
                 " with gravity = \"" + std::string(toString(a.gravity)) +
                     "\" (only with gravity = \"vertical\")");
  }
  if (!a.mu_per_t0) a.mu_per_t0 = 1.0;
}

void applyVerticalOscillator(TableReader& r, AnalyticConfig& a, AnalyticGravity given) {
  rejectUnused(r, "scale_height_rstar", DiscModel::VerticalOscillator, "");
  rejectUnused(r, "eta", DiscModel::VerticalOscillator, "");
  if (given != AnalyticGravity::Default && given != AnalyticGravity::Vertical) {
    r.fail("gravity",
           "disc.model = \"vertical_oscillator\" is the vertical oscillator "
           "g = -Omega^2 z: gravity must be \"vertical\"");
  }
  a.gravity = AnalyticGravity::Vertical;
  if (!a.mu_per_t0 && !a.stokes) a.stokes = 1.0;
}

void applyStratifiedEpstein(TableReader& r, AnalyticConfig& a, AnalyticGravity given) {
  rejectUnused(r, "eta", DiscModel::StratifiedEpstein, "");
  if (given == AnalyticGravity::None) {
    r.fail("gravity", "a stratified disc needs vertical gravity: \"vertical\" or \"point_mass\"");
  }
  if (given == AnalyticGravity::Default) a.gravity = AnalyticGravity::Vertical;
  if (!a.mu_per_t0 && !a.stokes) a.stokes = 1e-3;
}

void applySubKeplerian(TableReader& r, AnalyticConfig& a, AnalyticGravity given) {
  const DiscModel m = DiscModel::SubKeplerian;
  rejectUnused(r, "mu_per_t0", m, ": its drag is mu = Omega_K(rho)/St; give stokes");
  rejectUnused(r, "omega_per_t0", m, ": its orbital frequency is Omega_K(rho) = rho^-3/2");
  rejectUnused(r, "scale_height_rstar", m, "");
  if (given != AnalyticGravity::Default && given != AnalyticGravity::PointMass) {
    r.fail("gravity",
           "sub-Keplerian gas is defined against the point-mass Keplerian speed: "
           "gravity must be \"point_mass\"");
  }
  a.gravity = AnalyticGravity::PointMass;
  if (a.gas_velocity_rstar_per_t0[1] != 0.0) {
    r.fail("gas_velocity_rstar_per_t0",
           "the azimuthal gas velocity of sub_keplerian is "
           "v_K (1 - eta): set its u_phi component to 0");
  }
  if (!a.stokes) a.stokes = 0.1;
}

/// [analytic]: the analytic test environments (docs/validation.md). Keys that the chosen
/// disc.model does not use, and contradictory settings, are rejected with their line.
void readAnalytic(TableReader& r, const toml::table* table, DiscModel model, AnalyticConfig& a,
                  const std::string& origin) {
  if (!isAnalyticModel(model)) {
    if (table) {
      throw InputError(origin + ": [analytic]" + lineOf(*table) +
                       " is used only by the analytic disc models (disc.model = \"uniform\", "
                       "\"vertical_oscillator\", \"stratified_epstein\", \"sub_keplerian\"), "
                       "not by disc.model = \"" +
                       toString(model) + "\"");
    }
    return;
  }
  readAnalyticKeys(r, a);
  r.finish();  // unknown keys first, then keys this model does not use
  // The model's gravity and which settings it accepts (docs/validation.md).
  const AnalyticGravity given = a.gravity;
  if (model == DiscModel::Uniform) applyUniform(r, a, given);
  if (model == DiscModel::VerticalOscillator) applyVerticalOscillator(r, a, given);
  if (model == DiscModel::StratifiedEpstein) applyStratifiedEpstein(r, a, given);
  if (model == DiscModel::SubKeplerian) applySubKeplerian(r, a, given);
  if (a.tau_model == AnalyticTauModel::None) {
    rejectUnused(r, "tau0", model, " with tau_model = \"none\"");
    rejectUnused(r, "tau_scale_rstar", model, " with tau_model = \"none\"");
  }
  if (a.tau_model != AnalyticTauModel::LinearRho) {
    rejectUnused(r, "tau_rho0_rstar", model, " unless tau_model = \"linear_rho\"");
  }
}

/// A number, or the one allowed word (e.g. q_star = "mie"); returns true for the word.
bool numberOrWord(TableReader& r, const toml::table* t, const std::string& key, double& value,
                  const std::string& word) {
  const toml::node* n = t ? t->get(key) : nullptr;
  if (n && n->is_string()) {
    if (r.string(key, "") != word) r.fail(key, "expected a positive number or \"" + word + "\"");
    return true;
  }
  value = r.positive(key, value);
  return false;
}

/// [grain] (and the [grain] keys of a [[grains]] entry): the table keys, then the numbers that
/// may be a word and the optical-constants path, relative to the configuration file's folder.
void readGrain(TableReader& r, const toml::table* t, GrainConfig& g, const std::string& base_dir) {
  readKeys(r, grainKeys(), g);
  if (numberOrWord(r, t, "density_kg_m3", g.density_kg_m3, "lnk")) g.density_from_file = true;
  if (numberOrWord(r, t, "q_star", g.q_star, "mie")) g.q_star_mie = true;
  if (r.has("optical_constants")) {
    std::string path = r.string("optical_constants", "");
    if (path.empty()) r.fail("optical_constants", "expected a file name");
    if (path.front() != '/') path = base_dir + "/" + path;
    g.optical_constants = std::filesystem::absolute(path).lexically_normal().string();
  } else {
    r.string("optical_constants", "");
  }
  if ((g.q_star_mie || g.density_from_file) && g.optical_constants.empty()) {
    r.fail(g.q_star_mie ? "q_star" : "density_kg_m3",
           "needs optical_constants = \"file.lnk\" (the measured n, k table)");
  }
}

/// [radiation]: the table keys, the field file relative to the configuration file's folder.
void readRadiation(TableReader& r, RadiationConfig& c, const std::string& base_dir) {
  readKeys(r, radiationKeys(), c);
  if (!c.field_file.empty()) {  // relative to the configuration file's folder, like every path
    if (c.field_file.front() != '/') c.field_file = base_dir + "/" + c.field_file;
    c.field_file = std::filesystem::absolute(c.field_file).lexically_normal().string();
  }
  if (c.field_temperature && c.mode != RadiationMode::Field)
    r.fail("field_temperature",
           "expected false unless mode = \"field\" (the temperature comes from the field file)");
  if ((c.mode == RadiationMode::Field || c.mode == RadiationMode::TTauField) &&
      c.field_file.empty()) {
    r.fail("field_file", std::string("mode = \"") + toString(c.mode) +
                             "\" needs field_file = \"path\" (netCDF or ASCII f(r, theta) table)");
  }
  r.finish();
}

void readIntegrator(TableReader& r, IntegratorConfig& c) {
  readKeys(r, integratorKeys(), c);
  const bool arkode = c.method == MethodChoice::ArkImex || c.method == MethodChoice::Dirk;
  if (c.linear_solver == LinearSolverChoice::KluBatch && arkode)
    r.fail("linear_solver", std::string("\"klu-batch\" integrates with CVODE's BDF; it cannot be "
                                        "combined with method = \"") + toString(c.method) + "\"");
  if (c.stability_limit_detection && arkode)
    r.fail("stability_limit_detection",
           std::string("expected false with method = \"") + toString(c.method) +
               "\" (a CVODE BDF option)");
  if (c.ark_order != 0 && c.ark_order < 3)
    r.fail("ark_order", "expected 0 (ARKODE's default) or an order 3 to 5");
  if (c.linear_solver == LinearSolverChoice::KluBatch && c.method == MethodChoice::Adams)
    r.fail("linear_solver",
           "\"klu-batch\" integrates with BDF; it cannot be combined with "
           "method = \"adams\" (use \"auto\" or \"bdf\", or linear_solver = \"dense\")");
  if (c.stability_limit_detection && c.linear_solver == LinearSolverChoice::KluBatch)
    r.fail("stability_limit_detection",
           "expected false with linear_solver = \"klu-batch\" (the option is applied to the "
           "dense BDF solver only)");
  if (c.stability_limit_detection && c.method == MethodChoice::Adams)
    r.fail("stability_limit_detection",
           "expected false with method = \"adams\" (stability-limit detection is a BDF option)");
  r.finish();
}

/// Fails `key` if two of `levels` give one output name (`name_of`): equal levels, or levels
/// that agree to the 10 significant digits the name keeps.
void checkDistinctNames(TableReader& r, const char* key, const std::vector<double>& levels,
                        std::string (*name_of)(double), const char* unit) {
  for (size_t i = 0; i < levels.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (name_of(levels[j]) != name_of(levels[i])) continue;
      std::ostringstream msg;
      msg.precision(17);
      msg << "levels " << levels[j] << " and " << levels[i] << unit << " both give the output name "
          << name_of(levels[i]) << "; expected distinct levels (to 10 significant digits)";
      r.fail(key, msg.str());
    }
  }
}

void readEvents(TableReader& r, EventsConfig& e) {
  readKeys(r, eventsKeys(), e);
  if (e.r_max_rstar <= e.r_min_rstar) r.fail("r_max_rstar", "expected r_max_rstar > r_min_rstar");
  checkDistinctNames(r, "tau_levels", e.tau_levels, tauLevelWord, "");
  r.finish();
}

void readAnalysis(TableReader& r, AnalysisConfig& a) {
  readKeys(r, analysisKeys(), a);
  checkDistinctNames(r, "temperature_levels_k", a.temperature_levels_k, timeAboveName, " K");
  r.finish();
}

void readOutput(TableReader& r, OutputConfig& o) {
  readKeys(r, outputKeys(), o);
  if (o.path.empty()) r.fail("path", "expected a non-empty file name");
  r.finish();
}

void readLimits(TableReader& r, LimitsConfig& l) {
  readKeys(r, limitsKeys(), l);
  r.finish();
}

constexpr double kSampleBytes = 80.0;  // one trajectory sample in memory (core/trajectory.h)

/// "8e+18 bytes (7.5e+09 GiB)": the memory a request would need.
std::string memoryText(double bytes) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g bytes (%.3g GiB)", bytes, bytes / 1073741824.0);
  return buf;
}

/// Fails on `key` when `amount` exceeds the limit `limit_key` = `limit` (docs/reliability.md).
void checkLimit(TableReader& r, const std::string& key, const std::string& what, double amount,
                double bytes_each, const std::string& limit_key, long limit) {
  if (!(amount > static_cast<double>(limit))) return;
  char n[32];
  std::snprintf(n, sizeof n, "%.3g", amount);
  r.fail(key, what + " = " + n + " would need " + memoryText(amount * bytes_each) +
                  "; the limit is limits." + limit_key + " = " + std::to_string(limit) +
                  " (raise it in [limits] to allow this)");
}

/// Nodes of an axis over `length` whose spacing starts at `step` and grows by `growth` per node.
double axisNodes(double length, double step, double growth) {
  if (growth <= 1.0 + 1e-12) return length / step + 1.0;
  return std::log1p(length * (growth - 1.0) / step) / std::log(growth) + 1.0;
}

/// Samples per grain (t_end / cadence) and the τ-table size of the Herbig Ae disc.
void checkRunLimits(TableReader& out, TableReader& disc, const Config& c) {
  const double samples = c.integrator.t_end_days / c.output.cadence_days + 1.0;
  checkLimit(out, "cadence_days",
             "integrator.t_end_days / output.cadence_days + 1 samples per grain", samples,
             kSampleBytes, "max_samples_per_grain", c.limits.max_samples_per_grain);
  if (c.disc.model != DiscModel::HerbigAe) return;  // only the Herbig Ae disc builds a τ table
  const double w = c.disc.rim_width_rin * c.disc.r_in_rstar;  // as HerbigAeDisc::buildTauGrid
  const double r_lo = std::max(1e-3, std::min(c.events.r_min_rstar, c.disc.r_in_rstar - 60.0 * w));
  const double nr = c.disc.tau_grid_nr > 0
                        ? c.disc.tau_grid_nr
                        : std::ceil((1.02 * c.events.r_max_rstar - r_lo) / (0.25 * w)) + 1.0;
  checkLimit(disc, c.disc.tau_grid_nr > 0 ? "tau_grid_nr" : "rim_width_rin",
             "the τ table's tau_grid_nr x tau_grid_ns points", nr * c.disc.tau_grid_ns,
             sizeof(double), "max_grid_points", c.limits.max_grid_points);
}

/// The snapshot count of `make-wind` (an int in the PLUTO dump list, computed without a wrap)
/// and the bytes of its dump files: 5 fields of n_r x n_theta words of 4 (flt) or 8 (dbl) bytes.
void checkWindSeriesLimits(TableReader& wind, const Config& c) {
  const WindConfig& w = c.wind;
  const double dumps = std::ceil(w.duration_days / w.interval_days - 1e-9) + 1.0;
  const double word = w.precision == "dbl" ? 8.0 : 4.0;
  const double dump_bytes = 5.0 * double(w.n_r) * w.n_theta * word;
  checkLimit(wind, "interval_days", "duration_days / interval_days + 1 snapshots", dumps,
             dump_bytes, "max_wind_snapshots", c.limits.max_wind_snapshots);
  checkLimit(wind, "interval_days",
             "the bytes of the dump files (snapshots x 5 fields x n_r x n_theta words)",
             dumps * dump_bytes, 1.0, "max_wind_bytes", c.limits.max_wind_bytes);
  if (!(dumps <= static_cast<double>(std::numeric_limits<int>::max()))) {
    char n[32];
    std::snprintf(n, sizeof n, "%.3g", dumps);
    wind.fail("interval_days", std::string("duration_days / interval_days + 1 = ") + n +
                                   " snapshots; expected at most " +
                                   std::to_string(std::numeric_limits<int>::max()) +
                                   " (the PLUTO dump index is an int)");
  }
}

/// Grid sizes of `dustflow fields`, `radfield` and `make-wind`.
void checkGridLimits(TableReader& fields, TableReader& radfield, TableReader& wind,
                     const Config& c) {
  const long max = c.limits.max_grid_points;
  checkLimit(fields, "n_rho", "n_rho x n_z", double(c.fields.n_rho) * c.fields.n_z, sizeof(double),
             "max_grid_points", max);
  const RadfieldConfig& f = c.radfield;
  const double rho = axisNodes((f.rho_max_rin - f.rho_min_rin), f.drho_min_rin, f.rho_growth);
  const double s = f.s_fine_max / f.ds + axisNodes(f.s_max, f.ds, f.s_growth);
  checkLimit(radfield, "drho_min_rin", "the source grid's (rho, s) nodes", rho * s,
             sizeof(double) * std::max(1, f.n_bands), "max_grid_points", max);
  const double r = axisNodes((f.r_max_rin - f.r_min_rin), f.dr_min_rin, f.r_growth);
  const double el = f.elevation_fine_max_deg / f.delevation_deg +
                    axisNodes(f.elevation_max_deg, f.delevation_deg, f.elevation_growth);
  checkLimit(radfield, "dr_min_rin", "the output grid's (r, theta) nodes", r * el,
             sizeof(double) * std::max(1, f.n_bands), "max_grid_points", max);
  checkLimit(radfield, "n_mu", "the directions n_mu x (mu_breaks + 1) x n_phi",
             double(f.n_mu) * (f.mu_breaks.size() + 1) * f.n_phi, sizeof(double), "max_grid_points",
             max);
  checkLimit(wind, "n_r", "n_r x n_theta", double(c.wind.n_r) * c.wind.n_theta, sizeof(double) * 4,
             "max_grid_points", max);
  checkWindSeriesLimits(wind, c);
}

void readFields(TableReader& r, FieldsConfig& f) {
  readKeys(r, fieldsKeys(), f);
  if (f.rho_max_rstar <= f.rho_min_rstar) r.fail("rho_max_rstar", "expected > rho_min_rstar");
  if (f.z_max_rstar <= f.z_min_rstar) r.fail("z_max_rstar", "expected > z_min_rstar");
  r.finish();
}

/// [mhd] (docs/model.md §5; docs/ttau_wind.md): only with disc.model = "mhd_wind".
void readMhd(TableReader& r, const toml::table* table, DiscModel model, MhdConfig& m,
             const std::string& origin, const std::string& base_dir) {
  if (model != DiscModel::MhdWind) {
    if (table) {
      throw InputError(origin + ": [mhd]" + lineOf(*table) +
                       " is used only by disc.model = \"mhd_wind\", not by disc.model = \"" +
                       toString(model) + "\"");
    }
    return;
  }
  readKeys(r, mhdKeys(), m);
  if (m.directory.empty())
    r.fail("directory", "disc.model = \"mhd_wind\" needs the PLUTO folder (or netCDF series file)");
  if (m.directory.front() != '/') m.directory = base_dir + "/" + m.directory;
  m.directory = std::filesystem::absolute(m.directory).lexically_normal().string();
  if (m.temperature == "pressure" && m.pressure_name.empty())
    r.fail("temperature", "\"pressure\" needs pressure_name (the PLUTO pressure variable)");
  if (m.r_in_thin_rstar >= m.r_in_thick_rstar)
    r.fail("r_in_thin_rstar", "expected 0 (auto) or < r_in_thick_rstar");
  r.finish();
}

/// [wind]: the synthetic wind of `dustflow make-wind` (docs/ttau_wind.md).
void readWind(TableReader& r, WindConfig& w) {
  readKeys(r, windKeys(), w);
  if (w.r_max_rstar <= w.r_min_rstar) r.fail("r_max_rstar", "expected > r_min_rstar");
  if (w.column_r_max_rstar < w.column_r_min_rstar)
    r.fail("column_r_max_rstar", "expected >= column_r_min_rstar");
  r.finish();
}

/// The spectral keys of [radfield]: band edges and the medium's optical constants (default:
/// Dorschner olivine, relative to the configuration file's folder).
void checkRadfieldSpectral(TableReader& r, RadfieldConfig& f, const std::string& base_dir) {
  if (f.lambda_max_um <= f.lambda_min_um) r.fail("lambda_max_um", "expected > lambda_min_um");
  if (!f.band_edges_um.empty()) {
    if (f.band_edges_um.size() < 2 || f.band_edges_um.size() > 65)
      r.fail("band_edges_um", "expected 2..65 edges [um]");
    for (size_t k = 0; k < f.band_edges_um.size(); ++k) {
      if (!(f.band_edges_um[k] > (k ? f.band_edges_um[k - 1] : 0.0)) ||
          !std::isfinite(f.band_edges_um[k]))
        r.fail("band_edges_um", "expected positive, strictly increasing edges [um]");
    }
  }
  std::string path = r.string("optical_constants", "");
  if (r.has("optical_constants") && path.empty())
    r.fail("optical_constants", "expected a file name");
  if (path.empty()) path = dataFile(kDefaultOpticalConstantsFile);
  if (path.front() != '/') path = base_dir + "/" + path;
  f.optical_constants = std::filesystem::absolute(path).lexically_normal().string();
}

/// A path key relative to the configuration file's folder, absolute after reading ("" if absent).
std::string pathKey(TableReader& r, const std::string& key, const std::string& base_dir) {
  std::string path = r.string(key, "");
  if (r.has(key) && path.empty()) r.fail(key, "expected a file name");
  if (path.empty()) return path;
  if (path.front() != '/') path = base_dir + "/" + path;
  return std::filesystem::absolute(path).lexically_normal().string();
}

/// One [[radfield.species]] table.
RadfieldSpecies readRadfieldSpecies(TableReader& r, const RadfieldConfig& f,
                                    const std::string& base_dir) {
  RadfieldSpecies sp;
  readKeys(r, radfieldSpeciesKeys(), sp);
  sp.optical_constants = pathKey(r, "optical_constants", base_dir);
  if (sp.optical_constants.empty()) sp.optical_constants = f.optical_constants;
  if (sp.label.find_first_of(std::string(" \t\n\0/", 5)) != std::string::npos)
    r.fail("label", "expected a name without spaces, tabs, newlines, NUL or '/'");
  r.finish();
  return sp;
}

/// [[radfield.species]] and the rules of the mixture and the sublimation rim.
void readRadfieldMixture(TableReader& r, RadfieldConfig& f, const std::string& base_dir) {
  if (const toml::node* n = r.take("species")) {
    const toml::array* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables())
      r.fail("species", "expected an array of tables [[radfield.species]]");
    if (arr->size() > 16) r.fail("species", "expected at most 16 species");
    for (std::size_t k = 0; k < arr->size(); ++k) {
      TableReader sr(arr->get(k)->as_table(), "radfield.species[" + std::to_string(k) + "]",
                     r.origin());
      f.species.push_back(readRadfieldSpecies(sr, f, base_dir));
      if (f.species.back().label.empty()) f.species.back().label = "species" + std::to_string(k);
      for (std::size_t j = 0; j < k; ++j) {
        if (f.species[j].radius_um == f.species[k].radius_um)
          sr.fail("radius_um", "expected a radius no other species has (a run takes a grain's "
                               "temperature from the species of its radius)");
        if (f.species[j].label == f.species[k].label)
          sr.fail("label", "expected a label no other species has, got \"" +
                               f.species[k].label + "\" twice");
      }
    }
    double total = 0.0;
    for (const RadfieldSpecies& sp : f.species) total += sp.abundance;
    if (!(total > 0.0)) r.fail("species", "expected at least one species with abundance > 0");
  }
  const bool mixture = !f.species.empty() || f.rim != "fixed";
  if (mixture && f.spectral != "bands")
    r.fail(f.species.empty() ? "rim" : "species",
           "grain species and the sublimation rim need radfield.spectral = \"bands\"");
  if (f.reservoir != "bounded" && f.rim != "sublimation")
    r.fail("reservoir", "expected \"bounded\" unless radfield.rim = \"sublimation\"");
}

void readRadfield(TableReader& r, RadfieldConfig& f, const std::string& base_dir) {
  readKeys(r, radfieldKeys(), f);
  if (f.r_max_rin <= f.r_min_rin) r.fail("r_max_rin", "expected > r_min_rin");
  for (size_t k = 0; k < f.mu_breaks.size(); ++k) {
    if (!(f.mu_breaks[k] > (k ? f.mu_breaks[k - 1] : 0.0) && f.mu_breaks[k] < 1.0))
      r.fail("mu_breaks", "expected increasing values inside (0, 1)");
  }
  checkRadfieldSpectral(r, f, base_dir);
  readRadfieldMixture(r, f, base_dir);
  r.finish();
}

double lengthKey(TableReader& r, const std::string& base, const UnitSystem& units, bool required,
                 bool allow_negative) {
  const std::string k_r = base + "_rstar", k_au = base + "_au";
  if (r.has(k_r) && r.has(k_au)) r.fail(k_au, "give " + k_r + " or " + k_au + ", not both");
  if (!r.has(k_r) && !r.has(k_au)) {
    r.number(k_r, 0.0);
    r.number(k_au, 0.0);
    if (required) r.fail(k_r, "missing: give " + k_r + " or " + k_au);
    return std::nan("");
  }
  double v = r.has(k_r) ? r.number(k_r, 0.0) : units.auToScaled(r.number(k_au, 0.0));
  r.number(k_r, 0.0);
  r.number(k_au, 0.0);
  if (!std::isfinite(v) || (!allow_negative && v <= 0.0)) {
    r.fail(r.has(k_r) ? k_r : k_au,
           allow_negative ? "expected a finite number" : "expected a positive finite length");
  }
  return v;
}

/// phi_deg [deg] as radians: finite and within ±360° (a larger angle is a typing error, and
/// beyond ~1e16 degrees the start angle would be rounding noise).
double startAngleRad(TableReader& r) {
  const double phi_deg = r.number("phi_deg", 0.0);
  if (!(std::abs(phi_deg) <= 360.0)) r.fail("phi_deg", "expected a finite start angle within ±360 degrees");
  return phi_deg * constants::kPi / 180.0;
}

/// `key` as a name written to the output: no control character (a NUL would cut it short).
std::string printableName(TableReader& r, const char* key, const std::string& fallback) {
  const std::string name = r.string(key, fallback);
  for (size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "U+%04X", unsigned(c));
      r.fail(key, std::string("expected no control characters; found ") + code + " at character " +
                      std::to_string(i + 1));
    }
  }
  return name;
}

GrainStart readGrainStart(TableReader& r, const toml::table* table, const Config& c,
                          const UnitSystem& units, int line, const std::string& base_dir) {
  GrainStart g;
  g.source_line = line;
  g.grain = c.grain;
  g.label = printableName(r, "label", "");
  g.rho_rstar = lengthKey(r, "rho", units, true, false);
  g.phi_rad = startAngleRad(r);
  double z = lengthKey(r, "z", units, false, true);
  if (r.has("tau")) {
    if (std::isfinite(z)) r.fail("tau", "give z_rstar/z_au or tau, not both");
    g.tau = r.positive("tau", 1.0);
  } else {
    r.number("tau", 0.0);
    if (!std::isfinite(z)) r.fail("rho_rstar", "missing start height: give z_rstar, z_au or tau");
    g.z_rstar = z;
  }
  g.below_midplane = r.boolean("below_midplane", false);
  g.velocity = r.choice<InitialVelocity>("velocity", InitialVelocity::Gas,
                                         initialVelocityWords());
  readGrain(r, table, g.grain, base_dir);
  r.finish();
  if (g.z_rstar) {
    const double rr = std::hypot(g.rho_rstar, *g.z_rstar);
    if (rr <= 1.0)
      r.fail("rho_rstar", "start position r = " + std::to_string(rr) + " R* is inside the star");
    if (rr < c.events.r_min_rstar || rr > c.events.r_max_rstar ||
        std::abs(*g.z_rstar) / g.rho_rstar > c.events.max_z_over_rho) {
      r.fail("rho_rstar", "start position (rho, z) = (" + std::to_string(g.rho_rstar) + ", " +
                              std::to_string(*g.z_rstar) + ") R* is outside the domain [events]");
    }
  }
  return g;
}

/// A number or a list of numbers, all positive.
std::vector<double> positiveList(TableReader& r, const toml::table* t, const std::string& key,
                                 const std::vector<double>& fallback) {
  const toml::node* n = t ? t->get(key) : nullptr;
  std::vector<double> v = fallback;
  if (n && n->is_array()) {
    v = r.numberList(key, fallback);
  } else if (n) {
    v = {r.number(key, 0.0)};
  } else {
    r.number(key, 0.0);
  }
  if (v.empty()) r.fail(key, "expected at least one value");
  for (double x : v)
    if (!(x > 0.0) || !std::isfinite(x)) r.fail(key, "expected positive finite values");
  return v;
}

/// [min, max] pair of finite numbers with min <= max.
std::pair<double, double> rangeKey(TableReader& r, const std::string& key, double scale) {
  const std::vector<double> v = r.numberList(key, {});
  if (v.size() != 2 || !(v[0] <= v[1]) || !std::isfinite(v[0]) || !std::isfinite(v[1]))
    r.fail(key, "expected [min, max] with min <= max");
  return {v[0] * scale, v[1] * scale};
}

/// A seed's start positions: the ϱ range [R*] and the z [R*] or τ range, with the point counts.
void readSeedPositions(TableReader& r, const UnitSystem& units, SeedConfig& s) {
  if (r.has("rho_rstar") == r.has("rho_au"))
    r.fail("rho_rstar", "give rho_rstar = [min, max] or rho_au, exactly one");
  const double au = units.auToScaled(1.0);
  std::tie(s.rho_min_rstar, s.rho_max_rstar) =
      r.has("rho_rstar") ? rangeKey(r, "rho_rstar", 1.0) : rangeKey(r, "rho_au", au);
  r.numberList(r.has("rho_rstar") ? "rho_au" : "rho_rstar", {});
  if (!(s.rho_min_rstar > 0.0)) r.fail("rho_rstar", "expected positive radii");
  const int vertical = r.has("z_rstar") + r.has("z_au") + r.has("tau");
  if (vertical != 1) r.fail("z_rstar", "give exactly one of z_rstar, z_au or tau = [min, max]");
  s.by_tau = r.has("tau");
  if (s.by_tau) {
    std::tie(s.v_min, s.v_max) = rangeKey(r, "tau", 1.0);
    if (!(s.v_min > 0.0)) r.fail("tau", "expected positive optical depths");
  } else {
    std::tie(s.v_min, s.v_max) =
        r.has("z_rstar") ? rangeKey(r, "z_rstar", 1.0) : rangeKey(r, "z_au", au);
  }
  for (const char* k : {"z_rstar", "z_au", "tau"}) r.numberList(k, {});
  s.n_rho = r.count("n_rho", 1, 1);
  s.n_vertical = r.count(s.by_tau ? "n_tau" : "n_z", 1, 1);
  r.integer(s.by_tau ? "n_z" : "n_tau", 1, 1);
  s.n = r.count("n", 0, 0);
  s.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0));
  if (s.kind == SeedConfig::Kind::Random && s.n < 1)
    r.fail("n", "a random seed needs n >= 1 samples");
}

/// A seed's grain radii [μm] (a list, or radius_um_log = [min, max, count]), densities
/// [kg m^-3] and optional ⟨Q⟩* per radius; the grain count is bounded by limits.max_grains.
void readSeedGrains(TableReader& r, const toml::table* t, const Config& c, SeedConfig& s) {
  if (r.has("radius_um") && r.has("radius_um_log"))
    r.fail("radius_um_log", "give radius_um or radius_um_log, not both");
  if (r.has("radius_um_log")) {
    const std::vector<double> v = r.numberList("radius_um_log", {});
    if (v.size() != 3 || !(v[0] > 0) || !(v[1] >= v[0]) || v[2] < 1 || v[2] != std::floor(v[2]))
      r.fail("radius_um_log",
             "expected [min, max, count] with 0 < min <= max and an integer count");
    checkLimit(r, "radius_um_log", "the radius count", v[2], sizeof(GrainStart), "max_grains",
               c.limits.max_grains);
    const int n = static_cast<int>(v[2]);
    for (int i = 0; i < n; ++i)
      s.radii_um.push_back(n == 1 ? v[0] : v[0] * std::pow(v[1] / v[0], double(i) / (n - 1)));
    r.number("radius_um", 0.0);
  } else {
    s.radii_um = positiveList(r, t, "radius_um", {c.grain.radius_um});
  }
  s.densities_kg_m3 = positiveList(r, t, "density_kg_m3", {c.grain.density_kg_m3});
  const double points = s.kind == SeedConfig::Kind::Grid ? double(s.n_rho) * s.n_vertical : s.n;
  checkLimit(r, s.kind == SeedConfig::Kind::Grid ? "n_rho" : "n",
             "the grains so far plus this seed's points x radii x densities",
             c.grains.size() + points * s.radii_um.size() * s.densities_kg_m3.size(),
             sizeof(GrainStart), "max_grains", c.limits.max_grains);
  if (r.has("q_star")) {
    s.q_stars = positiveList(r, t, "q_star", {});
    if (s.q_stars.size() != s.radii_um.size())
      r.fail("q_star", "expected one <Q>* per grain radius (" + std::to_string(s.radii_um.size()) +
                           " radii), got " + std::to_string(s.q_stars.size()));
    if (c.grain.q_star_mie)
      r.fail("q_star", "[grain] q_star = \"mie\" computes <Q>*; give no q_star list here");
  }
}

SeedConfig readSeed(TableReader& r, const toml::table* t, const Config& c, const UnitSystem& units,
                    int line) {
  SeedConfig s;
  s.source_line = line;
  s.kind = r.choice<SeedConfig::Kind>(
      "kind", s.kind, {{"grid", SeedConfig::Kind::Grid}, {"random", SeedConfig::Kind::Random}});
  readSeedPositions(r, units, s);
  readSeedGrains(r, t, c, s);
  s.cells = r.boolean("cells", false);
  if (s.cells && (s.kind != SeedConfig::Kind::Grid || s.n_rho < 2 || s.n_vertical < 2))
    r.fail("cells", "Lagrangian cells need kind = \"grid\" with at least 2 x 2 points");
  s.below_midplane = r.boolean("below_midplane", false);
  s.velocity = r.choice<InitialVelocity>("velocity", InitialVelocity::Gas,
                                         initialVelocityWords());
  s.phi_rad = startAngleRad(r);
  s.label = printableName(r, "label", s.label);
  r.finish();
  return s;
}

/// Uniform deviate in [0, 1) from a 64-bit Mersenne twister (portable: no std distribution).
double uniform01(std::mt19937_64& rng) { return (rng() >> 11) * (1.0 / 9007199254740992.0); }

/// Expands one seed into grains (and cells) appended to the configuration.
void expandSeed(const SeedConfig& s, Config& c) {
  std::mt19937_64 rng(s.seed);
  auto vertical = [&](double u) {  // u in [0, 1]: z linear, τ logarithmic
    return s.by_tau ? s.v_min * std::pow(s.v_max / s.v_min, u) : s.v_min + (s.v_max - s.v_min) * u;
  };
  auto frac = [](int i, int n) { return n == 1 ? 0.0 : double(i) / (n - 1); };
  for (size_t ia = 0; ia < s.radii_um.size(); ++ia) {
    const double a = s.radii_um[ia];
    for (double dens : s.densities_kg_m3) {
      GrainStart g;
      g.grain = c.grain;
      g.grain.radius_um = a;
      if (!s.q_stars.empty()) g.grain.q_star = s.q_stars[ia];
      g.grain.density_kg_m3 = dens;
      g.velocity = s.velocity;
      g.phi_rad = s.phi_rad;
      g.below_midplane = s.below_midplane;
      g.source_line = s.source_line;
      g.from_seed = true;
      const int first = static_cast<int>(c.grains.size());
      const int n_total = s.kind == SeedConfig::Kind::Grid ? s.n_rho * s.n_vertical : s.n;
      for (int k = 0; k < n_total; ++k) {
        const bool grid = s.kind == SeedConfig::Kind::Grid;
        const int i = grid ? k / s.n_vertical : k, j = grid ? k % s.n_vertical : 0;
        const double ur = grid ? frac(i, s.n_rho) : uniform01(rng);
        const double uv = grid ? frac(j, s.n_vertical) : uniform01(rng);
        g.rho_rstar = s.rho_min_rstar + (s.rho_max_rstar - s.rho_min_rstar) * ur;
        g.z_rstar.reset();
        g.tau.reset();
        if (s.by_tau) {
          g.tau = vertical(uv);
        } else {
          g.z_rstar = (s.below_midplane ? -1.0 : 1.0) * vertical(uv);
        }
        char label[128];
        std::snprintf(label, sizeof label, grid ? "%s_a%g_r%g_i%d_j%d" : "%s_a%g_r%g_n%d",
                      s.label.c_str(), a, dens, grid ? i : k, j);
        g.label = label;
        c.grains.push_back(g);
      }
      if (!s.cells) continue;
      for (int i = 0; i + 1 < s.n_rho; ++i) {
        for (int j = 0; j + 1 < s.n_vertical; ++j) {
          auto at = [&](int ii, int jj) { return first + ii * s.n_vertical + jj; };
          c.cells.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      }
    }
  }
}

VariantConfig readVariant(TableReader& r) {
  VariantConfig v;
  v.name = printableName(r, "name", "");
  if (v.name.empty() || v.name.find_first_of(" \t") != std::string::npos)
    r.fail("name", "expected a non-empty name without blanks");
  v.overrides = r.stringList("set");
  for (const std::string& o : v.overrides) {
    if (o.find('=') == std::string::npos) r.fail("set", "expected \"section.key=value\" entries");
    std::string key = o.substr(0, o.find('='));
    key.erase(key.find_last_not_of(' ') + 1);
    if (key == "output.path")
      r.fail("set", "variant \"" + v.name + "\" sets output.path; every variant is written to "
                    "the one output file (set output.path outside [[variants]], or use -o)");
  }
  r.finish();
  return v;
}

/// The folder of the configuration file, for resolving relative paths in it.
std::string baseDir(const std::string& origin) {
  const auto slash = origin.find_last_of('/');
  return slash == std::string::npos ? "." : origin.substr(0, slash);
}

/// Applies one "section.key=value" override to the parsed table.
void applyOverride(toml::table& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + text + ": expected section.key=value");
  }
  std::string path = text.substr(0, eq);
  std::string value = text.substr(eq + 1);
  while (!path.empty() && path.back() == ' ') path.pop_back();
  checkTomlLimits(path + " = " + value,
                  "--set " + (text.size() > 60 ? text.substr(0, 60) + "..." : text));
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // bare words are strings
  }
  toml::table* t = &root;
  std::string rest = path;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    std::string sec = rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    if (!t->contains(sec)) t->insert(sec, toml::table{});
    t = t->get_as<toml::table>(sec);
    if (!t) throw InputError("--set " + text + ": '" + sec + "' is not a section");
  }
  if (rest.empty()) throw InputError("--set " + text + ": expected section.key=value");
  t->insert_or_assign(rest, *parsed.get("v"));
}

}  // namespace

static void readSeedsAndVariants(const toml::table& root, Config& c, const UnitSystem& units,
                                 const std::string& origin) {
  for (const char* section : {"seeds", "variants"}) {
    const toml::node* n = root.get(section);
    if (!n) continue;
    const toml::array* arr = n->as_array();
    if (!arr)
      throw InputError(origin + ": '" + section + "'" + lineOf(*n) +
                       " must be an array of tables [[" + section + "]]");
    int index = 0;
    for (const auto& el : *arr) {
      const toml::table* t = el.as_table();
      if (!t)
        throw InputError(origin + ": " + section + " entry" + lineOf(el) + " must be a table");
      TableReader r(t, std::string(section) + "[" + std::to_string(index++) + "]", origin);
      if (std::string(section) == "seeds") {
        c.seeds.push_back(readSeed(r, t, c, units, static_cast<int>(el.source().begin.line)));
        expandSeed(c.seeds.back(), c);
      } else {
        c.variants.push_back(readVariant(r));
        checkLimit(r, "name", "the grains times the [[variants]]",
                   double(c.grains.size()) * c.variants.size(), sizeof(GrainStart), "max_grains",
                   c.limits.max_grains);
        for (size_t k = 0; k + 1 < c.variants.size(); ++k)
          if (c.variants[k].name == c.variants.back().name)
            r.fail("name", "duplicate variant name");
      }
    }
  }
}

/// The TOML document with the --set overrides applied; only known top-level sections.
toml::table parseToml(const std::string& text, const std::string& origin,
                      const std::vector<std::string>& overrides) {
  checkTomlLimits(text, origin);  // before toml++: no stack exhaustion on hostile nesting
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin + ": TOML syntax error at line " +
                     std::to_string(e.source().begin.line) + ", column " +
                     std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
  for (const auto& o : overrides) applyOverride(root, o);
  static const std::set<std::string> kSections = {
      "star",     "disc",     "analytic", "grain",  "radiation", "integrator",
      "events",   "analysis", "output",   "limits", "fields",    "grains",
      "radfield", "seeds",    "variants", "mhd",    "wind"};
  for (const auto& [k, node] : root) {
    if (!kSections.count(std::string(k.str()))) {
      throw InputError(origin + ": unknown section or key '" + std::string(k.str()) + "'" +
                       lineOf(node) + " at top level");
    }
  }
  return root;
}

/// Every plain section, in the order their limits depend on each other.
void readSections(const toml::table& root, const std::string& origin, Config& c) {
  auto section = [&](const char* name) {
    return TableReader(sectionTable(root, name, origin), name, origin);
  };
  TableReader limits = section("limits");
  readLimits(limits, c.limits);
  TableReader star = section("star");
  readStar(star, c.star);
  const UnitSystem units(c.star.mass_msun, c.star.radius_rsun);
  TableReader disc = section("disc");
  readDisc(disc, c.disc, units);
  TableReader analytic = section("analytic");
  readAnalytic(analytic, sectionTable(root, "analytic", origin), c.disc.model, c.analytic, origin);
  TableReader grain = section("grain");
  readGrain(grain, sectionTable(root, "grain", origin), c.grain, baseDir(origin));
  grain.finish();
  TableReader rad = section("radiation");
  readRadiation(rad, c.radiation, baseDir(origin));
  if (c.disc.tau_source == TauSource::Field && c.radiation.mode != RadiationMode::Field)
    disc.fail("tau_source", std::string("\"field\" takes tau from radiation.field_file: it needs "
                                        "radiation.mode = \"field\", not \"") +
                                toString(c.radiation.mode) + "\"");
  TableReader integ = section("integrator");
  readIntegrator(integ, c.integrator);
  TableReader ev = section("events");
  readEvents(ev, c.events);
  TableReader analysis = section("analysis");
  readAnalysis(analysis, c.analysis);
  TableReader out = section("output");
  readOutput(out, c.output);
  checkRunLimits(out, disc, c);
  TableReader fields = section("fields");
  readFields(fields, c.fields);
  TableReader radfield = section("radfield");
  readRadfield(radfield, c.radfield, baseDir(origin));
  TableReader mhd = section("mhd");
  readMhd(mhd, sectionTable(root, "mhd", origin), c.disc.model, c.mhd, origin, baseDir(origin));
  TableReader wind = section("wind");
  readWind(wind, c.wind);
  checkGridLimits(fields, radfield, wind, c);
}

/// The [[grains]] tables.
void readGrains(const toml::table& root, const std::string& origin, const UnitSystem& units,
                Config& c) {
  const toml::node* gn = root.get("grains");
  if (!gn) return;
  const toml::array* arr = gn->as_array();
  if (!arr)
    throw InputError(origin + ": 'grains'" + lineOf(*gn) +
                     " must be an array of tables [[grains]]");
  int index = 0;
  for (const auto& el : *arr) {
    const toml::table* t = el.as_table();
    if (!t) throw InputError(origin + ": grains entry" + lineOf(el) + " must be a table");
    TableReader gr(t, "grains[" + std::to_string(index) + "]", origin);
    c.grains.push_back(
        readGrainStart(gr, t, c, units, static_cast<int>(el.source().begin.line), baseDir(origin)));
    ++index;
  }
}

Config parseConfig(const std::string& text, const std::string& origin,
                   const std::vector<std::string>& overrides) {
  const toml::table root = parseToml(text, origin, overrides);
  Config c;
  c.source_path = origin;
  readSections(root, origin, c);
  const UnitSystem units(c.star.mass_msun, c.star.radius_rsun);
  readGrains(root, origin, units, c);
  readSeedsAndVariants(root, c, units, origin);
  if (c.grains.empty())
    throw InputError(origin + ": no [[grains]] or [[seeds]] given: nothing to integrate");
  return c;
}

Config loadConfig(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status))
    throw InputError(path + ": is a directory; expected a configuration file (TOML)");
  if (std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status) ||
      std::filesystem::is_socket(status))  // e.g. /dev/zero; a pipe is read up to the limit
    throw InputError(path + ": is a device or socket; expected a configuration file (TOML)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the configuration file (does it exist?)");
  std::string text;
  text.resize(kMaxConfigBytes + 1);  // read at most one byte past the limit
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parseConfig(text, path, overrides);
}

}  // namespace dustflow
