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
#include <atomic>

namespace dustflow {

/// Installs the handlers (call once, first thing in main).
void installInterruptHandlers();

/// Raised once one of the four signals has arrived (deferred mode), for loops to poll.
const std::atomic<bool>& interruptRequested();

/// The signal that arrived, or 0.
int interruptSignal();

/// Marks a recorded signal as handled (the caller reports it and returns 128 + the signal
/// itself), so that leaving the deferred scope does not end the process.
void consumeInterrupt();

class DeferInterrupts {
 public:
  DeferInterrupts();
  ~DeferInterrupts();
  DeferInterrupts(const DeferInterrupts&) = delete;
  DeferInterrupts& operator=(const DeferInterrupts&) = delete;
};

}  // namespace dustflow
