// Faults during a run: per-grain solver failures are isolated and summarised, write
// errors (file-size limit, full disc) give a clear message and no corrupt or partial final
// file, an existing output survives a failed --force run, and a fixed configuration gives
// bitwise-identical output apart from the history attribute. Also a small version of the soak
// of scripts/soak.sh (mixed statuses; the counts add up).
#include <gtest/gtest.h>
#include <netcdf.h>
#include <sys/mount.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "../support/cli_test_util.h"
#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

namespace fs = std::filesystem;

using Result = CommandResult;

/// Runs `sh -c "<prefix> exec dustflow <args>"` in `dir` (prefix e.g. "ulimit -f 100;").
Result sh(const std::string& dir, const std::string& args, const std::string& prefix = "") {
  const std::string inner = prefix + " exec " + shellQuote(binary()) + " " + args;
  return runCaptured("cd " + shellQuote(dir) + " && /bin/sh -c " + shellQuote(inner));
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// --- bitwise comparison of two netCDF files ----------------------------------------------

std::vector<char> attBytes(int nc, int var, const char* name, nc_type& type, size_t& len) {
  ncOk(nc_inq_att(nc, var, name, &type, &len), std::string("nc_inq_att ") + name);
  size_t size = 0;
  ncOk(nc_inq_type(nc, type, nullptr, &size), "nc_inq_type");
  if (type == NC_STRING) {
    std::vector<char*> s(len);
    ncOk(nc_get_att_string(nc, var, name, s.data()), "nc_get_att_string");
    std::vector<char> out;
    for (char* p : s) out.insert(out.end(), p, p + std::strlen(p) + 1);
    nc_free_string(len, s.data());
    return out;
  }
  std::vector<char> out(len * size);
  if (len) ncOk(nc_get_att(nc, var, name, out.data()), std::string("nc_get_att ") + name);
  return out;
}

/// name -> (type, length, bytes) of every attribute of `var` (NC_GLOBAL for the file's).
std::map<std::string, std::tuple<nc_type, size_t, std::vector<char>>> attributes(int nc, int var) {
  int n = 0;
  ncOk(nc_inq_varnatts(nc, var, &n), "nc_inq_varnatts");
  std::map<std::string, std::tuple<nc_type, size_t, std::vector<char>>> out;
  for (int k = 0; k < n; ++k) {
    char name[NC_MAX_NAME + 1];
    ncOk(nc_inq_attname(nc, var, k, name), "nc_inq_attname");
    nc_type t;
    size_t len;
    auto bytes = attBytes(nc, var, name, t, len);
    out[name] = {t, len, std::move(bytes)};
  }
  return out;
}

std::vector<char> varBytes(const NcReader& r, const std::string& v) {
  const int id = r.varId(v);
  nc_type t;
  ncOk(nc_inq_vartype(r.id(), id, &t), "nc_inq_vartype");
  const size_t n = r.varSize(v);
  if (t == NC_STRING) {
    std::vector<char> out;
    for (const auto& s : r.strings(v)) out.insert(out.end(), s.c_str(), s.c_str() + s.size() + 1);
    return out;
  }
  size_t size = 0;
  ncOk(nc_inq_type(r.id(), t, nullptr, &size), "nc_inq_type");
  std::vector<char> out(n * size);
  if (n) ncOk(nc_get_var(r.id(), id, out.data()), "nc_get_var " + v);
  return out;
}

/// Every dimension, variable (type, dimensions, bytes) and attribute is identical, except the
/// global `history` (it carries the time stamp and the command line).
void expectBitwiseIdentical(const std::string& a, const std::string& b) {
  NcReader x(a), y(b);
  int ndx = 0, ndy = 0;
  ncOk(nc_inq_ndims(x.id(), &ndx), "nc_inq_ndims");
  ncOk(nc_inq_ndims(y.id(), &ndy), "nc_inq_ndims");
  ASSERT_EQ(ndx, ndy);
  for (int d = 0; d < ndx; ++d) {
    char name[NC_MAX_NAME + 1];
    size_t lx = 0;
    ncOk(nc_inq_dim(x.id(), d, name, &lx), "nc_inq_dim");
    EXPECT_EQ(y.dimLength(name), lx) << name;
  }
  ASSERT_EQ(x.varNames(), y.varNames());
  for (const auto& v : x.varNames()) {
    EXPECT_EQ(x.varType(v), y.varType(v)) << v;
    EXPECT_EQ(x.varDims(v), y.varDims(v)) << v;
    EXPECT_TRUE(varBytes(x, v) == varBytes(y, v)) << "variable " << v << " differs";
    EXPECT_TRUE(attributes(x.id(), x.varId(v)) == attributes(y.id(), y.varId(v)))
        << "attributes of " << v << " differ";
  }
  auto gx = attributes(x.id(), NC_GLOBAL), gy = attributes(y.id(), NC_GLOBAL);
  ASSERT_TRUE(gx.count("history") && gy.count("history"));  // time stamp + command line
  gx.erase("history");
  gy.erase("history");
  ASSERT_EQ(gx.size(), gy.size());
  for (const auto& [name, value] : gx) EXPECT_TRUE(gy.count(name) && gy[name] == value) << "global " << name;
}

// A realistic ensemble: the Herbig Ae rim with seeds on τ surfaces, Lagrangian cells, τ
// events, two grain sizes and two variants (one with radiation off).
const char* kEnsemble = R"(
[integrator]
t_end_days = 150.0
[output]
cadence_days = 5.0
title = "reproducibility"
[events]
tau_levels = [0.1, 1.0]
[[seeds]]
kind = "grid"
label = "layer"
rho_rstar = [44.5, 50.0]
tau = [0.1, 1.0]
n_rho = 4
n_tau = 3
cells = true
[[seeds]]
kind = "random"
rho_rstar = [45.0, 55.0]
tau = [0.05, 2.0]
n = 6
seed = 7
radius_um = [0.5, 2.0]
[[variants]]
name = "radial"
[[variants]]
name = "norad"
set = ["radiation.mode=\"off\""]
)";

TEST(Reproducibility, SameConfigurationGivesBitwiseIdenticalFilesApartFromHistory) {
  ScratchDir dir;
  writeText(dir.file("ens.toml"), kEnsemble);
  // Same configuration and output path (it is part of the dustflow_config attribute); the
  // second run also uses two threads.
  const Result a = sh(dir.path(), "run ens.toml -q -o out.nc");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  fs::rename(dir.file("out.nc"), dir.file("first.nc"));
  const Result b = sh(dir.path(), "run ens.toml -q -o out.nc --threads 2");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  expectBitwiseIdentical(dir.file("first.nc"), dir.file("out.nc"));
  // The comparison is sharp: another setting differs.
  fs::rename(dir.file("out.nc"), dir.file("second.nc"));
  const Result c = sh(dir.path(), "run ens.toml -q -o out.nc --set integrator.rtol=1e-7");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  NcReader x(dir.file("first.nc")), z(dir.file("out.nc"));
  EXPECT_FALSE(varBytes(x, "rho") == varBytes(z, "rho"));
  EXPECT_FALSE(attributes(x.id(), NC_GLOBAL)["dustflow_config"] ==
               attributes(z.id(), NC_GLOBAL)["dustflow_config"]);
}

// --- per-grain failures ------------------------------------------------------------------

// Two variants of the same grains: drag-free uniform gas (all fine), and stiff drag
// (μ = 10¹² / t0) with Adams from a Keplerian start, where every grain's step size collapses.
const char* kFailing = R"(
[disc]
model = "uniform"
[analytic]
mu_per_t0 = 0.01
[radiation]
mode = "off"
[integrator]
method = "adams"
t_end_days = 1.0
[output]
cadence_days = 0.1
[events]
r_min_rstar = 1
r_max_rstar = 1e6
max_z_over_rho = 10
tau_levels = []
[[grains]]
rho_rstar = 50
z_rstar = 1
velocity = "keplerian"
label = "first"
[[grains]]
rho_rstar = 60
z_rstar = -2
velocity = "keplerian"
label = "second"
[[variants]]
name = "fine"
[[variants]]
name = "stiff"
set = ["analytic.mu_per_t0=1e12"]
)";

TEST(GrainFailures, AreIsolatedRecordedWithTheLastGoodStateAndSummarised) {
  ScratchDir dir;
  writeText(dir.file("f.toml"), kFailing);
  const Result r = sh(dir.path(), "run f.toml -o f.nc");  // not quiet: the summary
  ASSERT_EQ(r.exit_code, 0) << r.output;  // a failing grain is a status, not an exit code
  EXPECT_NE(r.output.find("4 grains"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("reached_t_end: 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("solver_failure: 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first failures:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first (trajectory 2, solver_failure"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step size collapsed"), std::string::npos) << r.output;
  NcReader nc(dir.file("f.nc"));
  const auto status = nc.ints("status");
  ASSERT_EQ(status, (std::vector<int>{0, 0, 5, 5}));
  const auto msg = nc.strings("status_message");
  EXPECT_TRUE(msg[0].empty());
  EXPECT_NE(msg[2].find("step size collapsed"), std::string::npos) << msg[2];
  EXPECT_FALSE(msg[3].empty());
  // The last sample of a failed grain is its last good state, at its end time.
  const auto rows = nc.ints("rowSize");
  const auto time = nc.doubles("time"), rho = nc.doubles("rho"), z = nc.doubles("z");
  const auto end = nc.doubles("end_time");
  size_t last = 0;
  for (int i = 0; i < 4; ++i) {
    last += rows[i];
    ASSERT_GE(rows[i], 1);
    EXPECT_DOUBLE_EQ(time[last - 1], end[i]) << i;
    EXPECT_TRUE(std::isfinite(rho[last - 1]) && std::isfinite(z[last - 1])) << i;
  }
  EXPECT_LT(end[2], 1e-6);
  EXPECT_NEAR(rho[rows[0] + rows[1] + rows[2] - 1], 50.0, 1e-6);  // it failed where it started
}

// --- write errors ----------------------------------------------------------------------------

// Fast (analytic environment), 16 grains with 601 samples each: a ~0.7 MB journal.
const char* kWriter = R"(
[disc]
model = "uniform"
[analytic]
mu_per_t0 = 0.01
[radiation]
mode = "off"
[integrator]
t_end_days = 600.0
[events]
r_min_rstar = 1
r_max_rstar = 1e6
max_z_over_rho = 10
tau_levels = []
[[seeds]]
kind = "grid"
rho_rstar = [45.0, 60.0]
z_rstar = [0.0, 3.0]
n_rho = 4
n_z = 4
[output]
cadence_days = 1.0
)";

class WriteErrors : public ::testing::Test {
 protected:
  ScratchDir dir;
  void SetUp() override {
    writeText(dir.file("w.toml"), kWriter);
    // The reference is written under the same name as the runs it is compared with (the
    // output path is part of the dustflow_config attribute).
    const Result r = sh(dir.path(), "run w.toml -q -o out.nc");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    fs::rename(dir.file("out.nc"), dir.file("ref.nc"));
  }
  /// No file under the final name, no temporary; returns whether a journal is left.
  bool expectNoFinalFile(const std::string& out, const std::string& where) {
    EXPECT_FALSE(fs::exists(where + "/" + out)) << out;
    bool journal = false;
    for (const auto& e : fs::directory_iterator(where)) {
      const std::string name = e.path().filename().string();
      EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
      journal = journal || name.rfind(out + ".journal", 0) == 0;
    }
    return journal;
  }
};

// ulimit -f (dash counts 512-byte blocks, bash 1024): 32-64 kB, far below the journal.
TEST_F(WriteErrors, JournalHittingTheFileSizeLimitIsAClearErrorAndResumable) {
  const Result r = sh(dir.path(), "run w.toml -q -o out.nc", "ulimit -f 64;");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // not killed by SIGXFSZ (153), not bad input (2)
  EXPECT_NE(r.output.find("out.nc.journal"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot append to the journal (disk full?): File too large"),
            std::string::npos) << r.output;
  EXPECT_TRUE(expectNoFinalFile("out.nc", dir.path()));  // the journal is the "incomplete" mark
  // The torn last record is dropped, and the resumed file is the uninterrupted run's.
  const Result again = sh(dir.path(), "run w.toml -q -o out.nc --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  expectBitwiseIdentical(dir.file("ref.nc"), dir.file("out.nc"));
  EXPECT_FALSE(fs::exists(dir.file("out.nc.journal")));
}

// A 2 MB title makes the final file (title and dustflow_config attributes) far larger than
// the journal: the journal is complete, the final netCDF hits the limit.
TEST_F(WriteErrors, FinalFileHittingTheLimitKeepsTheOldFileAndTheJournal) {
  // 13 samples per grain: a 16 kB journal.
  const std::string sparse = " --set output.cadence_days=50";
  ASSERT_EQ(sh(dir.path(), "run w.toml -q -o ref50.nc" + sparse).exit_code, 0);
  const std::string title(2 << 20, 'x');
  std::ofstream(dir.file("w.toml"), std::ios::app) << "title = \"" << title << "\"\n";
  fs::copy_file(dir.file("ref.nc"), dir.file("out.nc"));
  const std::string before = readAll(dir.file("out.nc"));
  const Result r = sh(dir.path(), "run w.toml -q -o out.nc --force" + sparse, "ulimit -f 1000;");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write out.nc: netCDF"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no output file was written"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  // The existing file is untouched (--force replaces it only by a complete file) ...
  EXPECT_EQ(readAll(dir.file("out.nc")), before);
  bool journal = false, tmp = false;
  for (const auto& e : dir.entries()) {
    journal = journal || e == "out.nc.journal";
    tmp = tmp || e.find(".tmp") != std::string::npos;
  }
  EXPECT_TRUE(journal);
  EXPECT_FALSE(tmp);
  // ... and without the limit the run completes from the journal alone.
  const Result again = sh(dir.path(), "run w.toml -o out.nc --force --resume" + sparse);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("16 grains (16 resumed)"), std::string::npos) << again.output;
  NcReader a(dir.file("ref50.nc")), b(dir.file("out.nc"));
  EXPECT_TRUE(varBytes(a, "rho") == varBytes(b, "rho"));
  EXPECT_EQ(b.text("", "title").size(), title.size());
}

// A real full file system: a 512 kB tmpfs (needs root and mount(2); skipped otherwise).
class FullDisc : public WriteErrors {
 protected:
  std::string mnt;
  bool mounted = false;
  void SetUp() override {
    WriteErrors::SetUp();
    mnt = dir.file("tmpfs");
    fs::create_directories(mnt);
    mounted = ::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=512k") == 0;
  }
  void TearDown() override {
    if (mounted) ::umount2(mnt.c_str(), MNT_DETACH);
  }
};

TEST_F(FullDisc, JournalOnAFullDiscIsAClearError) {
  if (!mounted) GTEST_SKIP() << "cannot mount a tmpfs here (not root?): " << std::strerror(errno);
  const Result r = sh(dir.path(), "run w.toml -q -o tmpfs/out.nc");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("journal"), std::string::npos) << r.output;
  EXPECT_TRUE(expectNoFinalFile("out.nc", mnt));
}

TEST_F(FullDisc, FinalFileOnAFullDiscLeavesNoFile) {
  if (!mounted) GTEST_SKIP() << "cannot mount a tmpfs here (not root?): " << std::strerror(errno);
  // 4 grains: a ~0.2 MB journal fits; the final file with a 0.4 MB title does not.
  std::string text = kWriter;
  text.replace(text.find("n_z = 4"), 7, "n_z = 1");
  writeText(dir.file("w.toml"), text + "title = \"" + std::string(400 << 10, 't') + "\"\n");
  const Result r = sh(dir.path(), "run w.toml -q -o tmpfs/out.nc");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no output file was written"), std::string::npos) << r.output;
  EXPECT_TRUE(expectNoFinalFile("out.nc", mnt));  // the journal stays for --resume
}

// --- soak (small CI version of scripts/soak.sh) ------------------------------------------

// scripts/soak.sh runs 6 x (3 x 500 + 167) = 10 002 grains; here 6 x (3 x 12 + 4) = 240.
TEST(Soak, MixedStatusesAddUp) {
  ScratchDir dir;
  std::string text = readAll(sourceDir() + "/scripts/soak.toml.in");
  ASSERT_FALSE(text.empty()) << "scripts/soak.toml.in missing";
  text = std::regex_replace(text, std::regex("@N_MIX@"), "12");
  text = std::regex_replace(text, std::regex("@N_KEP@"), "4");
  writeText(dir.file("soak.toml"), text);
  const Result r = sh(dir.path(), "run soak.toml -o soak.nc --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  NcReader nc(dir.file("soak.nc"));
  EXPECT_EQ(nc.dimLength("trajectory"), 240u);
  const auto status = nc.ints("status");
  std::map<int, int> count;
  for (int s : status) ++count[s];
  const size_t total = nc.dimLength("trajectory");
  EXPECT_EQ(total, status.size());
  int sum = 0;
  for (const auto& [s, n] : count) sum += n;
  EXPECT_EQ(static_cast<size_t>(sum), total);
  for (int s : {0, 1, 2, 3, 4, 5, 6}) EXPECT_GT(count[s], 0) << "no grain with status " << s;
  // The summary printed at the end gives the same counts.
  const char* names[] = {"reached_t_end", "escaped_outward", "accreted_inward", "left_domain_vertically",
                         "max_steps", "solver_failure", "stopped_at_tau"};
  for (int s = 0; s < 7; ++s)
    EXPECT_NE(r.output.find(std::string(names[s]) + ": " + std::to_string(count[s]) + "\n"),
              std::string::npos) << names[s] << "\n" << r.output;
  EXPECT_NE(r.output.find(std::to_string(total) + " grains (0 resumed)"), std::string::npos) << r.output;
  const auto rows = nc.ints("rowSize");
  long obs = 0;
  for (int n : rows) obs += n;
  EXPECT_EQ(static_cast<size_t>(obs), nc.dimLength("obs"));
}

// A radiation-field file cut short (a copy that stopped) stops the run as "truncated", naming
// the file, in netCDF-4 as `radfield` writes it and in netCDF-3 classic (nccopy -k classic).
const char* kTinyField = R"(
[[grains]]
rho_rstar = 46.0
tau = 0.1
[integrator]
t_end_days = 2.0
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

TEST(TruncatedInputs, ACutFieldFileStopsTheRunAsTruncated) {
  ScratchDir dir;
  const std::string d = dir.path().string();
  writeText(dir.file("rf.toml"), kTinyField);
  ASSERT_EQ(sh(d, "radfield rf.toml -o field4.nc -q").exit_code, 0);
  ASSERT_EQ(runCaptured("cd " + shellQuote(d) + " && nccopy -k classic field4.nc field3.nc")
                .exit_code, 0);
  const std::string use = " --set radiation.mode='\"field\"' --set radiation.field_file=";
  for (const std::string kind : {"field4.nc", "field3.nc"}) {
    SCOPED_TRACE(kind);
    const Result whole = sh(d, "run rf.toml -q -o whole.nc --force" + use + "'\"" + kind + "\"'");
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    fs::copy_file(dir.file(kind), dir.file("cut.nc"), fs::copy_options::overwrite_existing);
    fs::resize_file(dir.file("cut.nc"), fs::file_size(dir.file(kind)) * 4 / 5);
    const Result r = sh(d, "run rf.toml -q -o out.nc" + use + "'\"cut.nc\"'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("cut.nc"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.file("out.nc")));
  }
}

// Standard output is an output: every command that prints to it ends with exit 1 and a message
// when the write fails, on a full disk (/dev/full) as through a closed pipe.
TEST(StandardOutput, AFailedWriteIsExit1WithAMessageForEveryCommandThatPrints) {
  ScratchDir dir;
  const std::string d = dir.path().string();
  writeText(dir.file("g.toml"), kGrain);
  const std::string lnk = shellQuote(opticalDataFile("ol-mg40-Dorschner1995.lnk"));
  const std::vector<std::string> commands = {
      "check g.toml", "check --keys", "check --keys --format json",
      "optics --lnk " + lnk + " --radius-um 1", "--help", "run --help", "--version",
      "completion", "plot --help"};
  for (const std::string& c : commands) {
    SCOPED_TRACE(c);
    const Result ok = sh(d, c + " > /dev/null");
    ASSERT_EQ(ok.exit_code, 0) << ok.output;
    const Result full = sh(d, c + " > /dev/full");
    EXPECT_EQ(full.exit_code, 1) << full.output;
    EXPECT_NE(full.output.find("cannot write to standard output: No space left on device"),
              std::string::npos)
        << full.output;
    const std::string pipe = "set -o pipefail; cd " + shellQuote(d) + " && (sleep 0.3; exec " +
                             shellQuote(binary()) + " " + c + ") | head -c 0";
    const Result closed = runCaptured("bash -c " + shellQuote(pipe));
    EXPECT_EQ(closed.exit_code, 1) << closed.output;
    EXPECT_NE(closed.output.find("cannot write to standard output"), std::string::npos)
        << closed.output;
  }
}

}  // namespace
}  // namespace dustflow::test
