#pragma once
// `dustflow run`: variants, the journal (resume), signals, MPI distribution, and the final
// assembly of one CF file from the journals.
#include "dustflow/cli/commands.h"
#include "dustflow/core/process_group.h"

namespace dustflow {

/// Exit status of an interrupted run (SIGINT, SIGTERM, SIGHUP, SIGQUIT): 128 + signal number.
int runDriver(const CommandOptions& opt, const ProcessGroup& group);

}  // namespace dustflow
