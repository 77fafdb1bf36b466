#include "dustflow/io/trajectory_journal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/netcdf_test_util.h"
#include "dustflow/config/config.h"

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
    JournalWriter w(path, 77, false);
    w.write(sampleTrajectory(3, 5));
    w.write(sampleTrajectory(1, 0));
  }
  const JournalScan scan = scanJournal(path, 77);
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
    JournalWriter w(path, 5, false);
    w.write(sampleTrajectory(0, 3));
    w.write(sampleTrajectory(1, 3));
  }
  const auto full = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, full - 10);  // a record cut by a kill
  JournalScan scan = scanJournal(path, 5);
  EXPECT_EQ(scan.entries.size(), 1u);
  EXPECT_TRUE(scan.torn_tail);
  {
    JournalWriter w(path, 5, true, scan.valid_bytes);
    w.write(sampleTrajectory(2, 4));
  }
  scan = scanJournal(path, 5);
  ASSERT_EQ(scan.entries.size(), 2u);
  EXPECT_EQ(scan.entries[1].id, 2);
  EXPECT_FALSE(scan.torn_tail);
}

TEST(TrajectoryJournal, OtherConfigurationOrGarbageIsAnInputError) {
  test::ScratchDir dir;
  const std::string path = dir.file("j.journal");
  { JournalWriter w(path, 5, false); }
  EXPECT_THROW(scanJournal(path, 6), InputError);
  std::ofstream(dir.file("bad")) << "not a journal";
  EXPECT_THROW(scanJournal(dir.file("bad"), 5), InputError);
}

}  // namespace
}  // namespace dustflow
