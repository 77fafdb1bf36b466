// Analytic test environments (docs/validation.md): closed-form μ, gas velocity, gravity and τ,
// each with its exact (ϱ, z) gradients for the analytic Jacobian.
#include "dustflow/physics/analytic_environment.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dustflow {

namespace {

AnalyticGravity defaultGravity(DiscModel model) {
  switch (model) {
    case DiscModel::Uniform: return AnalyticGravity::None;
    case DiscModel::VerticalOscillator: return AnalyticGravity::Vertical;
    case DiscModel::StratifiedEpstein: return AnalyticGravity::Vertical;
    case DiscModel::SubKeplerian: return AnalyticGravity::PointMass;
    case DiscModel::HerbigAe:
    case DiscModel::MhdWind: break;
  }
  throw std::invalid_argument("AnalyticEnvironment: not an analytic disc model");
}

[[noreturn]] void bad(const std::string& what) {
  throw std::invalid_argument("AnalyticEnvironment: " + what);
}

}  // namespace

AnalyticEnvironment::AnalyticEnvironment(DiscModel model, const AnalyticConfig& config)
    : model_(model), config_(config), gravity_(config.gravity) {
  if (!isAnalyticModel(model)) bad("disc model \"herbig_ae\" is not analytic");
  if (gravity_ == AnalyticGravity::Default) gravity_ = defaultGravity(model);
  if (config_.gas_velocity_rstar_per_t0.size() != 3) bad("gas velocity needs three components");
  if (config_.mu_per_t0 && config_.stokes) bad("give mu or stokes, not both");
  if (!(config_.omega_per_t0 > 0.0)) bad("omega must be > 0");
  if (!(config_.scale_height_rstar > 0.0)) bad("scale height must be > 0");
  if (!(config_.tau_scale_rstar > 0.0)) bad("tau scale must be > 0");
  switch (model) {
    case DiscModel::Uniform:
      if (config_.stokes) bad("uniform gas takes mu, not a Stokes number");
      mu0_ = config_.mu_per_t0.value_or(1.0);
      break;
    case DiscModel::VerticalOscillator:
      if (gravity_ != AnalyticGravity::Vertical) bad("vertical_oscillator needs vertical gravity");
      mu0_ = config_.mu_per_t0 ? *config_.mu_per_t0 : config_.omega_per_t0 / config_.stokes.value_or(1.0);
      break;
    case DiscModel::StratifiedEpstein:
      if (gravity_ == AnalyticGravity::None) bad("stratified_epstein needs vertical gravity");
      mu0_ = config_.mu_per_t0 ? *config_.mu_per_t0 : config_.omega_per_t0 / config_.stokes.value_or(1e-3);
      break;
    case DiscModel::SubKeplerian:
      if (gravity_ != AnalyticGravity::PointMass) bad("sub_keplerian needs point-mass gravity");
      if (config_.mu_per_t0) bad("sub_keplerian takes a Stokes number, not mu");
      if (!config_.stokes) config_.stokes = 0.1;
      if (!(*config_.stokes > 0.0)) bad("Stokes number must be > 0");
      if (!(config_.eta < 1.0)) bad("eta must be < 1");
      mu0_ = 0.0;
      break;
    case DiscModel::HerbigAe:
    case DiscModel::MhdWind:
      break;
  }
  if (!(mu0_ >= 0.0) || !std::isfinite(mu0_)) bad("mu must be finite and >= 0");
}

void AnalyticEnvironment::tauWithGradient(double rho, double z, double& tau, double d_tau[2]) const {
  d_tau[0] = d_tau[1] = 0.0;
  const double l = config_.tau_scale_rstar;
  switch (config_.tau_model) {
    case AnalyticTauModel::None:
      tau = 0.0;
      return;
    case AnalyticTauModel::GaussianZ:  // τ = τ0 exp(-z²/2H_τ²)
      tau = config_.tau0 * std::exp(-0.5 * z * z / (l * l));
      d_tau[1] = -tau * z / (l * l);
      return;
    case AnalyticTauModel::LinearRho: {  // τ = τ0 max(0, (ϱ - ϱ_τ)/L_τ)
      const double x = (rho - config_.tau_rho0_rstar) / l;
      tau = x > 0.0 ? config_.tau0 * x : 0.0;
      d_tau[0] = x > 0.0 ? config_.tau0 / l : 0.0;
      return;
    }
  }
  tau = 0.0;
}

double AnalyticEnvironment::tau(double rho, double z, double /*t*/) const {
  double t, d[2];
  tauWithGradient(rho, z, t, d);
  return t;
}

double AnalyticEnvironment::dustDensity(double /*rho*/, double z) const {
  if (model_ != DiscModel::StratifiedEpstein) return 1.0;
  const double h = config_.scale_height_rstar;
  return std::exp(-0.5 * z * z / (h * h));
}

DiscSample AnalyticEnvironment::sample(double rho, double z, double /*t*/) const {
  DiscSample s;
  const double* u = config_.gas_velocity_rstar_per_t0.data();
  // Density (for the field maps; the drag below is prescribed) and μ.
  s.gas_density = dustDensity(rho, z);
  s.prescribes_mu = true;
  switch (model_) {
    case DiscModel::Uniform:
    case DiscModel::VerticalOscillator:
      s.mu = mu0_;
      break;
    case DiscModel::StratifiedEpstein: {  // μ = μ0 exp(-z²/2H²) (Epstein: μ ∝ ρ_gas)
      const double h2 = config_.scale_height_rstar * config_.scale_height_rstar;
      s.d_gas_density[1] = -s.gas_density * z / h2;
      s.mu = mu0_ * s.gas_density;
      s.d_mu[1] = -s.mu * z / h2;
      break;
    }
    case DiscModel::SubKeplerian: {  // μ = Ω_K(ϱ)/St = ϱ^-3/2/St
      s.mu = 1.0 / (rho * std::sqrt(rho) * *config_.stokes);
      s.d_mu[0] = -1.5 * s.mu / rho;
      break;
    }
    case DiscModel::HerbigAe:
    case DiscModel::MhdWind:
      break;
  }
  // Gas velocity (v_ϱ, v_φ, v_z).
  for (int i = 0; i < 3; ++i) s.gas_velocity[i] = u[i];
  if (model_ == DiscModel::SubKeplerian) {  // u_φ = v_K (1 - η), v_K = ϱ^-1/2
    const double vk = 1.0 / std::sqrt(rho);
    s.gas_velocity[1] = vk * (1.0 - config_.eta);
    s.d_gas_velocity[1][0] = -0.5 * s.gas_velocity[1] / rho;
  }
  // Gravity.
  switch (gravity_) {
    case AnalyticGravity::PointMass:
      pointMassGravity(rho, z, s);
      break;
    case AnalyticGravity::Vertical: {  // g = (0, -Ω² z)
      const double om2 = config_.omega_per_t0 * config_.omega_per_t0;
      s.gravity[1] = -om2 * z;
      s.d_gravity[1][1] = -om2;
      break;
    }
    case AnalyticGravity::None:
    case AnalyticGravity::Default:
      break;
  }
  tauWithGradient(rho, z, s.tau, s.d_tau);
  return s;
}

}  // namespace dustflow
