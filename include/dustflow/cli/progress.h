#pragma once
// A small progress display on stderr: a bar when stderr is a terminal, otherwise plain
// periodic lines; the rate and the time left (ETA) from the work done so far. `dustflow run`
// counts grains with it, `dustflow radfield` each stage's rows, iterations and points.
#include <chrono>
#include <cstddef>
#include <string>

namespace dustflow {

class ProgressDisplay {
 public:
  /// `label` starts each line ("label: 3/10 unit done ..." on a pipe, "label [###] 3/10 ..." on
  /// a terminal); `unit` names what is counted.
  ProgressDisplay(size_t total, bool enabled, std::string label = "dustflow",
                  std::string unit = "grains");
  /// done of total; a new total (> 0) replaces the old one (an estimate that improves).
  void update(size_t done, size_t total = 0);
  void finish();

 private:
  size_t total_;
  bool enabled_;
  bool tty_;
  std::string label_, unit_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace dustflow
