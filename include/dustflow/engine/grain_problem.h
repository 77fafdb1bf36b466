#pragma once
// One grain as an OdeSystem: P3 eqs. 6-8 plus the event root functions of docs/model.md §8.
#include <limits>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/numerics/ode_system.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {

/// Root functions, in this order (EventKind):
///   g0 = r - r_min            (crossing downward: accreted inward)
///   g1 = r - r_max            (crossing upward: escaped outward)
///   g2 = |z| - zlim ϱ         (crossing upward: left the domain vertically)
///   g3+k = τ - τ_k            (either direction: τ-surface crossing)
///   g3+n = T - T_sub          (crossing upward: sublimated; only with
///                              events.sublimation_temperature_k > 0)
/// The number of root functions for `events`.
int rootCountFor(const EventsConfig& events);

class GrainProblem final : public OdeSystem {
 public:
  GrainProblem(const GrainForces& forces, const EventsConfig& events);

  int size() const override { return 6; }
  void rhs(double t, const double* y, double* ydot) override;
  void jacobian(double t, const double* y, double* jac) override;
  int rootCount() const override {
    return 3 + static_cast<int>(tau_levels_.size()) + (sublimation_k_ > 0.0 ? 1 : 0);
  }
  void roots(double t, const double* y, double* g) override;
  /// The drag of P3 eqs. 6-8: μ(ϱ, z, t) and the gas velocity (v_gas,ϱ, v_gas,φ/ϱ, v_gas,z).
  bool relaxation(double t, const double* y, double& mu, double* w) override;
  /// P3 eqs. 6-8 without the drag terms (gravity, centrifugal, Coriolis, radiation pressure).
  void explicitRhs(double t, const double* y, double* ydot) override;

  const GrainForces& forces() const { return forces_; }
  long rhsCalls() const { return rhs_calls_; }
  /// 1/St = μ/Ω_K at the state of the latest RHS evaluation (the last Newton or fixed-point
  /// iterate of the latest step): the stiffness measure of the method switch, without another
  /// evaluation of the forces per step. NaN before the first evaluation.
  double latestInverseStokes() const { return latest_inverse_stokes_; }

 private:
  const GrainForces& forces_;
  double r_min_, r_max_, z_over_rho_max_;
  std::vector<double> tau_levels_;
  double sublimation_k_;  // events.sublimation_temperature_k [K]; 0 = no sublimation root
  long rhs_calls_ = 0;
  double latest_inverse_stokes_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace dustflow
