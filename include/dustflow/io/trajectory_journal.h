#pragma once
// The run journal: completed trajectories appended to "<output>.journal[.rN]" as they finish,
// so that a killed run (even by SIGKILL) loses only the grains in flight and
// `dustflow run --resume` completes the rest. Binary, native byte order, one checksummed
// record per trajectory after a header holding the run's stamp: the effective configuration
// and the size and digest of every file the run reads (run_driver.cpp runStamp), so that a
// resume that would continue a different run is refused, naming what changed.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "dustflow/core/trajectory.h"

namespace dustflow {

/// FNV-1a 64-bit hash (of the effective configuration text).
std::uint64_t fnv1a64(const std::string& text);

class JournalWriter {
 public:
  /// Creates `path` (header with `stamp`), or with `append` reopens an existing journal after
  /// truncating it to `valid_bytes` (dropping a torn last record).
  JournalWriter(const std::string& path, const std::string& stamp, bool append,
                std::uint64_t valid_bytes = 0);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  /// Appends one record and flushes it to the kernel (it survives the process being killed).
  void write(const Trajectory& t);
  /// fsync to the disk.
  void sync();
  /// Closes and deletes the journal (a run that failed before completing any grain).
  void discard();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

struct JournalEntry {
  int id = 0;
  std::uint64_t offset = 0;   // of the record's payload
  std::uint64_t n_samples = 0, n_events = 0;
};

struct JournalScan {
  std::vector<JournalEntry> entries;  // complete, checksummed records in file order
  std::uint64_t valid_bytes = 0;      // length of the valid prefix
  bool torn_tail = false;             // a partial last record was found (and is ignored)
};

/// Reads the journal's records. Throws InputError if the file is not a dustflow journal or was
/// written with another stamp (another configuration, or an input file that changed since),
/// naming the first difference.
JournalScan scanJournal(const std::string& path, const std::string& stamp);

/// The lines of a stamp that record the files a run reads: "#input FILE: <size> bytes, digest
/// <hex>" for each of `files` (core/input_file.h fileStamp), sorted, each once.
std::string inputsStamp(std::vector<std::string> files);

/// What the journal's header keeps of `stamp`: its input-file lines as they are, and a 64-bit
/// digest of each other line (a configuration with a 2 MB title keeps a small journal).
std::string recordedStamp(const std::string& stamp);

/// What differs between the stamp a journal recorded (`was`, from recordedStamp) and a run's
/// (`now`): an input file that changed, appeared or went ("FILE changed since the journal was
/// written: ..."), else the first configuration line of `now` that differs. Empty when none.
std::string stampDifference(const std::string& was, const std::string& now);

/// Reads the trajectory whose payload starts at `offset`.
Trajectory readJournalRecord(const std::string& path, std::uint64_t offset);

}  // namespace dustflow
