#pragma once
// `dustflow run`: variants, the journal (resume), signals, MPI distribution, and the final
// assembly of one CF file from the journals.
#include "dustflow/cli/commands.h"
#include "dustflow/core/process_group.h"

#include <cstddef>
#include <string>
#include <vector>

namespace dustflow {

/// Exit status of an interrupted run (SIGINT, SIGTERM, SIGHUP, SIGQUIT): 128 + signal number.
int runDriver(const CommandOptions& opt, const ProcessGroup& group);

/// One [[variants]] entry as `run` prepares it, for `check`.
struct CheckedVariant {
  std::string name;
  std::size_t grains = 0;
  std::vector<std::string> warnings;  // setupWarnings of the variant
};

/// Prepares every [[variants]] entry of `base` as `run` does (its configuration with the
/// variant's overrides, environment and grains), so that what `check` accepts `run` runs.
/// Throws InputError naming the variant; empty when the configuration has no variants.
std::vector<CheckedVariant> checkVariants(const Config& base, const CommandOptions& opt);

}  // namespace dustflow
