#include "dustflow/cli/run_driver.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <new>
#include <set>
#include <sstream>

#include "dustflow/cli/output_policy.h"
#include "dustflow/cli/progress.h"
#include "dustflow/config/config.h"
#include "dustflow/core/interrupt.h"
#include "dustflow/engine/coverage_warnings.h"
#include "dustflow/engine/lagrangian_cells.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/io/trajectory_journal.h"
#include "dustflow/io/trajectory_writer.h"

namespace dustflow {

namespace {

/// One variant of the run, with its own configuration and environment.
struct VariantRun {
  std::string name;
  Config config;
  Environment env;
  std::vector<PreparedGrain> grains;
  int first_id = 0;                   // global trajectory index of its first grain
  std::vector<std::string> warnings;  // setupWarnings (printed before the integration)
};

std::string variantPrefix(const std::string& name) {
  return name.empty() ? "" : "variant \"" + name + "\": ";
}

/// The grains that left each variant's field table (counted from the completed records).
std::vector<std::string> exitWarnings(const std::vector<VariantRun>& runs,
                                      const std::vector<FieldExitCounter>& exits) {
  std::vector<std::string> out;
  for (size_t v = 0; v < exits.size(); ++v) {
    const std::string w = exits[v].warning();
    if (!w.empty()) out.push_back(variantPrefix(runs[v].name) + w);
  }
  return out;
}

/// One counter per variant that has a field table (an empty vector when none has).
std::vector<FieldExitCounter> fieldExitCounters(const std::vector<VariantRun>& runs) {
  std::vector<FieldExitCounter> counters;
  bool any = false;
  for (const auto& r : runs) {
    FieldExtent e;
    if (r.env.fields) {
      e = fieldExtent(r.env.fields->greyField());
      any = true;
    } else {
      e = {0.0, std::numeric_limits<double>::infinity(), 0.0};  // everything is inside
    }
    counters.emplace_back(e);
  }
  if (!any) counters.clear();
  return counters;
}

std::vector<VariantRun> prepareVariants(const Config& base, const CommandOptions& opt,
                                        const UnitSystem& units) {
  std::vector<VariantRun> runs;
  std::vector<VariantConfig> variants = base.variants;
  if (variants.empty()) variants.push_back({"", {}});
  int next_id = 0;
  for (size_t v = 0; v < variants.size(); ++v) {
    VariantRun run;
    run.name = variants[v].name;
    std::vector<std::string> overrides = opt.overrides;
    overrides.insert(overrides.end(), variants[v].overrides.begin(), variants[v].overrides.end());
    run.config = variants[v].overrides.empty() ? base : loadConfig(opt.config_path, overrides);
    run.config.output.path = base.output.path;
    if (run.config.analysis.temperature_levels_k != base.analysis.temperature_levels_k)
      throw InputError(base.source_path + ": [[variants]] \"" + run.name +
                       "\" changes analysis.temperature_levels_k: every variant must use the "
                       "same levels (one output variable per level)");
    run.env = buildEnvironment(run.config);
    run.grains = prepareGrains(run.config, units, run.env);
    const std::string note = fieldWeightingNote(run.grains);
    if (!note.empty() && !opt.quiet) std::cerr << "dustflow: note: " << note << "\n";
    run.warnings = setupWarnings(run.config, run.env, run.grains);
    for (const std::string& w : run.warnings)
      if (!opt.quiet) std::cerr << "dustflow: warning: " << variantPrefix(run.name) << w << "\n";
    run.first_id = next_id;
    for (auto& g : run.grains) {
      g.trajectory.id += next_id;
      g.trajectory.variant = static_cast<int>(v);
    }
    next_id += static_cast<int>(run.grains.size());
    runs.push_back(std::move(run));
  }
  return runs;
}

std::string runHash(const std::vector<VariantRun>& runs) {
  std::string text;
  for (const auto& r : runs) text += effectiveToml(r.config) + "\n#variant " + r.name + "\n";
  return text;
}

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

struct Located {
  std::string file;
  std::uint64_t offset, n_samples, n_events;
};

/// Every complete record of every journal, first occurrence of each id.
std::map<int, Located> indexJournals(const std::vector<std::string>& files, std::uint64_t hash) {
  std::map<int, Located> index;
  for (const auto& f : files) {
    for (const JournalEntry& e : scanJournal(f, hash).entries)
      index.emplace(e.id, Located{f, e.offset, e.n_samples, e.n_events});
  }
  return index;
}

CellTable buildCells(const std::vector<VariantRun>& runs, const std::map<int, Located>& index,
                     const UnitSystem& units) {
  CellTable cells;
  const Config& c = runs.front().config;
  const double cadence = c.output.cadence_days;
  const long n_times = static_cast<long>(std::floor(c.integrator.t_end_days / cadence + 1e-9)) + 1;
  for (long k = 0; k < n_times; ++k) cells.time_days.push_back(k * cadence);
  std::map<int, std::vector<Point2>> paths;  // corner grains only: (ϱ, z) per time index
  auto pathOf = [&](int id) -> const std::vector<Point2>& {
    auto it = paths.find(id);
    if (it != paths.end()) return it->second;
    const Located& loc = index.at(id);
    const Trajectory t = readJournalRecord(loc.file, loc.offset);
    std::vector<Point2> p;
    for (const Sample& s : t.samples) {
      const double days = units.scaledToDays(s.t);
      const long k = std::lround(days / cadence);
      if (k != static_cast<long>(p.size()) || std::abs(days - k * cadence) > 1e-6 * cadence) break;
      p.push_back({s.y[kRho], s.y[kZ]});
    }
    return paths.emplace(id, std::move(p)).first->second;
  };
  for (const auto& run : runs) {
    for (const auto& corner : run.config.cells) {
      std::array<int, 4> ids;
      for (int q = 0; q < 4; ++q) ids[q] = run.first_id + corner[q];
      cells.corners.push_back(ids);
      std::array<const std::vector<Point2>*, 4> p;
      for (int q = 0; q < 4; ++q) p[q] = &pathOf(ids[q]);
      const double v0 = ringVolume({(*p[0])[0], (*p[1])[0], (*p[2])[0], (*p[3])[0]});
      cells.volume0_rstar3.push_back(v0);
      for (long k = 0; k < n_times; ++k) {
        bool alive = true;
        for (int q = 0; q < 4; ++q) alive = alive && k < static_cast<long>(p[q]->size());
        cells.volume_ratio.push_back(
            alive ? ringVolume({(*p[0])[k], (*p[1])[k], (*p[2])[k], (*p[3])[k]}) / v0
                  : std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  return cells;
}

/// Writes the final file from the journals in trajectory order; returns status counts and
/// (in `failures`) the first three messages of each of solver_failure and max_steps, and (in
/// `warnings`) the grains that left the field table. The file's `warnings` attribute holds
/// these and each variant's set-up warnings.
std::map<std::string, int> assemble(const std::vector<VariantRun>& runs, const CommandOptions& opt,
                                    const UnitSystem& units, std::uint64_t hash, int total,
                                    std::vector<std::string>& failures,
                                    std::vector<std::string>& warnings) {
  const std::string& out = runs.front().config.output.path;
  const auto index = indexJournals(journalFiles(out), hash);
  for (int id = 0; id < total; ++id) {
    if (!index.count(id))
      throw std::runtime_error("the journals of " + out + " lack grain " + std::to_string(id) +
                               ": the run is incomplete; complete it with --resume");
  }
  std::uint64_t n_obs = 0, n_events = 0;
  for (const auto& [id, loc] : index) {
    if (id >= total) continue;
    n_obs += loc.n_samples;
    n_events += loc.n_events;
  }
  TrajectoryFileInfo info = fileInfoFor(runs.front().config, opt);
  if (runs.size() > 1 || !runs.front().name.empty())
    for (const auto& r : runs) info.variant_names.push_back(r.name);
  bool any_cells = false;
  for (const auto& r : runs) any_cells = any_cells || !r.config.cells.empty();
  CellTable cells;
  if (any_cells) {
    cells = buildCells(runs, index, units);
    info.cells = &cells;
  }
  std::map<std::string, int> counts;
  TrajectoryFileWriter writer(out, total, n_obs, n_events, units, info);
  std::vector<FieldExitCounter> exits = fieldExitCounters(runs);
  std::vector<Trajectory> batch;
  for (int id = 0; id < total; ++id) {
    const Located& loc = index.at(id);
    batch.push_back(readJournalRecord(loc.file, loc.offset));
    const Trajectory& t = batch.back();
    if (!exits.empty()) exits[t.variant].add(t);
    ++counts[statusName(t.status)];
    if ((t.status == GrainStatus::SolverFailure || t.status == GrainStatus::MaxSteps) &&
        counts[statusName(t.status)] <= 3)
      failures.push_back(
          t.label + " (trajectory " + std::to_string(id) + ", " + statusName(t.status) +
          " at t = " + std::to_string(units.scaledToDays(t.t_end)) + " d): " + t.message);
    if (batch.size() == 256 || id + 1 == total) {
      writer.append(batch);
      batch.clear();
    }
  }
  warnings = exitWarnings(runs, exits);
  std::vector<std::string> all;
  for (const auto& r : runs)
    for (const std::string& w : r.warnings) all.push_back(variantPrefix(r.name) + w);
  all.insert(all.end(), warnings.begin(), warnings.end());
  writer.setWarnings(all);
  writer.commit();
  return counts;
}

void checkOutputPolicy(const std::string& out, const CommandOptions& opt, const Config& config) {
  checkOutputPath(out, opt.force, configInputs(config));
  const auto journals = journalFiles(out);
  if (!journals.empty() && !opt.resume)
    throw InputError(journals.front() +
                     ": a journal of an interrupted run exists; complete it "
                     "with --resume, or remove " +
                     out + ".journal*");
}

/// What a resumed run finds: the grains already in the journals, and this rank's journal file
/// (whether it exists, and its bytes up to the last complete record).
struct ResumeState {
  std::set<int> done;
  std::string journal;
  std::uint64_t valid_bytes = 0;
  bool exists = false;
};

ResumeState scanForResume(const std::string& out, const CommandOptions& opt,
                          const ProcessGroup& group, std::uint64_t hash) {
  ResumeState r;
  r.journal = out + ".journal" + (group.size() > 1 ? ".r" + std::to_string(group.rank()) : "");
  if (!opt.resume) return r;
  for (const auto& f : journalFiles(out)) {
    const JournalScan scan = scanJournal(f, hash);
    for (const auto& e : scan.entries) r.done.insert(e.id);
    if (f == r.journal) {
      r.exists = true;
      r.valid_bytes = scan.valid_bytes;
    }
  }
  return r;
}

bool isMine(const Trajectory& t, const ProcessGroup& group, const std::set<int>& done) {
  return t.id % group.size() == group.rank() && !done.count(t.id);
}

/// Integrates this rank's grains not yet done, journalling each as it finishes; returns their
/// number. A journal without a completed grain is removed after an input error or exhausted
/// memory (it would block the next run); a write error keeps it, for --resume.
std::size_t integrateMine(std::vector<VariantRun>& runs, const CommandOptions& opt,
                          const UnitSystem& units, const ProcessGroup& group,
                          const ResumeState& resume, JournalWriter& journal) {
  std::size_t mine = 0;
  for (const auto& r : runs)
    for (const auto& g : r.grains) mine += isMine(g.trajectory, group, resume.done) ? 1 : 0;
  ProgressDisplay progress(mine, !opt.quiet && group.rank() == 0);
  std::size_t finished = 0;
  try {
    for (auto& r : runs) {
      std::vector<PreparedGrain> todo;
      for (auto& g : r.grains)
        if (isMine(g.trajectory, group, resume.done)) todo.push_back(std::move(g));
      integrateGrains(
          r.config, units, r.env, std::move(todo), opt.threads,
          [&](Trajectory&& t) {
            journal.write(t);
            progress.update(++finished);
          },
          &interruptRequested());
      if (interruptRequested()) break;
    }
  } catch (const InputError&) {
    if (finished == 0 && !resume.exists) journal.discard();
    throw;
  } catch (const std::bad_alloc&) {
    if (finished == 0 && !resume.exists) journal.discard();
    throw;
  }
  progress.finish();
  return finished;
}

/// The message of an interrupted run; the exit code 128 + the signal.
int reportInterrupt(const CommandOptions& opt, const std::string& out, const std::string& journal,
                    std::size_t finished) {
  const int sig = interruptSignal() ? interruptSignal() : SIGINT;
  consumeInterrupt();
  std::cerr << "dustflow: interrupted (signal " << sig << "): " << finished
            << " grains completed on this rank are kept in " << journal
            << "; finish with: dustflow run " << opt.config_path << " --resume -o " << out << "\n";
  return 128 + sig;
}

/// Rank 0: the final file from the journals, the journals removed, and the summary on stderr.
void finishRun(const std::vector<VariantRun>& runs, const CommandOptions& opt,
               const UnitSystem& units, std::uint64_t hash, int total, std::size_t resumed,
               const ProcessGroup& group, std::chrono::steady_clock::time_point t_start) {
  const std::string& out = runs.front().config.output.path;
  std::vector<std::string> failures, warnings;
  std::map<std::string, int> counts;
  try {
    counts = assemble(runs, opt, units, hash, total, failures, warnings);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // e.g. disk full: no final file, the journal stays
    throw std::runtime_error("cannot write " + out + ": " + e.what() +
                             "; no output file was written; the completed grains are kept in " +
                             out + ".journal*: free space and finish with --resume");
  }
  for (const auto& f : journalFiles(out)) std::filesystem::remove(f);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (opt.quiet) return;
  std::cerr << "dustflow: " << total << " grains (" << resumed << " resumed) in " << secs
            << " s on " << group.size() << " rank(s) x " << opt.threads << " thread(s) -> " << out
            << "\n";
  for (const auto& [name, n] : counts) std::cerr << "  " << name << ": " << n << "\n";
  for (const auto& w : warnings) std::cerr << "dustflow: warning: " << w << "\n";
  if (!failures.empty()) std::cerr << "  first failures:\n";
  for (const auto& f : failures) std::cerr << "    " << f << "\n";
}

}  // namespace

int runDriver(const CommandOptions& opt, const ProcessGroup& group) {
  const auto t_start = std::chrono::steady_clock::now();
  Config base = loadConfig(opt.config_path, opt.overrides);
  if (!opt.output_path.empty()) base.output.path = opt.output_path;
  const UnitSystem units(base.star.mass_msun, base.star.radius_rsun);
  const std::string out = base.output.path;
  checkOutputPolicy(out, opt, base);
  group.barrier();  // every rank checked before any journal is created
  std::vector<VariantRun> runs = prepareVariants(base, opt, units);
  for (const auto& r : runs)
    checkOutputPath(out, true, configInputs(r.config));  // variants' inputs
  const std::uint64_t hash = fnv1a64(runHash(runs));
  int total = 0;
  for (const auto& r : runs) total += static_cast<int>(r.grains.size());
  createOutputFolder(out, opt.quiet || group.rank() != 0);
  const ResumeState resume = scanForResume(out, opt, group, hash);
  group.barrier();  // all ranks scanned before anyone appends
  // From here on a signal winds the run down: the completed grains stay in the journal.
  const DeferInterrupts defer;
  JournalWriter journal(resume.journal, hash, resume.exists, resume.valid_bytes);
  const std::size_t finished = integrateMine(runs, opt, units, group, resume, journal);
  journal.sync();
  if (group.anyOf(interruptRequested().load()))
    return reportInterrupt(opt, out, resume.journal, finished);
  group.barrier();
  if (group.rank() == 0)
    finishRun(runs, opt, units, hash, total, resume.done.size(), group, t_start);
  group.barrier();
  return 0;
}

}  // namespace dustflow
