#include "dustflow/io/column_table.h"

#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "dustflow/config/output_names.h"

namespace dustflow {
namespace {
constexpr const char* kAngularVelocityUnits = "rad d-1";
constexpr const char* kVelocityUnits = "km s-1";
}  // namespace

OutputScales makeScales(const UnitSystem& units) {
  const double days_per_t0 = units.time_s() / constants::kDay_s;
  const double km_s = units.velocity_m_s() / 1000.0;  // [R*/t0] -> [km s-1]
  const double rad_d = 1.0 / days_per_t0;             // [rad/t0] -> [rad d-1]
  const std::string length = stellarRadiusUnits(units);
  return {days_per_t0,
          {1.0, 1.0, 1.0, km_s, rad_d, km_s},
          {length, "rad", length, kVelocityUnits, kAngularVelocityUnits, kVelocityUnits}};
}

namespace {

constexpr const char* kObsCoordinates = "time rho phi z";
constexpr const char* kEventCoordinates = "event_time event_rho event_phi event_z";

// --- columns: one netCDF variable along one dimension, gathered only when written --------------

template <typename T>
constexpr nc_type ncTypeOf() {
  if constexpr (std::is_same_v<T, double>) {
    return NC_DOUBLE;
  } else if constexpr (std::is_same_v<T, int>) {
    return NC_INT;
  } else if constexpr (std::is_same_v<T, long long>) {
    return NC_INT64;
  } else if constexpr (std::is_same_v<T, signed char>) {
    return NC_BYTE;
  } else {
    static_assert(std::is_same_v<T, std::string>, "no netCDF type for this column type");
    return NC_STRING;
  }
}

// `gather` returns std::vector<T>; T fixes the netCDF type.
template <typename Gather>
Column makeColumn(std::string name, TextAttributes attributes, Gather gather) {
  using T = typename std::invoke_result_t<Gather>::value_type;
  Column c;
  c.name = std::move(name);
  c.type = ncTypeOf<T>();
  c.attributes = std::move(attributes);
  c.values = [gather]() -> ColumnData { return gather(); };
  return c;
}

Column withFlags(Column c, std::vector<int> values, const std::string& meanings) {
  c.flag_values = std::move(values);
  c.attributes.emplace_back("flag_meanings", meanings);
  return c;
}

// --- gathering --------------------------------------------------------------------------------

using Trajectories = std::vector<Trajectory>;

template <typename F>
auto perTrajectory(const Trajectories& ts, F f) {
  std::vector<std::decay_t<decltype(f(ts.front()))>> out;
  out.reserve(ts.size());
  for (const Trajectory& t : ts) out.push_back(f(t));
  return out;
}

template <typename F>
auto perSample(const Trajectories& ts, F f) {
  std::size_t n = 0;
  for (const Trajectory& t : ts) n += t.samples.size();
  std::vector<std::decay_t<decltype(f(ts.front().samples.front()))>> out;
  out.reserve(n);
  for (const Trajectory& t : ts) {
    for (const Sample& s : t.samples) out.push_back(f(s));
  }
  return out;
}

// f(trajectory index, trajectory, event)
template <typename F>
auto perEvent(const Trajectories& ts, F f) {
  std::size_t n = 0;
  for (const Trajectory& t : ts) n += t.events.size();
  std::vector<std::decay_t<decltype(f(std::size_t{0}, ts.front(), ts.front().events.front()))>> out;
  out.reserve(n);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    for (const Event& e : ts[i].events) out.push_back(f(i, ts[i], e));
  }
  return out;
}

struct StateComponent {
  const char* name;
  const char* long_name;
  const char* axis;  // CF axis of the position coordinates (rho X, phi Y, z Z); "" for velocities
};
constexpr std::array<StateComponent, 6> kStateComponents = {{
    {"rho", "cylindrical radius (distance from the stellar rotation axis)", "X"},
    {"phi", "azimuth", "Y"},
    {"z", "height above the disc midplane", "Z"},
    {"v_rho", "cylindrical radial velocity d(rho)/dt", ""},
    {"omega", "angular velocity d(phi)/dt", ""},
    {"v_z", "vertical velocity dz/dt", ""},
}};

// Six columns "<prefix><name><suffix>"; state_of(k, factor) gathers component k times factor.
template <typename StateOf>
std::vector<Column> stateColumns(const std::string& prefix, const std::string& suffix,
                                 const std::string& qualifier, const std::string& coordinates,
                                 const OutputScales& scales, StateOf state_of) {
  std::vector<Column> columns;
  for (int k = 0; k < 6; ++k) {
    const StateComponent& sc = kStateComponents[k];
    TextAttributes attributes = {{"long_name", sc.long_name + qualifier},
                                 {"units", scales.state_units[k]}};
    if (k == kRho || k == kZ) attributes.emplace_back("unit_name", "R_star");
    const bool is_coordinate = k == kRho || k == kPhi || k == kZ;
    if (!is_coordinate && !coordinates.empty()) attributes.emplace_back("coordinates", coordinates);
    if (is_coordinate && !coordinates.empty()) attributes.emplace_back("axis", sc.axis);
    const double factor = scales.state[k];
    columns.push_back(makeColumn(prefix + sc.name + suffix, std::move(attributes),
                                 [state_of, k, factor] { return state_of(k, factor); }));
  }
  return columns;
}

void append(std::vector<Column>& to, std::vector<Column> more) {
  for (Column& c : more) to.push_back(std::move(c));
}

// --- per-trajectory variables -----------------------------------------------------------------

std::vector<int> range(int first, int count) {
  std::vector<int> values(count);
  for (int i = 0; i < count; ++i) values[i] = first + i;
  return values;
}

std::vector<Column> identityColumns(const Trajectories& ts) {
  std::vector<Column> c;
  c.push_back(
      makeColumn("trajectory_id",
                 {{"long_name", "grain identifier"}, {"cf_role", "trajectory_id"}, {"units", "1"}},
                 [&ts] { return perTrajectory(ts, [](const Trajectory& t) { return t.id; }); }));
  c.push_back(makeColumn("rowSize",
                         {{"long_name", "number of observations for this trajectory"},
                          {"sample_dimension", "obs"},
                          {"units", "1"}},
                         [&ts] {
                           return perTrajectory(ts, [](const Trajectory& t) {
                             return static_cast<int>(t.samples.size());
                           });
                         }));
  c.push_back(makeColumn("label", {{"long_name", "grain label"}}, [&ts] {
    return perTrajectory(ts, [](const Trajectory& t) { return t.label; });
  }));
  return c;
}

std::vector<Column> grainColumns(const Trajectories& ts) {
  std::vector<Column> c;
  c.push_back(makeColumn("grain_radius", {{"long_name", "grain radius"}, {"units", "um"}}, [&ts] {
    return perTrajectory(ts, [](const Trajectory& t) { return t.radius_um; });
  }));
  c.push_back(makeColumn(
      "grain_density", {{"long_name", "grain bulk density"}, {"units", "kg m-3"}},
      [&ts] { return perTrajectory(ts, [](const Trajectory& t) { return t.density_kg_m3; }); }));
  c.push_back(makeColumn(
      "q_star",
      {{"long_name", "radiation pressure efficiency <Q>* (docs/model.md section 3)"},
       {"units", "1"}},
      [&ts] { return perTrajectory(ts, [](const Trajectory& t) { return t.q_star; }); }));
  c.push_back(makeColumn(
      "beta0",
      {{"long_name", "radiation pressure strength B (docs/model.md section 3)"}, {"units", "1"}},
      [&ts] { return perTrajectory(ts, [](const Trajectory& t) { return t.beta0; }); }));
  std::string meanings;
  for (int i = 0; i < kFieldWeightingCount; ++i)
    meanings += std::string(i ? " " : "") + fieldWeightingName(static_cast<FieldWeighting>(i));
  c.push_back(withFlags(
      makeColumn("field_weighting",
                 {{"long_name", "radiation-pressure vector f felt by the grain (P3 eq. 3)"},
                  {"comment",
                   "grey_ratio: a multi-band field felt with a wavelength-independent "
                   "efficiency, because the grain has no optical constants; grain_optics: "
                   "weighted by the grain's Mie efficiencies; field_medium: by the field "
                   "medium's band efficiencies stored in the field file"},
                  {"units", "1"}},
                 [&ts] {
                   return perTrajectory(ts, [](const Trajectory& t) {
                     return static_cast<signed char>(t.field_weighting);
                   });
                 }),
      range(0, kFieldWeightingCount), meanings));
  return c;
}

std::vector<Column> initialStateColumns(const Trajectories& ts, const OutputScales& scales) {
  return stateColumns("", "0", " at the start", "", scales, [&ts](int k, double factor) {
    return perTrajectory(ts, [k, factor](const Trajectory& t) { return t.y0[k] * factor; });
  });
}

std::string statusFlagMeanings() {
  std::string meanings;
  for (int i = 0; i < kGrainStatusCount; ++i) {
    if (i > 0) meanings += ' ';
    meanings += statusName(static_cast<GrainStatus>(i));
  }
  return meanings;
}

std::vector<Column> outcomeColumns(const Trajectories& ts, const OutputScales& scales) {
  std::vector<Column> c;
  c.push_back(withFlags(
      makeColumn("status",
                 {{"long_name", "how the integration of the grain ended"}, {"units", "1"}},
                 [&ts] {
                   return perTrajectory(
                       ts, [](const Trajectory& t) { return static_cast<int>(t.status); });
                 }),
      range(0, kGrainStatusCount), statusFlagMeanings()));
  c.push_back(makeColumn(
      "status_message", {{"long_name", "solver message or reason for the status, empty when none"}},
      [&ts] { return perTrajectory(ts, [](const Trajectory& t) { return t.message; }); }));
  const double days = scales.days_per_t0;
  c.push_back(makeColumn(
      "end_time", withTime({{"long_name", "time at which the integration stopped"}}), [&ts, days] {
        return perTrajectory(ts, [days](const Trajectory& t) { return t.t_end * days; });
      }));
  return c;
}

Column counterColumn(const Trajectories& ts, const char* name, const char* long_name,
                     long SolverCounters::*member) {
  return makeColumn(name, {{"long_name", long_name}, {"units", "1"}}, [&ts, member] {
    return perTrajectory(
        ts, [member](const Trajectory& t) { return static_cast<long long>(t.counters.*member); });
  });
}

std::vector<Column> counterColumns(const Trajectories& ts) {
  return {
      counterColumn(ts, "n_steps", "number of integrator steps", &SolverCounters::steps),
      counterColumn(ts, "n_rhs_evals", "number of right-hand side evaluations",
                    &SolverCounters::rhs_evals),
      counterColumn(ts, "n_jac_evals", "number of Jacobian evaluations",
                    &SolverCounters::jac_evals),
      counterColumn(ts, "n_method_switches", "number of Adams <-> BDF method switches",
                    &SolverCounters::switches),
      counterColumn(ts, "n_bdf_steps", "number of integrator steps taken with BDF",
                    &SolverCounters::bdf_steps),
      counterColumn(ts, "n_error_test_failures", "number of local error test failures",
                    &SolverCounters::error_test_failures),
      counterColumn(ts, "n_nonlinear_failures", "number of nonlinear solver convergence failures",
                    &SolverCounters::nonlinear_failures),
  };
}

Column variantColumn(const Trajectories& ts, const std::vector<std::string>& names) {
  std::string meanings;
  for (const auto& n : names) meanings += (meanings.empty() ? "" : " ") + n;
  return withFlags(
      makeColumn(
          "variant",
          {{"long_name", "run variant ([[variants]] of the configuration)"}, {"units", "1"}},
          [&ts] { return perTrajectory(ts, [](const Trajectory& t) { return t.variant; }); }),
      range(0, static_cast<int>(names.size())), meanings);
}

bool endsAtFate(GrainStatus s) {
  return s == GrainStatus::EscapedOutward || s == GrainStatus::LeftVertically ||
         s == GrainStatus::AccretedInward || s == GrainStatus::Sublimated;
}

constexpr const char* kResidenceComment =
    "integrated over [0, end_time] on the integrator's dense output: crossings located on the "
    "step interpolant (the dustflow documentation, docs/outputs.md)";

std::vector<Column> residenceColumns(const Trajectories& ts, const OutputScales& scales,
                                     const std::vector<double>& levels_k) {
  std::vector<Column> c;
  const double days = scales.days_per_t0;
  char level[32];
  for (std::size_t i = 0; i < levels_k.size(); ++i) {
    std::snprintf(level, sizeof level, "%.10g", levels_k[i]);
    c.push_back(makeColumn(
        timeAboveName(levels_k[i]),
        {{"long_name", std::string("time with the grain temperature above ") + level + " K"},
         {"units", "d"},
         {"comment", kResidenceComment}},
        [&ts, days, i] {
          return perTrajectory(ts, [days, i](const Trajectory& t) {
            return t.residence.above_temperature[i] * days;
          });
        }));
  }
  c.push_back(makeColumn("time_exposed",
                         {{"long_name", "time at radial optical depth tau < 1"},
                          {"units", "d"},
                          {"comment", kResidenceComment}},
                         [&ts, days] {
                           return perTrajectory(ts, [days](const Trajectory& t) {
                             return t.residence.exposed * days;
                           });
                         }));
  c.push_back(makeColumn(
      "time_to_fate",
      {{"long_name",
        "time to the first escape (escaped_outward, left_domain_vertically), accretion "
        "(accreted_inward) or sublimation (sublimated); NaN for any other status"},
       {"units", "d"}},
      [&ts, days] {
        return perTrajectory(ts, [days](const Trajectory& t) {
          return endsAtFate(t.status) ? t.t_end * days : std::numeric_limits<double>::quiet_NaN();
        });
      }));
  return c;
}

/// The radius [μm] of the field species whose dust temperature is the grain's (NaN: none).
Column speciesTemperatureColumn(const Trajectories& ts) {
  return makeColumn(
      "grain_temperature_species_radius",
      {{"long_name", "grain radius of the field file's species whose dust temperature is "
                     "grain_temperature (the grain's own radius, else the nearest in ln radius)"},
       {"units", "um"}},
      [&ts] {
        return perTrajectory(ts, [](const Trajectory& t) {
          return t.temperature_species_radius_um > 0.0 ? t.temperature_species_radius_um
                                                       : std::numeric_limits<double>::quiet_NaN();
        });
      });
}

std::vector<Column> trajectoryColumns(const Trajectories& ts, const OutputScales& scales,
                                      const std::vector<std::string>& variant_names,
                                      const std::vector<double>& temperature_levels_k,
                                      bool species_temperatures) {
  std::vector<Column> c = identityColumns(ts);
  if (!variant_names.empty()) c.push_back(variantColumn(ts, variant_names));
  append(c, grainColumns(ts));
  if (species_temperatures) c.push_back(speciesTemperatureColumn(ts));
  append(c, initialStateColumns(ts, scales));
  append(c, outcomeColumns(ts, scales));
  append(c, counterColumns(ts));
  append(c, residenceColumns(ts, scales, temperature_levels_k));
  return c;
}

// --- obs variables ----------------------------------------------------------------------------

/// The method flags: CVODE's two, and ARKODE's two when the file's runs use them
/// (TrajectoryFileInfo::arkode_methods; files of CVODE runs keep the attributes they always had).
std::vector<int> methodFlags(bool arkode) {
  return arkode ? std::vector<int>{0, 1, 2, 3} : std::vector<int>{0, 1};
}
const char* methodFlagMeanings(bool arkode) {
  return arkode ? "adams bdf ark_imex dirk" : "adams bdf";
}

std::vector<Column> sampleColumns(const Trajectories& ts, const OutputScales& scales,
                                  bool arkode_methods) {
  std::vector<Column> c;
  const double days = scales.days_per_t0;
  c.push_back(makeColumn(
      "time",
      withTime({{"long_name", "time since the start of the integration"},
                {"standard_name", "time"},
                {"axis", "T"}}),
      [&ts, days] { return perSample(ts, [days](const Sample& s) { return s.t * days; }); }));
  append(c, stateColumns("", "", "", kObsCoordinates, scales, [&ts](int k, double factor) {
           return perSample(ts, [k, factor](const Sample& s) { return s.y[k] * factor; });
         }));
  c.push_back(makeColumn("tau",
                         {{"long_name", "radial visual optical depth from the star"},
                          {"units", "1"},
                          {"coordinates", kObsCoordinates}},
                         [&ts] { return perSample(ts, [](const Sample& s) { return s.tau; }); }));
  c.push_back(
      makeColumn("stokes",
                 {{"long_name", "local Stokes number Omega_K/mu"},
                  {"units", "1"},
                  {"coordinates", kObsCoordinates}},
                 [&ts] { return perSample(ts, [](const Sample& s) { return s.stokes; }); }));
  c.push_back(
      makeColumn("grain_temperature",
                 {{"long_name",
                   "grain temperature (field file's converged dust temperature, else the disc's "
                   "or wind's temperature)"},
                  {"units", "K"},
                  {"coordinates", kObsCoordinates}},
                 [&ts] { return perSample(ts, [](const Sample& s) { return s.temperature_k; }); }));
  c.push_back(withFlags(makeColumn("method",
                                   {{"long_name", "integration method in use"},
                                    {"units", "1"},
                                    {"coordinates", kObsCoordinates}},
                                   [&ts] {
                                     return perSample(ts, [](const Sample& s) {
                                       return static_cast<signed char>(s.method);
                                     });
                                   }),
                        methodFlags(arkode_methods), methodFlagMeanings(arkode_methods)));
  return c;
}

// --- event variables --------------------------------------------------------------------------

std::string eventKindFlagMeanings(const std::vector<double>& tau_levels) {
  std::string meanings = "r_min r_max z_limit";
  for (double level : tau_levels) meanings += " " + tauLevelWord(level);
  return meanings + " sublimation";
}

// event_trajectory, event_trajectory_id and event_time: whose event it is, and when.
std::vector<Column> eventIndexColumns(const Trajectories& ts, const std::size_t& traj_offset,
                                      const OutputScales& scales) {
  std::vector<Column> c;
  c.push_back(makeColumn(
      "event_trajectory",
      {{"long_name", "index along dimension trajectory of the grain this event belongs to"},
       {"instance_dimension", "trajectory"},
       {"comment",
        "indexed ragged array (CF-1.8 section 9.3.4, appendix H.2.5): the events of trajectory "
        "i are the e with event_trajectory[e] == i, in time order"},
       {"units", "1"}},
      [&ts, &traj_offset] {
        return perEvent(ts, [&traj_offset](std::size_t i, const Trajectory&, const Event&) {
          return static_cast<int>(traj_offset + i);
        });
      }));
  c.push_back(makeColumn(
      "event_trajectory_id",
      {{"long_name", "trajectory_id of the grain this event belongs to"}, {"units", "1"}}, [&ts] {
        return perEvent(ts, [](std::size_t, const Trajectory& t, const Event&) { return t.id; });
      }));
  const double days = scales.days_per_t0;
  c.push_back(makeColumn(
      "event_time",
      withTime({{"long_name", "time of the event"}, {"standard_name", "time"}, {"axis", "T"}}),
      [&ts, days] {
        return perEvent(
            ts, [days](std::size_t, const Trajectory&, const Event& e) { return e.t * days; });
      }));
  return c;
}

// event_kind, event_direction and event_tau_level: what each event is.
std::vector<Column> eventKindColumns(const Trajectories& ts,
                                     const std::vector<double>& tau_levels) {
  std::vector<Column> c;
  const int kinds = sublimationEventKind(tau_levels.size()) + 1;
  c.push_back(withFlags(makeColumn("event_kind",
                                   {{"long_name",
                                     "kind of root event (tau_* = crossing of that tau level, "
                                     "sublimation = the grain temperature reaching "
                                     "events.sublimation_temperature_k)"},
                                    {"units", "1"},
                                    {"coordinates", kEventCoordinates}},
                                   [&ts] {
                                     return perEvent(ts, [](std::size_t, const Trajectory&,
                                                            const Event& e) { return e.kind; });
                                   }),
                        range(0, kinds), eventKindFlagMeanings(tau_levels)));
  c.push_back(withFlags(
      makeColumn("event_direction",
                 {{"long_name",
                   "direction of the crossing: +1 = root function increasing (tau increasing, or "
                   "moving out of the domain), -1 = decreasing"},
                  {"units", "1"},
                  {"coordinates", kEventCoordinates}},
                 [&ts] {
                   return perEvent(ts, [](std::size_t, const Trajectory&, const Event& e) {
                     return e.direction;
                   });
                 }),
      {-1, 1}, "decreasing increasing"));
  c.push_back(makeColumn("event_tau_level",
                         {{"long_name", "crossed tau level (NaN for non-tau events)"},
                          {"units", "1"},
                          {"coordinates", kEventCoordinates}},
                         [&ts] {
                           return perEvent(ts, [](std::size_t, const Trajectory&, const Event& e) {
                             return e.tau_level;
                           });
                         }));
  return c;
}

std::vector<Column> eventColumns(const Trajectories& ts, const std::size_t& traj_offset,
                                 const OutputScales& scales,
                                 const std::vector<double>& tau_levels) {
  std::vector<Column> c = eventIndexColumns(ts, traj_offset, scales);
  append(c, eventKindColumns(ts, tau_levels));
  append(c, stateColumns("event_", "", " at the event", kEventCoordinates, scales,
                         [&ts](int k, double factor) {
                           return perEvent(
                               ts, [k, factor](std::size_t, const Trajectory&, const Event& e) {
                                 return e.y[k] * factor;
                               });
                         }));
  return c;
}

}  // namespace

ColumnTable trajectoryColumnTable(const std::vector<Trajectory>& batch,
                                  const std::size_t& traj_offset, const OutputScales& scales,
                                  const TrajectoryFileInfo& info) {
  return {trajectoryColumns(batch, scales, info.variant_names, info.temperature_levels_k,
                            info.species_temperatures),
          sampleColumns(batch, scales, info.arkode_methods), eventColumns(batch, traj_offset, scales, info.tau_levels)};
}

}  // namespace dustflow
