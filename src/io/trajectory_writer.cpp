#include "dustflow/io/trajectory_writer.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "dustflow/io/column_table.h"
#include "dustflow/io/netcdf_file.h"
#include "dustflow/io/trajectory_schema.h"

namespace dustflow {

namespace {

using Trajectories = std::vector<Trajectory>;

void validateEvents(const Trajectories& ts, const std::vector<double>& tau_levels,
                    const std::vector<double>& temperature_levels_k) {
  const int kinds = sublimationEventKind(tau_levels.size()) + 1;
  for (const Trajectory& t : ts) {
    if (t.residence.above_temperature.size() != temperature_levels_k.size()) {
      throw std::invalid_argument(
          "writeTrajectoryFile: trajectory " + std::to_string(t.id) + " has " +
          std::to_string(t.residence.above_temperature.size()) + " residence times for " +
          std::to_string(temperature_levels_k.size()) + " temperature levels");
    }
    for (const Event& e : t.events) {
      if (e.kind < 0 || e.kind >= kinds) {
        throw std::invalid_argument("writeTrajectoryFile: trajectory " + std::to_string(t.id) +
                                    " has an event of kind " + std::to_string(e.kind) +
                                    ", outside [0, " + std::to_string(kinds) +
                                    ") for the configured tau levels and sublimation");
      }
    }
  }
}

std::size_t totalSamples(const Trajectories& ts) {
  std::size_t n = 0;
  for (const Trajectory& t : ts) n += t.samples.size();
  return n;
}

std::size_t totalEvents(const Trajectories& ts) {
  std::size_t n = 0;
  for (const Trajectory& t : ts) n += t.events.size();
  return n;
}

}  // namespace

struct TrajectoryFileWriter::Impl {
  AtomicOutput output;
  NetcdfFile file;
  OutputScales scales;
  Trajectories batch;  // the columns read the current batch through this reference
  std::size_t traj_offset = 0, obs_offset = 0, event_offset = 0;
  std::size_t n_traj, n_obs, n_events;
  std::vector<double> tau_levels, temperature_levels_k;
  TrajectorySchema schema;

  Impl(const std::string& path, std::size_t nt, std::size_t no, std::size_t ne,
       const UnitSystem& units, const TrajectoryFileInfo& info)
      : output(path),
        file(NetcdfFile::create(output.tempPath())),
        scales(makeScales(units)),
        n_traj(nt),
        n_obs(no),
        n_events(ne),
        tau_levels(info.tau_levels),
        temperature_levels_k(info.temperature_levels_k),
        schema(file, nt, no, ne, units, info,
               trajectoryColumnTable(batch, traj_offset, scales, info)) {}
};

TrajectoryFileWriter::TrajectoryFileWriter(const std::string& path, std::size_t n_trajectories,
                                           std::size_t n_obs, std::size_t n_events,
                                           const UnitSystem& units, const TrajectoryFileInfo& info)
    : impl_(std::make_unique<Impl>(path, n_trajectories, n_obs, n_events, units, info)) {}

TrajectoryFileWriter::~TrajectoryFileWriter() = default;

void TrajectoryFileWriter::append(const std::vector<Trajectory>& batch) {
  Impl& m = *impl_;
  validateEvents(batch, m.tau_levels, m.temperature_levels_k);
  const std::size_t nt = batch.size(), no = totalSamples(batch), ne = totalEvents(batch);
  if (m.traj_offset + nt > m.n_traj || m.obs_offset + no > m.n_obs ||
      m.event_offset + ne > m.n_events) {
    throw std::invalid_argument("TrajectoryFileWriter::append: more data than declared");
  }
  m.batch = batch;
  m.schema.write(m.file, m.traj_offset, m.obs_offset, m.event_offset);
  m.traj_offset += nt;
  m.obs_offset += no;
  m.event_offset += ne;
  m.batch.clear();
}

void TrajectoryFileWriter::setWarnings(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return;
  std::string text;
  for (const std::string& w : warnings) text += (text.empty() ? "" : "\n") + w;
  impl_->file.putTextAttribute(NC_GLOBAL, "warnings", text);  // netCDF-4: no nc_redef needed
}

void TrajectoryFileWriter::commit() {
  Impl& m = *impl_;
  if (m.traj_offset != m.n_traj || m.obs_offset != m.n_obs || m.event_offset != m.n_events) {
    throw std::logic_error(
        "TrajectoryFileWriter::commit: fewer trajectories written than declared");
  }
  m.file.close();
  m.output.commit();
}

void writeTrajectoryFile(const std::string& path, const std::vector<Trajectory>& trajectories,
                         const UnitSystem& units, const TrajectoryFileInfo& info) {
  validateEvents(trajectories, info.tau_levels, info.temperature_levels_k);
  TrajectoryFileWriter writer(path, trajectories.size(), totalSamples(trajectories),
                              totalEvents(trajectories), units, info);
  writer.append(trajectories);
  writer.commit();
}

}  // namespace dustflow
