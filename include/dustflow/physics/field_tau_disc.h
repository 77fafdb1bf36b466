#pragma once
// A disc whose radial visual optical depth from the star τ (P3 eq. 2) is the `tau` variable of a
// radiation-field table instead of the disc's own: the disc that pushes the grains (the field's
// f) is then the disc that shades them (the stellar attenuation e^-τ, the τ events, `fields` and
// the τ seeding). τ and ∇τ come from a MirroredTableScalar (monotone bicubic in (ln r, θ), C¹).
// Outside the table τ holds the nearest edge value; coverageProblem() names a domain the table
// does not cover. Every other field (the gas D of P3 eq. 1 and so the drag of P3 eq. 9, the
// temperature, gravity, gas velocity) is the wrapped disc's. Opt-in: disc.tau_source = "field"
// (docs/radiation_field.md "τ from the field").
#include <memory>
#include <string>
#include <vector>

#include "dustflow/io/radiation_field_table.h"
#include "dustflow/physics/disc_environment.h"
#include "dustflow/physics/tabulated_radiation_field.h"

namespace dustflow {

class FieldTauDisc final : public DiscEnvironment {
 public:
  /// `table` must hold `tau` (InputError otherwise); it is placed as the field is (`placement`).
  FieldTauDisc(std::unique_ptr<DiscEnvironment> disc, const RadiationFieldTable& table,
               const FieldPlacement& placement);

  DiscSample sample(double rho, double z, double t) const override;
  DiscConditions conditions(double rho, double z, double t) const override;
  double tau(double rho, double z, double t) const override;
  double dustDensity(double rho, double z) const override { return disc_->dustDensity(rho, z); }
  std::vector<double> breakpoints() const override { return disc_->breakpoints(); }

  /// τ at (ϱ, z) [R*] and its gradient d_tau [1/R*] (∂/∂ϱ, ∂/∂z); τ >= 0.
  double fieldTau(double rho, double z, double d_tau[2]) const;
  /// Empty when the table's τ covers the grains' domain: spherical r in [r_min, r_max] R* and
  /// |z|/ϱ <= s_max. Inside the table's inner edge and above its top edge τ = 0 is exact only
  /// when the table's τ is 0 along that edge (no dust between it and the star, or above it);
  /// beyond the outer edge τ is unknown. Otherwise the text says what is not covered.
  std::string coverageProblem(double r_min_rstar, double r_max_rstar, double s_max) const;

 private:
  std::unique_ptr<DiscEnvironment> disc_;
  MirroredTableScalar tau_;
  double r_min_rstar_ = 0.0, r_max_rstar_ = 0.0;  // extent of the placed table [R*]
  double theta_min_rad_ = 0.0;                    // its edge colatitude nearest the pole [rad]
  double tau_inner_edge_ = 0.0, tau_top_edge_ = 0.0;  // largest τ along those edges
};

}  // namespace dustflow
