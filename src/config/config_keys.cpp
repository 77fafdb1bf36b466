// The key tables of the configuration sections (include/dustflow/config/config_keys.h).
// A new key: one line in its section's table below; the parser, the dump, the generated
// reference (`dustflow check --keys`, docs/configuration.md) and the key test follow.
#include "dustflow/config/config_keys.h"

#include <optional>

#include "dustflow/config/choice_words.h"

namespace dustflow {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KeyValue toValue(double v) { return v; }
KeyValue toValue(int v) { return static_cast<long>(v); }
KeyValue toValue(long v) { return v; }
KeyValue toValue(bool v) { return v; }
KeyValue toValue(const std::string& v) { return v; }
KeyValue toValue(const std::vector<double>& v) { return v; }

void fromValue(const KeyValue& v, double& out) { out = std::get<double>(v); }
void fromValue(const KeyValue& v, int& out) { out = static_cast<int>(std::get<long>(v)); }
void fromValue(const KeyValue& v, long& out) { out = std::get<long>(v); }
void fromValue(const KeyValue& v, bool& out) { out = std::get<bool>(v); }
void fromValue(const KeyValue& v, std::string& out) { out = std::get<std::string>(v); }
void fromValue(const KeyValue& v, std::vector<double>& out) {
  out = std::get<std::vector<double>>(v);
}

/// A key stored in member `m` of the section struct.
template <class S, class T>
KeySpec<S> key(const char* name, KeyKind kind, T S::*m, const char* unit, Range range,
               const char* doc) {
  return {name,
          kind,
          [m](const S& s) { return toValue(s.*m); },
          [m](S& s, const KeyValue& v) { fromValue(v, s.*m); },
          unit,
          range,
          doc};
}

/// A key with a fixed set of words, stored in member `m` as the word's value (an enum or the
/// word itself).
template <class S, class E>
KeySpec<S> choice(const char* name, E S::*m, std::vector<std::pair<std::string, E>> map,
                  const char* doc) {
  std::vector<std::string> words;
  for (const auto& entry : map) words.push_back(entry.first);
  auto get = [m, map](const S& s) -> KeyValue {
    for (const auto& [word, value] : map)
      if (value == s.*m) return word;
    return std::string("?");
  };
  auto set = [m, map](S& s, const KeyValue& v) {
    for (const auto& [word, value] : map)
      if (word == std::get<std::string>(v)) s.*m = value;
  };
  return {name, KeyKind::Choice, get, set, "", {}, doc, words};
}

/// An optional number: not written while unset.
template <class S>
KeySpec<S> optional(const char* name, KeyKind kind, std::optional<double> S::*m, const char* unit,
                    const char* doc) {
  return {name,
          kind,
          [m](const S& s) { return s.*m ? KeyValue(*(s.*m)) : KeyValue(); },
          [m](S& s, const KeyValue& v) { s.*m = std::get<double>(v); },
          unit,
          {},
          doc};
}

/// A key read by the section's own code; the table gives its dump value and its doc.
template <class S>
KeySpec<S> custom(const char* name, std::function<KeyValue(const S&)> get, const char* unit,
                  const char* doc) {
  return {name, KeyKind::Custom, std::move(get), nullptr, unit, {}, doc};
}

constexpr KeyKind kNum = KeyKind::Number, kPos = KeyKind::Positive, kNonNeg = KeyKind::NonNegative,
                  kInt = KeyKind::Integer, kCount = KeyKind::Count, kBool = KeyKind::Bool,
                  kStr = KeyKind::String, kList = KeyKind::NumberList;

/// min <= v (integers: the kind's lower bound).
Range atLeast(double min, const char* message = nullptr) {
  return {min, kInf, false, false, message};
}
Range above(double min, const char* message) { return {min, kInf, true, false, message}; }
Range below(double max, const char* message) { return {-kInf, max, false, true, message}; }
/// A growth factor of a stretched grid axis.
Range factor() { return atLeast(1.0, "expected a factor >= 1"); }

}  // namespace

const std::vector<KeySpec<StarConfig>>& starKeys() {
  using S = StarConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("luminosity_lsun", kPos, &S::luminosity_lsun, "L_sun", {}, "L* (P3 §2.1)"),
      key("temperature_k", kPos, &S::temperature_k, "K", {}, "T*"),
      key("radius_rsun", kPos, &S::radius_rsun, "R_sun", {}, "R*"),
      key("mass_msun", kPos, &S::mass_msun, "M_sun", {}, "M*"),
  };
  return keys;
}

const std::vector<KeySpec<DiscConfig>>& discKeys() {
  using S = DiscConfig;
  static const std::vector<KeySpec<S>> keys = {
      choice<S, DiscModel>(
          "model", &S::model, discModelWords(),
          "environment: the Herbig Ae disc (P3 §2), an analytic one, the MHD wind"),
      custom<S>(
          "r_in_rstar", [](const S& s) { return KeyValue(s.r_in_rstar); }, "R*",
          "inner rim radius R_in (or r_in_au in au)"),
      key("p", kNum, &S::p, "", {}, "radial density exponent (P3 eq. 1)"),
      key("m", kNum, &S::m, "", {}, "flaring exponent (P3 eq. 1)"),
      key("h0", kPos, &S::h0, "", {}, "vertical scale parameter (P3 eq. 1)"),
      key("tau_coefficient", kPos, &S::tau_coefficient, "", {}, "C of dtau = C (R*/R_in) D dl"),
      key("rim_width_rin", kPos, &S::rim_width_rin, "R_in", {}, "logistic rim step width"),
      key("psi_thin", kPos, &S::psi_thin, "", {}, "Psi_thin of the temperature law [R]"),
      key("psi_thick", kPos, &S::psi_thick, "", {}, "Psi_thick of the temperature law [R]"),
      key("temperature_cap_k", kNonNeg, &S::temperature_cap_k, "K", {}, "cap of T; 0 = off"),
      key("tau_grid_nr", kCount, &S::tau_grid_nr, "", atLeast(0), "tau grid r points; 0 = auto"),
      key("tau_grid_ns", kCount, &S::tau_grid_ns, "", atLeast(16), "tau grid points in |z|/rho"),
      key("tau_substeps", kCount, &S::tau_substeps, "", atLeast(2), "Simpson sub-steps per cell"),
      choice<S, std::string>("start_tau", &S::start_tau,
                             {{"tau_source", "tau_source"}, {"analytic", "analytic"}},
                             "tau placing the grains' tau starts: tau_source's, or P3 eq. 2's"),
      choice<S, TauSource>("tau_source", &S::tau_source, tauSourceWords(),
                           "tau of attenuation, events, seeding: disc (P3 eq. 2) or field file"),
  };
  return keys;
}

const std::vector<KeySpec<AnalyticConfig>>& analyticKeys() {
  using S = AnalyticConfig;
  static const std::vector<KeySpec<S>> keys = {
      optional<S>("mu_per_t0", kNonNeg, &S::mu_per_t0, "1/t0", "drag mu = t0/t_stop"),
      optional<S>("stokes", kPos, &S::stokes, "", "drag as a Stokes number"),
      key("omega_per_t0", kPos, &S::omega_per_t0, "1/t0", {}, "Omega of the oscillator"),
      key("scale_height_rstar", kPos, &S::scale_height_rstar, "R*", {}, "H of stratified_epstein"),
      key("eta", kNum, &S::eta, "",
          below(1.0, "expected a finite eta < 1 (u_phi = v_K (1 - eta) > 0)"),
          "sub_keplerian: u_phi = v_K (1 - eta)"),
      key("gas_velocity_rstar_per_t0", kList, &S::gas_velocity_rstar_per_t0, "R*/t0", {},
          "(u_rho, u_phi, u_z) of the gas"),
      choice<S, AnalyticGravity>("gravity", &S::gravity, analyticGravityWords(),
                                 "gravity of the environment"),
      choice<S, AnalyticTauModel>("tau_model", &S::tau_model, analyticTauModelWords(),
                                  "analytic optical-depth field"),
      key("tau0", kPos, &S::tau0, "", {}, "tau amplitude"),
      key("tau_scale_rstar", kPos, &S::tau_scale_rstar, "R*", {}, "H_tau or L_tau"),
      key("tau_rho0_rstar", kNonNeg, &S::tau_rho0_rstar, "R*", {}, "start of the linear_rho ramp"),
  };
  return keys;
}

const std::vector<KeySpec<GrainConfig>>& grainKeys() {
  using S = GrainConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("radius_um", kPos, &S::radius_um, "um", {}, "grain radius a"),
      custom<S>(
          "density_kg_m3",
          [](const S& s) {
            return s.density_from_file ? KeyValue(std::string("lnk")) : KeyValue(s.density_kg_m3);
          },
          "kg m^-3", "bulk density, or \"lnk\": from the .lnk header"),
      custom<S>(
          "q_star",
          [](const S& s) {
            return s.q_star_mie ? KeyValue(std::string("mie")) : KeyValue(s.q_star);
          },
          "", "<Q>* (P3 eq. 5), or \"mie\": from optical_constants"),
      custom<S>(
          "optical_constants",
          [](const S& s) {
            return s.optical_constants.empty() ? KeyValue() : KeyValue(s.optical_constants);
          },
          "", ".lnk table, relative to the configuration file's folder"),
      choice<S, QStarChoice>("q_choice", &S::q_choice,
                             {{"extinction", QStarChoice::Extinction},
                              {"radiation_pressure", QStarChoice::RadiationPressure}},
                             "efficiency <Q>* averages: extinction or Q_pr"),
      choice<S, BandWeighting>("q_bands", &S::q_bands,
                               {{"auto", BandWeighting::Auto},
                                {"grey", BandWeighting::Grey},
                                {"medium", BandWeighting::Medium}},
                               "weighting of a multi-band field's bands"),
  };
  return keys;
}

const std::vector<KeySpec<RadiationConfig>>& radiationKeys() {
  using S = RadiationConfig;
  static const std::vector<KeySpec<S>> keys = {
      choice<S, RadiationMode>("mode", &S::mode, radiationModeWords(),
                               "radiation pressure: off, radial-only, field, T Tau field"),
      key("field_file", kStr, &S::field_file, "", {}, "the f(r, theta) table (netCDF or ASCII)"),
      key("field_r_in_rstar", kNonNeg, &S::field_r_in_rstar, "R*", {},
          "radius the field's R_in maps to; 0 = disc R_in"),
      key("field_scale", kNonNeg, &S::field_scale, "", {}, "scale of the diffuse part"),
      key("field_blend_fraction", kPos, &S::field_blend_fraction, "",
          below(0.5, "expected a fraction < 0.5"), "edge band blending to radial-only"),
      key("field_temperature", kBool, &S::field_temperature, "", {},
          "drag temperature from the field file"),
      key("stellar_bands", kBool, &S::stellar_bands, "", {}, "starlight attenuated per band"),
  };
  return keys;
}

const std::vector<KeySpec<IntegratorConfig>>& integratorKeys() {
  using S = IntegratorConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("rtol", kPos, &S::rtol, "", {1e-15, 0.1, false, true, "expected 1e-15 <= rtol < 0.1"},
          "relative tolerance"),
      key("atol", kPos, &S::atol, "", {}, "absolute tolerance in each component's scale"),
      choice<S, MethodChoice>("method", &S::method, methodWords(),
                              "auto (switching), adams, bdf (CVODE); ark-imex, dirk (ARKODE)"),
      key("stiffness_threshold", kPos, &S::stiffness_threshold, "", {},
          "Adams -> BDF when mu/Omega_K exceeds it"),
      key("hysteresis", kPos, &S::hysteresis, "", factor(),
          "BDF -> Adams below threshold / hysteresis"),
      key("max_steps", kInt, &S::max_steps, "", atLeast(1), "steps per grain"),
      key("max_step_orbits", kPos, &S::max_step_orbits, "orbits", {},
          "h_max as a fraction of the local Keplerian period"),
      key("max_step_length_rstar", kPos, &S::max_step_length_rstar, "R*", {},
          "h_max x meridional speed bound"),
      key("t_end_days", kPos, &S::t_end_days, "d", {}, "end time"),
      choice<S, LinearSolverChoice>(
          "linear_solver", &S::linear_solver, linearSolverWords(),
          "dense (per grain) or klu-batch"),
      key("batch_size", kCount, &S::batch_size, "", atLeast(1), "grains per klu-batch system"),
      key("stability_limit_detection", kBool, &S::stability_limit_detection, "", {},
          "CVODE BDF stability-limit detection (dense BDF)"),
      key("ark_order", kInt, &S::ark_order, "",
          {0, 5, false, false, "expected 0 (ARKODE's default) or an order 3 to 5"},
          "order of ark-imex and dirk: 0 (ARKODE's default, 4) or 3 to 5"),
  };
  return keys;
}

const std::vector<KeySpec<EventsConfig>>& eventsKeys() {
  using S = EventsConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("r_min_rstar", kPos, &S::r_min_rstar, "R*",
          atLeast(1.0, "expected >= 1 (the stellar surface)"), "accreted inside this radius"),
      key("r_max_rstar", kPos, &S::r_max_rstar, "R*", {}, "escaped beyond this radius"),
      key("max_z_over_rho", kPos, &S::max_z_over_rho, "", {}, "vertical edge of the domain"),
      key("tau_levels", kList, &S::tau_levels, "", above(0.0, "expected positive finite τ levels"),
          "tau surfaces whose crossings are recorded"),
      key("tau_terminal", kBool, &S::tau_terminal, "", {}, "a tau crossing ends the grain"),
      key("sublimation_temperature_k", kNonNeg, &S::sublimation_temperature_k, "K", {},
          "the grain sublimates at this temperature; 0 = off"),
  };
  return keys;
}

const std::vector<KeySpec<AnalysisConfig>>& analysisKeys() {
  using S = AnalysisConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("temperature_levels_k", kList, &S::temperature_levels_k, "K",
          above(0.0, "expected positive finite temperatures [K]"), "levels of the residence times"),
  };
  return keys;
}

const std::vector<KeySpec<OutputConfig>>& outputKeys() {
  using S = OutputConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("path", kStr, &S::path, "", {}, "trajectory file"),
      key("cadence_days", kPos, &S::cadence_days, "d", {}, "sample interval"),
      key("title", kStr, &S::title, "", {}, "the file's title attribute"),
  };
  return keys;
}

const std::vector<KeySpec<LimitsConfig>>& limitsKeys() {
  using S = LimitsConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("max_samples_per_grain", kInt, &S::max_samples_per_grain, "", atLeast(1),
          "largest t_end_days / cadence_days + 1"),
      key("max_grains", kInt, &S::max_grains, "", atLeast(1), "largest number of grains"),
      key("max_grid_points", kInt, &S::max_grid_points, "", atLeast(1), "largest grid"),
      key("max_wind_snapshots", kInt, &S::max_wind_snapshots, "", atLeast(1),
          "largest make-wind wind.duration_days / wind.interval_days + 1"),
      key("max_wind_bytes", kInt, &S::max_wind_bytes, "bytes", atLeast(1),
          "largest make-wind series on disc"),
  };
  return keys;
}

const std::vector<KeySpec<FieldsConfig>>& fieldsKeys() {
  using S = FieldsConfig;
  static const std::vector<KeySpec<S>> keys = {
      key("rho_min_rstar", kPos, &S::rho_min_rstar, "R*", {}, "inner edge of the fields grid"),
      key("rho_max_rstar", kPos, &S::rho_max_rstar, "R*", {}, "outer edge of the fields grid"),
      key("z_min_rstar", kNum, &S::z_min_rstar, "R*", {}, "lower edge of the fields grid"),
      key("z_max_rstar", kNum, &S::z_max_rstar, "R*", {}, "upper edge of the fields grid"),
      key("n_rho", kCount, &S::n_rho, "", atLeast(2), "rho nodes"),
      key("n_z", kCount, &S::n_z, "", atLeast(2), "z nodes"),
  };
  return keys;
}

const std::vector<KeySpec<MhdConfig>>& mhdKeys() {
  using S = MhdConfig;
  using Str = std::string;
  static const std::vector<KeySpec<S>> keys = {
      key("directory", kStr, &S::directory, "", {}, "PLUTO output folder or netCDF series file"),
      choice<S, Str>("format", &S::format,
                     {{"auto", "auto"}, {"dbl", "dbl"}, {"flt", "flt"}, {"netcdf", "netcdf"}},
                     "format of the series"),
      key("rho_name", kStr, &S::rho_name, "", {}, "PLUTO variable of rho"),
      key("v_r_name", kStr, &S::v_r_name, "", {}, "PLUTO variable of v_r"),
      key("v_theta_name", kStr, &S::v_theta_name, "", {}, "PLUTO variable of v_theta"),
      key("v_phi_name", kStr, &S::v_phi_name, "", {}, "PLUTO variable of v_phi"),
      key("pressure_name", kStr, &S::pressure_name, "", {}, "PLUTO variable of p; \"\" = none"),
      key("density_unit_kg_m3", kNonNeg, &S::density_unit_kg_m3, "kg m^-3", {},
          "code density unit; 0 = from dustflow_wind.toml"),
      key("first_dump", kCount, &S::first_dump, "", atLeast(0), "dump taken as t = 0"),
      choice<S, Str>("temperature", &S::temperature, {{"law", "law"}, {"pressure", "pressure"}},
                     "temperature from the disc law or p/rho"),
      key("mu_mol", kPos, &S::mu_mol, "", {}, "mean molecular weight"),
      key("kappa_m2_kg", kPos, &S::kappa_m2_kg, "m^2 kg^-1", {}, "visual opacity per dust mass"),
      key("xi_thick", kPos, &S::xi_thick, "", {}, "dust-to-gas ratio beyond R_in^thick"),
      key("r_in_thick_rstar", kPos, &S::r_in_thick_rstar, "R*", {}, "R_in^thick (P3 Table 1)"),
      key("r_in_thin_rstar", kNonNeg, &S::r_in_thin_rstar, "R*", {}, "R_in^thin; 0 = auto"),
      key("accretion_luminosity_lsun", kNonNeg, &S::accretion_luminosity_lsun, "L_sun", {},
          "L_acc (P3 Table 1)"),
      key("include_accretion_luminosity", kBool, &S::include_accretion_luminosity, "", {},
          "L = L* + L_acc in B (P3 eq. 10)"),
  };
  return keys;
}

const std::vector<KeySpec<WindConfig>>& windKeys() {
  using S = WindConfig;
  using Str = std::string;
  static const std::vector<KeySpec<S>> keys = {
      key("r_min_rstar", kPos, &S::r_min_rstar, "R*", above(1.0, "expected > 1 (outside the star)"),
          "inner edge of the grid"),
      key("r_max_rstar", kPos, &S::r_max_rstar, "R*", {}, "outer edge of the grid"),
      key("n_r", kCount, &S::n_r, "", atLeast(4), "r nodes (log-spaced)"),
      key("elevation_max_deg", kPos, &S::elevation_max_deg, "deg", below(90.0, "expected < 90"),
          "grid extent about the midplane"),
      key("n_theta", kCount, &S::n_theta, "", atLeast(4), "theta nodes"),
      key("interval_days", kPos, &S::interval_days, "d", {}, "snapshot interval (P3 §3.2)"),
      key("duration_days", kPos, &S::duration_days, "d", {}, "series length"),
      choice<S, Str>("precision", &S::precision, {{"flt", "flt"}, {"dbl", "dbl"}},
                     "float32 or float64 dumps"),
      key("epsilon", kPos, &S::epsilon, "", below(0.5, "expected a thin disc, epsilon < 0.5"),
          "eps_d = H/R"),
      key("alpha_v", kPos, &S::alpha_v, "", {}, "alpha_v (P3 Table 1)"),
      key("alpha_v_radial", kPos, &S::alpha_v_radial, "", {}, "alpha of the KK v_r profile"),
      key("mdot_msun_yr", kPos, &S::mdot_msun_yr, "M_sun/yr", {}, "accretion rate"),
      key("mdot_radius_rstar", kPos, &S::mdot_radius_rstar, "R*", {},
          "radius of the accretion rate"),
      key("corona_density", kPos, &S::corona_density, "rho0", {}, "rho_c of the corona"),
      key("column_r_min_rstar", kPos, &S::column_r_min_rstar, "R*", {}, "column sweep inner end"),
      key("column_r_max_rstar", kPos, &S::column_r_max_rstar, "R*", {}, "column sweep outer end"),
      key("column_width_rstar", kPos, &S::column_width_rstar, "R*", {}, "column Gaussian sigma"),
      key("column_period_days", kPos, &S::column_period_days, "d", {}, "column period"),
      key("column_contrast", kNonNeg, &S::column_contrast, "", {}, "column over corona density"),
      key("column_top", kPos, &S::column_top, "", {}, "column upper end in z/rho"),
      key("column_speed", kNonNeg, &S::column_speed, "v_K", {}, "column gas speed"),
      key("modulation_amplitude", kNonNeg, &S::modulation_amplitude, "", below(1.0, "expected < 1"),
          "disc density modulation"),
      key("modulation_period_days", kPos, &S::modulation_period_days, "d", {},
          "modulation period (P*)"),
  };
  return keys;
}

namespace {
/// [radfield] grids: the source grid in (ϱ, s) and the output grid in (r, θ).
std::vector<KeySpec<RadfieldConfig>> radfieldGridKeys() {
  using S = RadfieldConfig;
  return {
      key("rho_min_rin", kPos, &S::rho_min_rin, "R_in", below(1.0, "expected < 1 (inside the rim)"),
          "source grid inner edge"),
      key("rho_max_rin", kPos, &S::rho_max_rin, "R_in",
          above(1.0, "expected > 1 (outside the rim)"), "source grid outer edge"),
      key("drho_min_rin", kPos, &S::drho_min_rin, "R_in", {}, "finest rho spacing"),
      key("rho_focus_rin", kPos, &S::rho_focus_rin, "R_in", {},
          "where the finest rho spacing lies (clamped to the source grid)"),
      key("rho_growth", kPos, &S::rho_growth, "", factor(), "rho spacing growth"),
      key("s_max", kPos, &S::s_max, "", {}, "source grid upper edge in z/rho"),
      key("ds", kPos, &S::ds, "", {}, "uniform s spacing"),
      key("s_fine_max", kPos, &S::s_fine_max, "", {}, "end of the uniform s spacing"),
      key("s_growth", kPos, &S::s_growth, "", factor(), "s spacing growth"),
      key("r_min_rin", kPos, &S::r_min_rin, "R_in", {}, "output grid inner edge"),
      key("r_max_rin", kPos, &S::r_max_rin, "R_in", {}, "output grid outer edge"),
      key("dr_min_rin", kPos, &S::dr_min_rin, "R_in", {}, "finest r spacing"),
      key("r_growth", kPos, &S::r_growth, "", factor(), "r spacing growth"),
      key("elevation_max_deg", kPos, &S::elevation_max_deg, "deg", below(90.0, "expected < 90"),
          "output grid extent"),
      key("delevation_deg", kPos, &S::delevation_deg, "deg", {}, "uniform elevation spacing"),
      key("elevation_fine_max_deg", kPos, &S::elevation_fine_max_deg, "deg", {},
          "end of the uniform elevation spacing"),
      key("elevation_growth", kPos, &S::elevation_growth, "", factor(), "elevation spacing growth"),
  };
}

/// [radfield] directions, ray steps, Λ-iteration, τ table, energy check and spectral treatment.
std::vector<KeySpec<RadfieldConfig>> radfieldSolverKeys() {
  using S = RadfieldConfig;
  using Str = std::string;
  return {
      key("n_mu", kCount, &S::n_mu, "", atLeast(1), "Gauss-Legendre nodes per mu segment"),
      key("n_phi", kCount, &S::n_phi, "", atLeast(1), "azimuth nodes"),
      key("dtau_max", kPos, &S::dtau_max, "", {}, "largest dtau per ray step"),
      key("cell_fraction", kPos, &S::cell_fraction, "", {}, "largest ray step per cell"),
      key("tau_max", kPos, &S::tau_max, "", {}, "rays end beyond this tau"),
      choice<S, Str>("acceleration", &S::acceleration,
                     {{"none", "none"}, {"ali", "ali"}, {"ali_ng", "ali_ng"}},
                     "Lambda-iteration acceleration"),
      key("tolerance", kPos, &S::tolerance, "",
          below(0.01, "expected < 0.01 (the temperature must converge to 1 %)"),
          "max |dT/T| per iteration"),
      key("max_iterations", kCount, &S::max_iterations, "", atLeast(1), "iteration limit"),
      key("ng_order", kCount, &S::ng_order, "", {1.0, 4.0, false, false, "expected 1..4"},
          "Ng acceleration order"),
      key("ng_delay", kCount, &S::ng_delay, "", atLeast(0), "ALI iterations before Ng"),
      key("tau_converge", kPos, &S::tau_converge, "", {}, "convergence is checked up to this tau"),
      key("tau_table_drho_rstar", kPos, &S::tau_table_drho_rstar, "R*", {}, "tau table spacing"),
      key("tau_table_ns", kCount, &S::tau_table_ns, "", atLeast(16), "tau table s points"),
      key("energy_n_mu", kCount, &S::energy_n_mu, "", atLeast(0), "energy check mu; 0 = off"),
      key("energy_n_phi", kCount, &S::energy_n_phi, "", atLeast(1), "energy check phi"),
      key("energy_seed", kCount, &S::energy_seed, "", atLeast(0), "energy check seed"),
      key("mu_breaks", kList, &S::mu_breaks, "", {}, "composite-Gauss breaks in |cos|"),
      choice<S, Str>("spectral", &S::spectral, {{"grey", "grey"}, {"bands", "bands"}},
                     "grey or multi-band equilibrium"),
      key("n_bands", kCount, &S::n_bands, "", {1.0, 64.0, false, false, "expected 1..64"},
          "log-spaced bands"),
      key("lambda_min_um", kPos, &S::lambda_min_um, "um", {}, "shortest band edge"),
      key("lambda_max_um", kPos, &S::lambda_max_um, "um", {}, "longest band edge"),
      key("band_edges_um", kList, &S::band_edges_um, "um", {}, "explicit band edges"),
      key("grain_radius_um", kPos, &S::grain_radius_um, "um", {}, "the medium grain's radius"),
      custom<S>(
          "optical_constants",
          [](const S& s) {  // empty until the reader resolves it to the data folder's file
            return s.optical_constants.empty() ? KeyValue() : KeyValue(s.optical_constants);
          },
          "", "the medium's .lnk; default: the data folder's optical/ol-mg50-Dorschner1995.lnk"),
      choice<S, Str>("scattering", &S::scattering,
                     {{"none", "none"},
                      {"isotropic", "isotropic"},
                      {"henyey_greenstein", "henyey_greenstein"}},
                     "scattering phase function"),
      choice<S, Str>("abundance_basis", &S::abundance_basis, {{"mass", "mass"}, {"tau", "tau"}},
                     "species abundance: relative dust mass (total tau of eq. 2) or share of tau"),
      choice<S, Str>("rim", &S::rim, {{"fixed", "fixed"}, {"sublimation", "sublimation"}},
                     "dust rim: eq. 1's fixed step, or shaped by sublimation"),
      choice<S, Str>("reservoir", &S::reservoir,
                     {{"bounded", "bounded"}, {"unbounded", "unbounded"}},
                     "sublimation rim's dust: eq. 1 times the rim step, or eq. 1 to the grid edge"),
      key("sublimation_width", kPos, &S::sublimation_width, "",
          below(0.2, "expected < 0.2 (a cut of at most 20 % of T_sub)"),
          "logistic width of the sublimation cut in T/T_sub"),
      key("sublimation_tolerance", kPos, &S::sublimation_tolerance, "",
          below(0.1, "expected < 0.1"), "converged when no front moves by more (relative)"),
      key("sublimation_max_iterations", kCount, &S::sublimation_max_iterations, "", atLeast(1),
          "sublimation iteration limit"),
      key("sublimation_relaxation", kPos, &S::sublimation_relaxation, "",
          {0.0, 1.0, true, false, "expected in (0, 1]"}, "first relaxation factor of W"),
      key("sublimation_coarse_n_mu", kCount, &S::sublimation_coarse_n_mu, "", atLeast(0),
          "n_mu of the rim's coarse first phase; 0 = none"),
      key("sublimation_coarse_n_phi", kCount, &S::sublimation_coarse_n_phi, "", atLeast(0),
          "n_phi of the rim's coarse first phase; 0 = none"),
      key("gas_density_kg_m3", kNonNeg, &S::gas_density_kg_m3, "kg m^-3", {},
          "gas density at D = 1 for T_ev; 0 = P3 eq. 9's 9.5e-9 (2 R_sun/R*)"),
  };
}
}  // namespace

const std::vector<KeySpec<RadfieldSpecies>>& radfieldSpeciesKeys() {
  using S = RadfieldSpecies;
  using Str = std::string;
  static const std::vector<KeySpec<S>> keys = {
      key("label", kStr, &S::label, "", {}, "the species' name in the field file"),
      key("radius_um", kPos, &S::radius_um, "um", {}, "grain radius"),
      key("density_kg_m3", kPos, &S::density_kg_m3, "kg m^-3", {}, "bulk density"),
      custom<S>(
          "optical_constants",
          [](const S& s) {
            return s.optical_constants.empty() ? KeyValue() : KeyValue(s.optical_constants);
          },
          "", "the species' .lnk; default: radfield.optical_constants"),
      key("abundance", kNonNeg, &S::abundance, "", {}, "share of eq. 1's dust (abundance_basis)"),
      choice<S, Str>("sublimation", &S::sublimation,
                     {{"fixed", "fixed"}, {"evaporation", "evaporation"}},
                     "sublimation law: fixed t_sub_k, or T_ev = G rho_gas^gamma"),
      key("t_sub_k", kPos, &S::t_sub_k, "K", {}, "fixed sublimation temperature"),
      key("evaporation_g_k", kPos, &S::evaporation_g_k, "K", {}, "G of T_ev (rho_gas in g cm^-3)"),
      key("evaporation_gamma", kNum, &S::evaporation_gamma, "", {}, "gamma of T_ev"),
  };
  return keys;
}

const std::vector<KeySpec<RadfieldConfig>>& radfieldKeys() {
  static const std::vector<KeySpec<RadfieldConfig>> keys = [] {
    std::vector<KeySpec<RadfieldConfig>> all = radfieldGridKeys();
    for (auto& k : radfieldSolverKeys()) all.push_back(std::move(k));
    return all;
  }();
  return keys;
}

namespace {
template <class S>
void addKeys(std::vector<KeyInfo>& out, const char* section, const std::vector<KeySpec<S>>& keys) {
  const S defaults{};
  for (const auto& k : keys)
    out.push_back({section, k.name, k.kind, k.get(defaults), k.unit, k.doc, k.range, k.choices});
}
}  // namespace

std::vector<KeyInfo> allKeys() {
  std::vector<KeyInfo> out;
  addKeys(out, "star", starKeys());
  addKeys(out, "disc", discKeys());
  addKeys(out, "analytic", analyticKeys());
  addKeys(out, "grain", grainKeys());
  addKeys(out, "radiation", radiationKeys());
  addKeys(out, "integrator", integratorKeys());
  addKeys(out, "events", eventsKeys());
  addKeys(out, "analysis", analysisKeys());
  addKeys(out, "output", outputKeys());
  addKeys(out, "limits", limitsKeys());
  addKeys(out, "fields", fieldsKeys());
  addKeys(out, "mhd", mhdKeys());
  addKeys(out, "wind", windKeys());
  addKeys(out, "radfield", radfieldKeys());
  addKeys(out, "radfield.species", radfieldSpeciesKeys());
  return out;
}

}  // namespace dustflow
