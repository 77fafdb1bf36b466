// Size limits of a configuration (docs/reliability.md): a request that would need unbounded memory
// or disc (samples per grain, grains, grid points, Mie series, make-wind snapshots and bytes)
// is rejected when the file is read, with
// exit 2, the key, the memory it would need and the [limits] key that raises the bound; no
// output and no journal is left. Raising the limit lets the same request through.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "../support/cli_test_util.h"
#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

namespace fs = std::filesystem;

using Result = CommandResult;

class Limits : public ::testing::Test {
 protected:
  ScratchDir dir;
  Result expectRejected(const std::string& config_text, const std::vector<std::string>& needles,
                        const std::string& command = "run cfg.toml -q -o out.nc") {
    writeText(dir.file("cfg.toml"), config_text);
    const Result r = dustflowIn(dir.path(), command);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const auto& n : needles)
      EXPECT_NE(r.output.find(n), std::string::npos) << "'" << n << "' in: " << r.output;
    for (const auto& e : dir.entries()) {
      EXPECT_EQ(e.find("out.nc"), std::string::npos) << e;  // no output, temporary or journal
    }
    return r;
  }
};

TEST_F(Limits, SamplesPerGrainAreBoundedBeforeTheRun) {
  const std::vector<std::string> needles = {"cfg.toml", "output.cadence_days", "samples per grain",
                                            "GiB", "limits.max_samples_per_grain = 10000000"};
  expectRejected(std::string(kGrain) + "[output]\ncadence_days = 1e-9\n", needles);
  expectRejected(std::string(kGrain) + "[output]\ncadence_days = 1.0\n", needles,
                 "run cfg.toml -q -o out.nc --set integrator.t_end_days=1e308");
  // 2 d / 0.5 d + 1 = 5 samples: within a limit of 5, beyond a limit of 4.
  const std::string small = std::string(kGrain) + "[output]\ncadence_days = 0.5\n";
  expectRejected(small + "[limits]\nmax_samples_per_grain = 4\n",
                 {"output.cadence_days", "= 5 would need 400 bytes", "max_samples_per_grain = 4"});
  writeText(dir.file("cfg.toml"), small + "[limits]\nmax_samples_per_grain = 4\n");
  const Result ok =
      dustflowIn(dir.path(), "run cfg.toml -q -o ok.nc --set limits.max_samples_per_grain=5");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(dir.file("ok.nc")));
}

TEST_F(Limits, GrainCountsAreBoundedBeforeTheSeedsExpand) {
  const char* seeds = R"(
[integrator]
t_end_days = 2.0
[[seeds]]
kind = "random"
rho_rstar = [46.0, 50.0]
tau = [0.1, 1.0]
n = 1000000000
)";
  expectRejected(seeds, {"seeds[0].n", "line 8", "limits.max_grains = 10000000", "GiB"});
  const char* grid = R"(
[[seeds]]
rho_rstar = [46.0, 50.0]
tau = [0.1, 1.0]
n_rho = 100000
n_tau = 100000
)";
  expectRejected(grid, {"seeds[0].n_rho", "limits.max_grains"});
  const char* variants = R"(
[limits]
max_grains = 5
[[seeds]]
rho_rstar = [46.0, 50.0]
tau = [0.1, 1.0]
n_rho = 2
n_tau = 2
[[variants]]
name = "a"
[[variants]]
name = "b"
)";
  expectRejected(variants, {"variants[1].name", "the grains times the [[variants]] = 8",
                            "limits.max_grains = 5"});
  expectRejected(std::string(kGrain) +
                     "[[seeds]]\nrho_rstar = [46.0, 50.0]\ntau = [0.1, 1.0]\n"
                     "radius_um_log = [0.1, 10.0, 1e12]\n",
                 {"seeds[0].radius_um_log", "radius count", "limits.max_grains"});
}

TEST_F(Limits, GridsAreBoundedInEverySubcommand) {
  expectRejected(std::string(kGrain) + "[fields]\nn_rho = 100000\nn_z = 100000\n",
                 {"fields.n_rho", "n_rho x n_z = 1e+10", "limits.max_grid_points"},
                 "fields cfg.toml -o out.nc");
  expectRejected(std::string(kGrain) + "[disc]\ntau_grid_ns = 100000000\ntau_grid_nr = 100\n",
                 {"disc.tau_grid_nr", "tau_grid_nr x tau_grid_ns", "limits.max_grid_points"});
  expectRejected(std::string(kGrain) + "[disc]\nrim_width_rin = 1e-12\n",
                 {"disc.rim_width_rin", "τ table", "limits.max_grid_points"});
  expectRejected(std::string(kGrain) + "[radfield]\ndrho_min_rin = 1e-300\nrho_growth = 1.0\n",
                 {"radfield.drho_min_rin", "source grid", "limits.max_grid_points"},
                 "radfield cfg.toml -o out.nc");
  expectRejected(std::string(kGrain) + "[radfield]\nn_mu = 1000000\nn_phi = 1000000\n",
                 {"radfield.n_mu", "directions", "limits.max_grid_points"},
                 "radfield cfg.toml -o out.nc");
  // An integer stored as int never wraps around.
  expectRejected(std::string(kGrain) + "[fields]\nn_rho = 3000000000\n",
                 {"fields.n_rho", "expected an integer <= 2147483647"},
                 "fields cfg.toml -o out.nc");
}

TEST_F(Limits, OpticalConstantsOutsideTheRangeOfSolidsAreRejected) {
  const char* mie = R"(
[integrator]
t_end_days = 2.0
[[grains]]
rho_rstar = 46.0
tau = 0.1
q_star = "mie"
optical_constants = "ol.lnk"
)";
  writeText(dir.file("ol.lnk"), "# test\n3 3.71\n0.2 1.60 0.10\n1.0 1.65 1e300\n100 3.0 0.2\n");
  expectRejected(mie, {"ol.lnk:4", "k = 1e300", "expected 0 <= k <= 1e4"});
  const Result r = dustflowIn(dir.path(), "optics --lnk ol.lnk");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ol.lnk:4"), std::string::npos) << r.output;
  writeText(dir.file("ol.lnk"), "# test\n3 3.71\n0.2 1e5 0.10\n1.0 1.65 0.1\n100 3.0 0.2\n");
  expectRejected(mie, {"ol.lnk:3", "n = 1e5", "expected 0 < n <= 1e4"});
}

// make-wind: the snapshot count (computed without an int wrap) and the bytes of the series are
// bounded before the folder is created.
TEST_F(Limits, MakeWindSnapshotsAndBytesAreBoundedBeforeAnythingIsWritten) {
  const std::string wind = "make-wind cfg.toml -q -o wind";
  expectRejected(std::string(kGrain) + "[wind]\ninterval_days = 1e-9\n",
                 {"cfg.toml", "wind.interval_days", "snapshots = 6e+10 would need", "GiB",
                  "limits.max_wind_snapshots = 100000"},
                 wind);
  expectRejected(std::string(kGrain) + "[wind]\ninterval_days = 1e-5\n[limits]\n"
                                       "max_wind_snapshots = 100000000\n",
                 {"wind.interval_days", "the bytes of the dump files", "= 2.69e+12 would need",
                  "limits.max_wind_bytes = 100000000000"},
                 wind);
  expectRejected(std::string(kGrain) + "[wind]\ninterval_days = 1e-9\n[limits]\n"
                                       "max_wind_snapshots = 100000000000000\n"
                                       "max_wind_bytes = 9000000000000000000\n",
                 {"wind.interval_days", "6e+10 snapshots; expected at most 2147483647"}, wind);
  EXPECT_FALSE(fs::exists(dir.file("wind")));
  // 60 d / 0.232 d + 1 = 260 snapshots of 5 x 160 x 140 float32: 116 MB, beyond a 100 MB limit.
  expectRejected(std::string(kGrain) + "[limits]\nmax_wind_bytes = 100000000\n",
                 {"wind.interval_days", "= 1.16e+08 would need", "max_wind_bytes = 100000000"},
                 wind);
  EXPECT_FALSE(fs::exists(dir.file("wind")));
}

/// Peak resident memory [MB] of `dustflow run CONFIG -q -o OUT` run in `dir` (its own rusage).
double runPeakMb(const std::string& dir, const std::string& config, const std::string& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    // Under AddressSanitizer freed memory waits in a quarantine of 256 MB, which would count.
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string options = std::string(asan ? asan : "") + ":quarantine_size_mb=0";
    setenv("ASAN_OPTIONS", options.c_str(), 1);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(binary().c_str(), "dustflow", "run", config.c_str(), "-q", "-o", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return -1.0;
  return usage.ru_maxrss / 1024.0;  // ru_maxrss [KiB]
}

// Memory stays flat in the number of [[variants]] that change only the grain: they share one τ
// grid (17 MB on the default disc, which each variant used to build and keep: 200 variants
// needed 3.4 GB more than 5).
TEST_F(Limits, VariantsOfOneDiscShareItsTauGridAndMemoryStaysFlat) {
  for (const int n : {5, 200}) {
    std::string text = std::string(kGrain);
    for (int v = 0; v < n; ++v)
      text += "[[variants]]\nname = \"v" + std::to_string(v) + "\"\nset = [\"grain.radius_um=" +
              std::to_string(1.0 + 0.001 * v) + "\"]\n";
    writeText(dir.file("v" + std::to_string(n) + ".toml"), text);
  }
  const double few = runPeakMb(dir.path().string(), "v5.toml", "few.nc");
  const double many = runPeakMb(dir.path().string(), "v200.toml", "many.nc");
  ASSERT_GT(few, 0.0);
  ASSERT_GT(many, 0.0);
  EXPECT_LT(many - few, 150.0) << "5 variants: " << few << " MB, 200 variants: " << many << " MB";
  NcReader nc(dir.file("many.nc"));
  EXPECT_EQ(nc.dimLength("trajectory"), 200u);
}

}  // namespace
}  // namespace dustflow::test
