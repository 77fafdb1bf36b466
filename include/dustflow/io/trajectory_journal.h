#pragma once
// The run journal: completed trajectories appended to "<output>.journal[.rN]" as they finish,
// so that a killed run (even by SIGKILL) loses only the grains in flight and
// `dustflow run --resume` completes the rest. Binary, native byte order, one checksummed
// record per trajectory after a header holding a hash of the effective configuration.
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
  /// Creates `path` (header with `config_hash`), or with `append` reopens an existing journal
  /// after truncating it to `valid_bytes` (dropping a torn last record).
  JournalWriter(const std::string& path, std::uint64_t config_hash, bool append,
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
/// written for a different configuration (hash mismatch).
JournalScan scanJournal(const std::string& path, std::uint64_t config_hash);

/// Reads the trajectory whose payload starts at `offset`.
Trajectory readJournalRecord(const std::string& path, std::uint64_t offset);

}  // namespace dustflow
