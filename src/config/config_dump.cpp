// The effective configuration as TOML text, defaults included (cf. Athena++ ParameterDump).
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"

namespace dustflow {

const char* toString(DiscModel v) {
  switch (v) {
    case DiscModel::HerbigAe:
      return "herbig_ae";
    case DiscModel::Uniform:
      return "uniform";
    case DiscModel::VerticalOscillator:
      return "vertical_oscillator";
    case DiscModel::StratifiedEpstein:
      return "stratified_epstein";
    case DiscModel::SubKeplerian:
      return "sub_keplerian";
    case DiscModel::MhdWind:
      return "mhd_wind";
  }
  return "?";
}
const char* toString(AnalyticGravity v) {
  switch (v) {
    case AnalyticGravity::Default:
      return "default";
    case AnalyticGravity::PointMass:
      return "point_mass";
    case AnalyticGravity::None:
      return "none";
    case AnalyticGravity::Vertical:
      return "vertical";
  }
  return "?";
}
const char* toString(AnalyticTauModel v) {
  switch (v) {
    case AnalyticTauModel::None:
      return "none";
    case AnalyticTauModel::GaussianZ:
      return "gaussian_z";
    case AnalyticTauModel::LinearRho:
      return "linear_rho";
  }
  return "?";
}
const char* toString(RadiationMode v) {
  switch (v) {
    case RadiationMode::Off:
      return "off";
    case RadiationMode::Radial:
      return "radial";
    case RadiationMode::Field:
      return "field";
    case RadiationMode::TTauField:
      return "ttau_field";
  }
  return "?";
}
const char* toString(MethodChoice v) {
  switch (v) {
    case MethodChoice::Auto:
      return "auto";
    case MethodChoice::Adams:
      return "adams";
    case MethodChoice::Bdf:
      return "bdf";
  }
  return "?";
}
const char* toString(LinearSolverChoice v) {
  switch (v) {
    case LinearSolverChoice::Dense:
      return "dense";
    case LinearSolverChoice::KluBatch:
      return "klu-batch";
  }
  return "?";
}
const char* toString(InitialVelocity v) {
  switch (v) {
    case InitialVelocity::Gas:
      return "gas";
    case InitialVelocity::Steady:
      return "steady";
    case InitialVelocity::Keplerian:
      return "keplerian";
  }
  return "?";
}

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
  std::string text() const { return os_.str(); }

 private:
  std::ostringstream os_;
};

void dumpGrain(TomlWriter& w, const GrainConfig& g) {
  w.num("radius_um", g.radius_um);
  if (g.density_from_file) {
    w.str("density_kg_m3", "lnk");
  } else {
    w.num("density_kg_m3", g.density_kg_m3);
  }
  if (g.q_star_mie) {
    w.str("q_star", "mie");
  } else {
    w.num("q_star", g.q_star);
  }
  if (!g.optical_constants.empty()) w.str("optical_constants", g.optical_constants);
  w.str("q_choice", g.q_choice == QStarChoice::Extinction ? "extinction" : "radiation_pressure");
  w.str("q_bands", g.q_bands == BandWeighting::Auto   ? "auto"
                   : g.q_bands == BandWeighting::Grey ? "grey"
                                                      : "medium");
}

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

/// [star] and [disc].
void dumpStarAndDisc(TomlWriter& w, const Config& c) {
  w.section("star");
  w.num("luminosity_lsun", c.star.luminosity_lsun);
  w.num("temperature_k", c.star.temperature_k);
  w.num("radius_rsun", c.star.radius_rsun);
  w.num("mass_msun", c.star.mass_msun);
  w.section("disc");
  w.str("model", toString(c.disc.model));
  w.num("r_in_rstar", c.disc.r_in_rstar);
  w.num("p", c.disc.p);
  w.num("m", c.disc.m);
  w.num("h0", c.disc.h0);
  w.num("tau_coefficient", c.disc.tau_coefficient);
  w.num("rim_width_rin", c.disc.rim_width_rin);
  w.num("psi_thin", c.disc.psi_thin);
  w.num("psi_thick", c.disc.psi_thick);
  w.num("temperature_cap_k", c.disc.temperature_cap_k);
  w.integer("tau_grid_nr", c.disc.tau_grid_nr);
  w.integer("tau_grid_ns", c.disc.tau_grid_ns);
  w.integer("tau_substeps", c.disc.tau_substeps);
}

/// [analytic]: only the keys the analytic model uses, so that the dump reads back
/// (docs/validation.md).
void dumpAnalytic(TomlWriter& w, const Config& c) {
  if (isAnalyticModel(c.disc.model)) {
    // Only the keys the model uses, so that the dump reads back (docs/validation.md).
    const AnalyticConfig& a = c.analytic;
    const DiscModel m = c.disc.model;
    w.section("analytic");
    if (a.mu_per_t0 && m != DiscModel::SubKeplerian) w.num("mu_per_t0", *a.mu_per_t0);
    if (a.stokes && m != DiscModel::Uniform) w.num("stokes", *a.stokes);
    if (m == DiscModel::VerticalOscillator || m == DiscModel::StratifiedEpstein ||
        (m == DiscModel::Uniform && a.gravity == AnalyticGravity::Vertical)) {
      w.num("omega_per_t0", a.omega_per_t0);
    }
    if (m == DiscModel::StratifiedEpstein) w.num("scale_height_rstar", a.scale_height_rstar);
    if (m == DiscModel::SubKeplerian) w.num("eta", a.eta);
    w.list("gas_velocity_rstar_per_t0", a.gas_velocity_rstar_per_t0);
    w.str("gravity", toString(a.gravity));
    w.str("tau_model", toString(a.tau_model));
    if (a.tau_model != AnalyticTauModel::None) {
      w.num("tau0", a.tau0);
      w.num("tau_scale_rstar", a.tau_scale_rstar);
    }
    if (a.tau_model == AnalyticTauModel::LinearRho) w.num("tau_rho0_rstar", a.tau_rho0_rstar);
  }
}

/// [radiation] and [integrator].
void dumpRadiationAndIntegrator(TomlWriter& w, const Config& c) {
  w.section("radiation");
  w.str("mode", toString(c.radiation.mode));
  w.str("field_file", c.radiation.field_file);
  w.num("field_r_in_rstar", c.radiation.field_r_in_rstar);
  w.num("field_scale", c.radiation.field_scale);
  w.num("field_blend_fraction", c.radiation.field_blend_fraction);
  w.boolean("field_temperature", c.radiation.field_temperature);
  w.boolean("stellar_bands", c.radiation.stellar_bands);
  w.section("integrator");
  w.num("rtol", c.integrator.rtol);
  w.num("atol", c.integrator.atol);
  w.str("method", toString(c.integrator.method));
  w.num("stiffness_threshold", c.integrator.stiffness_threshold);
  w.num("hysteresis", c.integrator.hysteresis);
  w.integer("max_steps", c.integrator.max_steps);
  w.num("max_step_orbits", c.integrator.max_step_orbits);
  w.num("max_step_length_rstar", c.integrator.max_step_length_rstar);
  w.num("t_end_days", c.integrator.t_end_days);
  w.str("linear_solver", toString(c.integrator.linear_solver));
  w.integer("batch_size", c.integrator.batch_size);
}

/// [events], [analysis], [output] and [limits].
void dumpEventsOutputLimits(TomlWriter& w, const Config& c) {
  w.section("events");
  w.num("r_min_rstar", c.events.r_min_rstar);
  w.num("r_max_rstar", c.events.r_max_rstar);
  w.num("max_z_over_rho", c.events.max_z_over_rho);
  w.list("tau_levels", c.events.tau_levels);
  w.boolean("tau_terminal", c.events.tau_terminal);
  w.num("sublimation_temperature_k", c.events.sublimation_temperature_k);
  w.section("analysis");
  w.list("temperature_levels_k", c.analysis.temperature_levels_k);
  w.section("output");
  w.str("path", c.output.path);
  w.num("cadence_days", c.output.cadence_days);
  w.str("title", c.output.title);
  w.section("limits");
  w.integer("max_samples_per_grain", c.limits.max_samples_per_grain);
  w.integer("max_grains", c.limits.max_grains);
  w.integer("max_grid_points", c.limits.max_grid_points);
}

/// [fields], [mhd] (accepted only with disc.model = "mhd_wind") and [wind].
void dumpFieldsMhdWind(TomlWriter& w, const Config& c) {
  w.section("fields");
  w.num("rho_min_rstar", c.fields.rho_min_rstar);
  w.num("rho_max_rstar", c.fields.rho_max_rstar);
  w.num("z_min_rstar", c.fields.z_min_rstar);
  w.num("z_max_rstar", c.fields.z_max_rstar);
  w.integer("n_rho", c.fields.n_rho);
  w.integer("n_z", c.fields.n_z);
  if (c.disc.model == DiscModel::MhdWind) {  // [mhd] is accepted only with this model
    const MhdConfig& m = c.mhd;
    w.section("mhd");
    w.str("directory", m.directory);
    w.str("format", m.format);
    w.str("rho_name", m.rho_name);
    w.str("v_r_name", m.v_r_name);
    w.str("v_theta_name", m.v_theta_name);
    w.str("v_phi_name", m.v_phi_name);
    w.str("pressure_name", m.pressure_name);
    w.num("density_unit_kg_m3", m.density_unit_kg_m3);
    w.integer("first_dump", m.first_dump);
    w.str("temperature", m.temperature);
    w.num("mu_mol", m.mu_mol);
    w.num("kappa_m2_kg", m.kappa_m2_kg);
    w.num("xi_thick", m.xi_thick);
    w.num("r_in_thick_rstar", m.r_in_thick_rstar);
    w.num("r_in_thin_rstar", m.r_in_thin_rstar);
    w.num("accretion_luminosity_lsun", m.accretion_luminosity_lsun);
    w.boolean("include_accretion_luminosity", m.include_accretion_luminosity);
  }
  const WindConfig& wd = c.wind;
  w.section("wind");
  w.num("r_min_rstar", wd.r_min_rstar);
  w.num("r_max_rstar", wd.r_max_rstar);
  w.integer("n_r", wd.n_r);
  w.num("elevation_max_deg", wd.elevation_max_deg);
  w.integer("n_theta", wd.n_theta);
  w.num("interval_days", wd.interval_days);
  w.num("duration_days", wd.duration_days);
  w.str("precision", wd.precision);
  w.num("epsilon", wd.epsilon);
  w.num("alpha_v", wd.alpha_v);
  w.num("alpha_v_radial", wd.alpha_v_radial);
  w.num("mdot_msun_yr", wd.mdot_msun_yr);
  w.num("mdot_radius_rstar", wd.mdot_radius_rstar);
  w.num("corona_density", wd.corona_density);
  w.num("column_r_min_rstar", wd.column_r_min_rstar);
  w.num("column_r_max_rstar", wd.column_r_max_rstar);
  w.num("column_width_rstar", wd.column_width_rstar);
  w.num("column_period_days", wd.column_period_days);
  w.num("column_contrast", wd.column_contrast);
  w.num("column_top", wd.column_top);
  w.num("column_speed", wd.column_speed);
  w.num("modulation_amplitude", wd.modulation_amplitude);
  w.num("modulation_period_days", wd.modulation_period_days);
}

/// [radfield].
void dumpRadfield(TomlWriter& w, const Config& c) {
  const RadfieldConfig& rf = c.radfield;
  w.section("radfield");
  w.num("rho_min_rin", rf.rho_min_rin);
  w.num("rho_max_rin", rf.rho_max_rin);
  w.num("drho_min_rin", rf.drho_min_rin);
  w.num("rho_growth", rf.rho_growth);
  w.num("s_max", rf.s_max);
  w.num("ds", rf.ds);
  w.num("s_fine_max", rf.s_fine_max);
  w.num("s_growth", rf.s_growth);
  w.num("r_min_rin", rf.r_min_rin);
  w.num("r_max_rin", rf.r_max_rin);
  w.num("dr_min_rin", rf.dr_min_rin);
  w.num("r_growth", rf.r_growth);
  w.num("elevation_max_deg", rf.elevation_max_deg);
  w.num("delevation_deg", rf.delevation_deg);
  w.num("elevation_fine_max_deg", rf.elevation_fine_max_deg);
  w.num("elevation_growth", rf.elevation_growth);
  w.integer("n_mu", rf.n_mu);
  w.integer("n_phi", rf.n_phi);
  w.num("dtau_max", rf.dtau_max);
  w.num("cell_fraction", rf.cell_fraction);
  w.num("tau_max", rf.tau_max);
  w.str("acceleration", rf.acceleration);
  w.num("tolerance", rf.tolerance);
  w.integer("max_iterations", rf.max_iterations);
  w.integer("ng_order", rf.ng_order);
  w.integer("ng_delay", rf.ng_delay);
  w.num("tau_converge", rf.tau_converge);
  w.num("tau_table_drho_rstar", rf.tau_table_drho_rstar);
  w.integer("tau_table_ns", rf.tau_table_ns);
  w.integer("energy_n_mu", rf.energy_n_mu);
  w.integer("energy_n_phi", rf.energy_n_phi);
  w.integer("energy_seed", rf.energy_seed);
  w.list("mu_breaks", rf.mu_breaks);
  w.str("spectral", rf.spectral);
  w.integer("n_bands", rf.n_bands);
  w.num("lambda_min_um", rf.lambda_min_um);
  w.num("lambda_max_um", rf.lambda_max_um);
  w.list("band_edges_um", rf.band_edges_um);
  w.num("grain_radius_um", rf.grain_radius_um);
  w.str("optical_constants", rf.optical_constants);
  w.str("scattering", rf.scattering);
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
  dumpStarAndDisc(w, c);
  dumpAnalytic(w, c);
  w.section("grain");
  dumpGrain(w, c.grain);
  dumpRadiationAndIntegrator(w, c);
  dumpEventsOutputLimits(w, c);
  dumpFieldsMhdWind(w, c);
  dumpRadfield(w, c);
  dumpTables(w, c);
  return w.text();
}

}  // namespace dustflow
