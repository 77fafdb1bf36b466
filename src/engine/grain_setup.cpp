#include "dustflow/engine/grain_setup.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dustflow/physics/equations_of_motion.h"

namespace dustflow {

double heightOfTauSurface(const DiscEnvironment& disc, double rho, double tau0, double s_max) {
  double lo = 0.0, hi = s_max * rho;
  const double tau_mid = disc.tau(rho, 0.0, 0.0);
  if (tau_mid < tau0) {
    std::ostringstream os;
    os << "the tau = " << tau0 << " surface does not exist at rho = " << rho
       << " R*: the midplane optical depth there is only " << tau_mid;
    throw InputError(os.str());
  }
  if (disc.tau(rho, hi, 0.0) > tau0) {
    std::ostringstream os;
    os << "the tau = " << tau0 << " surface at rho = " << rho
       << " R* lies above the domain's |z|/rho limit " << s_max;
    throw InputError(os.str());
  }
  for (int it = 0; it < 200 && hi - lo > 1e-13 * rho; ++it) {
    const double mid = 0.5 * (lo + hi);
    (disc.tau(rho, mid, 0.0) > tau0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

/// Steady drift (docs/model.md §4 [R]): ż from the z equation, φ̇(ϱ̇) from the φ equation, and the
/// ϱ equation F(ϱ̇) = 0, which is monotone decreasing on ϱ̇ > -μϱ/2 (for v_gas,φ > 0); solved
/// in x = ϱ̇/(μϱ) by bracketing and bisection.
State6 steadyState(double rho, double phi, double z, const LocalForces& f) {
  const double g_rho = f.gravity[0], g_z = f.gravity[1];  // the environment's gravity
  const double mu = f.mu, u_r = f.gas_velocity[0], u_phi = f.gas_velocity[1];
  State6 y{rho, phi, z, 0.0, 0.0, 0.0};
  if (!(mu > 1e-300)) {
    // No drag: the reduced-gravity circular orbit (weak-drag limit).
    const double g = -g_rho - f.radiation[0];
    if (g <= 0.0) throw InputError("steady velocity: no drag and no bound circular orbit here");
    y[kOmega] = std::sqrt(g / rho);
    return y;
  }
  y[kVZ] = f.gas_velocity[2] + (f.radiation[1] + g_z) / mu;
  if (std::abs(y[kVZ]) > 1.0 / std::sqrt(rho)) {
    throw InputError(
        "steady velocity: the vertical terminal drift would exceed the Keplerian speed (drag too "
        "weak for a steady state here); use velocity = \"gas\" or \"keplerian\"");
  }
  auto omega = [&](double x) { return u_phi / (rho * (1.0 + 2.0 * x)); };  // x = ϱ̇/(μϱ)
  auto residual = [&](double x) {
    const double om = omega(x), vr = x * mu * rho;
    return rho * om * om + g_rho - mu * (vr - u_r) + f.radiation[0];
  };
  double lo = -0.5 + 1e-12, hi = 1.0;
  for (int k = 0; k < 200 && residual(hi) > 0.0; ++k) hi *= 2.0;
  if (residual(lo) < 0.0 || residual(hi) > 0.0) {
    throw InputError(
        "steady velocity: no steady drift exists here (the drag is too weak to balance the net "
        "outward force); use velocity = \"gas\" or \"keplerian\"");
  }
  for (int it = 0; it < 2000; ++it) {  // bisection to machine precision
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  const double x = 0.5 * (lo + hi);
  y[kVRho] = x * mu * rho;
  y[kOmega] = omega(x);
  return y;
}

}  // namespace

State6 initialState(double rho, double phi, double z, InitialVelocity mode,
                    const GrainForces& forces) {
  const LocalForces f = forces.evaluate(rho, z, 0.0);
  switch (mode) {
    case InitialVelocity::Gas:
      return {rho, phi, z, f.gas_velocity[0], f.gas_velocity[1] / rho, f.gas_velocity[2]};
    case InitialVelocity::Keplerian:
      return {rho, phi, z, 0.0, 1.0 / (rho * std::sqrt(rho)), 0.0};
    case InitialVelocity::Steady:
      return steadyState(rho, phi, z, f);
  }
  throw std::logic_error("initialState: unknown mode");
}

}  // namespace dustflow
