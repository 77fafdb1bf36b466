#pragma once
// SIGINT, SIGTERM, SIGHUP and SIGQUIT for every command, from main's first line to its last
// (docs/reliability.md); the four behave alike in every phase. Two modes:
//  - immediate (the default): the handler writes "dustflow: interrupted by SIGINT" (SIGTERM,
//    SIGHUP, SIGQUIT) and ends the process with 128 + the signal (130, 143, 129, 131). Used while nothing is written yet:
//    nothing computed is lost and no output exists.
//  - deferred, inside a DeferInterrupts scope: the handler only records the signal; the code
//    polls interruptRequested() and winds down (a run keeps its journal), or finishes what it is
//    writing. When the outermost scope ends in immediate mode with a signal recorded, the
//    process ends as above.
// A SIGINT, SIGHUP or SIGQUIT that the process inherited as ignored (a background job of a
// script, a job under nohup) stays ignored in every phase; SIGTERM always interrupts. SIGPIPE is ignored: a closed stderr never costs a run
// its output.
// In a process that did not install the handlers (the Python package runs the engine
// in-process), requestInterrupt() raises the same flag, leaving a deferred scope never ends the
// process, and the flag stays raised for every command running in the process until the caller
// clears it with clearInterruptRequest() once none is running.
#include <atomic>

namespace dustflow {

/// Installs the handlers (call once, first thing in main).
void installInterruptHandlers();

/// Raised once one of the four signals has arrived (deferred mode), for loops to poll.
const std::atomic<bool>& interruptRequested();

/// Raises the flag as the arrival of `sig` would, without a signal (an in-process caller asking
/// the running command to wind down).
void requestInterrupt(int sig);

/// The signal that arrived, or 0.
int interruptSignal();

/// Marks a recorded signal as handled (the caller reports it and returns 128 + the signal
/// itself), so that leaving the deferred scope does not end the process. Without the handlers
/// installed the flag stays raised (see clearInterruptRequest).
void consumeInterrupt();

/// Lowers the flag of requestInterrupt() (an in-process caller, once no command is running).
void clearInterruptRequest();

class DeferInterrupts {
 public:
  DeferInterrupts();
  ~DeferInterrupts();
  DeferInterrupts(const DeferInterrupts&) = delete;
  DeferInterrupts& operator=(const DeferInterrupts&) = delete;
};

}  // namespace dustflow
