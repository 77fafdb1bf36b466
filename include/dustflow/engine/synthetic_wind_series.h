#pragma once
// The synthetic T Tau disc wind (physics/synthetic_wind.h) written as a PLUTO series
// (io/pluto_writer.h) for `dustflow make-wind` (docs/ttau_wind.md "Synthetic wind").
#include <functional>
#include <string>

#include "dustflow/config/config.h"

namespace dustflow {

/// The snapshots of `wind`: duration_days / interval_days + 1, rounded up. loadConfig bounds it
/// by limits.max_wind_snapshots and by the largest int.
int syntheticWindDumps(const WindConfig& wind);

/// Writes the series of `config.wind` to `directory` in PLUTO format (rho vx1 vx2 vx3 prs;
/// dbl.out or flt.out) and `directory`/dustflow_wind.toml with density_unit_kg_m3 and the
/// calibration. `progress(done, total)` after each dump. Returns the number of dumps. Until the
/// last file is written the folder holds the incomplete-series marker (io/pluto_writer.h), so an
/// interrupted series is refused by its readers.
int writeSyntheticWind(const Config& config, const std::string& directory,
                       const std::function<void(int, int)>& progress = {});

}  // namespace dustflow
