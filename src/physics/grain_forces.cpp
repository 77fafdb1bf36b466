#include "dustflow/physics/grain_forces.h"

#include <cmath>
#include <stdexcept>

namespace dustflow {

double radiationStrength(const StarConfig& star, const GrainProperties& grain) {
  // P3 eq. 4
  return constants::kBetaCoefficient * star.luminosity_lsun / star.mass_msun *
         (constants::kReferenceGrainDensity_kg_m3 / grain.density_kg_m3) / grain.radius_um *
         grain.q_star;
}

double herbigAeDragCoefficient(const UnitSystem& units, const GrainProperties& grain) {
  // P3 eq. 9, generalised by 3000/ρ_grain (docs/model.md §4)
  return constants::kDragCoefficientP3 / grain.radius_um / units.stellarRadius_rsun() *
         units.time_s() * (constants::kReferenceGrainDensity_kg_m3 / grain.density_kg_m3);
}

double epsteinDragCoefficient(const UnitSystem& units, const GrainProperties& grain,
                              double mu_mol) {
  // docs/model.md §6: K = t0 √(8k/(π μ_mol m_H)) / (ρ_grain a), a in metres.
  const double vth_per_sqrt_k = std::sqrt(8.0 * constants::kBoltzmann_J_K /
                                          (constants::kPi * mu_mol * constants::kHydrogenMass_kg));
  return units.time_s() * vth_per_sqrt_k / (grain.density_kg_m3 * grain.radius_um * 1e-6);
}

double dragCoefficientFor(const Config& config, const UnitSystem& units,
                          const GrainProperties& grain) {
  if (config.disc.model == DiscModel::MhdWind)
    return epsteinDragCoefficient(units, grain, config.mhd.mu_mol);
  return herbigAeDragCoefficient(units, grain);
}

double radiationStrengthFor(const Config& config, const GrainProperties& grain) {
  StarConfig star = config.star;
  if (config.disc.model == DiscModel::MhdWind && config.mhd.include_accretion_luminosity)
    star.luminosity_lsun += config.mhd.accretion_luminosity_lsun;  // P3 eq. 10: L* + L_acc
  return radiationStrength(star, grain);
}

GrainForces::GrainForces(const DiscEnvironment& disc, double drag_coefficient, double beta0,
                         RadiationMode mode, const RadiationField* field)
    : disc_(disc), drag_coefficient_(drag_coefficient), beta0_(beta0), mode_(mode), field_(field) {
  if ((mode == RadiationMode::Field || mode == RadiationMode::TTauField) && !field) {
    throw std::invalid_argument("GrainForces: radiation mode 'field' needs a RadiationField");
  }
}

namespace {

// Radial-only field f = e^-τ r̂ (P3 eq. 3): a = β/r^2 with β = B e^-τ (ϱ/r, z/r).
void radialRadiation(double rho, double z, const DiscSample& s, double beta0, LocalForces& f) {
  const double r2 = rho * rho + z * z, r = std::sqrt(r2), r3 = r2 * r;
  const double att = beta0 * std::exp(-s.tau);
  const double x[2] = {rho, z};
  for (int i = 0; i < 2; ++i) {
    f.beta[i] = att * x[i] / r;
    const double a = att * x[i] / r3;
    f.radiation[i] = a;
    for (int j = 0; j < 2; ++j) {
      // ∂(x_i / r^3)/∂x_j = δ_ij / r^3 - 3 x_i x_j / r^5; ∂e^-τ/∂x_j = -e^-τ ∂τ/∂x_j
      f.d_radiation[i][j] =
          att * ((i == j ? 1.0 : 0.0) / r3 - 3.0 * x[i] * x[j] / (r3 * r2)) - a * s.d_tau[j];
    }
  }
}

// A tabulated field f = f_r r̂ + f_θ θ̂ (P3 eqs. 3-4): β = B (f_r ϱ/r + f_θ z/r, f_r z/r - f_θ ϱ/r)
// and a = β/r^2 (docs/model.md §3).
void fieldRadiation(double rho, double z, const RadiationFieldValue& fv, double beta0,
                    LocalForces& f) {
  const double r2 = rho * rho + z * z, r = std::sqrt(r2), r3 = r2 * r;
  // a = B/r^3 (f_r ϱ + f_θ z, f_r z - f_θ ϱ)
  const double c[2] = {fv.f_r * rho + fv.f_theta * z, fv.f_r * z - fv.f_theta * rho};
  // ∂c/∂(ϱ, z)
  const double dc[2][2] = {{fv.d_f_r[0] * rho + fv.f_r + fv.d_f_theta[0] * z,
                            fv.d_f_r[1] * rho + fv.d_f_theta[1] * z + fv.f_theta},
                           {fv.d_f_r[0] * z - fv.d_f_theta[0] * rho - fv.f_theta,
                            fv.d_f_r[1] * z + fv.f_r - fv.d_f_theta[1] * rho}};
  const double x[2] = {rho, z};
  for (int i = 0; i < 2; ++i) {
    f.beta[i] = beta0 * c[i] / r;
    f.radiation[i] = beta0 * c[i] / r3;
    for (int j = 0; j < 2; ++j) {
      f.d_radiation[i][j] = beta0 * (dc[i][j] / r3 - 3.0 * c[i] * x[j] / (r3 * r2));
    }
  }
}

// The T Tau form of P3 eq. 10: β = B (q_ext + |q_ext| f_θ θ̂) with q_ext = ⟨Q⟩* e^-τ r̂ [R]
// (docs/model.md §3). B already contains ⟨Q⟩* (P3 eq. 4), so β = B e^-τ (r̂ + f_θ θ̂): the field's
// f_θ is attenuated by the same e^-τ, and its f_r is not used (the stellar part is e^-τ r̂).
void ttauRadiation(double rho, double z, const DiscSample& s, const RadiationFieldValue& fv,
                   double beta0, LocalForces& f) {
  const double att = std::exp(-s.tau);
  RadiationFieldValue eq10;
  eq10.f_r = att;
  eq10.f_theta = att * fv.f_theta;
  for (int j = 0; j < 2; ++j) {
    eq10.d_f_r[j] = -att * s.d_tau[j];
    eq10.d_f_theta[j] = att * (fv.d_f_theta[j] - fv.f_theta * s.d_tau[j]);
  }
  fieldRadiation(rho, z, eq10, beta0, f);
}

}  // namespace

LocalForces GrainForces::evaluate(double rho, double z, double t) const {
  const DiscSample s = disc_.sample(rho, z, t);
  LocalForces f;
  f.tau = s.tau;
  if (s.prescribes_mu) {
    f.mu = s.mu;
    f.d_mu[0] = s.d_mu[0];
    f.d_mu[1] = s.d_mu[1];
  } else {
    // P3 eq. 9: μ = K T^1/2 D.
    const double sqrt_t = std::sqrt(s.temperature_k);
    f.mu = drag_coefficient_ * sqrt_t * s.gas_density;
    for (int j = 0; j < 2; ++j) {
      f.d_mu[j] = drag_coefficient_ * (sqrt_t * s.d_gas_density[j] +
                                       0.5 * s.gas_density * s.d_temperature_k[j] / sqrt_t);
    }
  }
  for (int i = 0; i < 2; ++i) {
    f.gravity[i] = s.gravity[i];
    for (int j = 0; j < 2; ++j) f.d_gravity[i][j] = s.d_gravity[i][j];
  }
  for (int i = 0; i < 3; ++i) {
    f.gas_velocity[i] = s.gas_velocity[i];
    for (int j = 0; j < 2; ++j) f.d_gas_velocity[i][j] = s.d_gas_velocity[i][j];
  }
  if (mode_ == RadiationMode::Radial) radialRadiation(rho, z, s, beta0_, f);
  // The field reuses this sample's τ for its stellar part (one disc sample per evaluation).
  if (mode_ == RadiationMode::Field)
    fieldRadiation(rho, z, field_->evaluateWithTau(rho, z, t, s.tau, s.d_tau), beta0_, f);
  if (mode_ == RadiationMode::TTauField)
    ttauRadiation(rho, z, s, field_->evaluateWithTau(rho, z, t, s.tau, s.d_tau), beta0_, f);
  return f;
}

GrainConditions GrainForces::conditions(double rho, double z, double t) const {
  if (!temperature_field_) {
    const DiscConditions d = disc_.conditions(rho, z, t);
    return {d.temperature_k, d.tau};
  }
  const DiscSample s = disc_.sample(rho, z, t);
  GrainConditions c{s.temperature_k, s.tau};
  if (temperature_field_) {
    double d_t_k[2] = {s.d_temperature_k[0], s.d_temperature_k[1]};
    if (species_ >= 0)
      temperature_field_->blendSpeciesTemperature(static_cast<std::size_t>(species_), rho, z,
                                                  c.temperature_k, d_t_k);
    else
      temperature_field_->blendTemperature(rho, z, c.temperature_k, d_t_k);
  }
  return c;
}

}  // namespace dustflow
