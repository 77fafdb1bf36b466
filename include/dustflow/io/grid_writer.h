#pragma once
// Writes 2-D fields on a (z, rho) grid as a CF-1.8 netCDF-4 file (`dustflow fields`).
#include <string>
#include <vector>

#include "dustflow/core/units.h"
#include "dustflow/io/trajectory_file_info.h"

namespace dustflow {

/// One field on the grid.
struct GridVariable {
  std::string name;
  std::string long_name;
  std::string units;         // UDUNITS string written as the units attribute ("1" if none)
  std::vector<double> data;  // row-major [n_z][n_rho]
};

/// Writes the grid to `path` atomically (via "<path>.tmp-<pid>", like writeTrajectoryFile).
/// Dimensions z and rho with coordinate variables of the same names, values in R* [scaled]
/// (units "<R* in m> m", unit_name "R_star", axis Z and X); every variable has dimensions
/// (z, rho).
/// Global attributes as writeTrajectoryFile except featureType (info.tau_levels is unused).
/// Throws std::invalid_argument, before touching the file system, for an empty axis or a
/// variable whose data size is not n_z * n_rho; std::runtime_error on I/O failure.
void writeGridFile(const std::string& path, const std::vector<double>& rho_rstar,
                   const std::vector<double>& z_rstar, const std::vector<GridVariable>& vars,
                   const UnitSystem& units, const TrajectoryFileInfo& info);

}  // namespace dustflow
