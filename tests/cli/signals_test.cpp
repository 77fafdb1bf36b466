// SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGPIPE in every phase (docs/reliability.md): a message
// and exit 128 + N with no output, journal or temporary left, from the first instruction on; a
// closed stderr never costs a run its output; an inherited ignored SIGINT stays ignored in every
// phase; --resume removes the temporaries of its output that an ended process left; an
// interrupted make-wind leaves a series that mhd-info and run refuse.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

namespace fs = std::filesystem;

// A slow set-up: a fine τ grid takes a few seconds to build before the first grain.
const char* kSlowSetup = R"(
[disc]
tau_grid_ns = 3001
[integrator]
t_end_days = 1.0
[[grains]]
rho_rstar = 46.0
tau = 0.1
)";

struct Signals : ::testing::Test {
  ScratchDir dir;
  void SetUp() override { writeText(dir.file("slow.toml"), kSlowSetup); }
  /// Starts `args` in the scratch folder (output to out.log), sends `sig` after `delay_ms`,
  /// and returns its exit code (128 + N if killed by signal N) and output. With
  /// `ignore_sigint` the command starts with SIGINT ignored, as a background job of a script.
  CommandResult interrupt(const std::string& args, int sig, int delay_ms, bool ignore_sigint = false) {
    const pid_t pid = fork();
    if (pid == 0) {
      if (ignore_sigint) std::signal(SIGINT, SIG_IGN);
      const std::string cmd = "cd " + shellQuote(dir.path().string()) + " && exec " +
                              shellQuote(binary()) + " " + args + " > out.log 2>&1";
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::ifstream log(dir.file("out.log"));
    r.output.assign(std::istreambuf_iterator<char>(log), std::istreambuf_iterator<char>());
    fs::remove(dir.file("out.log"));
    return r;
  }
  void expectNothingLeft() {
    for (const auto& e : dir.entries())
      EXPECT_TRUE(e == "slow.toml" || e == "small.toml") << "left behind: " << e;
  }
};

TEST_F(Signals, RunDuringSetUpEndsCleanly) {
  const CommandResult r = interrupt("run slow.toml -o out.nc", SIGINT, 300);
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted by SIGINT"), std::string::npos) << r.output;
  const CommandResult t = interrupt("run slow.toml -o out.nc", SIGTERM, 300);
  EXPECT_EQ(t.exit_code, 143) << t.output;
  EXPECT_NE(t.output.find("interrupted by SIGTERM"), std::string::npos) << t.output;
  expectNothingLeft();
}

TEST_F(Signals, HangupAndQuitStopARunAsSigtermDoes) {
  const CommandResult h = interrupt("run slow.toml -o out.nc", SIGHUP, 300);
  EXPECT_EQ(h.exit_code, 129) << h.output;
  EXPECT_NE(h.output.find("interrupted by SIGHUP"), std::string::npos) << h.output;
  const CommandResult q = interrupt("run slow.toml -o out.nc", SIGQUIT, 300);
  EXPECT_EQ(q.exit_code, 131) << q.output;
  EXPECT_NE(q.output.find("interrupted by SIGQUIT"), std::string::npos) << q.output;
  writeText(dir.file("small.toml"),
            std::string(kSlowSetup) + "[radfield]\nn_mu = 16\nn_phi = 32\n");
  const CommandResult r = interrupt("radfield small.toml -o field.nc", SIGHUP, 1000);
  EXPECT_EQ(r.exit_code, 129) << r.output;
  EXPECT_NE(r.output.find("interrupted by SIGHUP"), std::string::npos) << r.output;
  expectNothingLeft();
}

// A 25 MB final file takes most of the run's seconds to write: SIGHUP through the run's phases
// (set-up, integration, the final write, after it) leaves no temporary, and either nothing, the
// whole file, or a journal that --resume completes to it.
TEST_F(Signals, HangupInEveryPhaseOfARunLeavesNoTemporaryAndLosesNothing) {
  writeText(dir.file("big.toml"),
            "[integrator]\nt_end_days = 30.0\n[output]\ncadence_days = 0.0005\n[[seeds]]\n"
            "kind = \"grid\"\nn_rho = 10\nn_z = 10\nrho_rstar = [44.0, 48.0]\n"
            "tau = [0.05, 0.5]\n");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(interrupt("run big.toml -o whole.nc -q --threads 2", 0, 0).exit_code, 0);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const std::string quoted = shellQuote(dir.path().string());
  for (double at : {0.15, 0.4, 0.65, 0.9}) {
    SCOPED_TRACE(at);
    const CommandResult r =
        interrupt("run big.toml -o out.nc -q --threads 2", SIGHUP, static_cast<int>(at * ms));
    EXPECT_TRUE(r.exit_code == 129 || r.exit_code == 0) << r.output;
    for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".tmp-"), std::string::npos) << e;
    if (!fs::exists(dir.file("out.nc")) && !fs::exists(dir.file("out.nc.journal"))) {
      EXPECT_EQ(r.exit_code, 129) << "during the set-up, before any grain: " << r.output;
      continue;
    }
    if (!fs::exists(dir.file("out.nc"))) {
      const CommandResult resumed = runCaptured("cd " + quoted + " && " + shellQuote(binary()) +
                                                " run big.toml -o out.nc -q --threads 2 --resume");
      ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    }
    EXPECT_FALSE(fs::exists(dir.file("out.nc.journal")));
    EXPECT_EQ(NcReader(dir.file("out.nc")).dimLength("obs"),
              NcReader(dir.file("whole.nc")).dimLength("obs"));
    fs::remove(dir.file("out.nc"));
  }
}

/// The pid of a process that has ended (forked and reaped).
pid_t endedPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

TEST_F(Signals, ResumeRemovesTheTemporariesOfItsOutputThatEndedProcessesLeft) {
  const pid_t sleeper = fork();  // a running process that is not dustflow
  if (sleeper == 0) {
    execl("/bin/sleep", "sleep", "60", static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string ended = dir.file("out.nc.tmp-" + std::to_string(endedPid()));
  const std::string alive = dir.file("out.nc.tmp-" + std::to_string(sleeper));
  const std::string other = dir.file("other.nc.tmp-" + std::to_string(endedPid()));
  const std::string named = dir.file("out.nc.tmp-notes");
  for (const auto& f : {ended, alive, other, named}) writeText(f, "52 MB of an unfinished file");
  writeText(dir.file("quick.toml"),
            "[integrator]\nt_end_days = 1.0\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n");
  const CommandResult r = runCaptured("cd " + shellQuote(dir.path().string()) + " && " +
                                      shellQuote(binary()) + " run quick.toml --resume -o out.nc");
  kill(sleeper, SIGKILL);
  waitpid(sleeper, nullptr, 0);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(ended)) << r.output;
  EXPECT_FALSE(fs::exists(alive)) << "its process runs, but is not dustflow";
  EXPECT_NE(r.output.find("removed " + ended), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(other)) << "the temporary of another output";
  EXPECT_TRUE(fs::exists(named)) << "not a temporary's name";
  EXPECT_TRUE(fs::exists(dir.file("out.nc")));
}

// make-wind stopped mid-series: the folder is marked incomplete and refused by name.
TEST_F(Signals, AnInterruptedMakeWindSeriesIsRefused) {
  const std::string cfg = shellQuote(sourceDir() + "/inputs/ttau_inner_edge_norad.toml");
  const CommandResult r = interrupt("make-wind " + cfg + " -o wind -q", SIGTERM, 400);
  EXPECT_EQ(r.exit_code, 143) << r.output;
  ASSERT_TRUE(fs::exists(dir.file("wind/grid.out"))) << "stopped before any dump: " << r.output;
  const std::string quoted = shellQuote(dir.path().string());
  const CommandResult info =
      runCaptured("cd " + quoted + " && " + shellQuote(binary()) + " mhd-info wind");
  EXPECT_EQ(info.exit_code, 2) << info.output;
  EXPECT_NE(info.output.find("wind: an incomplete series"), std::string::npos) << info.output;
  const std::string series = shellQuote("mhd.directory=\"" + dir.file("wind") + "\"");
  const CommandResult run = runCaptured("cd " + quoted + " && " + shellQuote(binary()) + " run " +
                                        cfg + " --set " + series + " -o out.nc -q");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("an incomplete series"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir.file("out.nc")));
  // A series written to its end is read.
  const CommandResult whole = runCaptured(
      "cd " + quoted + " && " + shellQuote(binary()) + " make-wind " + cfg +
      " -o small -q --set wind.n_r=24 --set wind.n_theta=16 --set wind.duration_days=1.2 && " +
      shellQuote(binary()) + " mhd-info small");
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
}

TEST_F(Signals, RadfieldStopsWithoutAnOutputFile) {
  writeText(dir.file("small.toml"), std::string(kSlowSetup) + "[radfield]\nn_mu = 16\nn_phi = 32\n");
  const CommandResult r = interrupt("radfield small.toml -o field.nc", SIGTERM, 1000);
  EXPECT_EQ(r.exit_code, 143) << r.output;
  EXPECT_NE(r.output.find("interrupted by SIGTERM"), std::string::npos) << r.output;
  const CommandResult i = interrupt("radfield small.toml -o field.nc", SIGINT, 1000);
  EXPECT_EQ(i.exit_code, 130) << i.output;
  expectNothingLeft();
}

// Each of the four signals at three moments (set-up, mid-work, near the end) of radfield, fields
// and make-wind: exit 128 + N with no temporary and no output (or, when the signal came during
// the final write, the whole file), or exit 0 with a whole file when the command finished
// first; an interrupted make-wind series is absent or marked incomplete, never taken for a whole
// one.
TEST_F(Signals, EverySignalInEveryPhaseOfRadfieldFieldsAndMakeWindLeavesACleanState) {
  writeText(dir.file("small.toml"), std::string(kSlowSetup) + "[radfield]\nn_mu = 8\nn_phi = 16\n");
  const std::string wind_cfg = shellQuote(sourceDir() + "/inputs/ttau_inner_edge_norad.toml") +
                               " --set wind.n_r=24 --set wind.n_theta=16 --set wind.duration_days=3";
  const std::string quoted = shellQuote(dir.path().string());
  struct Case {
    std::string args, output;
  };
  auto windFiles = [&] {  // the names in wind/, sorted
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir.file("wind")))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  const CommandResult whole = runCaptured("cd " + quoted + " && " + shellQuote(binary()) +
                                          " make-wind " + wind_cfg + " -q -o wind");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const std::vector<std::string> whole_series = windFiles();
  fs::remove_all(dir.file("wind"));
  const std::vector<Case> cases = {{"radfield small.toml -q -o field.nc", "field.nc"},
                                   {"fields slow.toml -o f.nc", "f.nc"},
                                   {"make-wind " + wind_cfg + " -q -o wind", "wind"}};
  for (const Case& c : cases)
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT})
      for (int delay_ms : {30, 400, 1500}) {
        SCOPED_TRACE(c.args + ", signal " + std::to_string(sig) + " after " +
                     std::to_string(delay_ms) + " ms");
        const CommandResult r = interrupt(c.args, sig, delay_ms);
        const std::string out = dir.file(c.output);
        for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".tmp"), std::string::npos) << e;
        if (r.exit_code == 0) {
          const std::string check = c.output == "wind" ? " mhd-info wind > /dev/null"
                                                       : " mhd-info --help > /dev/null";
          EXPECT_TRUE(fs::exists(out)) << r.output;
          if (c.output == "wind")
            EXPECT_EQ(runCaptured("cd " + quoted + " && " + shellQuote(binary()) + check).exit_code, 0);
          else
            EXPECT_EQ(runCaptured("ncdump -h " + shellQuote(out) + " > /dev/null").exit_code, 0);
        } else {
          EXPECT_EQ(r.exit_code, 128 + sig) << r.output;
          if (c.output != "wind") {
            // None, or (a signal during the final rename) the whole file: it appears only by
            // renaming a complete temporary.
            if (fs::exists(out))
              EXPECT_EQ(runCaptured("ncdump " + shellQuote(out) + " > /dev/null").exit_code, 0);
          } else if (fs::exists(out)) {  // marked incomplete, or whole (the signal came last)
            const CommandResult info =
                runCaptured("cd " + quoted + " && " + shellQuote(binary()) + " mhd-info wind");
            if (info.exit_code == 0)
              EXPECT_EQ(windFiles(), whole_series) << info.output;
            else
              EXPECT_EQ(info.exit_code, 2) << info.output;
          }
        }
        fs::remove_all(out);
      }
  expectNothingLeft();
}

TEST_F(Signals, AnInheritedIgnoredSigintStaysIgnoredAndSigtermStillStops) {
  // As a background job of a script: SIGINT ignored; the set-up is not cut short by it.
  const CommandResult r = interrupt("run slow.toml -o out.nc -q", SIGINT, 300, true);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("out.nc")));
  fs::remove(dir.file("out.nc"));
  const CommandResult t = interrupt("run slow.toml -o out.nc -q", SIGTERM, 300, true);
  EXPECT_EQ(t.exit_code, 143) << t.output;
  expectNothingLeft();
}

TEST_F(Signals, AClosedStderrNeverCostsARunItsOutput) {
  const std::string cmd = "set -o pipefail; cd " + shellQuote(dir.path().string()) + " && " +
                          shellQuote(binary()) + " run slow.toml -o out.nc 2>&1 | head -c 0";
  const CommandResult r = runCaptured("bash -c " + shellQuote(cmd));
  EXPECT_EQ(r.exit_code, 0) << r.output;  // not 141 (SIGPIPE)
  EXPECT_TRUE(fs::exists(dir.file("out.nc")));
  for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".journal"), std::string::npos) << e;
}

}  // namespace
}  // namespace dustflow::test
