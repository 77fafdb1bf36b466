#include "dustflow/io/trajectory_journal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/netcdf_test_util.h"
#include "dustflow/config/config.h"
#include "dustflow/core/input_file.h"

namespace dustflow {
namespace {

Trajectory sampleTrajectory(int id, int n) {
  Trajectory t;
  t.id = id;
  t.variant = id % 2;
  t.label = "g" + std::to_string(id);
  t.radius_um = 2.0;
  t.density_kg_m3 = 3000;
  t.q_star = 2.2;
  t.beta0 = 3.3;
  t.y0 = {45, 0.1, 2, 1e-3, 3e-3, -1e-4};
  for (int k = 0; k < n; ++k) {
    Sample s;
    s.t = k * 0.5;
    s.y = {45.0 + k, 0.1 * k, 2.0, 1e-3, 3e-3, -1e-4 * k};
    s.tau = 0.1 * k;
    s.stokes = 1e-3;
    s.temperature_k = 1200.0 + k;
    s.method = k % 2 ? Method::Bdf : Method::Adams;
    t.samples.push_back(s);
  }
  Event e;
  e.t = 0.25;
  e.kind = kEventTauBase;
  e.direction = -1;
  e.tau_level = 0.1;
  t.events.push_back(e);
  t.status = GrainStatus::EscapedOutward;
  t.message = "msg";
  t.t_end = n * 0.5;
  t.counters.steps = 42;
  t.counters.switches = 3;
  t.counters.bdf_steps = 17;
  t.residence.above_temperature = {4.5, 1.25};
  t.residence.exposed = 2.75;
  return t;
}

TEST(TrajectoryJournal, RoundTripsEveryField) {
  test::ScratchDir dir;
  const std::string path = dir.file("j.journal");
  {
    JournalWriter w(path, "a = 1\n", false);
    w.write(sampleTrajectory(3, 5));
    w.write(sampleTrajectory(1, 0));
  }
  const JournalScan scan = scanJournal(path, "a = 1\n");
  ASSERT_EQ(scan.entries.size(), 2u);
  EXPECT_FALSE(scan.torn_tail);
  EXPECT_EQ(scan.entries[0].id, 3);
  EXPECT_EQ(scan.entries[0].n_samples, 5u);
  EXPECT_EQ(scan.entries[0].n_events, 1u);
  const Trajectory a = sampleTrajectory(3, 5), b = readJournalRecord(path, scan.entries[0].offset);
  EXPECT_EQ(b.label, a.label);
  EXPECT_EQ(b.variant, a.variant);
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.message, a.message);
  EXPECT_EQ(b.counters.switches, 3);
  EXPECT_EQ(b.counters.bdf_steps, 17);
  ASSERT_EQ(b.samples.size(), 5u);
  EXPECT_EQ(b.samples[3].y, a.samples[3].y);
  EXPECT_EQ(b.samples[3].method, Method::Bdf);
  EXPECT_EQ(b.samples[3].temperature_k, 1203.0);
  EXPECT_EQ(b.residence.above_temperature, a.residence.above_temperature);
  EXPECT_EQ(b.residence.exposed, 2.75);
  EXPECT_EQ(b.events[0].direction, -1);
}

TEST(TrajectoryJournal, TornTailIsDroppedAndAppendingResumes) {
  test::ScratchDir dir;
  const std::string path = dir.file("j.journal");
  {
    JournalWriter w(path, "a = 5\n", false);
    w.write(sampleTrajectory(0, 3));
    w.write(sampleTrajectory(1, 3));
  }
  const auto full = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, full - 10);  // a record cut by a kill
  JournalScan scan = scanJournal(path, "a = 5\n");
  EXPECT_EQ(scan.entries.size(), 1u);
  EXPECT_TRUE(scan.torn_tail);
  {
    JournalWriter w(path, "a = 5\n", true, scan.valid_bytes);
    w.write(sampleTrajectory(2, 4));
  }
  scan = scanJournal(path, "a = 5\n");
  ASSERT_EQ(scan.entries.size(), 2u);
  EXPECT_EQ(scan.entries[1].id, 2);
  EXPECT_FALSE(scan.torn_tail);
}

TEST(TrajectoryJournal, OtherConfigurationOrGarbageIsAnInputError) {
  test::ScratchDir dir;
  const std::string path = dir.file("j.journal");
  { JournalWriter w(path, "a = 5\n", false); }
  EXPECT_THROW(scanJournal(path, "a = 6\n"), InputError);
  std::ofstream(dir.file("bad")) << "not a journal";
  EXPECT_THROW(scanJournal(dir.file("bad"), "a = 5\n"), InputError);
}

/// The message of the InputError that scanning `path` with `stamp` throws ("" if none).
std::string scanError(const std::string& path, const std::string& stamp) {
  try {
    scanJournal(path, stamp);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryJournal, AChangedInputFileIsNamed) {
  test::ScratchDir dir;
  const std::string table = dir.file("olivine.lnk"), path = dir.file("j.journal");
  std::ofstream(table) << "0.5 1.6 0.01\n";
  const std::string before = "a = 5\n" + inputsStamp({table, table});
  { JournalWriter w(path, before, false); }
  EXPECT_EQ(scanError(path, before), "");
  std::ofstream(table, std::ios::app) << "1.0 1.7 0.02\n";  // the table was extended
  const std::string after = "a = 5\n" + inputsStamp({table});
  const std::string message = scanError(path, after);
  EXPECT_NE(message.find(table + " changed since the journal was written (was 13 bytes"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("now 26 bytes"), std::string::npos) << message;
  const std::string other = dir.file("field.nc");
  std::ofstream(other) << "x";
  EXPECT_NE(scanError(path, before + inputsStamp({other})).find("the run now reads " + other),
            std::string::npos);
  EXPECT_NE(scanError(path, "a = 5\n").find("the run no longer reads " + table), std::string::npos);
}

TEST(TrajectoryJournal, AChangedConfigurationLineIsNamed) {
  test::ScratchDir dir;
  const std::string path = dir.file("j.journal");
  { JournalWriter w(path, "[integrator]\nrtol = 1e-8\nt_end_days = 900\n", false); }
  const std::string message = scanError(path, "[integrator]\nrtol = 1e-8\nt_end_days = 1200\n");
  EXPECT_NE(message.find("differs at 't_end_days = 1200' (the journal's run had another line"),
            std::string::npos)
      << message;
  // The header keeps a digest of each configuration line, not the line: a 2 MB title costs
  // 17 bytes.
  const std::string title = "title = \"" + std::string(2u << 20, 'x') + "\"\n";
  { JournalWriter w(path, title, false); }
  EXPECT_LT(std::filesystem::file_size(path), 100u);
  EXPECT_EQ(scanError(path, title), "");
}

TEST(TrajectoryJournal, TheSameContentGivesTheSameStampAndOneByteChangesIt) {
  test::ScratchDir dir;
  const std::string a = dir.file("a"), b = dir.file("b");
  std::ofstream(a) << std::string(3u << 20, 'x');  // three read blocks
  std::ofstream(b) << std::string(3u << 20, 'x');
  EXPECT_EQ(fileStamp(a), fileStamp(b));
  EXPECT_EQ(fileStamp(a).rfind("3145728 bytes, digest ", 0), 0u) << fileStamp(a);
  {
    std::fstream f(b, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp((2u << 20) + 17);
    f.put('y');
  }
  EXPECT_NE(fileStamp(a), fileStamp(b));
  EXPECT_EQ(fileStamp(dir.file("missing")), "not a readable regular file");
  EXPECT_EQ(fileStamp(dir.path().string()), "not a readable regular file");
}

TEST(TrajectoryJournal, AJournalOfTheFormerFormatIsNamedAsSuch) {
  test::ScratchDir dir;
  const std::string path = dir.file("old.journal");
  std::ofstream(path, std::ios::binary) << "DFJOURNAL04\n" << std::string(8, '\0');
  EXPECT_NE(scanError(path, "a\n").find("a journal of an earlier dustflow version"),
            std::string::npos);
}

}  // namespace
}  // namespace dustflow
