#include "dustflow/io/trajectory_schema.h"

#include <utility>
#include <variant>

#include "dustflow/io/cf_attributes.h"
#include "dustflow/io/netcdf_file.h"
#include "dustflow/io/netcdf_lock.h"

namespace dustflow {
namespace {

constexpr int kDeflateLevel = 1;

void defineColumn(NetcdfFile& file, int dim_id, bool compress, const Column& c, int* var_id) {
  *var_id = file.defineVar(c.name, c.type, {dim_id});
  if (compress && c.type != NC_STRING) file.defineDeflate(*var_id, kDeflateLevel);
  for (const auto& [name, value] : c.attributes) file.putTextAttribute(*var_id, name, value);
  if (c.flag_values.empty()) return;
  if (c.type == NC_BYTE) {
    file.putByteAttribute(*var_id, "flag_values",
                          std::vector<signed char>(c.flag_values.begin(), c.flag_values.end()));
  } else {
    file.putIntAttribute(*var_id, "flag_values", c.flag_values);
  }
}

void defineDimension(NetcdfFile& file, TrajectorySchema::Dimension& table) {
  table.var_ids.assign(table.columns.size(), -1);
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    defineColumn(file, table.dim_id, table.compress, table.columns[i], &table.var_ids[i]);
  }
}

void writeDimension(NetcdfFile& file, const TrajectorySchema::Dimension& table, std::size_t start) {
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    std::visit([&](const auto& v) { file.putVar(table.var_ids[i], v, start); },
               table.columns[i].values());
  }
}

void defineCells(NetcdfFile& file, const CellTable& cells, const UnitSystem& units, int* ids) {
  const int cell = file.defineDim("cell", cells.corners.size());
  const int corner = file.defineDim("cell_corner", 4);
  const int time = file.defineDim("cell_time", cells.time_days.size());
  ids[0] = file.defineVar("cell_corners", NC_INT, {cell, corner});
  file.putTextAttribute(ids[0], "long_name",
                        "indices along trajectory of the four corner grains (counter-clockwise)");
  file.putTextAttribute(ids[0], "units", "1");
  ids[1] = file.defineVar("cell_time", NC_DOUBLE, {time});
  file.putTextAttribute(ids[1], "long_name", "common time axis of the Lagrangian cells");
  putTimeAttributes(file, ids[1]);
  file.putTextAttribute(ids[1], "standard_name", "time");
  file.putTextAttribute(ids[1], "axis", "T");
  ids[2] = file.defineVar("cell_volume0", NC_DOUBLE, {cell});
  file.putTextAttribute(ids[2], "long_name",
                        "initial cell volume 2 pi rho_centroid area (P3 sec. 2.3)");
  file.putTextAttribute(ids[2], "units", stellarRadiusCubedUnits(units));
  file.putTextAttribute(ids[2], "unit_name", "R_star3");
  ids[3] = file.defineVar("cell_volume_ratio", NC_DOUBLE, {cell, time});
  file.defineDeflate(ids[3], kDeflateLevel);
  file.putTextAttribute(ids[3], "long_name",
                        "dilution V/V0 of the Lagrangian cell; NaN once a corner grain has ended");
  file.putTextAttribute(ids[3], "units", "1");
}

void writeCells(NetcdfFile& file, const CellTable& cells, const int* ids) {
  std::vector<int> corners;
  for (const auto& c : cells.corners) corners.insert(corners.end(), c.begin(), c.end());
  if (!corners.empty()) {
    const std::size_t start[2] = {0, 0}, count[2] = {cells.corners.size(), 4};
    const NetcdfLock lock;
    checkNetcdf(nc_put_vara_int(file.id(), ids[0], start, count, corners.data()),
                "nc_put_vara_int cell_corners", file.path());
  }
  file.putVar(ids[1], cells.time_days);
  file.putVar(ids[2], cells.volume0_rstar3);
  file.putVar2D(ids[3], cells.corners.size(), cells.time_days.size(), cells.volume_ratio);
}

}  // namespace

TrajectorySchema::TrajectorySchema(NetcdfFile& file, std::size_t n_trajectories, std::size_t n_obs,
                                   std::size_t n_events, const UnitSystem& units,
                                   const TrajectoryFileInfo& info, ColumnTable columns) {
  per_trajectory_ = {
      file.defineDim("trajectory", n_trajectories), false, std::move(columns.per_trajectory), {}};
  per_obs_ = {file.defineDim("obs", n_obs), true, std::move(columns.per_obs), {}};
  per_event_ = {file.defineDim("event", n_events), true, std::move(columns.per_event), {}};
  putTrajectoryGlobalAttributes(file, units, info);
  for (Dimension* table : {&per_trajectory_, &per_obs_, &per_event_}) defineDimension(file, *table);
  int cell_ids[4] = {0, 0, 0, 0};
  if (info.cells) defineCells(file, *info.cells, units, cell_ids);
  file.endDefine();
  if (info.cells) writeCells(file, *info.cells, cell_ids);
}

void TrajectorySchema::write(NetcdfFile& file, std::size_t trajectory_start, std::size_t obs_start,
                             std::size_t event_start) const {
  writeDimension(file, per_trajectory_, trajectory_start);
  writeDimension(file, per_obs_, obs_start);
  writeDimension(file, per_event_, event_start);
}

}  // namespace dustflow
