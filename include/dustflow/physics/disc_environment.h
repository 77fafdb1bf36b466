#pragma once
// The gas/dust environment a grain moves through, independent of the grain itself.
// Implementations: HerbigAeDisc (P3 §2), the analytic environments of the validation cases
// (AnalyticEnvironment), the T Tau MHD wind (MhdWindEnvironment) and FieldTemperatureDisc (the
// temperature of a radiation-field file over another environment). Values in scaled units
// (docs/model.md §1) unless a field says otherwise.

#include <vector>

namespace dustflow {

/// Environment fields at one point, with gradients w.r.t. (ϱ, z) for the analytic Jacobian.
struct DiscSample {
  // Drag density: D of P3 eq. 1, dimensionless (Herbig Ae, analytic), or ρ_gas [kg m^-3] (the
  // MHD wind, whose drag law takes it so: docs/model.md §6).
  double gas_density = 0.0;
  double d_gas_density[2] = {0.0, 0.0};
  double tau = 0.0;  // radial visual optical depth from the star (P3 eq. 2)
  double d_tau[2] = {0.0, 0.0};
  double temperature_k = 0.0;  // gas temperature [K]
  double d_temperature_k[2] = {0.0, 0.0};
  double gas_velocity[3] = {0.0, 0.0, 0.0};  // (v_ϱ, v_φ, v_z) [R*/t0], v_φ linear
  double d_gas_velocity[3][2] = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  // Gravitational acceleration (g_ϱ, g_z) [R*/t0^2]; point mass: -(ϱ, z)/r^3 (P3 eqs. 6, 8).
  double gravity[2] = {0.0, 0.0};
  double d_gravity[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  // Analytic environments may prescribe μ directly instead of μ = K T^1/2 D (P3 eq. 9).
  bool prescribes_mu = false;
  double mu = 0.0;
  double d_mu[2] = {0.0, 0.0};
};

/// Temperature and τ alone: what a grain's residence clock and its sublimation test need.
struct DiscConditions {
  double temperature_k = 0.0;  // gas temperature [K]
  double tau = 0.0;            // radial visual optical depth from the star (P3 eq. 2)
};

/// Point-mass gravity of the star, -r̂/r^2 in scaled units (docs/model.md §1), into `s`.
void pointMassGravity(double rho, double z, DiscSample& s);

class DiscEnvironment {
 public:
  virtual ~DiscEnvironment() = default;
  /// All fields at (ϱ, z) [R*] and time t [t0].
  virtual DiscSample sample(double rho, double z, double t) const = 0;
  /// Temperature and τ at (ϱ, z) [R*], t [t0], equal to sample()'s; environments with a
  /// cheaper path than the whole sample override it (it is taken at every accepted step).
  virtual DiscConditions conditions(double rho, double z, double t) const {
    const DiscSample s = sample(rho, z, t);
    return {s.temperature_k, s.tau};
  }
  /// τ alone (root functions).
  virtual double tau(double rho, double z, double t) const = 0;
  /// Dust number density relative to its rim-midplane value (D with the rim step).
  virtual double dustDensity(double rho, double z) const = 0;
  /// Times [t0] at which the fields change slope (e.g. MHD snapshot times, P3 eqs. 11-12):
  /// the integrator stops there and restarts instead of stepping across. Sorted.
  virtual std::vector<double> breakpoints() const { return {}; }
};

}  // namespace dustflow
