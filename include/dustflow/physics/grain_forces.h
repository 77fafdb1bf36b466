#pragma once
// Per-grain coupling to the environment: the drag coefficient μ (P3 eq. 9) and the radiation
// pressure strength β (P3 eqs. 3-4), as local values with (ϱ, z) gradients.
#include <cstddef>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/physics/disc_environment.h"
#include "dustflow/physics/radiation_field.h"
#include "dustflow/physics/tabulated_radiation_field.h"

namespace dustflow {

struct GrainProperties {
  double radius_um = 2.0;         // a [μm]
  double density_kg_m3 = 3000.0;  // ρ_grain [kg m^-3]
  double q_star = 2.0;            // ⟨Q⟩* (P3 eq. 5)
};

/// B = 0.19 (L/L_sun)(M_sun/M)(3000 kg m^-3/ρ_grain)(1 μm/a) ⟨Q⟩* (P3 eq. 4, docs/model.md §3).
double radiationStrength(const StarConfig& star, const GrainProperties& grain);

/// K in μ = K T[K]^1/2 D (P3 eq. 9): K = 6.07e-4 / a_μm (R_sun/R*) t0[s] (3000/ρ_grain).
/// The factor 3000/ρ_grain is our generalisation to other bulk densities (Epstein μ ∝ 1/ρ_grain).
double herbigAeDragCoefficient(const UnitSystem& units, const GrainProperties& grain);

/// K in μ = K T[K]^1/2 ρ_gas[kg m^-3] for Epstein drag (docs/model.md §6, VČ21 eq. 30 [R]):
/// μ = t0/t_stop = t0 ρ_gas v_th/(ρ_grain a), v_th = √(8kT/(π μ_mol m_H)), so
/// K = t0 √(8k/(π μ_mol m_H)) / (ρ_grain a). Used by the MHD wind (disc.model = "mhd_wind").
double epsteinDragCoefficient(const UnitSystem& units, const GrainProperties& grain, double mu_mol);

/// The drag coefficient K of the configured environment: Epstein in physical units for
/// disc.model = "mhd_wind" (whose D is ρ_gas in kg m^-3), P3 eq. 9 otherwise.
double dragCoefficientFor(const Config& config, const UnitSystem& units,
                          const GrainProperties& grain);

/// B of the configured star (P3 eq. 4); for disc.model = "mhd_wind" the luminosity is
/// L* + L_acc unless mhd.include_accretion_luminosity = false (P3 eq. 10).
double radiationStrengthFor(const Config& config, const GrainProperties& grain);

/// Local forcing terms entering P3 eqs. 6-8, with gradients w.r.t. (ϱ, z).
struct LocalForces {
  double mu = 0.0;                 // drag coefficient t0/t_stop
  double d_mu[2] = {0.0, 0.0};
  double gas_velocity[3] = {0.0, 0.0, 0.0};  // (v_ϱ, v_φ, v_z) [R*/t0]
  double d_gas_velocity[3][2] = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
  double radiation[2] = {0.0, 0.0};          // (β_ϱ, β_z)/r^2 [R*/t0^2]
  double d_radiation[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  double gravity[2] = {0.0, 0.0};            // (g_ϱ, g_z) [R*/t0^2]
  double d_gravity[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  double tau = 0.0;
  double beta[2] = {0.0, 0.0};               // (β_ϱ, β_z)
};

/// What a grain experiences at one point besides the forces: its temperature and τ.
struct GrainConditions {
  double temperature_k = 0.0;  // grain temperature [K] (GrainForces::grainTemperature_k)
  double tau = 0.0;            // radial visual optical depth from the star (P3 eq. 2)
};

class GrainForces {
 public:
  /// `field` is required for RadiationMode::Field and ignored otherwise.
  GrainForces(const DiscEnvironment& disc, double drag_coefficient, double beta0,
              RadiationMode mode, const RadiationField* field = nullptr);

  LocalForces evaluate(double rho, double z, double t) const;
  const DiscEnvironment& disc() const { return disc_; }

  /// The grain temperature [K] at (ϱ, z) [R*] and t [t0] (docs/outputs.md): the
  /// field table's converged dust temperature (docs/model.md §7), blended into the environment's
  /// own outside the table, when setTemperatureField() gave one; else the environment's
  /// temperature (the [R] law of docs/model.md §4, the MHD wind's of §5; 0 K in the analytic
  /// test environments, which define none).
  double grainTemperature_k(double rho, double z, double t) const { return conditions(rho, z, t).temperature_k; }
  /// The grain temperature and τ at (ϱ, z) [R*] and t [t0] from one environment sample.
  GrainConditions conditions(double rho, double z, double t) const;
  /// Takes the grain temperature from `field` (must hold a temperature and outlive this).
  void setTemperatureField(const TabulatedRadiationField* field) { temperature_field_ = field; }
  /// Takes the grain temperature from species `species` of a multi-species `field`
  /// (TabulatedRadiationField::speciesRadii_um), blended into the environment's own outside it.
  void setSpeciesTemperature(const TabulatedRadiationField* field, std::size_t species) {
    temperature_field_ = field;
    species_ = static_cast<long>(species);
  }
  double beta0() const { return beta0_; }

 private:
  const DiscEnvironment& disc_;
  double drag_coefficient_;
  double beta0_;
  RadiationMode mode_;
  const RadiationField* field_;
  const TabulatedRadiationField* temperature_field_ = nullptr;
  long species_ = -1;  // species of temperature_field_'s species temperatures; -1: its own T
};

}  // namespace dustflow
