// CF-1.8 conformance of every netCDF output kind of the dustflow executable: `run` trajectories
// (with Lagrangian cells), `fields`, `radfield` (grey and multi-band) and `mhd-info --to-netcdf`
// (a real PLUTO fixture and a synthetic spherical wind). Every `units` attribute is parsed with
// UDUNITS-2 (ut_parse, CF-1.8 section 3.1); lengths stored in R*, R*^3 or R_in convert to metres
// with the file's own stellar radius; time coordinates carry a "since" reference (section 4.4);
// coordinate variables carry `axis` (section 4), except a time in PLUTO code units, which is no
// CF time coordinate and carries neither axis nor standard_name; the dimensions of a variable
// follow the T, Z, Y, X order of section 2.4; no global attribute is named `geometry`, which
// CF-1.8 reserves for a variable attribute naming a geometry container (section 7.5); `source`
// names dustflow and its version once.
#include <gtest/gtest.h>
#include <udunits2.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../support/netcdf_test_util.h"
#include "../support/shared_data.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

struct UnitSystemDeleter {
  void operator()(ut_system* s) const { ut_free_system(s); }
};
struct UnitDeleter {
  void operator()(ut_unit* u) const { ut_free(u); }
};
struct ConverterDeleter {
  void operator()(cv_converter* c) const { cv_free(c); }
};
using UnitPtr = std::unique_ptr<ut_unit, UnitDeleter>;

// The UDUNITS-2 database of the system (udunits2.xml), loaded once.
ut_system* unitSystem() {
  static const std::unique_ptr<ut_system, UnitSystemDeleter> system = [] {
    ut_set_error_message_handler(ut_ignore);
    return std::unique_ptr<ut_system, UnitSystemDeleter>(ut_read_xml(nullptr));
  }();
  return system.get();
}

UnitPtr parse(const std::string& units) {
  return UnitPtr(ut_parse(unitSystem(), units.c_str(), UT_UTF8));
}

// Factor taking a value in `units` to `target` (NaN when not convertible).
double factorTo(const std::string& units, const char* target) {
  const UnitPtr from = parse(units), to = parse(target);
  if (!from || !to || !ut_are_convertible(from.get(), to.get())) return std::nan("");
  const std::unique_ptr<cv_converter, ConverterDeleter> c(ut_get_converter(from.get(), to.get()));
  return cv_convert_double(c.get(), 1.0);
}

std::vector<std::string> attributeNames(const NcReader& nc, int var_id) {
  int n = 0;
  ncOk(nc_inq_varnatts(nc.id(), var_id, &n), "nc_inq_varnatts");
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) {
    char name[NC_MAX_NAME + 1];
    ncOk(nc_inq_attname(nc.id(), var_id, i, name), "nc_inq_attname");
    names.emplace_back(name);
  }
  return names;
}

// The text attribute, or "" when the variable has none.
std::string textOr(const NcReader& nc, const std::string& var, const std::string& att) {
  return nc.hasAttribute(var, att) ? nc.text(var, att) : "";
}

// Counts the non-overlapping occurrences of `word` in `s`.
std::size_t occurrences(const std::string& s, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t p = s.find(word); p != std::string::npos; p = s.find(word, p + word.size())) ++n;
  return n;
}

// Metres per unit_name ("R_star", "R_star3" [m3], "R_in") for this file; NaN when unknown.
struct LengthScales {
  double r_star_m = std::nan("");
  double r_in_m = std::nan("");
};

// The rank of a coordinate's axis in CF-1.8 section 2.4's order T, Z, Y, X (-1: no axis).
int axisRank(const NcReader& nc, const std::string& dim) {
  if (!nc.hasAttribute(dim, "axis")) return -1;
  const std::string a = nc.text(dim, "axis");
  return a == "T" ? 0 : a == "Z" ? 1 : a == "Y" ? 2 : a == "X" ? 3 : -1;
}

// The dimensions of `var` that are coordinates with an axis come in the order T, Z, Y, X.
void expectAxisOrder(const NcReader& nc, const std::string& var) {
  int last = -1;
  for (const std::string& d : nc.varDims(var)) {
    const std::vector<std::string> vars = nc.varNames();
    const bool coordinate = std::find(vars.begin(), vars.end(), d) != vars.end() &&
                            nc.varDims(d) == std::vector<std::string>{d};
    const int rank = coordinate ? axisRank(nc, d) : -1;
    if (rank < 0) continue;
    EXPECT_GT(rank, last) << var << ": dimension " << d << " out of the T, Z, Y, X order";
    last = rank;
  }
}

// A time in PLUTO code units (units "1"): not a CF time coordinate.
bool isCodeTime(const NcReader& nc, const std::string& var) {
  return textOr(nc, var, "units") == "1" &&
         textOr(nc, var, "long_name").rfind("snapshot time in PLUTO code units", 0) == 0;
}

// Checks the CF attributes of `path`: returns the number of `units` attributes parsed.
// `axis_order`: false for the shipped field files of format "radiation_field 1", kept in their
// (r, theta) order.
int checkCfFile(const std::string& path, const LengthScales& scales, bool axis_order = true) {
  SCOPED_TRACE(path);
  const NcReader nc(path);
  EXPECT_EQ(nc.text("", "Conventions"), "CF-1.8");
  const std::string source = nc.text("", "source");
  EXPECT_EQ(source.rfind("dustflow 0.1.0", 0), 0u) << source;
  EXPECT_EQ(occurrences(source, "dustflow"), 1u) << source;
  EXPECT_FALSE(nc.hasAttribute("", "geometry")) << "global attribute geometry (CF-1.8 7.5)";
  int parsed = 0;
  for (const std::string& var : nc.varNames()) {
    SCOPED_TRACE(var);
    const int id = nc.varId(var);
    for (const std::string& att : attributeNames(nc, id)) {
      if (att != "units") continue;
      const std::string units = nc.text(var, "units");
      EXPECT_TRUE(parse(units) != nullptr) << "ut_parse rejects units \"" << units << "\"";
      ++parsed;
    }
    const std::string unit_name = textOr(nc, var, "unit_name");
    const std::string units = textOr(nc, var, "units");
    if (unit_name == "R_star")
      EXPECT_NEAR(factorTo(units, "m"), scales.r_star_m, 1e-9 * scales.r_star_m);
    if (unit_name == "R_star3") {
      const double v = std::pow(scales.r_star_m, 3);
      EXPECT_NEAR(factorTo(units, "m3"), v, 1e-9 * v);
    }
    if (unit_name == "R_in" && units != "1") {
      // r_in_rstar is stored with 6 decimals: 1e-6 relative.
      EXPECT_NEAR(factorTo(units, "m"), scales.r_in_m, 1e-6 * scales.r_in_m);
    }
    if (textOr(nc, var, "standard_name") == "time") {
      EXPECT_NE(units.find(" since "), std::string::npos) << units;
      const std::string interval = units.substr(0, units.find(" since "));
      EXPECT_NEAR(factorTo(interval, "s"), 86400.0, 1e-9) << "times in days: " << units;
    }
    const std::vector<std::string> dims = nc.varDims(var);
    const bool coordinate = dims.size() == 1 && dims[0] == var;
    if (isCodeTime(nc, var)) {
      EXPECT_FALSE(nc.hasAttribute(var, "axis")) << "a code-unit time is no CF time axis";
      EXPECT_FALSE(nc.hasAttribute(var, "standard_name"));
    } else if (coordinate) {
      EXPECT_TRUE(nc.hasAttribute(var, "axis")) << "coordinate variable without axis";
    }
    if (textOr(nc, var, "axis") == "T") EXPECT_NE(units.find(" since "), std::string::npos) << units;
    if (axis_order && dims.size() > 1) expectAxisOrder(nc, var);
  }
  return parsed;
}

double stellarRadius_m(const std::string& path) {
  return NcReader(path).doubleAttribute("", "stellar_radius_m");
}

class CfConventions : public ::testing::Test {
 protected:
  CommandResult dustflow(const std::string& args) {
    return runCaptured("cd " + shellQuote(dir.path().string()) + " && " + shellQuote(binary()) +
                       " " + args + " 2>&1");
  }
  void expectRun(const std::string& args) {
    const CommandResult r = dustflow(args);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.output;
  }
  ScratchDir dir;
};

// 3 x 3 grains grouped in four cells, 20 days, on the default Herbig Ae disc (P3 Table 1).
const char* kCellsRun = R"(
[grain]
radius_um = 2.0
density_kg_m3 = 3000.0
q_star = 2.22275
[integrator]
t_end_days = 20.0
[output]
cadence_days = 2.0
[[seeds]]
kind = "grid"
rho_rstar = [44.5, 57.5]
tau = [0.1, 1.0]
n_rho = 3
n_tau = 3
cells = true
velocity = "gas"
)";

TEST_F(CfConventions, RunTrajectoriesWithCells) {
  writeText(dir.file("cells.toml"), kCellsRun);
  ASSERT_NO_FATAL_FAILURE(expectRun("run cells.toml -o cells.nc -q"));
  const std::string path = dir.file("cells.nc");
  const NcReader nc(path);
  ASSERT_TRUE(nc.hasDim("cell"));
  EXPECT_EQ(nc.text("cell_volume0", "unit_name"), "R_star3");
  for (const char* v : {"time", "event_time", "cell_time"}) EXPECT_EQ(nc.text(v, "axis"), "T") << v;
  EXPECT_EQ(nc.text("event_trajectory", "instance_dimension"), "trajectory");
  const double r_star_m = stellarRadius_m(path);
  EXPECT_NEAR(r_star_m, 2.0 * 6.957e8, 1e-6 * r_star_m);  // R* = 2 R_sun (P3 Table 1)
  EXPECT_GE(checkCfFile(path, {r_star_m, std::nan("")}), 40);
}

const char* kOneGrain = "[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n";

TEST_F(CfConventions, Fields) {
  writeText(dir.file("cfg.toml"), std::string("[grain]\nradius_um = 2.0\n") + kOneGrain);
  ASSERT_NO_FATAL_FAILURE(
      expectRun("fields cfg.toml -o fields.nc --set fields.n_rho=11 --set fields.n_z=5"));
  const std::string path = dir.file("fields.nc");
  EXPECT_EQ(NcReader(path).text("rho", "axis"), "X");
  EXPECT_EQ(NcReader(path).text("z", "axis"), "Z");
  EXPECT_GE(checkCfFile(path, {stellarRadius_m(path), std::nan("")}), 12);
}

// A small source and output grid (seconds of CPU), the structure of the shipped fields.
const char* kTinyRadfield = R"(
[[grains]]
rho_rstar = 46.0
tau = 0.1
[radfield]
rho_max_rin = 1.5
drho_min_rin = 0.003
rho_growth = 1.18
ds = 0.01
s_fine_max = 0.08
s_growth = 1.4
r_min_rin = 0.9
r_max_rin = 1.4
dr_min_rin = 0.02
r_growth = 1.4
elevation_max_deg = 20.0
delevation_deg = 2.0
elevation_fine_max_deg = 6.0
elevation_growth = 1.6
n_mu = 3
n_phi = 6
energy_n_mu = 4
energy_n_phi = 4
)";

// R_in = disc.r_in_rstar R* (the file's r_in_rstar attribute) with the default star,
// R* = 2 R_sun (P3 Table 1; IAU nominal R_sun = 6.957e8 m).
LengthScales radfieldScales(const std::string& path) {
  const double r_star_m = 2.0 * 6.957e8;
  return {r_star_m, std::stod(NcReader(path).text("", "r_in_rstar")) * r_star_m};
}

TEST_F(CfConventions, GreyRadfield) {
  writeText(dir.file("rf.toml"), kTinyRadfield);
  ASSERT_NO_FATAL_FAILURE(expectRun("radfield rf.toml -o grey.nc -q --threads 2"));
  EXPECT_EQ(NcReader(dir.file("grey.nc")).varDims("f_r"), (std::vector<std::string>{"theta", "r"}));
  EXPECT_GE(checkCfFile(dir.file("grey.nc"), radfieldScales(dir.file("grey.nc"))), 6);
}

TEST_F(CfConventions, BandRadfield) {
  const std::string lnk = opticalDataFile("ol-mg50-Dorschner1995.lnk");
  writeText(dir.file("rf.toml"), std::string(kTinyRadfield) +
                                     "spectral = \"bands\"\nn_bands = 3\n" +
                                     "optical_constants = \"" + lnk + "\"\n");
  ASSERT_NO_FATAL_FAILURE(expectRun("radfield rf.toml -o bands.nc -q --threads 2"));
  const std::string path = dir.file("bands.nc");
  EXPECT_TRUE(NcReader(path).hasDim("band"));
  EXPECT_EQ(NcReader(path).varDims("f_theta_diff_band"),
            (std::vector<std::string>{"band", "theta", "r"}));
  EXPECT_GE(checkCfFile(path, radfieldScales(path)), 9);
}

// The field files shipped in inputs/ (the default scenario reads the band field) pass the same
// checks as freshly written ones: UDUNITS units, axis attributes, CF-1.8 attributes.
TEST_F(CfConventions, ShippedFieldFiles) {
  for (const char* name : {"herbig_ae_rim_field.nc", "herbig_ae_rim_field_bands.nc"}) {
    const std::string path = sourceDir() + "/inputs/" + name;
    EXPECT_EQ(NcReader(path).text("r", "unit_name"), "R_in") << name;
    EXPECT_GE(checkCfFile(path, radfieldScales(path), false), 6) << name;
  }
}

TEST_F(CfConventions, MhdSeriesFromPlutoFixture) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/cylindrical-2d-dbl");
  const std::string fixture = sharedDir() + "/fixtures/pluto/cylindrical-2d-dbl";
  ASSERT_TRUE(std::filesystem::is_directory(fixture)) << "missing PLUTO fixture " << fixture;
  ASSERT_NO_FATAL_FAILURE(
      expectRun("mhd-info " + shellQuote(fixture) + " --to-netcdf cyl.nc --density-unit 2.5e-7"));
  const std::string path = dir.file("cyl.nc");
  const NcReader nc(path);
  EXPECT_EQ(nc.text("x1", "units"), "1");    // R in the code length unit
  EXPECT_EQ(nc.text("x3", "units"), "rad");  // CYLINDRICAL: x3 is phi
  EXPECT_EQ(nc.text("", "pluto_geometry"), "CYLINDRICAL");
  // No code time unit t0 is known for a PLUTO folder without dustflow_wind.toml: code time, no
  // time axis.
  EXPECT_FALSE(nc.hasAttribute("", "time_unit_s"));
  EXPECT_EQ(nc.text("time", "units"), "1");
  EXPECT_FALSE(nc.hasAttribute("time", "axis"));
  const std::vector<std::string> vars = nc.varNames();
  EXPECT_EQ(std::find(vars.begin(), vars.end(), "code_time"), vars.end());
  EXPECT_EQ(nc.doubles("time"), (std::vector<double>{0.0, 4.994092, 9.98998, 15.0}));
  EXPECT_GE(checkCfFile(path, {}), 10);
}

TEST_F(CfConventions, MhdSeriesFromSyntheticWind) {
  ASSERT_NO_FATAL_FAILURE(
      expectRun("make-wind " + shellQuote(sourceDir() + "/inputs/ttau_inner_edge_norad.toml") +
                " -o wind --set wind.n_r=12 --set wind.n_theta=8 --set wind.duration_days=0.5"));
  expectRun("mhd-info wind --to-netcdf wind.nc");
  const std::string path = dir.file("wind.nc");
  const NcReader nc(path);
  EXPECT_EQ(nc.text("x2", "units"), "rad");  // SPHERICAL: theta and phi
  EXPECT_EQ(nc.text("x3", "units"), "rad");
  EXPECT_EQ(nc.text("", "pluto_geometry"), "SPHERICAL");
  // make-wind records t0 = R*/v0: time in days since the arbitrary epoch, code time beside it.
  const double t0_s = nc.doubleAttribute("", "time_unit_s");
  EXPECT_NEAR(t0_s, std::sqrt(std::pow(2.0 * 6.957e8, 3) / (0.5 * 1.32712440018e20)),
              1e-6 * t0_s);  // t0 = (R*^3 / G M*)^1/2, R* = 2 R_sun, M* = 0.5 M_sun (P3 Table 1)
  EXPECT_EQ(nc.text("time", "axis"), "T");
  EXPECT_EQ(nc.text("time", "standard_name"), "time");
  EXPECT_EQ(nc.text("time", "units"), "days since 2000-01-01 00:00:00");
  EXPECT_EQ(nc.text("code_time", "units"), "1");
  const std::vector<double> days = nc.doubles("time"), code = nc.doubles("code_time");
  ASSERT_EQ(days.size(), 4u);  // every 0.232 d up to 0.5 d, and the first after it
  for (std::size_t k = 0; k < days.size(); ++k) {
    EXPECT_NEAR(days[k], 0.232 * static_cast<double>(k), 1e-12) << k;
    EXPECT_EQ(days[k], code[k] * (t0_s / 86400.0)) << k;
  }
  EXPECT_GE(checkCfFile(path, {}), 10);
}

TEST(Udunits, RejectsTheFormerUnitNames) {
  // The check above can fail: these units strings were written before and are not UDUNITS.
  for (const char* bad : {"R_star3", "R_in", "PLUTO code time"})
    EXPECT_TRUE(parse(bad) == nullptr) << bad;
  EXPECT_NEAR(factorTo("1391400000 m", "m"), 1.3914e9, 1e-3);
  EXPECT_NEAR(factorTo("2.693e27 m3", "m3"), 2.693e27, 1e15);
  EXPECT_TRUE(parse("days since 2000-01-01 00:00:00") != nullptr);
  EXPECT_NEAR(factorTo("d", "s"), 86400.0, 1e-9);
}

}  // namespace
}  // namespace dustflow::test
