#include "dustflow/physics/field_temperature_disc.h"

#include <cmath>

#include "dustflow/core/input_error.h"

namespace dustflow {

FieldTemperatureDisc::FieldTemperatureDisc(std::unique_ptr<DiscEnvironment> disc,
                                           const TabulatedRadiationField& field)
    : disc_(std::move(disc)), field_(field) {
  if (!field_.hasTemperature()) {
    throw InputError(
        "radiation.field_temperature = true needs a field file with a 'temperature' "
        "variable (dustflow radfield writes one)");
  }
}

DiscSample FieldTemperatureDisc::sample(double rho, double z, double t) const {
  DiscSample s = disc_->sample(rho, z, t);
  // The table is mirrored about the midplane, so T is even in z as the law is.
  field_.blendTemperature(rho, z, s.temperature_k, s.d_temperature_k);
  return s;
}

}  // namespace dustflow
