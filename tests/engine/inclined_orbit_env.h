#pragma once
// An analytic environment for grain temperatures and residence times: point-mass gravity, no
// gas (μ = 0), T = T0 (1 + A z/r) [K] and τ = c0 - c1 z/r. A grain on a circular orbit of radius
// r0 [R*] inclined by i has z/r = sin i sin(Ω t), Ω = r0^-3/2 [1/t0] (docs/model.md §1), so T(t) and
// τ(t) are known in closed form, and so are the times above any level.
#include <cmath>

#include "dustflow/core/trajectory.h"
#include "dustflow/physics/disc_environment.h"

namespace dustflow {

class InclinedOrbitEnv final : public DiscEnvironment {
 public:
  double t0_k = 1000.0, a = 0.5;  // T = t0_k (1 + a z/r)
  double c0 = 1.0, c1 = 2.0;      // τ = c0 - c1 z/r
  DiscSample sample(double rho, double z, double t) const override {
    DiscSample s;
    pointMassGravity(rho, z, s);
    s.prescribes_mu = true;
    s.mu = 0.0;
    s.temperature_k = t0_k * (1.0 + a * z / std::hypot(rho, z));
    s.tau = tau(rho, z, t);
    return s;
  }
  double tau(double rho, double z, double) const override {
    return c0 - c1 * z / std::hypot(rho, z);
  }
  double dustDensity(double, double) const override { return 1.0; }
};

/// The circular orbit of radius r0 [R*] inclined by `incl` [rad], starting at the ascending node.
inline State6 inclinedCircularOrbit(double r0, double incl) {
  const double v = 1.0 / std::sqrt(r0);  // v_K [R*/t0]
  return {r0, 0.0, 0.0, 0.0, v * std::cos(incl) / r0, v * std::sin(incl)};
}

/// The time in [0, t_end] [t0] with sin(Ω t) > s (|s| < 1): the arcs
/// (asin s + 2πk, π - asin s + 2πk) of the phase Ω t.
inline double timeWithSineAbove(double s, double omega, double t_end) {
  const double a = std::asin(s), b = M_PI - std::asin(s), phase_end = omega * t_end;
  double total = 0.0;
  for (int k = -1; 2.0 * M_PI * k + a < phase_end; ++k) {
    const double lo = std::max(0.0, a + 2.0 * M_PI * k), hi = std::min(phase_end, b + 2.0 * M_PI * k);
    if (hi > lo) total += hi - lo;
  }
  return total / omega;
}

}  // namespace dustflow
