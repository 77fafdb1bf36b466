#include "dustflow/cli/run_driver.h"

#include <array>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <set>

#include "dustflow/cli/output_policy.h"
#include "dustflow/cli/progress.h"
#include "dustflow/cli/run_summary.h"
#include "dustflow/cli/signal_guard.h"
#include "dustflow/config/config.h"
#include "dustflow/engine/coverage_warnings.h"
#include "dustflow/engine/lagrangian_cells.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/io/journal_index.h"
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

/// One [[variants]] entry: its configuration (the base with the variant's overrides), its
/// environment and its grains; an input error in it names the variant.
VariantRun prepareVariant(const Config& base, const CommandOptions& opt, const UnitSystem& units,
                          const VariantConfig& variant) {
  VariantRun run;
  run.name = variant.name;
  try {
    std::vector<std::string> overrides = opt.overrides;
    overrides.insert(overrides.end(), variant.overrides.begin(), variant.overrides.end());
    run.config = variant.overrides.empty() ? base : loadConfig(opt.config_path, overrides);
    run.config.output.path = base.output.path;
    if (run.config.analysis.temperature_levels_k != base.analysis.temperature_levels_k)
      throw InputError(base.source_path + ": [[variants]] \"" + run.name +
                       "\" changes analysis.temperature_levels_k: every variant must use the "
                       "same levels (one output variable per level)");
    run.env = buildEnvironment(run.config, opt.threads);
    run.grains = prepareGrains(run.config, units, run.env);
  } catch (const InputError& e) {
    if (run.name.empty()) throw;
    const std::string what = e.what();
    if (what.find("[[variants]] \"" + run.name + "\"") != std::string::npos) throw;
    throw InputError("[[variants]] \"" + run.name + "\": " + what);
  }
  const std::string note = fieldWeightingNote(run.grains);
  if (!note.empty() && !opt.quiet) std::cerr << "dustflow: note: " << note << "\n";
  run.warnings = setupWarnings(run.config, run.env, run.grains);
  for (const std::string& w : run.warnings)
    if (!opt.quiet) std::cerr << "dustflow: warning: " << variantPrefix(run.name) << w << "\n";
  return run;
}

std::vector<VariantRun> prepareVariants(const Config& base, const CommandOptions& opt,
                                        const UnitSystem& units) {
  std::vector<VariantRun> runs;
  std::vector<VariantConfig> variants = base.variants;
  if (variants.empty()) variants.push_back({"", {}});
  int next_id = 0;
  for (size_t v = 0; v < variants.size(); ++v) {
    VariantRun run = prepareVariant(base, opt, units, variants[v]);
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

/// What the journal records of the run (io/trajectory_journal.h): each variant's effective
/// configuration, then the size and digest of every file the run reads (the configuration file
/// itself apart, which the effective configuration covers).
std::string runStamp(const std::vector<VariantRun>& runs) {
  std::string text;
  std::vector<std::string> files;
  for (const auto& r : runs) {
    text += effectiveToml(r.config) + "\n#variant " + r.name + "\n";
    for (const std::string& f : configInputs(r.config))
      if (f != r.config.source_path) files.push_back(f);
  }
  return text + inputsStamp(files);
}

/// The Lagrangian cells of every variant (P3 §2.3), corner grains read from the journals.
CellTable cellsOf(const std::vector<VariantRun>& runs, const JournalIndex& index,
                  const UnitSystem& units) {
  std::vector<std::array<int, 4>> corners;
  for (const auto& run : runs) {
    for (const auto& corner : run.config.cells) {
      std::array<int, 4> ids;
      for (int q = 0; q < 4; ++q) ids[q] = run.first_id + corner[q];
      corners.push_back(ids);
    }
  }
  const Config& c = runs.front().config;
  return buildCells(corners, c.output.cadence_days, c.integrator.t_end_days, units,
                    [&index](int id) { return index.read(id); });
}

/// The file's description: title, history, configuration and the variant names (none for a
/// run without [[variants]]).
TrajectoryFileInfo assemblyInfo(const std::vector<VariantRun>& runs, const CommandOptions& opt) {
  TrajectoryFileInfo info = fileInfoFor(runs.front().config, opt);
  if (runs.size() > 1 || !runs.front().name.empty())
    for (const auto& r : runs) info.variant_names.push_back(r.name);
  for (const auto& r : runs)
    info.arkode_methods = info.arkode_methods || r.config.integrator.method == MethodChoice::ArkImex ||
                          r.config.integrator.method == MethodChoice::Dirk;
  for (const auto& r : runs)
    for (const PreparedGrain& g : r.grains)
      info.species_temperatures = info.species_temperatures || g.temperature_species >= 0;
  return info;
}

/// The `warnings` attribute: each variant's set-up warnings, then the field-table exits.
std::vector<std::string> fileWarnings(const std::vector<VariantRun>& runs,
                                      const std::vector<std::string>& exits) {
  std::vector<std::string> all;
  for (const auto& r : runs)
    for (const std::string& w : r.warnings) all.push_back(variantPrefix(r.name) + w);
  all.insert(all.end(), exits.begin(), exits.end());
  return all;
}

/// Writes the final file from the journals in trajectory order; returns the summary: status
/// counts, the first failures and the grains that left the field table. The file's `warnings`
/// attribute holds these and each variant's set-up warnings.
RunSummary assemble(const std::vector<VariantRun>& runs, const CommandOptions& opt,
                    const UnitSystem& units, const std::string& stamp, int total) {
  const std::string& out = runs.front().config.output.path;
  const JournalIndex index(journalFiles(out), stamp);
  index.requireComplete(total, out);
  TrajectoryFileInfo info = assemblyInfo(runs, opt);
  bool any_cells = false;
  for (const auto& r : runs) any_cells = any_cells || !r.config.cells.empty();
  CellTable cells;
  if (any_cells) {
    cells = cellsOf(runs, index, units);
    info.cells = &cells;
  }
  RunSummary summary;
  TrajectoryFileWriter writer(out, total, index.samples(total), index.events(total), units, info);
  std::vector<FieldExitCounter> exits = fieldExitCounters(runs);
  std::vector<Trajectory> batch;
  for (int id = 0; id < total; ++id) {
    batch.push_back(index.read(id));
    const Trajectory& t = batch.back();
    if (!exits.empty()) exits[t.variant].add(t);
    summary.add(t, id, units);
    if (batch.size() == 256 || id + 1 == total) {
      writer.append(batch);
      batch.clear();
    }
  }
  summary.setWarnings(exitWarnings(runs, exits));
  writer.setWarnings(fileWarnings(runs, summary.warnings()));
  writer.commit();
  return summary;
}

void checkOutputPolicy(const std::string& out, const CommandOptions& opt, const Config& config) {
  checkOutputPath(out, opt.force, configInputs(config));
  if (opt.resume) removeStaleTemporaries(out, opt.quiet);
  const auto journals = journalFiles(out);
  if (!journals.empty() && !opt.resume)
    throw InputError(journals.front() +
                     ": a journal of an interrupted run exists; complete it "
                     "with --resume, or remove " +
                     out + ".journal*");
}

/// With --resume what the journals of `out` already hold; a fresh run finds nothing.
JournalResume resumeState(const std::string& out, const std::string& journal,
                          const CommandOptions& opt, const std::string& stamp) {
  return opt.resume ? scanForResume(out, journal, stamp) : JournalResume{};
}

bool isMine(const Trajectory& t, const ProcessGroup& group, const std::set<int>& done) {
  return t.id % group.size() == group.rank() && !done.count(t.id);
}

/// Integrates this rank's grains not yet done, journalling each as it finishes; returns their
/// number. A journal without a completed grain is removed after an input error or exhausted
/// memory (it would block the next run); a write error keeps it, for --resume.
std::size_t integrateMine(std::vector<VariantRun>& runs, const CommandOptions& opt,
                          const UnitSystem& units, const ProcessGroup& group,
                          const JournalResume& resume, const SignalGuard& guard,
                          JournalWriter& journal) {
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
          &guard.requested());
      if (guard.requested()) break;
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

/// Rank 0: the final file from the journals, the journals removed, and the summary on stderr.
void finishRun(const std::vector<VariantRun>& runs, const CommandOptions& opt,
               const UnitSystem& units, const std::string& stamp, int total, std::size_t resumed,
               const ProcessGroup& group, std::chrono::steady_clock::time_point t_start) {
  const std::string& out = runs.front().config.output.path;
  RunSummary summary;
  try {
    summary = assemble(runs, opt, units, stamp, total);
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
  summary.print(std::cerr, {total, resumed, secs, group.size(), opt.threads, out});
}

int totalGrains(const std::vector<VariantRun>& runs) {
  int total = 0;
  for (const auto& r : runs) total += static_cast<int>(r.grains.size());
  return total;
}

}  // namespace

std::vector<CheckedVariant> checkVariants(const Config& base, const CommandOptions& opt) {
  if (base.variants.empty()) return {};
  const UnitSystem units(base.star.mass_msun, base.star.radius_rsun);
  CommandOptions quiet = opt;
  quiet.quiet = true;  // check prints the warnings itself
  std::vector<CheckedVariant> checked;
  for (VariantRun& run : prepareVariants(base, quiet, units))
    checked.push_back({run.name, run.grains.size(), std::move(run.warnings)});
  return checked;
}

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
  const std::string stamp = runStamp(runs);
  createOutputFolder(out, opt.quiet || group.rank() != 0);
  const std::string journal_path = journalPath(out, group.rank(), group.size());
  const JournalResume resume = resumeState(out, journal_path, opt, stamp);
  group.barrier();  // all ranks scanned before anyone appends
  // From here on a signal winds the run down: the completed grains stay in the journal.
  const SignalGuard guard;
  JournalWriter journal(journal_path, stamp, resume.exists, resume.valid_bytes);
  const std::size_t finished = integrateMine(runs, opt, units, group, resume, guard, journal);
  journal.sync();
  if (guard.interrupted(group)) return guard.report(opt.config_path, out, journal_path, finished);
  group.barrier();
  if (group.rank() == 0)
    finishRun(runs, opt, units, stamp, totalGrains(runs), resume.done.size(), group, t_start);
  // A signal while the final file was written waited for it (io/netcdf_file.h AtomicOutput):
  // the file is whole; the process still ends with 128 + the signal when the guard goes.
  if (guard.requested() && group.rank() == 0)
    std::cerr << "dustflow: " << out << " was written in full before the signal was acted on\n";
  group.barrier();
  return 0;
}

}  // namespace dustflow
