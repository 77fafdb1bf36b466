#include "dustflow/engine/grain_problem.h"

#include <cmath>

#include "dustflow/core/trajectory.h"
#include "dustflow/physics/equations_of_motion.h"

namespace dustflow {

GrainProblem::GrainProblem(const GrainForces& forces, const EventsConfig& events)
    : forces_(forces),
      r_min_(events.r_min_rstar),
      r_max_(events.r_max_rstar),
      z_over_rho_max_(events.max_z_over_rho),
      tau_levels_(events.tau_levels),
      sublimation_k_(events.sublimation_temperature_k) {}

int rootCountFor(const EventsConfig& events) {
  return 3 + static_cast<int>(events.tau_levels.size()) +
         (events.sublimation_temperature_k > 0.0 ? 1 : 0);
}

namespace {
State6 toState(const double* y) { return {y[0], y[1], y[2], y[3], y[4], y[5]}; }
void checkPosition(const double* y) {
  if (!(y[kRho] > 0.0) || !std::isfinite(y[kZ])) {
    throw RecoverableOdeError("trial state has rho <= 0 or non-finite z");
  }
}
}  // namespace

void GrainProblem::rhs(double t, const double* y, double* ydot) {
  checkPosition(y);
  ++rhs_calls_;
  const State6 s = toState(y);
  const LocalForces f = forces_.evaluate(y[kRho], y[kZ], t);
  latest_inverse_stokes_ = inverseStokes(y[kRho], f.mu);
  const State6 d = equationsOfMotion(s, f);
  for (int i = 0; i < 6; ++i) ydot[i] = d[i];
}

void GrainProblem::jacobian(double t, const double* y, double* jac) {
  checkPosition(y);
  double j[6][6];
  equationsOfMotionJacobian(toState(y), forces_.evaluate(y[kRho], y[kZ], t), j);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) jac[a * 6 + b] = j[a][b];
}

namespace {
/// w of relaxation(): the gas velocity in the state's velocity components.
void gasVelocityInState(const LocalForces& f, double rho, double* w) {
  w[0] = f.gas_velocity[0];
  w[1] = f.gas_velocity[1] / rho;
  w[2] = f.gas_velocity[2];
}
}  // namespace

bool GrainProblem::relaxation(double t, const double* y, double& mu, double* w) {
  checkPosition(y);
  const LocalForces f = forces_.evaluate(y[kRho], y[kZ], t);
  latest_inverse_stokes_ = inverseStokes(y[kRho], f.mu);
  mu = f.mu;
  gasVelocityInState(f, y[kRho], w);
  return true;
}

void GrainProblem::explicitRhs(double t, const double* y, double* ydot) {
  checkPosition(y);
  ++rhs_calls_;
  LocalForces f = forces_.evaluate(y[kRho], y[kZ], t);
  latest_inverse_stokes_ = inverseStokes(y[kRho], f.mu);
  f.mu = 0.0;  // the drag terms of P3 eqs. 6-8 vanish exactly
  const State6 d = equationsOfMotion(toState(y), f);
  for (int i = 0; i < 6; ++i) ydot[i] = d[i];
}

void GrainProblem::roots(double t, const double* y, double* g) {
  const double rho = std::max(y[kRho], 1e-300), z = y[kZ];
  const double r = std::hypot(rho, z);
  g[kEventRMin] = r - r_min_;
  g[kEventRMax] = r - r_max_;
  g[kEventZLimit] = std::abs(z) - z_over_rho_max_ * rho;
  if (sublimation_k_ > 0.0) {
    const GrainConditions c = forces_.conditions(rho, z, t);
    for (size_t k = 0; k < tau_levels_.size(); ++k) g[kEventTauBase + k] = c.tau - tau_levels_[k];
    g[sublimationEventKind(tau_levels_.size())] = c.temperature_k - sublimation_k_;
    return;
  }
  if (tau_levels_.empty()) return;
  const double tau = forces_.disc().tau(rho, z, t);
  for (size_t k = 0; k < tau_levels_.size(); ++k) g[kEventTauBase + k] = tau - tau_levels_[k];
}

}  // namespace dustflow
