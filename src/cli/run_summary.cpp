#include "dustflow/cli/run_summary.h"

namespace dustflow {

void RunSummary::add(const Trajectory& t, int id, const UnitSystem& units) {
  const std::string status = statusName(t.status);
  ++counts_[status];
  if ((t.status == GrainStatus::SolverFailure || t.status == GrainStatus::MaxSteps) &&
      counts_[status] <= 3)
    failures_.push_back(t.label + " (trajectory " + std::to_string(id) + ", " + status +
                        " at t = " + std::to_string(units.scaledToDays(t.t_end)) +
                        " d): " + t.message);
}

void RunSummary::print(std::ostream& os, const Shape& shape) const {
  os << "dustflow: " << shape.n_grains << " grains (" << shape.n_resumed << " resumed) in "
     << shape.wall_s << " s on " << shape.n_ranks << " rank(s) x " << shape.n_threads
     << " thread(s) -> " << shape.output << "\n";
  for (const auto& [name, n] : counts_) os << "  " << name << ": " << n << "\n";
  for (const auto& w : warnings_) os << "dustflow: warning: " << w << "\n";
  if (!failures_.empty()) os << "  first failures:\n";
  for (const auto& f : failures_) os << "    " << f << "\n";
}

}  // namespace dustflow
