#include "dustflow/core/interrupt.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace dustflow {

namespace {

std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_deferred{0};  // depth of DeferInterrupts scopes
std::atomic<bool> g_installed{false};  // the handlers end the process (the CLI)

// Only async-signal-safe calls here: the handler writes this text and may _exit.
const char* messageFor(int sig) {
  switch (sig) {
    case SIGTERM: return "\ndustflow: interrupted by SIGTERM\n";
    case SIGHUP: return "\ndustflow: interrupted by SIGHUP\n";
    case SIGQUIT: return "\ndustflow: interrupted by SIGQUIT\n";
    default: return "\ndustflow: interrupted by SIGINT\n";
  }
}

void writeMessage(int sig) {
  const char* text = messageFor(sig);
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, text, std::strlen(text));
}

extern "C" void onInterrupt(int sig) {
  g_signal = sig;
  g_requested = true;
  if (g_deferred.load() == 0) {
    writeMessage(sig);
    ::_exit(128 + sig);
  }
}

void install(int sig) {
  struct sigaction old {};
  sigaction(sig, nullptr, &old);
  // A background job (SIGINT, SIGQUIT) or a job under nohup (SIGHUP): keep ignoring.
  if (sig != SIGTERM && old.sa_handler == SIG_IGN) return;
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(sig, &sa, nullptr);
}

}  // namespace

void installInterruptHandlers() {
  g_installed = true;
  std::signal(SIGPIPE, SIG_IGN);
  install(SIGINT);
  install(SIGTERM);
  install(SIGHUP);
  install(SIGQUIT);
}

const std::atomic<bool>& interruptRequested() { return g_requested; }

void requestInterrupt(int sig) {
  g_signal = sig;
  g_requested = true;
}

int interruptSignal() { return g_signal.load(); }

void consumeInterrupt() {
  if (g_installed.load()) g_requested = false;  // in-process: other commands must see it too
}

void clearInterruptRequest() {
  g_requested = false;
  g_signal = 0;
}

DeferInterrupts::DeferInterrupts() { ++g_deferred; }

DeferInterrupts::~DeferInterrupts() {
  if (--g_deferred == 0 && g_requested.load() && g_installed.load()) {
    writeMessage(g_signal.load());
    ::_exit(128 + g_signal.load());
  }
}

}  // namespace dustflow
