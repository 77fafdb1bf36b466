#pragma once
// A disc whose gas temperature in the drag (P3 eq. 9, μ = K T^1/2 D) is the converged dust
// temperature of a radiation-field table (`dustflow radfield`, docs/model.md §7) instead of the
// disc's own [R] law, with T_gas = T_dust [R]. Outside the table the disc's law holds, blended
// smoothly with the field's own C² weight (TabulatedRadiationField::blendTemperature). Every
// other field (density, τ, gravity, gas velocity) is the wrapped disc's. Opt-in:
// radiation.field_temperature = true (docs/radiation_field.md).
#include <memory>
#include <vector>

#include "dustflow/physics/disc_environment.h"
#include "dustflow/physics/tabulated_radiation_field.h"

namespace dustflow {

class FieldTemperatureDisc final : public DiscEnvironment {
 public:
  /// `field` must outlive this object and hold a temperature (InputError otherwise).
  FieldTemperatureDisc(std::unique_ptr<DiscEnvironment> disc, const TabulatedRadiationField& field);

  DiscSample sample(double rho, double z, double t) const override;
  double tau(double rho, double z, double t) const override { return disc_->tau(rho, z, t); }
  double dustDensity(double rho, double z) const override { return disc_->dustDensity(rho, z); }
  std::vector<double> breakpoints() const override { return disc_->breakpoints(); }

 private:
  std::unique_ptr<DiscEnvironment> disc_;
  const TabulatedRadiationField& field_;
};

}  // namespace dustflow
