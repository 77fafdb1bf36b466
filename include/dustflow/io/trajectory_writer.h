#pragma once
// Writes trajectories as netCDF-4, CF-1.8 Discrete Sampling Geometry, featureType trajectory,
// contiguous ragged array representation. See README "Output".
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "dustflow/core/trajectory.h"
#include "dustflow/core/units.h"

namespace dustflow {

/// Lagrangian cells (P3 §2.3, Fig. 4): quadrilaterals of four trajectories in the (ϱ, z) plane.
struct CellTable {
  std::vector<std::array<int, 4>> corners;  // trajectory indices, counter-clockwise
  std::vector<double> time_days;            // common time axis [d]
  std::vector<double> volume0_rstar3;       // V0 = 2π ϱ_c A at t = 0 [R*^3]
  std::vector<double> volume_ratio;         // V/V0, row-major [cell][time]; NaN once a corner
                                            // has ended (left the domain or stopped)
};

struct TrajectoryFileInfo {
  std::string title;
  std::string history;             // e.g. "2026-12-12T19:00:00Z dustflow run inputs/x.toml"
  std::string version;             // dustflow version string with git SHA
  std::string config_toml;         // effective configuration (global attribute dustflow_config)
  std::vector<double> tau_levels;  // configured τ levels (event_kind meanings)
  // analysis.temperature_levels_k [K]: one time_above_<level>K variable each; every
  // trajectory's residence.above_temperature holds one time per level.
  std::vector<double> temperature_levels_k;
  std::vector<std::string> variant_names;  // [[variants]]; empty: no `variant` variable
  const CellTable* cells = nullptr;        // optional Lagrangian cells
};

/// Streaming writer: dimensions are fixed up front, trajectories are appended in file order in
/// batches, and the file is renamed to its final name by commit(). Without commit() the
/// temporary is removed. Memory is bounded by one batch.
class TrajectoryFileWriter {
 public:
  TrajectoryFileWriter(const std::string& path, std::size_t n_trajectories, std::size_t n_obs,
                       std::size_t n_events, const UnitSystem& units, const TrajectoryFileInfo& info);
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

// --- Shared with the other dustflow netCDF writers (grid_writer) ----------------------------

class NetcdfFile;

/// Units of every time variable: days since an arbitrary epoch, 2000-01-01 00:00:00, that marks
/// the start of the integration (t = 0). CF-1.8 section 4.4 asks time coordinates for a
/// reference time; the value stored is the elapsed time in days.
inline constexpr const char* kOutputTimeUnits = "days since 2000-01-01 00:00:00";
inline constexpr const char* kOutputTimeCalendar = "standard";
inline constexpr const char* kOutputTimeOriginMeaning =
    "the epoch 2000-01-01 00:00:00 is arbitrary and marks the start of the integration (t = 0); "
    "the values are elapsed days";

/// Sets units = kOutputTimeUnits, calendar and time_origin_meaning on variable `var_id`.
void putTimeAttributes(NetcdfFile& file, int var_id);

/// UDUNITS-parsable units for volumes stored in R*^3: "<R*^3 in m3> m3".
std::string stellarRadiusCubedUnits(const UnitSystem& units);

/// The global `source` attribute: `version` when it already starts with "dustflow" (the CLI's
/// "dustflow 0.1.0 (git <sha>)"), else "dustflow <version>".
std::string sourceAttribute(const std::string& version);

/// UDUNITS-parsable units for lengths stored in stellar radii: R* in metres followed by " m",
/// e.g. "1391400000 m" for R* = 2 R_sun (scaled values stay in R*).
std::string stellarRadiusUnits(const UnitSystem& units);

/// Sets units = stellarRadiusUnits(units) and unit_name = "R_star" on variable `var_id`.
void putStellarRadiusUnits(NetcdfFile& file, int var_id, const UnitSystem& units);

/// Global attributes common to all dustflow outputs (all but featureType): Conventions
/// ("CF-1.8"), title, history, source (sourceAttribute(info.version)), dustflow_version,
/// dustflow_config, stellar_mass_msun, stellar_radius_rsun, stellar_radius_m,
/// time_unit_s (t0) and velocity_unit_m_s (R*/t0).
void putCommonGlobalAttributes(NetcdfFile& file, const UnitSystem& units,
                               const TrajectoryFileInfo& info);

}  // namespace dustflow
