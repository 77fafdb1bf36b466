#pragma once
// The radiation-pressure field each grain feels in radiation.mode = "field": one placed table
// for a grey field file, or, for a multi-band file, one table per set of grain band
// efficiencies, weighted by the grain's own σ_λ (P3 eq. 3, docs/model.md §7.1).
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/trajectory.h"
#include "dustflow/io/radiation_field_reader.h"
#include "dustflow/physics/disc_environment.h"
#include "dustflow/physics/tabulated_radiation_field.h"

namespace dustflow {

/// Placement of radiation.field_file: its R_in on field_r_in_rstar (or the disc's R_in [R*]).
FieldPlacement fieldPlacement(const RadiationConfig& config, double disc_r_in_rstar);

class GrainRadiationFields {
 public:
  /// Places `table` on the disc. Throws InputError naming radiation.field_file.
  GrainRadiationFields(const RadiationConfig& config, RadiationFieldTable table,
                       double disc_r_in_rstar, const DiscEnvironment* disc);

  /// The grey-grain field (the file's f_r, f_θ): what a grain without band efficiencies feels.
  const TabulatedRadiationField& greyField() const { return *grey_; }
  const RadiationFieldTable& table() const { return table_; }
  bool hasBands() const { return table_.nBands() > 0; }

  /// The field of a grain with band-mean efficiencies q_band (the file's bands); built once per
  /// distinct q_band and kept. Thread-safe.
  const RadiationField& forBands(const std::vector<double>& q_band);

 private:
  RadiationConfig config_;
  RadiationFieldTable table_;
  FieldPlacement placement_;
  const DiscEnvironment* disc_;
  std::unique_ptr<TabulatedRadiationField> grey_;
  std::mutex mutex_;
  std::map<std::vector<double>, std::unique_ptr<TabulatedRadiationField>> grains_;
};

}  // namespace dustflow
