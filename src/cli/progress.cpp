#include "dustflow/cli/progress.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace dustflow {

ProgressDisplay::ProgressDisplay(size_t total, bool enabled, std::string label, std::string unit)
    : total_(total),
      enabled_(enabled),
      tty_(isatty(fileno(stderr)) != 0),
      label_(std::move(label)),
      unit_(std::move(unit)) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void ProgressDisplay::update(size_t done, size_t total) {
  if (!enabled_) return;
  if (total > 0) total_ = total;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (done < total_ && since_last < (tty_ ? 0.1 : 5.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();  // [s]
  const double rate = elapsed > 0 ? done / elapsed : 0.0;                       // [unit/s]
  const double eta = rate > 0 && total_ > done ? (total_ - done) / rate : 0.0;  // [s]
  const char* unit = unit_.c_str();
  if (tty_) {
    const int width = 30, fill = total_ ? static_cast<int>(width * done / total_) : width;
    std::fprintf(stderr, "\r%s [%-*.*s] %zu/%zu %s  %.1f/s  ETA %.0f s ", label_.c_str(), width,
                 fill, "##############################", done, total_, unit, rate, eta);
  } else {
    std::fprintf(stderr, "%s: %zu/%zu %s done (%.1f/s, ETA %.0f s)\n", label_.c_str(), done,
                 total_, unit, rate, eta);
  }
  std::fflush(stderr);
}

void ProgressDisplay::finish() {
  if (enabled_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace dustflow
