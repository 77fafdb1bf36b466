// Bad input through the dustflow executable, for every input path (docs/reliability.md): the
// TOML configuration (syntax, types, ranges, unknown keys, units, contradictory settings, NaN
// and Inf literals), PLUTO folders (missing grid.out, truncated dump, size mismatch, missing
// variable, NaN/Inf in a dump), .lnk tables and radiation-field files (NaN/Inf included).
// Each must exit with 2, print a message naming the file and the key or line plus what was
// expected, and leave no output file behind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "../support/cli_test_util.h"
#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

namespace fs = std::filesystem;

using Result = CommandResult;

class BadInput : public ::testing::Test {
 protected:
  ScratchDir dir;
  std::string out() const { return dir.file("out.nc"); }
  /// Runs `dustflow run cfg.toml` (or `command`) in the scratch folder and checks exit 2, the
  /// message fragments and that no output (nor temporary, nor journal) is left.
  Result expectRejected(const std::string& config_text, const std::vector<std::string>& needles,
                        const std::string& extra = "") {
    writeText(dir.file("cfg.toml"), config_text);
    const Result r = dustflowIn(dir.path(), "run cfg.toml -q -o out.nc" + extra);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const auto& n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << "'" << n << "' in: " << r.output;
    EXPECT_EQ(r.output.find("runtime failure"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out()));
    for (const auto& e : dir.entries()) {
      EXPECT_EQ(e.find(".tmp"), std::string::npos) << e;
      EXPECT_EQ(e.find(".journal"), std::string::npos) << e;
    }
    return r;
  }
  void expectAccepted(const std::string& config_text, const std::string& extra = "") {
    writeText(dir.file("cfg.toml"), config_text);
    const Result r = dustflowIn(dir.path(), "run cfg.toml -q --force -o ok.nc" + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
};

// --- TOML configuration ------------------------------------------------------------------

TEST_F(BadInput, ConfigSyntax) {
  expectRejected("[star]\nmass_msun = 2\n[disc\n", {"cfg.toml", "syntax error at line 3"});
  expectRejected("[star]\nmass_msun = 2\nmass_msun = 3\n" + std::string(kGrain),
                 {"cfg.toml", "syntax error at line 3"});  // duplicate key
  expectRejected("[output]\ntitle = \"open\n" + std::string(kGrain), {"cfg.toml", "line 2"});
}

TEST_F(BadInput, ConfigTypes) {
  expectRejected("[grain]\nradius_um = \"2 um\"\n" + std::string(kGrain),
                 {"cfg.toml", "grain.radius_um", "line 2", "expected a number, got a string"});
  expectRejected("[integrator]\nmax_steps = 2.5\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n",
                 {"integrator.max_steps", "line 2", "expected an integer"});
  expectRejected("[events]\ntau_terminal = \"yes\"\n" + std::string(kGrain),
                 {"events.tau_terminal", "expected true or false"});
  expectRejected("[events]\nsublimation_temperature_k = -1500\n" + std::string(kGrain),
                 {"events.sublimation_temperature_k", "line 2", "expected a finite number >= 0"});
  expectRejected("[analysis]\ntemperature_levels_k = [1000, 0]\n" + std::string(kGrain),
                 {"analysis.temperature_levels_k", "line 2", "expected positive finite"});
  expectRejected("[analysis]\ntemperature_levels_k = [1000, 1000]\n" + std::string(kGrain),
                 {"analysis.temperature_levels_k", "expected distinct"});
  expectRejected("[analysis]\nlevels = [1000]\n" + std::string(kGrain),
                 {"analysis.levels", "line 2"});
  expectRejected(std::string(kGrain) +
                     "[[variants]]\nname = \"a\"\nset = [\"analysis.temperature_levels_k=[900]\"]\n",
                 {"[[variants]] \"a\"", "analysis.temperature_levels_k", "same levels"});
  expectRejected("star = 3\n" + std::string(kGrain), {"'star'", "line 1", "must be a table"});
  expectRejected("[events]\ntau_levels = [0.1, \"one\"]\n" + std::string(kGrain),
                 {"events.tau_levels", "expected an array of numbers"});
}

TEST_F(BadInput, ConfigRanges) {
  expectRejected("[integrator]\nrtol = 0.5\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n",
                 {"integrator.rtol", "line 2", "1e-15 <= rtol < 0.1"});
  expectRejected("[integrator]\nmax_steps = 0\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n",
                 {"integrator.max_steps", "expected an integer >= 1"});
  expectRejected("[star]\nmass_msun = 0\n" + std::string(kGrain), {"star.mass_msun", "> 0"});
  expectRejected("[disc]\ntau_substeps = 3\n" + std::string(kGrain),
                 {"disc.tau_substeps", "even number"});
  expectRejected(kGrain, {"output.cadence_days", "> 0"}, " --set output.cadence_days=-1");
}

// integrator.method's ARKODE choices and the keys that go with them: a bad value or a
// contradictory pair exits 2 naming the key; the valid choices run.
TEST_F(BadInput, IntegratorMethodKeys) {
  expectRejected(kGrain, {"integrator.method", "ark-imex"}, " --set integrator.method='\"ark\"'");
  expectRejected("[integrator]\nark_order = 2\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n",
                 {"integrator.ark_order", "line 2", "order 3 to 5"});
  expectRejected("[integrator]\nstability_limit_detection = \"on\"\n[[grains]]\nrho_rstar = 46.0\n"
                 "tau = 0.1\n",
                 {"integrator.stability_limit_detection", "expected true or false"});
  expectRejected("[integrator]\nstability_limit_detection = true\nmethod = \"ark-imex\"\n"
                 "[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n",
                 {"integrator.stability_limit_detection", "a CVODE BDF option"});
  expectRejected("[integrator]\nmethod = \"dirk\"\nlinear_solver = \"klu-batch\"\n"
                 "[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n",
                 {"integrator.linear_solver", "\"dirk\""});
  for (const char* m : {"ark-imex", "dirk"})
    expectAccepted(kGrain, std::string(" --set integrator.method='\"") + m + "\"'");
  expectAccepted(kGrain, " --set integrator.stability_limit_detection=true");
}

TEST_F(BadInput, ConfigUnknownKeysAndSections) {
  expectRejected(std::string(kGrain) + "[radiation]\nmodus = \"radial\"\n",
                 {"cfg.toml", "unknown key 'radiation.modus'", "line 8"});
  expectRejected("[integrater]\nrtol = 1e-8\n" + std::string(kGrain),
                 {"cfg.toml", "unknown section or key 'integrater'", "line 1"});
  expectRejected(std::string(kGrain) + "colour = \"red\"\n", {"grains[0].colour"});
  expectRejected(std::string(kGrain) + "[[variants]]\nname = \"a\"\nset = [\"integrator.max_stepz=5\"]\n",
                 {"integrator.max_stepz"});
  expectRejected(kGrain, {"integrator.rtoll"}, " --set integrator.rtoll=1e-6");
}

TEST_F(BadInput, ConfigUnits) {
  // Lengths come in R* or au, never both; a value carrying a unit is a string, not a number.
  expectRejected("[disc]\nr_in_rstar = 44\nr_in_au = 0.4\n" + std::string(kGrain),
                 {"disc.r_in_au", "line 3", "give r_in_rstar or r_in_au, not both"});
  expectRejected("[[grains]]\nrho_rstar = 46.0\nrho_au = 0.43\ntau = 0.1\n",
                 {"grains[0].rho_au", "not both"});
  expectRejected("[[grains]]\nrho_au = \"0.43 au\"\ntau = 0.1\n",
                 {"grains[0].rho_au", "expected a number, got a string"});
  // 0.05 au = 5.4 R*: inside events.r_min_rstar = 20 (the au value is converted, then checked).
  expectRejected("[[grains]]\nrho_au = 0.05\nz_au = 0.0\n", {"cfg.toml", "outside the domain"});
}

TEST_F(BadInput, ConfigContradictorySettings) {
  expectRejected("[[grains]]\nrho_rstar = 46.0\nz_rstar = 1.0\ntau = 0.1\n",
                 {"grains[0].tau", "give z_rstar/z_au or tau, not both"});
  expectRejected("[radiation]\nmode = \"field\"\n" + std::string(kGrain),
                 {"radiation.field_file", "needs field_file"});
  expectRejected("[radiation]\nfield_temperature = true\n" + std::string(kGrain),
                 {"radiation.field_temperature", "unless mode = \"field\""});
  expectRejected("[grain]\nq_star = \"mie\"\n" + std::string(kGrain),
                 {"grain.q_star", "needs optical_constants"});
  expectRejected("[events]\nr_min_rstar = 50\nr_max_rstar = 40\n" + std::string(kGrain),
                 {"events.r_max_rstar", "r_max_rstar > r_min_rstar"});
  expectRejected("[mhd]\ndirectory = \"wind\"\n" + std::string(kGrain),
                 {"[mhd]", "line 1", "only by disc.model = \"mhd_wind\""});
  expectRejected("[analytic]\nstokes = 0.1\n" + std::string(kGrain), {"[analytic]", "analytic disc models"});
  expectRejected("[disc]\nmodel = \"uniform\"\n[analytic]\nmu_per_t0 = 1\nstokes = 0.1\n" + std::string(kGrain),
                 {"analytic.stokes", "give mu_per_t0 or stokes, not both"});
  expectRejected("[[seeds]]\nkind = \"random\"\nrho_rstar = [45, 50]\ntau = [0.1, 1]\nn = 4\ncells = true\n",
                 {"seeds[0].cells", "kind = \"grid\""});
  expectRejected("[[variants]]\nname = \"a\"\n[[variants]]\nname = \"a\"\n" + std::string(kGrain),
                 {"variants[1].name", "duplicate"});
  expectRejected("[integrator]\nt_end_days = 2.0\n", {"cfg.toml", "nothing to integrate"});
}

// TOML has nan and inf literals: no setting accepts them, wherever they appear.
TEST_F(BadInput, ConfigNanAndInfLiterals) {
  expectRejected("[disc]\np = nan\n" + std::string(kGrain),
                 {"cfg.toml", "disc.p", "line 2", "expected a finite number, got nan"});
  expectRejected("[disc]\nm = -inf\n" + std::string(kGrain), {"disc.m", "line 2", "finite"});
  expectRejected("[integrator]\nt_end_days = inf\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n",
                 {"integrator.t_end_days", "line 2", "finite"});
  expectRejected("[events]\ntau_levels = [0.1, +inf]\n" + std::string(kGrain),
                 {"events.tau_levels", "line 2", "finite"});
  expectRejected("[[grains]]\nrho_rstar = 46.0\nz_rstar = nan\n", {"grains[0].z_rstar", "line 3", "finite"});
  expectRejected("[[grains]]\nrho_rstar = 46.0\ntau = 0.1\nphi_deg = inf\n",
                 {"grains[0].phi_deg", "line 4", "finite"});
  expectRejected("[[seeds]]\nrho_rstar = [44.5, nan]\ntau = [0.1, 1]\n", {"seeds[0].rho_rstar", "finite"});
  expectRejected("[fields]\nz_min_rstar = -inf\n" + std::string(kGrain), {"fields.z_min_rstar", "finite"});
  expectRejected(kGrain, {"integrator.rtol", "finite"}, " --set integrator.rtol=nan");
  expectRejected(kGrain, {"disc.h0", "finite"}, " --set disc.h0=inf");
}

// --- PLUTO folders (disc.model = "mhd_wind", and `dustflow mhd-info`) ----------------------

const char* kWind = R"(
[star]
luminosity_lsun = 0.67
temperature_k = 3700
radius_rsun = 2
mass_msun = 0.5
[disc]
model = "mhd_wind"
[mhd]
directory = "wind"
r_in_thick_rstar = 6.38
[radiation]
mode = "off"
[wind]
n_r = 24
n_theta = 16
interval_days = 1.0
duration_days = 2.0
[integrator]
t_end_days = 0.5
[events]
r_min_rstar = 3.0
r_max_rstar = 38.0
max_z_over_rho = 0.6
[output]
cadence_days = 0.25
[[grains]]
rho_rstar = 6
z_rstar = 0.3
)";

class BadPluto : public BadInput {
 protected:
  void SetUp() override {
    writeText(dir.file("cfg.toml"), kWind);
    const Result r = dustflowIn(dir.path(), "make-wind cfg.toml -o wind -q");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_TRUE(fs::exists(dir.file("wind/grid.out")));
    ASSERT_TRUE(fs::exists(dir.file("wind/data.0000.flt")));
    const Result ok = dustflowIn(dir.path(), "run cfg.toml -q -o ok.nc");
    ASSERT_EQ(ok.exit_code, 0) << ok.output;  // the untouched series runs
    fs::remove(dir.file("ok.nc"));
  }
  std::string wind(const std::string& f) const { return dir.file("wind/" + f); }
  /// Overwrites one float32 of data.0000.flt (variable v of rho vx1 vx2 vx3 prs, cell c).
  void poke(int v, int c, float value) {
    std::fstream f(wind("data.0000.flt"), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp((static_cast<long>(v) * 24 * 16 + c) * 4);
    f.write(reinterpret_cast<const char*>(&value), 4);
  }
  void expectMhdInfoFails(const std::vector<std::string>& needles) {
    const Result r = dustflowIn(dir.path(), "mhd-info wind");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const auto& n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << "'" << n << "' in: " << r.output;
  }
};

TEST_F(BadPluto, MissingGridOut) {
  fs::remove(wind("grid.out"));
  expectRejected(kWind, {"wind/grid.out", "no such file; expected a PLUTO grid file"});
  expectMhdInfoFails({"wind/grid.out"});
}

TEST_F(BadPluto, MissingDumpList) {
  fs::remove(wind("flt.out"));
  expectRejected(kWind, {"wind", "neither dbl.out nor flt.out"});
}

TEST_F(BadPluto, TruncatedDump) {
  fs::resize_file(wind("data.0000.flt"), 24 * 16 * 4 * 5 - 100);
  expectRejected(kWind, {"data.0000.flt", "truncated dump", "expected 7680", "5 variables x 24 x 16 x 1"});
  expectMhdInfoFails({"data.0000.flt", "truncated dump", "UNREADABLE"});
}

TEST_F(BadPluto, SizeMismatch) {
  std::ofstream(wind("data.0001.flt"), std::ios::app | std::ios::binary) << "extra";
  expectRejected(kWind, {"data.0001.flt", "size mismatch: 7685 bytes, expected 7680"});
}

TEST_F(BadPluto, GridSizeDisagreesWithTheDumps) {
  // One x1 cell dropped from grid.out: every dump is now too long for the grid.
  std::ifstream in(wind("grid.out"));
  std::string text, line;
  bool x1 = false;
  while (std::getline(in, line)) {
    if (!x1 && line == "24") {
      line = "23";
      x1 = true;
    } else if (x1 && line.rfind(" 24 ", 0) == 0) {
      continue;
    }
    text += line + "\n";
  }
  ASSERT_TRUE(x1);
  writeText(wind("grid.out"), text);
  expectRejected(kWind, {"data.0000.flt", "size mismatch", "23 x 16 x 1"});
}

TEST_F(BadPluto, MissingVariable) {
  expectRejected(kWind, {"flt.out:1", "variable 'density' is not in dump 0", "rho vx1 vx2 vx3 prs"},
                 " --set mhd.rho_name=density");
}

TEST_F(BadPluto, ListedDumpMissing) {
  fs::remove(wind("data.0001.flt"));
  expectRejected(kWind, {"flt.out:2", "dump 1", "data.0001.flt does not exist"});
}

TEST_F(BadPluto, NanInADump) {
  poke(1, 37, std::numeric_limits<float>::quiet_NaN());  // vx1, cell (14, 2)
  expectRejected(kWind, {"data.0000.flt", "non-finite value nan of variable 'vx1' at cell (14, 2, 1)"});
  expectMhdInfoFails({"data.0000.flt", "non-finite", "UNREADABLE"});
}

TEST_F(BadPluto, InfInADump) {
  poke(3, 0, std::numeric_limits<float>::infinity());  // vx3
  expectRejected(kWind, {"data.0000.flt", "non-finite value inf of variable 'vx3' at cell (1, 1, 1)"});
  poke(3, 0, 0.0f);
  poke(4, 5, std::numeric_limits<float>::infinity());  // prs: not used by temperature = "law"
  expectAccepted(kWind);
  expectMhdInfoFails({"non-finite value inf of variable 'prs' at cell (6, 1, 1)"});
}

TEST_F(BadPluto, NanInGridOrList) {
  std::ifstream in(wind("flt.out"));
  std::string first;
  std::getline(in, first);
  std::string rest((std::istreambuf_iterator<char>(in)), {});
  writeText(wind("flt.out"), "0 nan 0 0 single_file little rho vx1 vx2 vx3 prs\n" + rest);
  expectRejected(kWind, {"flt.out:1", "non-finite time"});
  writeText(wind("flt.out"), first + "\n" + rest);
  std::ifstream g(wind("grid.out"));
  std::string grid((std::istreambuf_iterator<char>(g)), {});
  const auto at = grid.find("\n 2 ");
  ASSERT_NE(at, std::string::npos);
  const auto eol = grid.find('\n', at + 1);
  grid.replace(at + 1, eol - at - 1, " 2 inf inf");
  writeText(wind("grid.out"), grid);
  expectRejected(kWind, {"grid.out:", "non-finite cell edge"});
}

// --- .lnk optical constants ------------------------------------------------------------------

const char* kMie = R"(
[grain]
q_star = "mie"
optical_constants = "ol.lnk"
[integrator]
t_end_days = 2.0
[[grains]]
rho_rstar = 46.0
tau = 0.1
)";

TEST_F(BadInput, LnkTables) {
  const std::string good = "# test\n3 3.71\n0.2 1.60 0.10\n1.0 1.65 0.01\n100 3.0 0.2\n";
  writeText(dir.file("ol.lnk"), good);
  expectAccepted(kMie);
  struct Case { std::string text; std::vector<std::string> needles; };
  const std::vector<Case> cases = {
      {"# test\n3 3.71\n0.2 1.60 0.10\n1.0 nan 0.01\n100 3.0 0.2\n",
       {"ol.lnk:4", "'nan'", "expected a finite refractive index n"}},
      {"# test\n3 3.71\n0.2 1.60 0.10\n1.0 1.65 inf\n100 3.0 0.2\n",
       {"ol.lnk:4", "'inf'", "finite absorption index k"}},
      {"0.2 1.6 0.1\n1e999 1.6 0.1\n", {"ol.lnk:2", "finite wavelength"}},
      {"# test\n3 3.71\n0.2 1.60 0.10\n1.0 1.65 0.01\n",
       {"ol.lnk:2", "declares 3 wavelengths", "2 data rows"}},
      {"0.2 1.6 0.1\n0.1 1.6 0.1\n", {"ol.lnk:2", "not increasing"}},
      {"0.2 1.6 0.1\n0.3 1.6 0.1 7\n", {"ol.lnk:2", "found 4 columns; expected 3"}},
      {"0.2 -1.6 0.1\n", {"ol.lnk:1", "expected 0 < n <= 1e4"}},
      {"# only comments\n", {"ol.lnk", "expected rows"}},
  };
  for (const Case& c : cases) {
    writeText(dir.file("ol.lnk"), c.text);
    std::vector<std::string> needles = c.needles;
    needles.push_back("grains[0]");
    expectRejected(kMie, needles);
    const Result r = dustflowIn(dir.path(), "optics --lnk ol.lnk");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.needles.front()), std::string::npos) << r.output;
  }
  fs::remove(dir.file("ol.lnk"));
  expectRejected(kMie, {"ol.lnk: no such file; expected an optical-constants (.lnk) table"});
}

// --- radiation field files -------------------------------------------------------------------

const char* kField = R"(
[radiation]
mode = "field"
field_file = "f.txt"
[integrator]
t_end_days = 2.0
[[grains]]
rho_rstar = 46.0
tau = 0.1
)";

std::string fieldTable(const std::string& header, const std::string& bad_row = "") {
  std::string s = header;
  int k = 0;
  for (double r : {0.8, 1.0, 1.5, 3.0}) {
    for (double th : {50.0, 70.0, 90.0}) {
      char row[128];
      std::snprintf(row, sizeof row, "%g %g %g %g %g\n", r, th, 0.5, 0.01 * (90 - th), 0.2 * r);
      s += (k++ == 5 && !bad_row.empty()) ? bad_row + "\n" : std::string(row);
    }
  }
  return s;
}

const char* kFieldHeader =
    "# length_unit = R_in\n# theta_unit = degree\n# theta_convention = colatitude\n"
    "# columns = r theta f_r f_theta tau\n";

TEST_F(BadInput, RadiationFieldFiles) {
  writeText(dir.file("f.txt"), fieldTable(kFieldHeader));
  expectAccepted(kField);
  struct Case { std::string text; std::vector<std::string> needles; };
  const std::vector<Case> cases = {
      {fieldTable(kFieldHeader, "1.0 90 nan 0 0.2"), {"f.txt", "line 10", "non-finite value 'nan'"}},
      {fieldTable(kFieldHeader, "1.0 90 0.5 -inf 0.2"), {"f.txt", "line 10", "non-finite value '-inf'"}},
      {fieldTable(kFieldHeader, "1.0 90 0.5 1e400 0.2"), {"f.txt", "line 10", "non-finite value '1e400'"}},
      {fieldTable(kFieldHeader, "1.0 90 0.5 x 0.2"), {"f.txt", "line 10", "'x' is not a number"}},
      {fieldTable(kFieldHeader, "1.0 90 0.5 0.2"), {"f.txt", "line 10", "4 values", "5 columns"}},
      {fieldTable("# length_unit = parsec\n# theta_unit = degree\n# theta_convention = colatitude\n"
                  "# columns = r theta f_r f_theta tau\n"),
       {"f.txt", "unknown length unit 'parsec'"}},
      {fieldTable("# length_unit = au\n# theta_unit = degree\n# theta_convention = colatitude\n"
                  "# columns = r theta f_r f_theta tau\n"),
       {"f.txt", "metadata r_in", "required"}},
      {fieldTable("# length_unit = R_in\n# theta_unit = degree\n# columns = r theta f_r f_theta tau\n"),
       {"f.txt", "missing metadata: theta_convention"}},
      {fieldTable("# length_unit = R_in\n# theta_unit = gradian\n# theta_convention = colatitude\n"
                  "# columns = r theta f_r f_theta tau\n"),
       {"f.txt", "unknown theta unit 'gradian'"}},
      {fieldTable("# length_unit = R_in\n# theta_unit = degree\n# theta_convention = colatitude\n"
                  "# columns = r theta f_r f_theta colour\n"),
       {"f.txt", "unknown column 'colour'"}},
      {"1 2 3 4\n", {"f.txt", "line 1", "before the '# columns"}},
  };
  for (const Case& c : cases) {
    writeText(dir.file("f.txt"), c.text);
    expectRejected(kField, c.needles);
  }
  // radiation.field_temperature needs the file's temperature column.
  writeText(dir.file("f.txt"), fieldTable(kFieldHeader));
  const std::string with_t = std::string(kField).replace(std::string(kField).find("field_file"), 0,
                                                          "field_temperature = true\n");
  expectRejected(with_t, {"cfg.toml", "f.txt", "field_temperature", "'temperature' variable"});
  fs::remove(dir.file("f.txt"));
  expectRejected(kField, {"f.txt", "no such file; expected a radiation-field file"});
}

// The README documents the exit codes this file tests.
TEST(BadInputDocs, ReadmeDocumentsTheExitCodes) {
  std::ifstream in(sourceDir() + "/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), {});
  for (const char* s : {"**Exit codes:**", "2 bad input", "1 runtime failure", "130 / 143"})
    EXPECT_NE(readme.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace dustflow::test

namespace dustflow::test {
namespace {

// dustflow radfield with radfield.spectral = "bands": an ASCII output name and a missing .lnk
// are input errors (exit 2) naming the file, before any computation, with no output left.
TEST(BadInputRadfield, BandFieldNeedsNetcdfAndItsOpticalConstants) {
  ScratchDir dir;
  writeText(dir.file("cfg.toml"), kGrain);
  const Result ascii = dustflowIn(dir.path(), "radfield cfg.toml -q --set radfield.spectral=bands -o field.txt");
  EXPECT_EQ(ascii.exit_code, 2) << ascii.output;
  EXPECT_NE(ascii.output.find("field.txt"), std::string::npos) << ascii.output;
  EXPECT_NE(ascii.output.find(".nc"), std::string::npos) << ascii.output;
  const Result lnk = dustflowIn(dir.path(), "radfield cfg.toml -q --set radfield.spectral=bands "
                                            "--set radfield.optical_constants=missing.lnk -o field.nc");
  EXPECT_EQ(lnk.exit_code, 2) << lnk.output;
  EXPECT_NE(lnk.output.find("missing.lnk"), std::string::npos) << lnk.output;
  EXPECT_FALSE(fs::exists(dir.file("field.txt")));
  EXPECT_FALSE(fs::exists(dir.file("field.nc")));
}

}  // namespace
}  // namespace dustflow::test
