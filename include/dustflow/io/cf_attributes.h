#pragma once
// The CF-1.8 attribute sets shared by the dustflow netCDF writers (trajectory_writer,
// grid_writer, the MHD series): time units, lengths and volumes in stellar radii, and the
// global attributes common to every output.
#include <string>
#include <utility>
#include <vector>

#include "dustflow/core/units.h"

namespace dustflow {

class NetcdfFile;
struct TrajectoryFileInfo;

/// Text attributes of one variable, in the order they are written (long_name, units, ...).
using TextAttributes = std::vector<std::pair<std::string, std::string>>;

/// Units of every time variable: days since an arbitrary epoch, 2000-01-01 00:00:00, that marks
/// the start of the integration (t = 0). CF-1.8 section 4.4 asks time coordinates for a
/// reference time; the value stored is the elapsed time in days.
inline constexpr const char* kOutputTimeUnits = "days since 2000-01-01 00:00:00";
inline constexpr const char* kOutputTimeCalendar = "standard";
inline constexpr const char* kOutputTimeOriginMeaning =
    "the epoch 2000-01-01 00:00:00 is arbitrary and marks the start of the integration (t = 0); "
    "the values are elapsed days";

/// `attributes` followed by units = kOutputTimeUnits, calendar and time_origin_meaning.
TextAttributes withTime(TextAttributes attributes);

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

/// featureType = "trajectory", the common global attributes and the comment describing the
/// contiguous (obs) and indexed (event) ragged arrays of a trajectory file.
void putTrajectoryGlobalAttributes(NetcdfFile& file, const UnitSystem& units,
                                   const TrajectoryFileInfo& info);

}  // namespace dustflow
