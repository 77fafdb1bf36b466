#include "dustflow/cli/signal_guard.h"

#include <csignal>
#include <iostream>

namespace dustflow {

bool SignalGuard::interrupted(const ProcessGroup& group) const {
  return group.anyOf(interruptRequested().load());
}

int SignalGuard::report(const std::string& config_path, const std::string& output,
                        const std::string& journal, std::size_t finished) const {
  const int sig = interruptSignal() ? interruptSignal() : SIGINT;
  consumeInterrupt();
  std::cerr << "dustflow: interrupted (signal " << sig << "): " << finished
            << " grains completed on this rank are kept in " << journal
            << "; finish with: dustflow run " << config_path << " --resume -o " << output << "\n";
  return 128 + sig;
}

}  // namespace dustflow
