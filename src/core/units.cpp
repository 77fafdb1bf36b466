#include "dustflow/core/units.h"

#include <stdexcept>

namespace dustflow {

UnitSystem::UnitSystem(double mass_msun, double radius_rsun)
    : mass_msun_(mass_msun), radius_rsun_(radius_rsun) {
  if (!(mass_msun > 0.0) || !(radius_rsun > 0.0)) {
    throw std::invalid_argument("UnitSystem: stellar mass and radius must be positive");
  }
  length_m_ = radius_rsun * constants::kRSun_m;
  // docs/model.md §1: t0 = (R*^3 / G M*)^(1/2)
  time_s_ = std::sqrt(length_m_ * length_m_ * length_m_ / (mass_msun * constants::kGMSun_m3_s2));
}

}  // namespace dustflow
