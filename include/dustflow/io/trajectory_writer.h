#pragma once
// Writes trajectories as netCDF-4, CF-1.8 Discrete Sampling Geometry, featureType trajectory,
// contiguous ragged array representation. See docs/outputs.md.
#include <memory>
#include <string>
#include <vector>

#include "dustflow/core/trajectory.h"
#include "dustflow/core/units.h"
#include "dustflow/io/trajectory_file_info.h"

namespace dustflow {

/// Streaming writer: dimensions are fixed up front, trajectories are appended in file order in
/// batches, and the file is renamed to its final name by commit(). Without commit() the
/// temporary is removed. Memory is bounded by one batch.
class TrajectoryFileWriter {
 public:
  TrajectoryFileWriter(const std::string& path, std::size_t n_trajectories, std::size_t n_obs,
                       std::size_t n_events, const UnitSystem& units,
                       const TrajectoryFileInfo& info);
  ~TrajectoryFileWriter();
  TrajectoryFileWriter(const TrajectoryFileWriter&) = delete;
  TrajectoryFileWriter& operator=(const TrajectoryFileWriter&) = delete;
  /// Appends the next trajectories (their samples and events) at the current offsets.
  void append(const std::vector<Trajectory>& batch);
  /// Global attribute `warnings`: one line per warning of the run (none: no attribute).
  void setWarnings(const std::vector<std::string>& warnings);
  /// Checks that every declared trajectory, sample and event was written, then renames.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes `trajectories` to `path`. The file is written to "<path>.tmp-<pid>" and renamed to
/// `path` only when complete; on failure the temporary is removed and std::runtime_error
/// is thrown naming the file and the netCDF call. The parent directory is created if missing.
/// Throws std::invalid_argument, before touching the file system, if an event kind lies outside
/// [0, sublimationEventKind(info.tau_levels.size())] or a trajectory's residence times do not
/// match info.temperature_levels_k.
///
/// Layout: dimensions trajectory, obs (all samples, trajectory after trajectory; rowSize gives
/// the counts) and event (all events). A dimension of length 0 is written as an unlimited
/// dimension of current length 0, since netCDF has no zero-length fixed dimensions.
/// Output units: times in days since the start of the integration (units kOutputTimeUnits),
/// rho and z in R* (units "<R* in m> m", unit_name "R_star"), phi in rad, v_rho and v_z in
/// km s-1, omega in rad d-1, cell volumes in R*^3 (units "<R*^3 in m3> m3", unit_name
/// "R_star3"). Coordinates carry CF axis attributes: time T, rho X, phi Y, z Z.
void writeTrajectoryFile(const std::string& path, const std::vector<Trajectory>& trajectories,
                         const UnitSystem& units, const TrajectoryFileInfo& info);

}  // namespace dustflow
