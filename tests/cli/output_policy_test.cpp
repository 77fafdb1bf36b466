// Output safety of every command that writes a file (docs/reliability.md): no existing file is
// overwritten without --force, no command writes onto one of its own inputs even with --force,
// and unusable output paths are input errors (exit 2) found before any work.
#include "dustflow/cli/output_policy.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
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

/// A Unix socket bound at `path` (left in place when the descriptor is closed).
bool makeSocket(const std::string& path) {
  const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
  const bool ok = path.size() < sizeof addr.sun_path &&
                  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  close(fd);
  return ok;
}

// A device node, a FIFO or a socket is never replaced by a regular file, even with --force.
TEST_F(Policy, NoCommandWritesOntoADeviceAFifoOrASocketEvenWithForce) {
  std::vector<std::string> specials;
  ASSERT_EQ(mkfifo(dir.file("fifo").c_str(), 0600), 0);
  specials.push_back("fifo");
  if (makeSocket(dir.file("sock"))) specials.push_back("sock");
  // A character device like /dev/null (1, 3), made in the scratch folder (needs root).
  if (mknod(dir.file("null").c_str(), S_IFCHR | 0600, makedev(1, 3)) == 0) specials.push_back("null");
  for (const std::string& s : specials) {
    SCOPED_TRACE(s);
    const fs::file_type before = fs::status(dir.file(s)).type();
    const std::string what = "not a regular file; expected an output file name";
    expectExit2("run cfg.toml -o " + s + " --force -q", what);
    expectExit2("fields cfg.toml -o " + s + " --force", what);
    expectExit2("radfield cfg.toml -o " + s + " --force", what);
    expectExit2("mhd-info wind --to-netcdf " + s + " --force", what);
    expectExit2("make-wind cfg.toml -o " + s, "exists and is not a folder");
    EXPECT_EQ(fs::status(dir.file(s)).type(), before) << s << " was replaced";
  }
  EXPECT_GE(specials.size(), 2u);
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
