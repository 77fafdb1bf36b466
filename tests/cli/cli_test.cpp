// End-to-end tests of the dustflow executable: the default scenario's physics and CF
// structure, the companion without radiation, and bad input (exit 2, clear message, no file).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../support/cli_test_util.h"
#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

CommandResult run(const std::string& args) {
  return runCaptured("cd " + shellQuote(sourceDir()) + " && " + shellQuote(binary()) + " " + args);
}

struct GrainPath {
  std::vector<double> t, rho, z, tau;
  int status = -1;
};

std::vector<GrainPath> readPaths(const NcReader& nc) {
  const auto rows = nc.ints("rowSize");
  const auto t = nc.doubles("time"), rho = nc.doubles("rho"), z = nc.doubles("z"),
             tau = nc.doubles("tau");
  const auto status = nc.ints("status");
  std::vector<GrainPath> out;
  size_t o = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    GrainPath p;
    p.t.assign(t.begin() + o, t.begin() + o + rows[i]);
    p.rho.assign(rho.begin() + o, rho.begin() + o + rows[i]);
    p.z.assign(z.begin() + o, z.begin() + o + rows[i]);
    p.tau.assign(tau.begin() + o, tau.begin() + o + rows[i]);
    p.status = status[i];
    o += rows[i];
    out.push_back(p);
  }
  return out;
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

const char* kGood = R"(
[integrator]
t_end_days = 5.0
[output]
cadence_days = 1.0
[[grains]]
rho_rstar = 46.0
tau = 0.1
)";

TEST(Cli, VersionCarriesTheGitSha) {
  const CommandResult r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("dustflow 0."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(git "), std::string::npos) << r.output;
  // The SUNDIALS it runs on and how that was built (project -O2 build or the system library).
  EXPECT_NE(r.output.find("SUNDIALS 6."), std::string::npos) << r.output;
  EXPECT_TRUE(r.output.find("(project build, -O2") != std::string::npos ||
              r.output.find("(system library") != std::string::npos) << r.output;
}

TEST(Cli, HelpListsTheSubcommands) {
  const CommandResult r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* sub : {"run", "check", "fields"}) EXPECT_NE(r.output.find(sub), std::string::npos);
}

TEST(Cli, CheckPrintsTheEffectiveConfigurationWithDefaults) {
  const CommandResult r = run("check inputs/herbig_ae_rim.toml --set integrator.rtol=1e-7");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rtol = 1e-07"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("psi_thick = 4.0"), std::string::npos);  // a default not in the file
  EXPECT_NE(r.output.find("check: OK, 4 grain(s)"), std::string::npos);  // the first variant
}

// The default scenario (P3 §2.3): four rim grains radial-only, then with the multi-band field.
// Radial-only, the grains are pushed deeper into the disc (Takeuchi & Lin 2003): τ along each
// path ends above its start, and each grain ends closer to the midplane in |z|/ϱ. With the
// field each grain ends further from the star than radial-only (P3 Figs. 1-3).
TEST(Cli, DefaultScenarioPushesGrainsDeeperAndWritesCfTrajectories) {
  ScratchDir dir;
  const std::string out = dir.file("rim.nc");
  const CommandResult r = run("run inputs/herbig_ae_rim.toml -q -o " + shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(out));
  for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".tmp"), std::string::npos) << e;
  NcReader nc(out);
  EXPECT_EQ(nc.text("", "featureType"), "trajectory");
  EXPECT_EQ(nc.text("", "Conventions"), "CF-1.8");
  EXPECT_EQ(nc.text("trajectory_id", "cf_role"), "trajectory_id");
  EXPECT_EQ(nc.text("rowSize", "sample_dimension"), "obs");
  EXPECT_NE(nc.text("", "dustflow_config").find("[integrator]"), std::string::npos);
  EXPECT_NE(nc.text("", "history").find("dustflow"), std::string::npos);
  for (const auto& v : nc.varNames()) EXPECT_TRUE(nc.hasAttribute(v, "long_name")) << v;
  EXPECT_EQ(nc.text("time", "units"), "days since 2000-01-01 00:00:00");
  EXPECT_EQ(nc.text("", "source").rfind("dustflow 0.1.0 (git ", 0), 0u);
  const auto all = readPaths(nc);
  ASSERT_EQ(all.size(), 12u);
  EXPECT_EQ(nc.ints("variant"), (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2}));
  // no_field; field_medium (the band field); grain_optics (the sublimation rim's variant)
  EXPECT_EQ(nc.ints("field_weighting"), (std::vector<int>{0, 0, 0, 0, 4, 4, 4, 4, 3, 3, 3, 3}));
  const std::vector<GrainPath> paths(all.begin(), all.begin() + 4);
  for (size_t i = 0; i < 4; ++i) {
    const GrainPath &a = all[i], &f = all[i + 4], &s = all[i + 8];
    EXPECT_GT(std::hypot(f.rho.back(), f.z.back()), std::hypot(a.rho.back(), a.z.back())) << i;
    // The two-species rim (docs/radiation_field.md "The shipped two-species rim"): every grain
    // leaves outward, from the same start as the radial-only one (disc.start_tau = "analytic").
    EXPECT_EQ(s.status, 1) << i;  // escaped_outward
    EXPECT_EQ(s.rho.front(), a.rho.front()) << i;
    EXPECT_NEAR(s.z.front(), a.z.front(), 1e-12 * a.rho.front()) << i;
  }
  const double period_days = 68.26;  // at R_in
  for (const auto& p : paths) {
    EXPECT_EQ(p.status, 0);  // reached t_end
    EXPECT_GE(p.t.back(), 10 * period_days);
    EXPECT_GT(p.tau.back(), p.tau.front());
    EXPECT_GT(p.tau.back(), 2.0 * p.tau.front());
    EXPECT_LT(std::abs(p.z.back()) / p.rho.back(), std::abs(p.z.front()) / p.rho.front());
  }
  // Starts on the configured τ surfaces (0.1, 0.1, 1, 1).
  EXPECT_NEAR(paths[0].tau.front(), 0.1, 1e-6);
  EXPECT_NEAR(paths[2].tau.front(), 1.0, 1e-5);
  // Root events: the τ = 0.1 starters cross τ = 1 going deeper (direction +1).
  const auto kind = nc.ints("event_kind"), dir_ = nc.ints("event_direction"),
             traj = nc.ints("event_trajectory");
  int deeper_crossings = 0;
  for (size_t k = 0; k < kind.size(); ++k)
    if (kind[k] == 4 && dir_[k] == 1 && (traj[k] == 0 || traj[k] == 1)) ++deeper_crossings;
  EXPECT_EQ(deeper_crossings, 2);
  if (systemXarrayAvailable()) {
    EXPECT_EQ(runSystemPython("import sys, xarray; ds = xarray.open_dataset(sys.argv[1], decode_times=False); "
                              "assert ds.sizes['trajectory'] == 12; assert float(ds.time.max()) > 680",
                              out),
              0);
  }
  EXPECT_EQ(runCommand("ncdump -h " + shellQuote(out) + " > /dev/null"), 0);
}

// The companion with radiation off: well coupled to the Keplerian gas, the grains stay near
// their starting radius and settle toward the midplane.
TEST(Cli, WithoutRadiationGrainsStayAndSettle) {
  ScratchDir dir;
  const std::string out = dir.file("norad.nc");
  const CommandResult r = run("run inputs/herbig_ae_rim_norad.toml -q -o " + shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  NcReader nc(out);
  for (const auto& p : readPaths(nc)) {
    EXPECT_NEAR(p.rho.back(), p.rho.front(), 0.01 * p.rho.front());
    EXPECT_LT(std::abs(p.z.back()), 0.95 * std::abs(p.z.front()));
    for (size_t k = 1; k < p.z.size(); ++k) EXPECT_LE(p.z[k], p.z[k - 1] + 1e-9);  // monotone settling
  }
}

TEST(Cli, FieldsWritesTheEnvironmentGrids) {
  ScratchDir dir;
  const std::string out = dir.file("fields.nc");
  const CommandResult r = run("fields inputs/herbig_ae_rim.toml -o " + shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  NcReader nc(out);
  for (const char* v : {"D", "tau", "temperature", "mu", "beta_rho", "beta_z", "f_r", "f_theta"}) {
    EXPECT_EQ(nc.varDims(v), (std::vector<std::string>{"z", "rho"})) << v;
  }
  const auto rho = nc.doubles("rho"), z = nc.doubles("z"), tau = nc.doubles("tau"),
             fr = nc.doubles("f_r");
  // Midplane row: τ = 790 (1 - R_in/ϱ) (+ rim-smoothing offset 0.065) well outside the rim.
  for (size_t i = 0; i < rho.size(); ++i) {
    if (rho[i] < 50.0) continue;
    EXPECT_NEAR(tau[i], 790.0 * (1 - 44.28 / rho[i]), 0.08) << rho[i];
    EXPECT_NEAR(fr[i], std::exp(-tau[i]), 1e-12);
  }
  EXPECT_DOUBLE_EQ(z.front(), 0.0);
}

class CliBadInput : public ::testing::Test {
 protected:
  ScratchDir dir;
  std::string out() const { return dir.file("out.nc"); }
  void expectInputError(const std::string& config_text, const std::vector<std::string>& needles,
                        const std::string& extra = "") {
    const std::string cfg = dir.file("bad.toml");
    writeFile(cfg, config_text);
    const CommandResult r = run("run " + shellQuote(cfg) + " -q -o " + shellQuote(out()) + extra);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const auto& n : needles) EXPECT_NE(r.output.find(n), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out()));
    for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".nc"), std::string::npos) << e;
  }
};

TEST_F(CliBadInput, MissingFile) {
  const CommandResult r = run("run /nonexistent/config.toml -o " + shellQuote(out()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/config.toml"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out()));
}

TEST_F(CliBadInput, TomlSyntaxErrorReportsLine) {
  expectInputError("[star]\nmass_msun = 2\n[disc\nh0 = 1\n", {"bad.toml", "syntax error at line 3"});
}

TEST_F(CliBadInput, UnknownKey) {
  expectInputError(std::string(kGood) + "[radiation]\nmodus = \"radial\"\n",
                   {"bad.toml", "radiation.modus", "line 10"});
}

TEST_F(CliBadInput, NegativeRadius) {
  expectInputError("[grain]\nradius_um = -2.0\n" + std::string(kGood),
                   {"grain.radius_um", "line 2", "> 0"});
}

TEST_F(CliBadInput, StartInsideTheStar) {
  expectInputError("[events]\nr_min_rstar = 1.0\n[[grains]]\nrho_rstar = 0.6\nz_rstar = 0.2\n",
                   {"bad.toml", "inside the star"});
}

TEST_F(CliBadInput, StartOutsideTheDomain) {
  expectInputError("[[grains]]\nrho_rstar = 300.0\nz_rstar = 0.0\n", {"bad.toml", "outside the domain"});
  expectInputError("[[grains]]\nrho_rstar = 46.0\ntau = 2000.0\n",
                   {"bad.toml", "grains[0]", "line 1", "tau = 2000"});
}

TEST_F(CliBadInput, BadOverride) {
  expectInputError(kGood, {"integrator.rtol", "expected a number"}, " --set integrator.rtol=fast");
}

}  // namespace
}  // namespace dustflow::test

namespace dustflow::test {
namespace {

// q_star = "mie": the ⟨Q⟩* used is written to the output, and B follows P3 eq. 4 with it.
TEST(Cli, MieQStarIsUsedAndWritten) {
  ScratchDir dir;
  const std::string out = dir.file("mie.nc");
  const CommandResult r = run("run inputs/herbig_ae_rim_mie.toml -q --set integrator.t_end_days=2 -o " +
                              shellQuote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  NcReader nc(out);
  const auto q = nc.doubles("q_star"), b = nc.doubles("beta0");
  ASSERT_EQ(q.size(), 4u);
  EXPECT_NEAR(q[0], 2.2227, 2e-4);  // = dustflow optics --lnk ol-mg50 --radius-um 2 --tstar 10000
  EXPECT_NEAR(b[0], 0.19 * 35.0 / 2.0 / 2.0 * q[0], 1e-12);
}

TEST(Cli, OpticsCommandReportsBothAverages) {
  const CommandResult r = run("optics --lnk " + shellQuote(opticalDataFile("ol-mg50-Dorschner1995.lnk")) +
                              " --radius-um 2 --tstar 10000");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("<Q_ext>* = 2.22"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("<Q_pr>*"), std::string::npos);
  const CommandResult bad = run("optics --lnk /nonexistent.lnk");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("/nonexistent.lnk"), std::string::npos);
}

}  // namespace
}  // namespace dustflow::test

namespace dustflow::test {
namespace {

TEST(CliMessages, AnUnknownCommandIsNamedWithTheKnownOnes) {
  const CommandResult r = run("frobnicate inputs/herbig_ae_rim.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown command 'frobnicate'; expected one of run, check"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("completion"), std::string::npos) << "the hidden command is not offered";
  EXPECT_EQ(run("completion").exit_code, 0);
}

TEST(CliMessages, OverrideErrorsAreBlamedOnTheOverride) {
  const CommandResult r = run("check inputs/herbig_ae_rim_norad.toml --set integrator.rtol=-1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("integrator.rtol (from --set)"), std::string::npos) << r.output;
  const CommandResult u = run("check inputs/herbig_ae_rim_norad.toml --set integrator.bogus=1");
  EXPECT_NE(u.output.find("'integrator.bogus' (from --set)"), std::string::npos) << u.output;
}

TEST(CliMessages, ADirectoryAsTheConfigurationSaysSo) {
  const CommandResult r = run("run inputs -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("inputs: is a directory; expected a configuration file"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dustflow::test

namespace dustflow::test {
namespace {

// What `check` accepts, `run` runs: every [[variants]] entry is prepared as `run` prepares it,
// and an error in one names the variant, before any grain is integrated.
TEST(Cli, CheckValidatesEveryVariant) {
  ScratchDir dir;
  const std::string base = std::string(kGood) + "[[variants]]\nname = \"plain\"\n";
  writeFile(dir.file("good.toml"), base + "[[variants]]\nname = \"slow\"\nset = [\"integrator.rtol=1e-7\"]\n");
  const CommandResult ok = dustflowIn(dir.path().string(), "check good.toml");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("# check: variant \"slow\": OK, 1 grain(s)"), std::string::npos) << ok.output;
  for (const char* bad : {"integrator.atol=nan", "integrator.rtol=-1", "disc.model=bogus"}) {
    writeFile(dir.file("bad.toml"),
              base + "[[variants]]\nname = \"broken\"\nset = [\"" + std::string(bad) + "\"]\n");
    const CommandResult r = dustflowIn(dir.path().string(), "check bad.toml");
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("[[variants]] \"broken\""), std::string::npos) << r.output;
    const CommandResult ran = dustflowIn(dir.path().string(), "run bad.toml -q -o out.nc");
    EXPECT_EQ(ran.exit_code, 2) << ran.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out.nc")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("out.nc.journal")));
  }
}

}  // namespace
}  // namespace dustflow::test
