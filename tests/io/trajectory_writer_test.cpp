#include "dustflow/io/trajectory_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "dustflow/core/trajectory.h"
#include "dustflow/core/units.h"
#include "dustflow/io/cf_attributes.h"
#include "../support/netcdf_test_util.h"

namespace dustflow {
namespace {

using test::NcReader;
using test::ScratchDir;

// Independent of UnitSystem: M* = 2 M_sun, R* = 2 R_sun (IAU 2015 nominal values).
constexpr double kRStar_m = 2.0 * 6.957e8;
constexpr double kGM_m3_s2 = 2.0 * 1.32712440018e20;
const double kT0_s = std::sqrt(kRStar_m * kRStar_m * kRStar_m / kGM_m3_s2);  // ≈ 3186 s
const double kDaysPerT0 = kT0_s / 86400.0;
const double kKmSPerV = kRStar_m / kT0_s / 1000.0;  // R*/t0 in km/s
const double kRadDPerOmega = 86400.0 / kT0_s;       // rad/t0 in rad/d

Sample makeSample(double t, double base, Method method) {
  Sample s;
  s.t = t;
  s.y = {10.0 + base, 0.1 * base, 0.01 * base, 1e-3 * base, 0.03 - 1e-4 * base, -2e-4 * base};
  s.tau = 0.05 * base;
  s.stokes = 1.0 + base;
  s.method = method;
  return s;
}

Event makeEvent(double t, int kind, int direction, double tau_level, double base) {
  Event e;
  e.t = t;
  e.y = makeSample(t, base, Method::Adams).y;
  e.kind = kind;
  e.direction = direction;
  e.tau_level = tau_level;
  return e;
}

Trajectory makeTrajectory(int id, const std::string& label, int n_samples) {
  Trajectory t;
  t.id = id;
  t.label = label;
  t.radius_um = 0.5 * id;
  t.density_kg_m3 = 3000.0 + id;
  t.q_star = 0.9;
  t.beta0 = 0.01 * id;
  t.y0 = {20.0 + id, 0.5, 0.2, 0.001, 0.011, -0.002};
  for (int i = 0; i < n_samples; ++i) {
    t.samples.push_back(makeSample(100.0 * i, id + 0.1 * i, i % 2 ? Method::Bdf : Method::Adams));
  }
  t.t_end = 100.0 * n_samples;
  t.counters = {100L * id, 200L * id, 3L * id, 4L, 5L, 6L + id, 50L * id};
  return t;
}

// Three grains with 5, 1 and 3 samples; events on the first and the last.
std::vector<Trajectory> threeTrajectories() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Trajectory> ts = {makeTrajectory(10, "small grain", 5),
                                makeTrajectory(11, "single", 1), makeTrajectory(12, "big", 3)};
  ts[0].events = {makeEvent(150.0, kEventTauBase, +1, 0.1, 1.0),
                  makeEvent(420.0, kEventRMax, +1, nan, 2.0)};
  ts[0].status = GrainStatus::EscapedOutward;
  ts[1].status = GrainStatus::MaxSteps;
  ts[1].message = "could not place the grain on the tau = 1 surface";
  ts[2].events = {makeEvent(250.0, kEventTauBase + 1, -1, 1.0, 3.0)};
  ts[2].status = GrainStatus::StoppedAtTau;
  return ts;
}

TrajectoryFileInfo makeInfo() {
  TrajectoryFileInfo info;
  info.title = "writer test";
  info.history = "2026-12-12T19:00:00Z dustflow run inputs/test.toml";
  info.version = "0.1.0+abcdef123456";
  info.config_toml =
      "[star]\nmass_msun = 2.0\nradius_rsun = 2.0\n\n[events]\ntau_levels = [0.1, 1]\n";
  info.tau_levels = {0.1, 1.0};
  return info;
}

void expectValuesNear(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(actual[i], expected[i], 1e-12 * std::abs(expected[i]) + 1e-300) << "index " << i;
  }
}

// Concatenates f(sample) over all samples (the obs order).
template <typename F>
std::vector<double> expectedObs(const std::vector<Trajectory>& ts, F f) {
  std::vector<double> values;
  for (const Trajectory& t : ts) {
    for (const Sample& s : t.samples) values.push_back(f(s));
  }
  return values;
}

class TrajectoryWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = dir_.file("out/run.nc");  // "out" does not exist yet
    writeTrajectoryFile(path_, trajectories_, units_, info_);
  }

  ScratchDir dir_;
  std::string path_;
  std::vector<Trajectory> trajectories_ = threeTrajectories();
  UnitSystem units_{2.0, 2.0};
  TrajectoryFileInfo info_ = makeInfo();
};

TEST_F(TrajectoryWriterTest, IndependentTimeUnitMatchesExpectation) {
  EXPECT_NEAR(kT0_s, 3186.0, 1.0);
  EXPECT_NEAR(units_.time_s(), kT0_s, 1e-9 * kT0_s);
}

TEST_F(TrajectoryWriterTest, CreatesParentDirectoryAndLeavesNoTemporary) {
  EXPECT_TRUE(std::filesystem::is_regular_file(path_));
  EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"out", "out/run.nc"}));
}

TEST_F(TrajectoryWriterTest, DimensionsAndRowSizes) {
  NcReader f(path_);
  EXPECT_EQ(f.dimLength("trajectory"), 3u);
  EXPECT_EQ(f.dimLength("obs"), 9u);
  EXPECT_EQ(f.dimLength("event"), 3u);
  const std::vector<int> row_size = f.ints("rowSize");
  EXPECT_EQ(row_size, (std::vector<int>{5, 1, 3}));
  EXPECT_EQ(static_cast<std::size_t>(std::accumulate(row_size.begin(), row_size.end(), 0)),
            f.dimLength("obs"));
  EXPECT_EQ(f.varDims("time"), (std::vector<std::string>{"obs"}));
  EXPECT_EQ(f.varDims("grain_radius"), (std::vector<std::string>{"trajectory"}));
  EXPECT_EQ(f.varDims("event_time"), (std::vector<std::string>{"event"}));
}

TEST_F(TrajectoryWriterTest, GlobalAttributes) {
  NcReader f(path_);
  EXPECT_EQ(f.text("", "featureType"), "trajectory");
  EXPECT_EQ(f.text("", "Conventions"), "CF-1.8");
  EXPECT_EQ(f.text("", "title"), info_.title);
  EXPECT_EQ(f.text("", "history"), info_.history);
  EXPECT_EQ(f.text("", "source"), "dustflow " + info_.version);
  EXPECT_EQ(sourceAttribute("dustflow 0.1.0 (git abc)"), "dustflow 0.1.0 (git abc)");  // once
  EXPECT_EQ(f.text("", "dustflow_version"), info_.version);
  EXPECT_EQ(f.text("", "dustflow_config"), info_.config_toml);
  EXPECT_NEAR(f.doubleAttribute("", "stellar_radius_m"), kRStar_m, 1e-6);
  EXPECT_NEAR(f.doubleAttribute("", "time_unit_s"), kT0_s, 1e-9 * kT0_s);
}

TEST_F(TrajectoryWriterTest, DsgAttributes) {
  NcReader f(path_);
  EXPECT_EQ(f.text("trajectory_id", "cf_role"), "trajectory_id");
  EXPECT_EQ(f.text("rowSize", "sample_dimension"), "obs");
  EXPECT_EQ(f.text("rowSize", "long_name"), "number of observations for this trajectory");
  EXPECT_EQ(f.text("event_trajectory", "instance_dimension"), "trajectory");
  EXPECT_EQ(f.text("time", "standard_name"), "time");
  const std::pair<const char*, const char*> axes[] = {
      {"time", "T"},       {"rho", "X"},       {"phi", "Y"},       {"z", "Z"},
      {"event_time", "T"}, {"event_rho", "X"}, {"event_phi", "Y"}, {"event_z", "Z"}};
  for (const auto& [var, axis] : axes) EXPECT_EQ(f.text(var, "axis"), axis) << var;
  EXPECT_FALSE(f.hasAttribute("rho0", "axis"));  // a per-grain start value, not a coordinate
  for (const char* var : {"v_rho", "omega", "v_z", "tau", "stokes", "method"}) {
    EXPECT_EQ(f.text(var, "coordinates"), "time rho phi z") << var;
  }
}

TEST_F(TrajectoryWriterTest, EveryVariableHasLongNameAndNumericOnesHaveUnits) {
  NcReader f(path_);
  const std::vector<std::string> names = f.varNames();
  EXPECT_EQ(names.size(), 49u);  // 26 per trajectory, 11 along obs, 12 along event
  for (const std::string& name : names) {
    EXPECT_TRUE(f.hasAttribute(name, "long_name")) << name;
    if (f.varType(name) != NC_STRING) {
      EXPECT_TRUE(f.hasAttribute(name, "units")) << name;
    }
  }
}

TEST_F(TrajectoryWriterTest, FlagAttributes) {
  NcReader f(path_);
  EXPECT_EQ(f.text("status", "flag_meanings"),
            "reached_t_end escaped_outward accreted_inward left_domain_vertically max_steps "
            "solver_failure stopped_at_tau sublimated");
  EXPECT_EQ(f.intAttribute("status", "flag_values"), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(f.text("event_kind", "flag_meanings"), "r_min r_max z_limit tau_0p1 tau_1 sublimation");
  EXPECT_EQ(f.intAttribute("event_kind", "flag_values"), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(f.text("method", "flag_meanings"), "adams bdf");
  EXPECT_EQ(f.varType("method"), NC_BYTE);
  EXPECT_EQ(f.attributeType("method", "flag_values"), NC_BYTE);
  EXPECT_EQ(f.intAttribute("method", "flag_values"), (std::vector<int>{0, 1}));
  EXPECT_EQ(f.intAttribute("event_direction", "flag_values"), (std::vector<int>{-1, 1}));
}

TEST_F(TrajectoryWriterTest, UnitAttributes) {
  NcReader f(path_);
  for (const char* var : {"rho", "z", "rho0", "z0", "event_rho", "event_z"}) {
    EXPECT_EQ(f.text(var, "units"), "1391400000 m") << var;
    EXPECT_EQ(f.text(var, "unit_name"), "R_star") << var;
  }
  for (const char* var : {"time", "end_time", "event_time"}) {
    EXPECT_EQ(f.text(var, "units"), "days since 2000-01-01 00:00:00") << var;
    EXPECT_EQ(f.text(var, "calendar"), "standard") << var;
  }
  for (const char* var : {"v_rho", "v_z", "v_rho0", "event_v_z"}) {
    EXPECT_EQ(f.text(var, "units"), "km s-1") << var;
  }
  EXPECT_EQ(f.text("omega", "units"), "rad d-1");
  EXPECT_EQ(f.text("phi", "units"), "rad");
  EXPECT_EQ(f.text("grain_radius", "units"), "um");
  EXPECT_EQ(f.text("grain_density", "units"), "kg m-3");
  EXPECT_EQ(f.text("beta0", "long_name"), "radiation pressure strength B (docs/model.md section 3)");
}

TEST_F(TrajectoryWriterTest, ObservationsRoundTripWithUnitConversions) {
  NcReader f(path_);
  const auto& ts = trajectories_;
  expectValuesNear(f.doubles("time"),
                   expectedObs(ts, [](const Sample& s) { return s.t * kT0_s / 86400.0; }));
  expectValuesNear(f.doubles("rho"), expectedObs(ts, [](const Sample& s) { return s.y[kRho]; }));
  expectValuesNear(f.doubles("phi"), expectedObs(ts, [](const Sample& s) { return s.y[kPhi]; }));
  expectValuesNear(f.doubles("z"), expectedObs(ts, [](const Sample& s) { return s.y[kZ]; }));
  expectValuesNear(f.doubles("v_rho"),
                   expectedObs(ts, [](const Sample& s) { return s.y[kVRho] * kKmSPerV; }));
  expectValuesNear(f.doubles("omega"),
                   expectedObs(ts, [](const Sample& s) { return s.y[kOmega] * kRadDPerOmega; }));
  expectValuesNear(f.doubles("v_z"),
                   expectedObs(ts, [](const Sample& s) { return s.y[kVZ] * kKmSPerV; }));
  expectValuesNear(f.doubles("tau"), expectedObs(ts, [](const Sample& s) { return s.tau; }));
  expectValuesNear(f.doubles("stokes"), expectedObs(ts, [](const Sample& s) { return s.stokes; }));
  expectValuesNear(f.doubles("method"),
                   expectedObs(ts, [](const Sample& s) { return static_cast<double>(s.method); }));
}

TEST_F(TrajectoryWriterTest, PerTrajectoryVariablesRoundTrip) {
  NcReader f(path_);
  EXPECT_EQ(f.ints("trajectory_id"), (std::vector<int>{10, 11, 12}));
  EXPECT_EQ(f.strings("label"), (std::vector<std::string>{"small grain", "single", "big"}));
  EXPECT_EQ(f.ints("status"), (std::vector<int>{1, 4, 6}));
  EXPECT_EQ(f.strings("status_message"),
            (std::vector<std::string>{"", trajectories_[1].message, ""}));
  expectValuesNear(f.doubles("grain_radius"), {5.0, 5.5, 6.0});
  expectValuesNear(f.doubles("grain_density"), {3010.0, 3011.0, 3012.0});
  expectValuesNear(f.doubles("beta0"), {0.1, 0.11, 0.12});
  expectValuesNear(f.doubles("end_time"),
                   {500.0 * kDaysPerT0, 100.0 * kDaysPerT0, 300.0 * kDaysPerT0});
  expectValuesNear(f.doubles("rho0"), {30.0, 31.0, 32.0});
  expectValuesNear(f.doubles("omega0"), std::vector<double>(3, 0.011 * kRadDPerOmega));
  expectValuesNear(f.doubles("v_z0"), std::vector<double>(3, -0.002 * kKmSPerV));
  EXPECT_EQ(f.varType("n_steps"), NC_INT64);
  EXPECT_EQ(f.int64s("n_steps"), (std::vector<long long>{1000, 1100, 1200}));
  EXPECT_EQ(f.int64s("n_jac_evals"), (std::vector<long long>{30, 33, 36}));
  EXPECT_EQ(f.int64s("n_nonlinear_failures"), (std::vector<long long>{16, 17, 18}));
  EXPECT_EQ(f.int64s("n_bdf_steps"), (std::vector<long long>{500, 550, 600}));
}

TEST_F(TrajectoryWriterTest, EventsRoundTrip) {
  NcReader f(path_);
  EXPECT_EQ(f.ints("event_trajectory"), (std::vector<int>{0, 0, 2}));
  EXPECT_EQ(f.ints("event_trajectory_id"), (std::vector<int>{10, 10, 12}));
  EXPECT_EQ(f.ints("event_kind"), (std::vector<int>{3, 1, 4}));
  EXPECT_EQ(f.ints("event_direction"), (std::vector<int>{1, 1, -1}));
  const std::vector<double> tau_level = f.doubles("event_tau_level");
  ASSERT_EQ(tau_level.size(), 3u);
  EXPECT_DOUBLE_EQ(tau_level[0], 0.1);
  EXPECT_TRUE(std::isnan(tau_level[1]));
  EXPECT_DOUBLE_EQ(tau_level[2], 1.0);
  expectValuesNear(f.doubles("event_time"),
                   {150.0 * kDaysPerT0, 420.0 * kDaysPerT0, 250.0 * kDaysPerT0});
  const Event& e = trajectories_[2].events[0];
  EXPECT_NEAR(f.doubles("event_rho")[2], e.y[kRho], 1e-12);
  EXPECT_NEAR(f.doubles("event_phi")[2], e.y[kPhi], 1e-12);
  EXPECT_NEAR(f.doubles("event_z")[2], e.y[kZ], 1e-12);
  EXPECT_NEAR(f.doubles("event_v_rho")[2], e.y[kVRho] * kKmSPerV, 1e-12);
  EXPECT_NEAR(f.doubles("event_omega")[2], e.y[kOmega] * kRadDPerOmega, 1e-12);
  EXPECT_NEAR(f.doubles("event_v_z")[2], e.y[kVZ] * kKmSPerV, 1e-12);
}

TEST_F(TrajectoryWriterTest, OverwritesExistingFile) {
  std::vector<Trajectory> one = {makeTrajectory(1, "only", 2)};
  writeTrajectoryFile(path_, one, units_, info_);
  NcReader f(path_);
  EXPECT_EQ(f.dimLength("trajectory"), 1u);
  EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"out", "out/run.nc"}));
}

TEST_F(TrajectoryWriterTest, OpensInXarray) {
  if (!test::systemXarrayAvailable()) GTEST_SKIP() << "/usr/bin/python3 with xarray not found";
  const char* code =
      "import sys, xarray\n"
      "ds = xarray.open_dataset(sys.argv[1])\n"
      "ds.load()\n"
      "assert ds.sizes['trajectory'] == 3 and ds.sizes['obs'] == 9 and ds.sizes['event'] == 3\n"
      "assert ds['time'].dtype.kind == 'M', ds['time'].dtype\n"  // CF time decoded to datetime64
      "assert str(ds['time'].values[0])[:10] == '2000-01-01'\n"    // t = 0 at the epoch
      "raw = xarray.open_dataset(sys.argv[1], decode_times=False)\n"
      "assert raw['time'].dtype.kind == 'f' and float(raw['time'][0]) == 0.0\n"
      "assert 'rho' in ds.coords and 'time' in ds.coords\n"
      "assert int(ds['rowSize'].sum()) == ds.sizes['obs']\n"
      "assert list(ds['label'].values) == ['small grain', 'single', 'big']\n"
      "assert ds.attrs['featureType'] == 'trajectory'\n";
  EXPECT_EQ(test::runSystemPython(code, path_), 0);
}

TEST_F(TrajectoryWriterTest, ReadableByNcdump) {
  if (!test::ncdumpAvailable()) GTEST_SKIP() << "ncdump not found";
  EXPECT_EQ(test::runCommand("ncdump -h " + test::shellQuote(path_) + " >/dev/null"), 0);
  EXPECT_EQ(test::runCommand("ncdump " + test::shellQuote(path_) + " >/dev/null"), 0);
}

// --- edge cases -------------------------------------------------------------------------------

TEST(TrajectoryWriterEdgeTest, ZeroEventsGiveAnEmptyEventDimension) {
  ScratchDir dir;
  const std::string path = dir.file("no_events.nc");
  std::vector<Trajectory> ts = {makeTrajectory(1, "a", 4), makeTrajectory(2, "b", 1)};
  writeTrajectoryFile(path, ts, UnitSystem(2.0, 2.0), makeInfo());
  {
    NcReader f(path);
    EXPECT_EQ(f.dimLength("event"), 0u);
    EXPECT_EQ(f.dimLength("obs"), 5u);
    EXPECT_TRUE(f.doubles("event_time").empty());
    EXPECT_EQ(f.text("event_kind", "flag_meanings"),
              "r_min r_max z_limit tau_0p1 tau_1 sublimation");
  }
  if (test::ncdumpAvailable()) {
    EXPECT_EQ(test::runCommand("ncdump " + test::shellQuote(path) + " >/dev/null"), 0);
  }
  if (test::systemXarrayAvailable()) {
    EXPECT_EQ(test::runSystemPython("import sys, xarray\n"
                                    "ds = xarray.open_dataset(sys.argv[1]).load()\n"
                                    "assert ds.sizes['event'] == 0 and ds.sizes['obs'] == 5\n"
                                    "assert ds['event_rho'].size == 0\n",
                                    path),
              0);
  }
}

TEST(TrajectoryWriterEdgeTest, NoTrajectoriesStillWritesAValidFile) {
  ScratchDir dir;
  const std::string path = dir.file("empty.nc");
  writeTrajectoryFile(path, {}, UnitSystem(1.0, 1.0), makeInfo());
  {
    NcReader f(path);
    EXPECT_EQ(f.dimLength("trajectory"), 0u);
    EXPECT_EQ(f.dimLength("obs"), 0u);
    EXPECT_EQ(f.text("rho", "units"), "695700000 m");
  }
  if (test::systemXarrayAvailable()) {
    EXPECT_EQ(test::runSystemPython("import sys, xarray\n"
                                    "ds = xarray.open_dataset(sys.argv[1]).load()\n"
                                    "assert ds.sizes['trajectory'] == 0\n",
                                    path),
              0);
  }
}

TEST(TrajectoryWriterEdgeTest, TauLevelWordsAreSingleTokens) {
  ScratchDir dir;
  const std::string path = dir.file("levels.nc");
  TrajectoryFileInfo info = makeInfo();
  info.tau_levels = {0.001, 2.5, 1e-5, 30.0};
  writeTrajectoryFile(path, {makeTrajectory(1, "a", 1)}, UnitSystem(2.0, 2.0), info);
  NcReader f(path);
  EXPECT_EQ(f.text("event_kind", "flag_meanings"),
            "r_min r_max z_limit tau_0p001 tau_2p5 tau_1em05 tau_30 sublimation");
}

TEST(TrajectoryWriterEdgeTest, UnwritablePathThrowsAndLeavesNoFile) {
  const std::string path = "/proc/nonexistent/x.nc";
  EXPECT_THROW(writeTrajectoryFile(path, threeTrajectories(), UnitSystem(2.0, 2.0), makeInfo()),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists("/proc/nonexistent"));
}

TEST(TrajectoryWriterEdgeTest, PathUnderARegularFileThrowsAndLeavesNoFile) {
  ScratchDir dir;
  const std::string blocker = dir.file("plain");
  std::ofstream(blocker) << "not a directory\n";
  for (const std::string& path : {blocker + "/x.nc", blocker + "/sub/x.nc"}) {
    try {
      writeTrajectoryFile(path, threeTrajectories(), UnitSystem(2.0, 2.0), makeInfo());
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(blocker), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(std::filesystem::is_regular_file(blocker));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"plain"}));
}

TEST(TrajectoryWriterEdgeTest, EventKindOutsideTauLevelsIsRejectedBeforeWriting) {
  ScratchDir dir;
  const std::string path = dir.file("sub/bad.nc");
  std::vector<Trajectory> ts = threeTrajectories();
  ts[2].events[0].kind = kEventTauBase + 3;  // two τ levels and sublimation configured
  EXPECT_THROW(writeTrajectoryFile(path, ts, UnitSystem(2.0, 2.0), makeInfo()),
               std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(TrajectoryWriterEdgeTest, ResidenceTimesPerTemperatureLevelInDays) {
  ScratchDir dir;
  const std::string path = dir.file("residence.nc");
  TrajectoryFileInfo info = makeInfo();
  info.temperature_levels_k = {1000.0, 1300.5};
  std::vector<Trajectory> ts = threeTrajectories();
  for (std::size_t i = 0; i < ts.size(); ++i) {
    ts[i].residence.above_temperature = {10.0 * (i + 1), 5.0 * (i + 1)};  // [t0]
    ts[i].residence.exposed = 7.0 + i;
  }
  ts[1].status = GrainStatus::Sublimated;
  writeTrajectoryFile(path, ts, UnitSystem(2.0, 2.0), info);
  NcReader f(path);
  expectValuesNear(f.doubles("time_above_1000K"),
                   {10.0 * kDaysPerT0, 20.0 * kDaysPerT0, 30.0 * kDaysPerT0});
  expectValuesNear(f.doubles("time_above_1300p5K"),
                   {5.0 * kDaysPerT0, 10.0 * kDaysPerT0, 15.0 * kDaysPerT0});
  EXPECT_EQ(f.text("time_above_1300p5K", "units"), "d");
  expectValuesNear(f.doubles("time_exposed"), {7.0 * kDaysPerT0, 8.0 * kDaysPerT0, 9.0 * kDaysPerT0});
  // escaped_outward and sublimated end at their fate; stopped_at_tau does not (NaN).
  const std::vector<double> fate = f.doubles("time_to_fate");
  ASSERT_EQ(fate.size(), 3u);
  EXPECT_NEAR(fate[0], ts[0].t_end * kDaysPerT0, 1e-12 * fate[0]);
  EXPECT_NEAR(fate[1], ts[1].t_end * kDaysPerT0, 1e-12 * fate[1]);
  EXPECT_TRUE(std::isnan(fate[2]));
}

TEST(TrajectoryWriterEdgeTest, ResidenceTimesNotMatchingTheLevelsAreRejected) {
  ScratchDir dir;
  TrajectoryFileInfo info = makeInfo();
  info.temperature_levels_k = {1000.0};
  EXPECT_THROW(writeTrajectoryFile(dir.file("bad.nc"), threeTrajectories(), UnitSystem(2.0, 2.0),
                                   info),
               std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(StatusNameTest, NamesAllStatuses) {
  EXPECT_STREQ(statusName(GrainStatus::ReachedEnd), "reached_t_end");
  EXPECT_STREQ(statusName(GrainStatus::LeftVertically), "left_domain_vertically");
  EXPECT_STREQ(statusName(static_cast<GrainStatus>(kGrainStatusCount)), "unknown");
}

}  // namespace
}  // namespace dustflow
