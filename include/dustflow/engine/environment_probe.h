#pragma once
// The environment of a configuration and the forces on its [grain], evaluated point by point:
// what `dustflow fields` maps on its grid and the Python package's dustflow.environment
// evaluates on arrays. The numbers are those a run uses (buildEnvironment, Environment::forcesFor).
#include <memory>
#include <string>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/simulation.h"

namespace dustflow {

/// The environment and the [grain]'s coupling to it at one point (ϱ, z, t).
struct EnvironmentPoint {
  double gas_density = 0.0;          // D of P3 eq. 1 (herbig_ae, 1); ρ_gas [kg m^-3] for mhd_wind
  double dust_density = 0.0;         // D with the rim step [1]
  double tau = 0.0;                  // radial visual optical depth from the star (P3 eq. 2) [1]
  double temperature_k = 0.0;        // gas temperature [K]
  double grain_temperature_k = 0.0;  // the [grain]'s temperature (docs/outputs.md) [K]
  double mu = 0.0;                   // drag coefficient t0/t_stop (P3 eq. 9) [1]
  double stokes = 0.0;               // Ω_K/μ [1]; NaN without drag
  double beta[2] = {0.0, 0.0};       // (β_ϱ, β_z): radiation/gravity ratio (P3 eqs. 3-4) [1]
  double f[2] = {0.0, 0.0};          // (f_r, f_θ): scaled radiation pressure vector (P3 eq. 3) [1]
  double gas_velocity[3] = {0.0, 0.0, 0.0};  // (v_ϱ, v_φ, v_z) [R*/t0]
};

/// Evaluates a built environment for the configuration's [grain]; keeps references to
/// `config`, `units` and `env`, which must outlive it.
class EnvironmentProbe {
 public:
  EnvironmentProbe(const Config& config, const UnitSystem& units, const Environment& env);
  ~EnvironmentProbe();

  /// True inside the [events] domain (r_min ≤ r ≤ r_max, |z| ≤ max_z_over_rho ϱ), where the
  /// environment is tabulated.
  bool inDomain(double rho_rstar, double z_rstar) const;
  /// Everything at (ϱ, z) [R*] and t [t0]; call only inside the domain.
  EnvironmentPoint at(double rho_rstar, double z_rstar, double t_scaled) const;

  double dragCoefficient() const { return drag_coefficient_; }  // K of P3 eq. 9
  double beta0() const { return beta0_; }                       // B of P3 eq. 4 [1]

 private:
  const Config& config_;
  const Environment& env_;
  double drag_coefficient_ = 0.0;
  double beta0_ = 0.0;
  const RadiationField* field_ = nullptr;  // the [grain]'s f (owned by env_); null: none
  std::unique_ptr<GrainForces> forces_;
};

/// A configuration, its environment and a probe for its [grain], built together (the Python
/// package's dustflow.environment). `variant` selects one of the [[variants]] ("" : none).
/// Throws InputError for bad input and for an unknown variant.
class EnvironmentModel {
 public:
  EnvironmentModel(const std::string& config_path, const std::vector<std::string>& overrides,
                   const std::string& variant);

  const Config& config() const { return config_; }
  const UnitSystem& units() const { return units_; }
  const EnvironmentProbe& probe() const { return *probe_; }

 private:
  Config config_;
  UnitSystem units_;
  Environment env_;
  std::unique_ptr<EnvironmentProbe> probe_;
};

}  // namespace dustflow
