#pragma once
// The column table of a trajectory file: which variables lie along the dimensions trajectory,
// obs and event, with their long names, units, flags and coordinates (docs/outputs.md). A
// column gathers its values from the current batch of trajectories only when it is written.
#include <netcdf.h>

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "dustflow/core/trajectory.h"
#include "dustflow/core/units.h"
#include "dustflow/io/cf_attributes.h"
#include "dustflow/io/trajectory_file_info.h"

namespace dustflow {

using ColumnData = std::variant<std::vector<double>, std::vector<int>, std::vector<long long>,
                                std::vector<signed char>, std::vector<std::string>>;

/// One netCDF variable along one dimension.
struct Column {
  std::string name;
  nc_type type = NC_DOUBLE;
  TextAttributes attributes;     // long_name, units, ...
  std::vector<int> flag_values;  // written in the variable's type when non-empty
  std::function<ColumnData()> values;
};

/// Scaled units of docs/model.md §1 -> output units.
struct OutputScales {
  double days_per_t0;           // time [t0] -> [d]
  std::array<double, 6> state;  // State6 component [scaled] -> output units
  std::array<std::string, 6> state_units;
};

/// Days per t0, R* for lengths, rad for phi, km s-1 for v_rho and v_z, rad d-1 for omega.
OutputScales makeScales(const UnitSystem& units);

/// The columns of the three dimensions, in file order.
struct ColumnTable {
  std::vector<Column> per_trajectory, per_obs, per_event;
};

/// The columns of a file described by `info`. They read the trajectories of `batch` and, for
/// event_trajectory, the index `traj_offset` of its first trajectory, both when written: the
/// two must outlive the table.
ColumnTable trajectoryColumnTable(const std::vector<Trajectory>& batch,
                                  const std::size_t& traj_offset, const OutputScales& scales,
                                  const TrajectoryFileInfo& info);

}  // namespace dustflow
