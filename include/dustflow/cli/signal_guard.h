#pragma once
// The signal guard of `dustflow run`: while it lives, SIGINT, SIGTERM, SIGHUP and SIGQUIT only
// mark the run as interrupted (core/interrupt.h, deferred mode); the integration winds down,
// the grains completed so far stay in the journal, and the run ends with 128 + the signal and
// the command that resumes it (docs/reliability.md).
#include <atomic>
#include <cstddef>
#include <string>

#include "dustflow/core/interrupt.h"
#include "dustflow/core/process_group.h"

namespace dustflow {

class SignalGuard {
 public:
  SignalGuard() = default;
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  /// Raised once a signal has arrived on this rank (for the integration loops to poll).
  const std::atomic<bool>& requested() const { return interruptRequested(); }
  /// True on every rank when a signal arrived on any rank.
  bool interrupted(const ProcessGroup& group) const;
  /// Prints the interruption, how many grains `journal` keeps and the resume command for
  /// `config_path` and `output`; marks the signal handled and returns 128 + the signal.
  int report(const std::string& config_path, const std::string& output, const std::string& journal,
             std::size_t finished) const;

 private:
  DeferInterrupts defer_;
};

}  // namespace dustflow
