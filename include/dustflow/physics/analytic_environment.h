#pragma once
// Analytic test environments (docs/validation.md), selectable as disc.model alongside the
// Herbig Ae disc, with their parameters in [analytic]. Scaled units (docs/model.md §1). Each one
// prescribes μ directly (DiscSample::prescribes_mu) and provides its own gravity:
//
//   uniform              μ = mu_per_t0, u = gas_velocity (constant cylindrical components),
//                        gravity none (default), point_mass or vertical;
//   vertical_oscillator  local vertical oscillator g = (0, -Ω² z), no radial gravity,
//                        constant μ = mu_per_t0 or Ω/St;
//   stratified_epstein   Epstein drag in a Gaussian layer, μ = μ0 exp(-z²/2H²) with
//                        μ0 = mu_per_t0 or Ω/St; gravity vertical (default) or point_mass;
//   sub_keplerian        point-mass gravity, u_φ = v_K(ϱ)(1 - η), v_K = ϱ^-1/2, plus constant
//                        (u_ϱ, u_z); constant Stokes number, μ = Ω_K(ϱ)/St with Ω_K = ϱ^-3/2.
//
// The optical depth is an analytic field (AnalyticTauModel): zero, τ0 exp(-z²/2H_τ²) or the
// ramp τ0 max(0, (ϱ - ϱ_τ)/L_τ). Gas temperature is not defined (0 K).
#include "dustflow/config/config.h"
#include "dustflow/physics/disc_environment.h"

namespace dustflow {

class AnalyticEnvironment final : public DiscEnvironment {
 public:
  /// `model` must be an analytic model (isAnalyticModel); AnalyticGravity::Default is resolved
  /// to the model's default. Throws std::invalid_argument for a Herbig Ae model or a
  /// contradictory parameter set (the config parser rejects those with file and line first).
  AnalyticEnvironment(DiscModel model, const AnalyticConfig& config);

  DiscSample sample(double rho, double z, double t) const override;
  double tau(double rho, double z, double t) const override;
  /// Gas (= dust) density relative to the midplane: exp(-z²/2H²) for stratified_epstein, 1
  /// for the others.
  double dustDensity(double rho, double z) const override;

  DiscModel model() const { return model_; }
  AnalyticGravity gravity() const { return gravity_; }
  /// μ0: the constant μ (uniform, vertical_oscillator) or its midplane value (stratified);
  /// 0 for sub_keplerian, whose μ = ϱ^-3/2/St varies with ϱ.
  double referenceMu() const { return mu0_; }

 private:
  void tauWithGradient(double rho, double z, double& tau, double d_tau[2]) const;

  DiscModel model_;
  AnalyticConfig config_;
  AnalyticGravity gravity_;
  double mu0_ = 0.0;
};

}  // namespace dustflow
