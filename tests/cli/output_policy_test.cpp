// Output safety of every command that writes a file (docs/reliability.md): no existing file is
// overwritten without --force, no command writes onto one of its own inputs even with --force,
// and unusable output paths are input errors (exit 2) found before any work.
#include "dustflow/cli/output_policy.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/netcdf_test_util.h"
#include "../support/shared_data.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

namespace fs = std::filesystem;

const char* kConfig = R"(
[integrator]
t_end_days = 1.0
[[grains]]
rho_rstar = 46.0
tau = 0.1
)";

struct Policy : ::testing::Test {
  ScratchDir dir;
  std::string cfg = dir.file("cfg.toml");
  void SetUp() override { writeText(cfg, kConfig); }
  CommandResult dustflow(const std::string& args) {
    return runCaptured("cd " + shellQuote(dir.path().string()) + " && " + shellQuote(binary()) +
                       " " + args);
  }
  void expectExit2(const std::string& args, const std::string& needle) {
    const CommandResult r = dustflow(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << args << ": " << r.output;
  }
};

TEST_F(Policy, NoCommandWritesOntoItsOwnConfigurationEvenWithForce) {
  const std::string before = test::fileText(cfg);
  expectExit2("run cfg.toml -o cfg.toml --force -q", "is an input of this command");
  expectExit2("run cfg.toml -o ./sub/../cfg.toml --force -q", "is an input of this command");
  fs::create_hard_link(cfg, dir.file("alias.nc"));
  expectExit2("run cfg.toml -o alias.nc --force -q", "is an input of this command");  // same inode
  expectExit2("fields cfg.toml -o cfg.toml --force", "is an input of this command");
  EXPECT_TRUE(test::fileText(cfg) == before) << "the configuration was changed";
}

TEST_F(Policy, ExistingOutputsNeedForce) {
  writeText(dir.file("old.nc"), "keep me");
  expectExit2("fields cfg.toml -o old.nc", "the output file exists; use --force");
  expectExit2("run cfg.toml -o old.nc -q", "the output file exists; use --force");
  expectExit2("radfield cfg.toml -o old.nc", "the output file exists; use --force");
  expectExit2("radfield cfg.toml -o cfg.toml --force", "is an input of this command");
  EXPECT_TRUE(test::fileText(dir.file("old.nc")) == "keep me");
  const CommandResult forced =
      dustflow("fields cfg.toml -o old.nc --force --set fields.n_rho=11 --set fields.n_z=5");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_TRUE(test::fileText(dir.file("old.nc")) != "keep me");
}

TEST_F(Policy, UnusableOutputPathsAreInputErrorsBeforeAnyWork) {
  fs::create_directory(dir.file("folder"));
  expectExit2("run cfg.toml -o folder -q", "is a directory; expected an output file name");
  expectExit2("run cfg.toml -o folder --force -q", "is a directory; expected an output file name");
  writeText(dir.file("plain"), "x");
  expectExit2("run cfg.toml -o plain/out.nc -q", "is a file, not a folder");
  expectExit2("fields cfg.toml -o plain/sub/out.nc", "is a file, not a folder");
  expectExit2("run cfg.toml -q -o " + std::string(300, 'n') + ".nc",
              "is longer than 255 characters");
  for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".journal"), std::string::npos) << e;
}

TEST_F(Policy, PathsInASymbolicLinkLoopAreInputErrorsNamingThePath) {
  fs::create_symlink("loop", dir.file("loop"));  // "loop" -> itself
  expectExit2("run cfg.toml -q -o loop/out.nc", "Too many levels of symbolic links");
  expectExit2("mhd-info loop", "loop: Too many levels of symbolic links");
  writeText(dir.file("wind.toml"),
            "[disc]\nmodel = \"mhd_wind\"\n[mhd]\ndirectory = \"loop\"\n"
            "[events]\nr_min_rstar = 3.0\nr_max_rstar = 38.0\n"
            "[[grains]]\nrho_rstar = 7.0\nz_rstar = 0.0\n");
  expectExit2("check wind.toml",
              "Too many levels of symbolic links (expected a PLUTO output folder)");
}

TEST_F(Policy, AMissingOutputFolderIsCreatedAndSaidSo) {
  const CommandResult r = dustflow("run cfg.toml -o new/sub/out.nc");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("new/sub/out.nc")));
  EXPECT_NE(r.output.find("created the output folder"), std::string::npos) << r.output;
}

TEST_F(Policy, MhdInfoNeverOverwritesWithoutForceNorWritesIntoItsSeries) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/cylindrical-2d-dbl");
  const std::string series = sharedDir() + "/fixtures/pluto/cylindrical-2d-dbl";
  if (!fs::exists(series)) GTEST_SKIP() << "needs " << series;
  writeText(dir.file("old.nc"), "keep me");
  expectExit2("mhd-info " + shellQuote(series) + " --to-netcdf old.nc",
              "the output file exists; use --force");
  EXPECT_TRUE(test::fileText(dir.file("old.nc")) == "keep me");
  expectExit2("mhd-info " + shellQuote(series) + " --to-netcdf " +
                  shellQuote(series + "/grid.out") + " --force",
              "is an input of this command");
}

}  // namespace
}  // namespace dustflow::test
