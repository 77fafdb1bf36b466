#include "dustflow/io/journal_index.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "dustflow/io/trajectory_journal.h"

namespace dustflow {

std::vector<std::string> journalFiles(const std::string& output) {
  namespace fs = std::filesystem;
  const fs::path out(output);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const std::string prefix = out.filename().string() + ".journal";
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;  // also a folder that cannot be examined
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    // Spelled as the writer spells it (out + ".journal..."): "out.nc.journal", not
    // "./out.nc.journal", or a resume with a bare -o name recreated (emptied) the journal.
    if (name.rfind(prefix, 0) == 0) files.push_back((out.parent_path() / name).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string journalPath(const std::string& output, int rank, int n_ranks) {
  return output + ".journal" + (n_ranks > 1 ? ".r" + std::to_string(rank) : "");
}

JournalIndex::JournalIndex(const std::vector<std::string>& files, const std::string& stamp) {
  for (const auto& f : files) {
    for (const JournalEntry& e : scanJournal(f, stamp).entries)
      index_.emplace(e.id, JournalLocation{f, e.offset, e.n_samples, e.n_events});
  }
}

void JournalIndex::requireComplete(int n_trajectories, const std::string& output) const {
  for (int id = 0; id < n_trajectories; ++id) {
    if (!index_.count(id))
      throw std::runtime_error("the journals of " + output + " lack grain " + std::to_string(id) +
                               ": the run is incomplete; complete it with --resume");
  }
}

std::uint64_t JournalIndex::samples(int n_trajectories) const {
  std::uint64_t n = 0;
  for (const auto& [id, loc] : index_)
    if (id < n_trajectories) n += loc.n_samples;
  return n;
}

std::uint64_t JournalIndex::events(int n_trajectories) const {
  std::uint64_t n = 0;
  for (const auto& [id, loc] : index_)
    if (id < n_trajectories) n += loc.n_events;
  return n;
}

Trajectory JournalIndex::read(int id) const {
  const JournalLocation& loc = index_.at(id);
  return readJournalRecord(loc.file, loc.offset);
}

JournalResume scanForResume(const std::string& output, const std::string& journal,
                            const std::string& stamp) {
  JournalResume r;
  for (const auto& f : journalFiles(output)) {
    const JournalScan scan = scanJournal(f, stamp);
    for (const auto& e : scan.entries) r.done.insert(e.id);
    if (f == journal) {
      r.exists = true;
      r.valid_bytes = scan.valid_bytes;
    }
  }
  return r;
}

}  // namespace dustflow
