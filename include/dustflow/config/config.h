#pragma once
// The run configuration: parsed once from TOML (in the units users think in) into these
// plain structs. Every field carries its unit in its name. See docs/configuration.md.
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dustflow/core/input_error.h"

namespace dustflow {

struct StarConfig {
  double luminosity_lsun = 35.0;  // L* [L_sun]           (P3 §2.1)
  double temperature_k = 10000.0; // T* [K]
  double radius_rsun = 2.0;       // R* [R_sun]
  double mass_msun = 2.0;         // M* [M_sun]
};

/// Which gas/dust environment the grains move through. HerbigAe is the disc of P3 §2; the
/// others are the analytic test environments of docs/validation.md (parameters in [analytic]).
/// MhdWind is the T Tau star's time-dependent MHD disc wind of P3 §3 (parameters in [mhd]).
enum class DiscModel { HerbigAe, Uniform, VerticalOscillator, StratifiedEpstein, SubKeplerian, MhdWind };

/// Where the radial visual optical depth τ from the star comes from (docs/radiation_field.md
/// "τ from the field"): the disc's own (P3 eq. 2), or the `tau` variable of radiation.field_file.
enum class TauSource { Analytic, Field };

/// True for the analytic environments (everything but the Herbig Ae disc).
inline bool isAnalyticModel(DiscModel m) {
  return m != DiscModel::HerbigAe && m != DiscModel::MhdWind;
}

struct DiscConfig {
  DiscModel model = DiscModel::HerbigAe;
  double r_in_rstar = 44.28;     // inner rim radius R_in [R*] (P3 §2.1); may be given in au
  double p = 2.0;                // radial density exponent (P3 eq. 1)
  double m = 1.25;               // flaring exponent (P3 eq. 1)
  double h0 = 1800.0;            // vertical scale parameter (P3 eq. 1)
  double tau_coefficient = 790.0;  // dtau = C (R*/R_in) D dl, C = 790 (P3 eq. 2)
  double rim_width_rin = 0.005;  // logistic rim step width [R_in] (docs/model.md §4)
  // Temperature law (VČ21 §5.2) [R]: T = T* (R*/2r)^1/2 [Ψ_thin + (Ψ_thick-Ψ_thin)(1-e^-τ)]^1/4
  double psi_thin = 1.0;
  double psi_thick = 4.0;
  double temperature_cap_k = 0.0;  // optional cap, e.g. 1500 K sublimation; 0 = off
  // τ grid (r, s = z/ϱ) for the cumulative radial quadrature (P3 eq. 2).
  int tau_grid_nr = 0;           // points along r; 0 = automatic (resolves the rim step)
  int tau_grid_ns = 1201;        // points in |s| on [0, s_max]
  int tau_substeps = 8;          // Simpson sub-steps per r cell
  // τ of the stellar attenuation, the τ events, `fields` and the τ seeding: the disc's (P3 eq. 2)
  // or the field file's `tau` (needs radiation.mode = "field"). The gas D (P3 eq. 1) is the disc's.
  TauSource tau_source = TauSource::Analytic;
  // τ that places the [[grains]] tau = ... starts: "tau_source" (the same τ) or "analytic"
  // (P3 eq. 2, the paper's definition of the starts, with the field's τ for everything else).
  std::string start_tau = "tau_source";
};

/// Gravity of an analytic environment: point mass -r̂/r² (docs/model.md §1), none, or the local
/// vertical oscillator g = (0, -Ω² z). Default: the model's own choice (docs/validation.md).
enum class AnalyticGravity { Default, PointMass, None, Vertical };

/// Analytic optical-depth field of an analytic environment (docs/validation.md):
/// none: τ = 0; gaussian_z: τ = τ0 exp(-z²/2H_τ²); linear_rho: τ = τ0 max(0, (ϱ - ϱ_τ)/L_τ).
enum class AnalyticTauModel { None, GaussianZ, LinearRho };

/// Parameters of the analytic environments ([analytic], docs/validation.md). Scaled units:
/// lengths R*, times t0, so μ and Ω are in 1/t0 and velocities in R*/t0.
struct AnalyticConfig {
  // Drag: either μ = t0/t_stop directly or a Stokes number (after parsing exactly one is set,
  // whichever the model uses; see docs/validation.md for the per-model defaults).
  std::optional<double> mu_per_t0;   // uniform, vertical_oscillator; midplane μ0 (stratified_epstein)
  std::optional<double> stokes;      // St = Ω/μ (oscillator, stratified midplane), Ω_K(ϱ)/μ (sub_keplerian)
  double omega_per_t0 = 1e-3;        // Ω of the vertical oscillator [1/t0] (= Ω_K at ϱ = 100 R*)
  double scale_height_rstar = 1.0;   // H of stratified_epstein: μ = μ0 exp(-z²/2H²) [R*]
  double eta = 1e-3;                 // sub_keplerian: u_φ = v_K (1 - η)
  std::vector<double> gas_velocity_rstar_per_t0 = {0.0, 0.0, 0.0};  // (u_ϱ, u_φ, u_z) [R*/t0]
  AnalyticGravity gravity = AnalyticGravity::Default;  // resolved to the model's default on parse
  AnalyticTauModel tau_model = AnalyticTauModel::None;
  double tau0 = 1.0;                 // τ amplitude (gaussian_z: midplane τ; linear_rho: slope scale)
  double tau_scale_rstar = 1.0;      // H_τ (gaussian_z) or L_τ (linear_rho) [R*]
  double tau_rho0_rstar = 0.0;       // ϱ_τ where the linear_rho ramp starts [R*]
};

/// Which efficiency ⟨Q⟩* averages (P3 eq. 5): extinction (the paper's) or Q_pr = Q_ext - g Q_sca.
enum class QStarChoice { Extinction, RadiationPressure };

/// How a grain weights the bands of a multi-band radiation field (P3 eq. 3 with the grain's own
/// σ_λ, docs/model.md §7.1): `Auto` = its Mie Q_λ from optical_constants when given, else the grey
/// ratio; `Grey` = the file's grey-grain f (σ_λ constant); `Medium` = the band efficiencies of
/// the field's own medium grain, stored in the field file (the grain must be that grain).
enum class BandWeighting { Auto, Grey, Medium };

struct GrainConfig {
  double radius_um = 2.0;           // grain radius a [μm]
  double density_kg_m3 = 3000.0;    // bulk density ρ_grain [kg m^-3]
  double q_star = 2.0;              // ⟨Q⟩*, spectrum-averaged extinction efficiency (P3 eq. 5)
  bool q_star_mie = false;          // q_star = "mie": compute ⟨Q⟩* from optical_constants
  std::string optical_constants;    // .lnk file (λ[μm] n k); relative to the config file's folder
  QStarChoice q_choice = QStarChoice::Extinction;
  bool density_from_file = false;   // density_kg_m3 = "lnk": take ρ_grain from the .lnk header
  BandWeighting q_bands = BandWeighting::Auto;  // weighting of a multi-band field's bands
};

/// off: β = 0; radial: f = e^-τ r̂ (P3 "radial-only"); field: f from a RadiationField;
/// ttau_field: the T Tau form of P3 eq. 10, β = B e^-τ (r̂ + f_θ θ̂), f_θ from field_file.
enum class RadiationMode { Off, Radial, Field, TTauField };

struct RadiationConfig {
  RadiationMode mode = RadiationMode::Radial;
  std::string field_file;             // mode = "field": the f(r, θ) table (netCDF or ASCII)
  double field_r_in_rstar = 0.0;      // the radius [R*] the field's R_in maps to; 0 = disc R_in
  double field_scale = 1.0;           // documented scale factor applied to the diffuse part
  double field_blend_fraction = 0.05; // edge band (fraction of each table axis) that blends the
                                      // diffuse part smoothly to the radial-only limit
  bool field_temperature = false;     // mode = "field": drag uses the file's temperature [K]
                                      // (T_gas = T_dust [R]) instead of the disc's law
  // mode = "field" with a multi-band file and a grain with band efficiencies: true = the
  // starlight is attenuated per band, τ_λ = τ Q_ext,b/⟨Q_ext⟩* (docs/model.md §7.1); false = e^-τ.
  bool stellar_bands = true;
};

/// Auto, Adams, Bdf: CVODE (Auto switches by 1/St); ArkImex, Dirk: ARKODE ARKStep
/// (numerics/arkode_integrator.h; docs/performance.md "Integrator study").
enum class MethodChoice { Auto, Adams, Bdf, ArkImex, Dirk };

/// Linear solver of the BDF Newton iteration: "dense" (per-grain 6x6, the default) or
/// "klu-batch" (batch_size grains as one block-diagonal system, sparse KLU; docs/performance.md).
enum class LinearSolverChoice { Dense, KluBatch };

struct IntegratorConfig {
  double rtol = 1e-8;                // relative tolerance
  double atol = 1e-10;               // absolute tolerance, in units of each component's scale
  MethodChoice method = MethodChoice::Auto;
  double stiffness_threshold = 10.0; // switch Adams -> BDF when 1/St = μ/Ω_K exceeds this
  double hysteresis = 4.0;           // switch BDF -> Adams when 1/St < threshold / hysteresis
  long max_steps = 2000000;          // per grain
  double max_step_orbits = 0.25;     // h_max as a fraction of the local Keplerian period
  double max_step_length_rstar = 0.05;  // h_max * |meridional speed| bound [R*]
  double t_end_days = 700.0;         // integration end time [days]
  LinearSolverChoice linear_solver = LinearSolverChoice::Dense;  // "dense" | "klu-batch"
  int batch_size = 64;               // grains per block-diagonal system (klu-batch only)
  // CVODE's BDF stability-limit detection (CVodeSetStabLimDet): lowers the BDF order when the
  // order-3+ step nears its stability limit on a lightly damped oscillation; dense BDF only.
  bool stability_limit_detection = false;
  int ark_order = 0;  // ARKStepSetOrder of ark-imex and dirk; 0 = ARKODE's default (4)
};

struct EventsConfig {
  double r_min_rstar = 20.0;        // accreted/sublimated inside this spherical radius [R*]
  double r_max_rstar = 120.0;       // escaped outward beyond this spherical radius [R*]
  double max_z_over_rho = 0.5;      // left the domain vertically when |z|/ϱ exceeds this
  std::vector<double> tau_levels = {0.1, 1.0};  // τ surfaces whose crossings are recorded
  bool tau_terminal = false;        // true: a τ crossing ends the grain (status stopped_at_tau)
  // The grain ends (status sublimated) when its temperature rises to this [K]; 0 = off.
  double sublimation_temperature_k = 0.0;
};

/// [analysis]: per-trajectory residence times (docs/outputs.md).
struct AnalysisConfig {
  std::vector<double> temperature_levels_k = {1000.0, 1300.0};  // time above each level [K]
};

struct OutputConfig {
  std::string path = "outputs/dustflow.nc";
  double cadence_days = 1.0;        // sample interval [days]
  std::string title = "dustflow trajectories";
};

/// [limits]: upper bounds on the sizes a configuration can request, checked when it is read,
/// before anything is allocated (docs/reliability.md). Raise one to run a larger problem.
struct LimitsConfig {
  long max_samples_per_grain = 10000000;  // t_end_days / cadence_days + 1 (80 bytes each in memory)
  long max_grains = 10000000;             // all [[grains]] and [[seeds]], times the [[variants]]
  long max_grid_points = 100000000;       // nodes of any grid: τ table, fields, radfield, wind
  long max_wind_snapshots = 100000;       // make-wind: wind.duration_days / interval_days + 1
  long max_wind_bytes = 100000000000;     // make-wind: the series' dump files [bytes] (100 GB)
};

struct FieldsConfig {  // grid of `dustflow fields`
  double rho_min_rstar = 30.0, rho_max_rstar = 120.0;
  double z_min_rstar = 0.0, z_max_rstar = 30.0;
  int n_rho = 361, n_z = 241;
};

/// `dustflow radfield`: grey radiative equilibrium of the disc's dust and the radiation-pressure
/// field f(r, θ) it implies (docs/model.md §7; docs/radiation_field.md). Defaults from the
/// convergence study in docs/radiation_field.md.
/// One [[radfield.species]] grain population of the band solver's dust (docs/radiation_field.md
/// "Grain mixtures and the sublimation rim").
struct RadfieldSpecies {
  std::string label;                // name in the field file ("" : "species<k>")
  double radius_um = 2.0;           // grain radius [μm]
  double density_kg_m3 = 3000.0;    // bulk density [kg m⁻³] (the mass abundance basis)
  std::string optical_constants;    // .lnk (absolute after reading; default radfield's)
  double abundance = 1.0;           // share of the dust of P3 eq. 1 (radfield.abundance_basis)
  std::string sublimation = "fixed";  // "fixed" (t_sub_k) or "evaporation" (T_ev = G ρ_gas^γ)
  double t_sub_k = 1500.0;          // fixed sublimation temperature [K] (P3 §2.1)
  double evaporation_g_k = 2000.0;  // G of T_ev = G (ρ_gas / 1 g cm⁻³)^γ [K] (Pollack et al. 1994)
  double evaporation_gamma = 0.0195;  // γ of T_ev (Isella & Natta 2005)
};

struct RadfieldConfig {
  // Source grid in (ϱ, s = |z|/ϱ), on which the dust temperature is solved.
  double rho_min_rin = 0.95;        // inner edge [R_in]; the dust rim step is negligible inside
  double rho_max_rin = 3.5;         // outer edge [R_in]; the dust is truncated beyond
  double drho_min_rin = 0.001;      // finest ϱ spacing, at rho_focus_rin [R_in]
  double rho_focus_rin = 1.0;       // where the finest ϱ spacing lies [R_in] (clamped to the grid)
  double rho_growth = 1.08;         // spacing growth factor per node away from rho_focus_rin
  double s_max = 0.2;               // upper edge in z/ϱ; the dust is truncated above
  double ds = 0.003;                // uniform s spacing up to s_fine_max
  double s_fine_max = 0.12;
  double s_growth = 1.15;           // s spacing growth above s_fine_max
  // Output grid in (r, θ): the file that `radiation.mode = "field"` reads.
  double r_min_rin = 0.45, r_max_rin = 3.0;  // [R_in]
  double dr_min_rin = 0.0025;       // finest r spacing, at R_in [R_in]
  double r_growth = 1.08;
  double elevation_max_deg = 35.0;  // output θ from 90° - this to 90° (midplane)
  double delevation_deg = 0.2;      // uniform elevation spacing up to elevation_fine_max_deg
  double elevation_fine_max_deg = 8.0;
  double elevation_growth = 1.15;
  // Directions and ray steps.
  int n_mu = 8;                     // Gauss-Legendre nodes in |cos Θ| per mu_breaks segment
  std::vector<double> mu_breaks;    // composite-Gauss breaks in |cos Θ| (dense near the disc plane)
  int n_phi = 16;                   // azimuth nodes on [0, π] (mirror-folded)
  double dtau_max = 0.2;            // largest Δτ per ray step
  double cell_fraction = 0.5;       // largest ray step as a fraction of the source-grid cell
  double tau_max = 20.0;            // rays end beyond this optical depth
  // Λ-iteration.
  std::string acceleration = "ali_ng";  // "none", "ali" or "ali_ng"
  double tolerance = 1e-5;          // max |ΔT/T| per iteration where τ_r <= tau_converge
  int max_iterations = 3000;
  int ng_order = 2;
  int ng_delay = 20;                // ALI iterations before the first Ng step (earlier ones hurt)
  double tau_converge = 10.0;
  // Stellar radial optical depth table.
  double tau_table_drho_rstar = 0.02;
  int tau_table_ns = 601;
  // Energy check: escape probabilities by stratified sampling of 2 energy_n_mu x energy_n_phi
  // directions per point (energy_n_mu = 0: off); energy_seed makes it reproducible.
  int energy_n_mu = 8;
  int energy_n_phi = 8;
  int energy_seed = 1;
  // Spectral treatment (docs/radiation_field.md "Non-grey field"): "grey" (the grey solver
  // above) or "bands" (multi-band radiative equilibrium with Mie opacities, docs/model.md §7.1).
  std::string spectral = "grey";
  int n_bands = 6;                      // log-spaced bands on [lambda_min_um, lambda_max_um]
  double lambda_min_um = 0.1;           // [μm]
  double lambda_max_um = 1000.0;        // [μm]
  std::vector<double> band_edges_um;    // explicit band edges [μm] (replace the three keys above)
  double grain_radius_um = 2.0;         // the medium grain's radius [μm]
  std::string optical_constants;        // the medium's .lnk (absolute after reading; relative
                                        // to the config file's folder in the file; default
                                        // dataFile(kDefaultOpticalConstantsFile))
  std::string scattering = "henyey_greenstein";  // "none", "isotropic" or "henyey_greenstein"
  // Grain mixtures and the sublimation rim (docs/radiation_field.md): [[radfield.species]]
  // (empty: the one medium grain above), how their abundance is counted, and the rim.
  std::vector<RadfieldSpecies> species;
  std::string abundance_basis = "mass";  // "mass": relative dust mass fractions, the mixture
                                         // carrying eq. 2's τ; "tau": shares of eq. 2's τ
  std::string rim = "fixed";             // "fixed": eq. 1's logistic step; "sublimation"
  std::string reservoir = "bounded";     // "bounded": eq. 1 times the rim step; "unbounded"
  double sublimation_width = 0.01;       // width of the cut in T/T_sub (logistic scale)
  double sublimation_tolerance = 1e-3;   // stop when no front would move by more (relative)
  int sublimation_max_iterations = 40;
  double sublimation_relaxation = 1.0;   // first W ← W + α (cut(T) − W); halved on oscillation
  int sublimation_coarse_n_mu = 4;       // directions of the first, coarse phase (0: none)
  int sublimation_coarse_n_phi = 8;
  double gas_density_kg_m3 = 0.0;        // ρ_gas at D = 1 [kg m⁻³]; 0: P3 eq. 9's 9.5e-9 (2 R☉/R*)
};

/// [mhd]: the time-dependent MHD disc wind of the T Tau star (P3 §3, docs/model.md §5;
/// docs/ttau_wind.md). Read when disc.model = "mhd_wind".
struct MhdConfig {
  std::string directory;            // PLUTO output folder, or a netCDF series file (relative to
                                    // the config file's folder; docs/ttau_wind.md)
  std::string format = "auto";      // "dbl", "flt", "netcdf" or "auto" (a file: netCDF;
                                    // a folder: dbl.out, else flt.out)
  // Names of the PLUTO variables holding ρ, v_r, v_θ, v_φ and (optional, "" = none) p.
  std::string rho_name = "rho", v_r_name = "vx1", v_theta_name = "vx2", v_phi_name = "vx3";
  std::string pressure_name;
  double density_unit_kg_m3 = 0.0;  // code density unit ρ0; 0 = from DIR/dustflow_wind.toml
  int first_dump = 0;               // list position of the dump taken as t = 0
  std::string temperature = "law";  // "law" (docs/model.md §4 with this τ) or "pressure" (p/ρ)
  double mu_mol = 2.3;              // mean molecular weight (docs/model.md §6)
  double kappa_m2_kg = 250.0;       // visual opacity per dust mass: 3<Q>*/(4 a ρ) for a = 2 μm,
                                    // ρ = 3000 kg m^-3, <Q>* = 2 [R] (docs/model.md §5)
  double xi_thick = 0.01;           // dust-to-gas ratio beyond R_in^thick (P3 footnote 3)
  double r_in_thick_rstar = 6.38;   // R_in^thick (P3 Table 1)
  double r_in_thin_rstar = 0.0;     // R_in^thin; 0 = √(Ψ_thin/Ψ_thick) R_in^thick [R]
  double accretion_luminosity_lsun = 0.073;  // L_acc (P3 Table 1)
  bool include_accretion_luminosity = true;  // L in B = L* + L_acc (P3 eq. 10)
};

/// [wind]: the synthetic T Tau disc wind of `dustflow make-wind` (docs/model.md §5;
/// docs/ttau_wind.md lists every parameter with its source).
struct WindConfig {
  // Spherical grid: r log-spaced, θ uniform within ±elevation_max_deg of the midplane.
  double r_min_rstar = 2.5, r_max_rstar = 40.0;
  int n_r = 160;
  double elevation_max_deg = 35.0;
  int n_theta = 140;
  double interval_days = 0.232;     // snapshot interval δt = 0.1 P* (P3 §3.2)
  double duration_days = 60.0;      // series length (>= 60 d)
  std::string precision = "flt";    // "flt" (float32) or "dbl"
  // Kluźniak & Kita (2000) disc.
  double epsilon = 0.1;             // ε_d = H/R
  double alpha_v = 1.0;             // α_v in λ and v_φ (P3 Table 1)
  double alpha_v_radial = 0.5;      // α in the KK v_r profile: < 0.685 gives the midplane
                                    // backflow of P3 §3.3 (see docs/ttau_wind.md)
  double mdot_msun_yr = 1.14e-8;    // accretion rate that sets ρ0 (P3 Table 1)
  double mdot_radius_rstar = 6.38;  // radius where Ṁ = 2πϱ∫ρ v_r dz is imposed
  // Corona ρ = ρ_c r^-3/2, p = (2/5) ρ_c r^-5/2 (hydrostatic).
  double corona_density = 0.01;     // ρ_c [ρ0]
  // Moving coronal density column ("current sheet", P3 §3.4).
  double column_r_min_rstar = 20.0, column_r_max_rstar = 26.0;  // range swept by its centre
  double column_width_rstar = 1.0;  // Gaussian σ in ϱ
  double column_period_days = 46.4; // period of its radial motion (20 P*)
  double column_contrast = 10.0;    // peak density over the local corona density
  double column_top = 0.6;          // upper end in z/ϱ
  double column_speed = 0.3;        // speed of its gas away from the disc [local v_K]
  // Mild time modulation of the disc density elsewhere.
  double modulation_amplitude = 0.05;
  double modulation_period_days = 2.32;  // P* (P3 Table 1)
};

enum class InitialVelocity { Gas, Steady, Keplerian };

/// One grain to integrate. Position is given in R* (or au in TOML); z may be replaced by a
/// τ level, placing the grain on that τ surface above (or below) the midplane.
struct GrainStart {
  double rho_rstar = 0.0;
  double phi_rad = 0.0;
  std::optional<double> z_rstar;
  std::optional<double> tau;        // start on this τ surface
  bool below_midplane = false;      // with tau: pick the z < 0 solution
  InitialVelocity velocity = InitialVelocity::Gas;
  GrainConfig grain;                // defaults from [grain]
  std::string label;
  int source_line = 0;              // line of the [[grains]] entry, for error messages
  bool from_seed = false;           // generated by [[seeds]] (not dumped as a [[grains]] entry)
};

/// A named variant of the whole run: extra "section.key=value" overrides (same syntax as
/// --set), e.g. radiation off. All variants run in one invocation into one file.
struct VariantConfig {
  std::string name;
  std::vector<std::string> overrides;
};

/// Generated grains ([[seeds]]): a regular grid or seeded random samples over a (ϱ, z) box or a
/// τ-bounded region, for each combination of the listed radii and densities.
struct SeedConfig {
  enum class Kind { Grid, Random } kind = Kind::Grid;
  double rho_min_rstar = 0.0, rho_max_rstar = 0.0;
  bool by_tau = false;               // vertical coordinate τ (log-spaced) instead of z
  double v_min = 0.0, v_max = 0.0;   // z range [R*] or τ range
  int n_rho = 1, n_vertical = 1;     // grid
  int n = 0;                         // random count
  std::uint64_t seed = 1;            // random seed
  std::vector<double> radii_um, densities_kg_m3;
  std::vector<double> q_stars;       // ⟨Q⟩* per radius (empty: the [grain] q_star for all)
  bool cells = false;                // group grid neighbours in fours into Lagrangian cells
  bool below_midplane = false;
  InitialVelocity velocity = InitialVelocity::Gas;
  double phi_rad = 0.0;
  std::string label = "seed";
  int source_line = 0;
};

struct Config {
  std::string source_path;          // file it was read from
  StarConfig star;
  DiscConfig disc;
  AnalyticConfig analytic;          // [analytic]: used only by the analytic disc models
  GrainConfig grain;
  RadiationConfig radiation;
  IntegratorConfig integrator;
  EventsConfig events;
  AnalysisConfig analysis;
  OutputConfig output;
  LimitsConfig limits;
  FieldsConfig fields;
  RadfieldConfig radfield;
  MhdConfig mhd;                    // [mhd]: disc.model = "mhd_wind"
  WindConfig wind;                  // [wind]: dustflow make-wind
  std::vector<GrainStart> grains;   // listed [[grains]] followed by the expanded [[seeds]]
  std::vector<SeedConfig> seeds;
  /// Lagrangian cells (P3 §2.3): four indices into `grains`, in grid order (i,j), (i+1,j),
  /// (i+1,j+1), (i,j+1).
  std::vector<std::array<int, 4>> cells;
  std::vector<VariantConfig> variants;
};

/// Parses the TOML file at `path`, then applies `overrides` ("section.key=value", TOML value
/// syntax). Throws InputError naming the file, key and line for any problem.
Config loadConfig(const std::string& path, const std::vector<std::string>& overrides = {});

/// Parses TOML text (used by loadConfig and the tests); `origin` names the source in errors.
Config parseConfig(const std::string& text, const std::string& origin,
                   const std::vector<std::string>& overrides = {});

/// The effective configuration, defaults included, as TOML text (ParameterDump).
std::string effectiveToml(const Config& config);

const char* toString(DiscModel v);
const char* toString(TauSource v);
const char* toString(AnalyticGravity v);
const char* toString(AnalyticTauModel v);
const char* toString(RadiationMode v);
const char* toString(MethodChoice v);
const char* toString(LinearSolverChoice v);
const char* toString(InitialVelocity v);

}  // namespace dustflow
