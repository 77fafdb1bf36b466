// Ensembles end to end: seeding, thread and MPI identity, kill-and-resume, clean SIGINT,
// and the output overwrite policy.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

const char* kEnsemble = R"(
[integrator]
t_end_days = 300.0
[output]
cadence_days = 5.0
[[seeds]]
kind = "grid"
label = "layer"
rho_rstar = [44.5, 50.0]
tau = [0.1, 1.0]
n_rho = 8
n_tau = 4
cells = true
[[seeds]]
kind = "random"
rho_rstar = [45.0, 55.0]
tau = [0.05, 2.0]
n = 12
seed = 7
radius_um = [1.0, 2.0]
[[variants]]
name = "radial"
[[variants]]
name = "norad"
set = ["radiation.mode=\"off\""]
)";

int dustflow(const std::string& args) {
  return runCommand(shellQuote(binary()) + " " + args + " > /dev/null 2>&1");
}

/// Every variable of the two files is identical (bitwise for numbers), global attributes apart.
void expectSameData(const std::string& a, const std::string& b) {
  NcReader x(a), y(b);
  ASSERT_EQ(x.varNames(), y.varNames());
  for (const auto& v : x.varNames()) {
    const nc_type t = x.varType(v);
    if (t == NC_STRING) {
      EXPECT_EQ(x.strings(v), y.strings(v)) << v;
    } else if (t == NC_DOUBLE) {
      const auto p = x.doubles(v), q = y.doubles(v);
      ASSERT_EQ(p.size(), q.size()) << v;
      for (size_t i = 0; i < p.size(); ++i) {
        if (std::isnan(p[i])) {
          EXPECT_TRUE(std::isnan(q[i])) << v << "[" << i << "]";
        } else {
          EXPECT_EQ(p[i], q[i]) << v << "[" << i << "]";
        }
      }
    } else {
      EXPECT_EQ(x.int64s(v), y.int64s(v)) << v;
    }
  }
}

class EnsembleRun : public ::testing::Test {
 protected:
  ScratchDir dir;
  std::string cfg;
  void SetUp() override {
    cfg = dir.file("ens.toml");
    std::ofstream(cfg) << kEnsemble;
  }
  std::string run(const std::string& out, const std::string& extra = "") {
    return "run " + shellQuote(cfg) + " -q -o " + shellQuote(out) + " " + extra;
  }
  /// Starts dustflow in the background; returns its pid.
  pid_t spawn(const std::string& out, const std::string& extra) {
    const pid_t pid = fork();
    if (pid == 0) {
      const std::string cmd = "exec " + shellQuote(binary()) + " " + run(out, extra) + " > /dev/null 2>&1";
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  }
  /// Waits until the journal holds at least `bytes`, or the process exits.
  bool waitForJournal(const std::string& out, pid_t pid, std::uintmax_t bytes) {
    const std::string j = out + ".journal";
    for (int i = 0; i < 4000; ++i) {
      std::error_code ec;
      if (std::filesystem::exists(j) && std::filesystem::file_size(j, ec) > bytes) return true;
      int status;
      if (waitpid(pid, &status, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
};

TEST_F(EnsembleRun, SeedsVariantsAndCellsAreWritten) {
  const std::string out = dir.file("a.nc");
  ASSERT_EQ(dustflow(run(out)), 0);
  NcReader nc(out);
  EXPECT_EQ(nc.dimLength("trajectory"), 2u * (32 + 24));
  EXPECT_EQ(nc.dimLength("cell"), 2u * 7 * 3);
  EXPECT_EQ(nc.text("variant", "flag_meanings"), "radial norad");
  const auto variant = nc.ints("variant");
  EXPECT_EQ(variant.front(), 0);
  EXPECT_EQ(variant.back(), 1);
  const auto ratio = nc.doubles("cell_volume_ratio");
  const size_t n_time = nc.dimLength("cell_time");
  EXPECT_EQ(n_time, 61u);
  for (size_t c = 0; c < nc.dimLength("cell"); ++c) EXPECT_DOUBLE_EQ(ratio[c * n_time], 1.0);
}

TEST_F(EnsembleRun, OneAndTwoThreadsGiveIdenticalFiles) {
  const std::string a = dir.file("t1.nc"), b = dir.file("t2.nc");
  ASSERT_EQ(dustflow(run(a, "--threads 1")), 0);
  ASSERT_EQ(dustflow(run(b, "--threads 2")), 0);
  expectSameData(a, b);
}

TEST_F(EnsembleRun, OneAndTwoMpiRanksGiveIdenticalFiles) {
  ASSERT_EQ(runCommand("command -v mpirun > /dev/null"), 0) << "mpirun missing: scripts/setup.sh installs openmpi-bin";
  const std::string a = dir.file("m1.nc"), b = dir.file("m2.nc");
  ASSERT_EQ(dustflow(run(a)), 0);
  const std::string mpi = "mpirun --allow-run-as-root --oversubscribe -np 2 " + shellQuote(binary()) +
                          " " + run(b) + " > /dev/null 2>&1";
  ASSERT_EQ(runCommand(mpi), 0);
  expectSameData(a, b);
  for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".journal"), std::string::npos) << e;
}

TEST_F(EnsembleRun, KilledRunResumesToTheIdenticalFile) {
  const std::string full = dir.file("full.nc"), out = dir.file("k.nc");
  ASSERT_EQ(dustflow(run(full, "--set integrator.t_end_days=1200")), 0);
  const pid_t pid = spawn(out, "--set integrator.t_end_days=1200");
  ASSERT_TRUE(waitForJournal(out, pid, 4096)) << "the run ended before it could be killed";
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_FALSE(std::filesystem::exists(out));  // no half-written final file
  EXPECT_EQ(dustflow(run(out, "--set integrator.t_end_days=1200")), 2);  // journal needs --resume
  ASSERT_EQ(dustflow(run(out, "--resume --set integrator.t_end_days=1200")), 0);
  expectSameData(full, out);
  EXPECT_FALSE(std::filesystem::exists(out + ".journal"));
  // A resume with a different configuration is refused.
}

TEST_F(EnsembleRun, SigintStopsCleanlyAndKeepsCompletedGrains) {
  const std::string full = dir.file("full.nc"), out = dir.file("i.nc");
  ASSERT_EQ(dustflow(run(full, "--set integrator.t_end_days=1200")), 0);
  const pid_t pid = spawn(out, "--set integrator.t_end_days=1200");
  ASSERT_TRUE(waitForJournal(out, pid, 4096));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_FALSE(std::filesystem::exists(out));
  ASSERT_TRUE(std::filesystem::exists(out + ".journal"));
  EXPECT_EQ(dustflow(run(out, "--resume --set integrator.t_end_days=900")), 2);  // other config
  ASSERT_EQ(dustflow(run(out, "--resume --set integrator.t_end_days=1200")), 0);
  expectSameData(full, out);
}

// A resume continues exactly the run it started: an input file that changed since (here the
// optical-constants table of the grains) is refused, naming the file; restored, the run resumes.
TEST_F(EnsembleRun, ResumeRefusesAnInputFileThatChangedNamingIt) {
  const std::string table = dir.file("olivine.lnk"), out = dir.file("c.nc");
  std::filesystem::copy_file(opticalDataFile("ol-mg40-Dorschner1995.lnk"), table);
  const std::string extra = "--set integrator.t_end_days=1200 --set 'grain.q_star=\"mie\"' "
                            "--set 'grain.optical_constants=\"olivine.lnk\"'";
  const pid_t pid = spawn(out, extra);
  ASSERT_TRUE(waitForJournal(out, pid, 4096));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(std::filesystem::exists(out + ".journal"));
  const std::string original = fileText(table);
  std::string changed = original;  // k at 500 um, 0.054 -> 0.055
  ASSERT_NE(changed.find("3.130000    0.054000"), std::string::npos);
  changed.replace(changed.find("3.130000    0.054000"), 20, "3.130000    0.055000");
  std::ofstream(table, std::ios::trunc) << changed;
  const std::string err = dir.file("err.txt");
  EXPECT_EQ(runCommand(shellQuote(binary()) + " " + run(out, "--resume " + extra) + " 2> " +
                       shellQuote(err)),
            2);
  EXPECT_NE(fileText(err).find(table + " changed since the journal was written"), std::string::npos)
      << fileText(err);
  std::ofstream(table, std::ios::trunc) << original;
  EXPECT_EQ(dustflow(run(out, "--resume " + extra)), 0);
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST_F(EnsembleRun, ExistingOutputNeedsForce) {
  const std::string out = dir.file("f.nc");
  ASSERT_EQ(dustflow(run(out, "--set integrator.t_end_days=10")), 0);
  const auto before = std::filesystem::last_write_time(out);
  EXPECT_EQ(dustflow(run(out, "--set integrator.t_end_days=10")), 2);
  EXPECT_EQ(std::filesystem::last_write_time(out), before);
  EXPECT_EQ(dustflow(run(out, "--force --set integrator.t_end_days=10")), 0);
}

}  // namespace
}  // namespace dustflow::test
