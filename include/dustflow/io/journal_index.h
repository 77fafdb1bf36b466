#pragma once
// The journals of one output read back: which files belong to it, where each completed
// trajectory's record lies, and what a resumed run finds already done. The final file is
// assembled from these records in trajectory order (docs/reliability.md).
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dustflow/core/trajectory.h"

namespace dustflow {

/// The journals of `output` ("<output>.journal", "<output>.journal.rN"), sorted by name and
/// spelled as the writer spells them (output + ".journal..."). Empty when the folder is absent
/// or cannot be examined.
std::vector<std::string> journalFiles(const std::string& output);

/// The journal of one rank: "<output>.journal", with more than one rank "<output>.journal.r<rank>".
std::string journalPath(const std::string& output, int rank, int n_ranks);

/// Where one completed trajectory's record lies.
struct JournalLocation {
  std::string file;
  std::uint64_t offset = 0, n_samples = 0, n_events = 0;
};

/// Every complete record of a set of journals, the first occurrence of each trajectory id.
class JournalIndex {
 public:
  JournalIndex(const std::vector<std::string>& files, const std::string& stamp);
  /// Throws std::runtime_error naming `output` and the first id in [0, n_trajectories) that no
  /// journal holds (the run is incomplete).
  void requireComplete(int n_trajectories, const std::string& output) const;
  /// Samples and events of the trajectories [0, n_trajectories): the file's obs and event lengths.
  std::uint64_t samples(int n_trajectories) const;
  std::uint64_t events(int n_trajectories) const;
  /// The record of trajectory `id` (it must be in the index).
  Trajectory read(int id) const;

 private:
  std::map<int, JournalLocation> index_;
};

/// What a resumed run finds: the trajectories already in the journals of the output, and
/// whether this rank's journal exists with how many of its bytes end at a complete record.
struct JournalResume {
  std::set<int> done;
  std::uint64_t valid_bytes = 0;
  bool exists = false;
};

/// Scans every journal of `output` for a resume; `journal` is this rank's journal path.
JournalResume scanForResume(const std::string& output, const std::string& journal,
                            const std::string& stamp);

}  // namespace dustflow
