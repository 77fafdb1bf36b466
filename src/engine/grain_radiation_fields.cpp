#include "dustflow/engine/grain_radiation_fields.h"

#include "dustflow/physics/grain_band_weights.h"

namespace dustflow {

FieldPlacement fieldPlacement(const RadiationConfig& config, double disc_r_in_rstar) {
  FieldPlacement pl;
  pl.r_in_rstar = config.field_r_in_rstar > 0.0 ? config.field_r_in_rstar : disc_r_in_rstar;
  pl.scale = config.field_scale;
  pl.blend_fraction = config.field_blend_fraction;
  return pl;
}

namespace {
[[noreturn]] void fieldError(const RadiationConfig& config, const std::string& what) {
  throw InputError("radiation.field_file = \"" + config.field_file + "\": " + what);
}
}  // namespace

GrainRadiationFields::GrainRadiationFields(const RadiationConfig& config, RadiationFieldTable table,
                                           double disc_r_in_rstar, const DiscEnvironment* disc)
    : config_(config), table_(std::move(table)), placement_(fieldPlacement(config, disc_r_in_rstar)),
      disc_(disc) {
  try {
    grey_ = std::make_unique<TabulatedRadiationField>(table_, placement_, disc_);
  } catch (const InputError& e) {
    fieldError(config_, e.what());
  }
}

const RadiationField& GrainRadiationFields::forBands(const std::vector<double>& q_band) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = grains_.find(q_band);
  if (it != grains_.end()) return *it->second;
  try {
    const GrainBandWeights w = grainBandWeights(table_, q_band);
    auto field = std::make_unique<TabulatedRadiationField>(grainFieldTable(table_, w), placement_, disc_);
    if (config_.stellar_bands && disc_) field->setStellarTransmission(std::make_shared<StellarTransmission>(w));
    it = grains_.emplace(q_band, std::move(field)).first;
  } catch (const InputError& e) {
    fieldError(config_, e.what());
  }
  return *it->second;
}

}  // namespace dustflow
