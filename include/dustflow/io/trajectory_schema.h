#pragma once
// The schema of a trajectory file: the dimensions trajectory, obs and event (and cell,
// cell_corner, cell_time with Lagrangian cells), the variables of the column table defined along
// them, and the global attributes. netCDF-4, CF-1.8 Discrete Sampling Geometry, featureType
// trajectory, contiguous ragged array representation (docs/outputs.md).
#include <cstddef>
#include <vector>

#include "dustflow/core/units.h"
#include "dustflow/io/column_table.h"
#include "dustflow/io/trajectory_file_info.h"

namespace dustflow {

class NetcdfFile;

class TrajectorySchema {
 public:
  /// Defines everything in `file` for n_trajectories, n_obs and n_events, ends define mode and
  /// writes the cells of `info` (if any). A zero length defines an unlimited dimension (netCDF
  /// has no zero-length fixed dimensions).
  TrajectorySchema(NetcdfFile& file, std::size_t n_trajectories, std::size_t n_obs,
                   std::size_t n_events, const UnitSystem& units, const TrajectoryFileInfo& info,
                   ColumnTable columns);
  /// Writes every column of the current batch at these offsets along the three dimensions.
  void write(NetcdfFile& file, std::size_t trajectory_start, std::size_t obs_start,
             std::size_t event_start) const;

  /// The columns along one dimension and their netCDF variable ids.
  struct Dimension {
    int dim_id = -1;
    bool compress = false;
    std::vector<Column> columns;
    std::vector<int> var_ids;
  };

 private:
  Dimension per_trajectory_, per_obs_, per_event_;
};

}  // namespace dustflow
