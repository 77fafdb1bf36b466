// The effective configuration as TOML text, defaults included (cf. Athena++ ParameterDump).
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "dustflow/config/choice_words.h"
#include "dustflow/config/config.h"
#include "dustflow/config/config_keys.h"
#include "dustflow/core/units.h"

namespace dustflow {

const char* toString(DiscModel v) { return wordOf(discModelWords(), v); }
const char* toString(TauSource v) { return wordOf(tauSourceWords(), v); }
const char* toString(AnalyticGravity v) { return wordOf(analyticGravityWords(), v); }
const char* toString(AnalyticTauModel v) { return wordOf(analyticTauModelWords(), v); }
const char* toString(RadiationMode v) { return wordOf(radiationModeWords(), v); }
const char* toString(MethodChoice v) { return wordOf(methodWords(), v); }
const char* toString(LinearSolverChoice v) { return wordOf(linearSolverWords(), v); }
const char* toString(InitialVelocity v) { return wordOf(initialVelocityWords(), v); }

namespace {

/// A TOML basic string: quotes and backslashes escaped, control characters (which TOML
/// forbids unescaped, apart from tab) as \uXXXX.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if ((u < 0x20 && ch != '\t') || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", u);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

class TomlWriter {
 public:
  TomlWriter() { os_ << std::setprecision(17); }
  void section(const std::string& name) { os_ << "\n[" << name << "]\n"; }
  void arraySection(const std::string& name) { os_ << "\n[[" << name << "]]\n"; }
  void num(const std::string& key, double v) {
    std::ostringstream s;
    s << std::setprecision(15) << v;
    std::string t = s.str();
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
    os_ << key << " = " << t << "\n";
  }
  void integer(const std::string& key, long v) { os_ << key << " = " << v << "\n"; }
  void str(const std::string& key, const std::string& v) {
    os_ << key << " = " << quoted(v) << "\n";
  }
  void boolean(const std::string& key, bool v) {
    os_ << key << " = " << (v ? "true" : "false") << "\n";
  }
  void list(const std::string& key, const std::vector<double>& v) {
    os_ << key << " = [";
    for (size_t i = 0; i < v.size(); ++i) os_ << (i ? ", " : "") << std::setprecision(15) << v[i];
    os_ << "]\n";
  }
  void comment(const std::string& c) { os_ << "# " << c << "\n"; }
  void strList(const std::string& key, const std::vector<std::string>& v) {
    os_ << key << " = [";
    for (size_t i = 0; i < v.size(); ++i) os_ << (i ? ", " : "") << quoted(v[i]);
    os_ << "]\n";
  }
  void pair(const std::string& key, double a, double b) { list(key, {a, b}); }
  /// One key of a section table, as its value's type says; an unset value is not written.
  void value(const std::string& key, const KeyValue& v) {
    if (const auto* x = std::get_if<double>(&v)) num(key, *x);
    if (const auto* x = std::get_if<long>(&v)) integer(key, *x);
    if (const auto* x = std::get_if<bool>(&v)) boolean(key, *x);
    if (const auto* x = std::get_if<std::string>(&v)) str(key, *x);
    if (const auto* x = std::get_if<std::vector<double>>(&v)) list(key, *x);
    if (const auto* x = std::get_if<std::vector<std::string>>(&v)) strList(key, *x);
  }
  std::string text() const { return os_.str(); }

 private:
  std::ostringstream os_;
};

/// Every key of a section table, in the table's order; `wanted` filters by key name.
template <class S, class F>
void dumpKeys(TomlWriter& w, const std::vector<KeySpec<S>>& keys, const S& s, F wanted) {
  for (const KeySpec<S>& k : keys)
    if (wanted(std::string(k.name))) w.value(k.name, k.get(s));
}

template <class S>
void dumpKeys(TomlWriter& w, const std::vector<KeySpec<S>>& keys, const S& s) {
  dumpKeys(w, keys, s, [](const std::string&) { return true; });
}

void dumpGrain(TomlWriter& w, const GrainConfig& g) { dumpKeys(w, grainKeys(), g); }

void dumpSeed(TomlWriter& w, const SeedConfig& s) {
  w.arraySection("seeds");
  w.str("kind", s.kind == SeedConfig::Kind::Grid ? "grid" : "random");
  w.str("label", s.label);
  w.pair("rho_rstar", s.rho_min_rstar, s.rho_max_rstar);
  w.pair(s.by_tau ? "tau" : "z_rstar", s.v_min, s.v_max);
  w.integer("n_rho", s.n_rho);
  w.integer(s.by_tau ? "n_tau" : "n_z", s.n_vertical);
  w.integer("n", s.n);
  w.integer("seed", static_cast<long>(s.seed));
  w.list("radius_um", s.radii_um);
  if (!s.q_stars.empty()) w.list("q_star", s.q_stars);
  w.list("density_kg_m3", s.densities_kg_m3);
  w.boolean("cells", s.cells);
  w.boolean("below_midplane", s.below_midplane);
  w.str("velocity", toString(s.velocity));
  w.num("phi_deg", s.phi_rad * 180.0 / constants::kPi);
}

/// Whether the analytic model of `c` uses [analytic] key `key`: only those are written, so that
/// the dump reads back (docs/validation.md).
bool analyticKeyUsed(const Config& c, const std::string& key) {
  const AnalyticConfig& a = c.analytic;
  const DiscModel m = c.disc.model;
  if (key == "mu_per_t0") return m != DiscModel::SubKeplerian;
  if (key == "stokes") return m != DiscModel::Uniform;
  if (key == "omega_per_t0")
    return m == DiscModel::VerticalOscillator || m == DiscModel::StratifiedEpstein ||
           (m == DiscModel::Uniform && a.gravity == AnalyticGravity::Vertical);
  if (key == "scale_height_rstar") return m == DiscModel::StratifiedEpstein;
  if (key == "eta") return m == DiscModel::SubKeplerian;
  if (key == "tau0" || key == "tau_scale_rstar") return a.tau_model != AnalyticTauModel::None;
  if (key == "tau_rho0_rstar") return a.tau_model == AnalyticTauModel::LinearRho;
  return true;
}

/// Every plain section from its key table; [analytic] only for an analytic model and [mhd]
/// only with disc.model = "mhd_wind" (the only models that accept them).
void dumpSections(TomlWriter& w, const Config& c) {
  w.section("star");
  dumpKeys(w, starKeys(), c.star);
  w.section("disc");
  dumpKeys(w, discKeys(), c.disc);
  if (isAnalyticModel(c.disc.model)) {
    w.section("analytic");
    dumpKeys(w, analyticKeys(), c.analytic,
             [&](const std::string& key) { return analyticKeyUsed(c, key); });
  }
  w.section("grain");
  dumpGrain(w, c.grain);
  w.section("radiation");
  dumpKeys(w, radiationKeys(), c.radiation);
  w.section("integrator");
  dumpKeys(w, integratorKeys(), c.integrator);
  w.section("events");
  dumpKeys(w, eventsKeys(), c.events);
  w.section("analysis");
  dumpKeys(w, analysisKeys(), c.analysis);
  w.section("output");
  dumpKeys(w, outputKeys(), c.output);
  w.section("limits");
  dumpKeys(w, limitsKeys(), c.limits);
  w.section("fields");
  dumpKeys(w, fieldsKeys(), c.fields);
  if (c.disc.model == DiscModel::MhdWind) {
    w.section("mhd");
    dumpKeys(w, mhdKeys(), c.mhd);
  }
  w.section("wind");
  dumpKeys(w, windKeys(), c.wind);
  w.section("radfield");
  dumpKeys(w, radfieldKeys(), c.radfield);
  for (const RadfieldSpecies& sp : c.radfield.species) {
    w.arraySection("radfield.species");
    dumpKeys(w, radfieldSpeciesKeys(), sp);
  }
}

/// [[seeds]], [[variants]] and the [[grains]] not generated from seeds.
void dumpTables(TomlWriter& w, const Config& c) {
  for (const auto& s : c.seeds) dumpSeed(w, s);
  for (const auto& v : c.variants) {
    w.arraySection("variants");
    w.str("name", v.name);
    w.strList("set", v.overrides);
  }
  for (const auto& g : c.grains) {
    if (g.from_seed) continue;  // regenerated from [[seeds]]
    w.arraySection("grains");
    if (!g.label.empty()) w.str("label", g.label);
    w.num("rho_rstar", g.rho_rstar);
    w.num("phi_deg", g.phi_rad * 180.0 / constants::kPi);
    if (g.z_rstar) w.num("z_rstar", *g.z_rstar);
    if (g.tau) w.num("tau", *g.tau);
    w.boolean("below_midplane", g.below_midplane);
    w.str("velocity", toString(g.velocity));
    dumpGrain(w, g.grain);
  }
}

}  // namespace

std::string effectiveToml(const Config& c) {
  TomlWriter w;
  w.comment("dustflow effective configuration (defaults included), read from " + c.source_path);
  dumpSections(w, c);
  dumpTables(w, c);
  return w.text();
}

}  // namespace dustflow
