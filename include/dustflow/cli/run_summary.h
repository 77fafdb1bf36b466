#pragma once
// The summary `dustflow run` prints on stderr after the final file is written: grains, ranks,
// threads and wall time, the count per status, the field-table warnings and the first failures.
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "dustflow/core/trajectory.h"
#include "dustflow/core/units.h"

namespace dustflow {

/// Tallied while the final file is assembled, one trajectory after the other.
class RunSummary {
 public:
  /// Counts `t` under its status; keeps the first three messages of each of solver_failure and
  /// max_steps, with the end time in days.
  void add(const Trajectory& t, int id, const UnitSystem& units);
  /// The grains that left the field table, one line per variant (printed as warnings).
  void setWarnings(std::vector<std::string> warnings) { warnings_ = std::move(warnings); }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// How the run was done, for the first line.
  struct Shape {
    int n_grains = 0;
    std::size_t n_resumed = 0;
    double wall_s = 0.0;  // wall-clock time of the run [s]
    int n_ranks = 1, n_threads = 1;
    std::string output;
  };
  void print(std::ostream& os, const Shape& shape) const;

 private:
  std::map<std::string, int> counts_;  // trajectories per status name
  std::vector<std::string> failures_;
  std::vector<std::string> warnings_;
};

}  // namespace dustflow
