#include "dustflow/io/cf_attributes.h"

#include <cstdio>

#include "dustflow/io/netcdf_file.h"
#include "dustflow/io/trajectory_file_info.h"

namespace dustflow {

std::string stellarRadiusUnits(const UnitSystem& units) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.12g m", units.length_m());
  return buffer;
}

std::string stellarRadiusCubedUnits(const UnitSystem& units) {
  const double r = units.length_m();
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.12g m3", r * r * r);
  return buffer;
}

void putStellarRadiusUnits(NetcdfFile& file, int var_id, const UnitSystem& units) {
  file.putTextAttribute(var_id, "units", stellarRadiusUnits(units));
  file.putTextAttribute(var_id, "unit_name", "R_star");
}

void putTimeAttributes(NetcdfFile& file, int var_id) {
  file.putTextAttribute(var_id, "units", kOutputTimeUnits);
  file.putTextAttribute(var_id, "calendar", kOutputTimeCalendar);
  file.putTextAttribute(var_id, "time_origin_meaning", kOutputTimeOriginMeaning);
}

std::string sourceAttribute(const std::string& version) {
  if (version.empty()) return "dustflow";
  if (version.rfind("dustflow", 0) == 0) return version;
  return "dustflow " + version;
}

void putCommonGlobalAttributes(NetcdfFile& file, const UnitSystem& units,
                               const TrajectoryFileInfo& info) {
  file.putTextAttribute(NC_GLOBAL, "Conventions", "CF-1.8");
  file.putTextAttribute(NC_GLOBAL, "title", info.title);
  file.putTextAttribute(NC_GLOBAL, "history", info.history);
  file.putTextAttribute(NC_GLOBAL, "source", sourceAttribute(info.version));
  file.putTextAttribute(NC_GLOBAL, "dustflow_version", info.version);
  file.putTextAttribute(NC_GLOBAL, "dustflow_config", info.config_toml);
  file.putDoubleAttribute(NC_GLOBAL, "stellar_mass_msun", units.stellarMass_msun());
  file.putDoubleAttribute(NC_GLOBAL, "stellar_radius_rsun", units.stellarRadius_rsun());
  file.putDoubleAttribute(NC_GLOBAL, "stellar_radius_m", units.length_m());
  file.putDoubleAttribute(NC_GLOBAL, "time_unit_s", units.time_s());
  file.putDoubleAttribute(NC_GLOBAL, "velocity_unit_m_s", units.velocity_m_s());
}

// Appends the time units of every time variable (days since the arbitrary epoch that marks the
// start of the integration; see kOutputTimeUnits).
TextAttributes withTime(TextAttributes attributes) {
  attributes.emplace_back("units", kOutputTimeUnits);
  attributes.emplace_back("calendar", kOutputTimeCalendar);
  attributes.emplace_back("time_origin_meaning", kOutputTimeOriginMeaning);
  return attributes;
}

void putTrajectoryGlobalAttributes(NetcdfFile& file, const UnitSystem& units,
                                   const TrajectoryFileInfo& info) {
  file.putTextAttribute(NC_GLOBAL, "featureType", "trajectory");
  putCommonGlobalAttributes(file, units, info);
  file.putTextAttribute(
      NC_GLOBAL, "comment",
      "Contiguous ragged array (CF-1.8 section 9.3.3): the observations of trajectory i are "
      "obs[sum(rowSize[:i]) : sum(rowSize[:i+1])]. Root events along dimension event form an "
      "indexed ragged array of the trajectory instances (CF-1.8 section 9.3.4, appendix H.2.5): "
      "event e belongs to trajectory event_trajectory[e], whose instance_dimension is "
      "trajectory. Lengths are in stellar radii R* (their units attribute is R* in metres, "
      "unit_name R_star), times in days since 2000-01-01 00:00:00, an arbitrary epoch that "
      "marks the start of the integration (time = 0).");
}

}  // namespace dustflow
