#include "dustflow/engine/grain_batch_problem.h"

#include <algorithm>

#include "dustflow/core/trajectory.h"

namespace dustflow {

GrainBatchProblem::GrainBatchProblem(const std::vector<const GrainForces*>& forces,
                                     const EventsConfig& events) {
  grains_.reserve(forces.size());
  for (const GrainForces* f : forces) grains_.emplace_back(*f, events);
  active_.assign(forces.size(), 1);
  roots_per_grain_ = grains_.empty() ? rootCountFor(events)
                                     : grains_.front().rootCount();
}

int GrainBatchProblem::activeCount() const {
  return static_cast<int>(std::count(active_.begin(), active_.end(), 1));
}

void GrainBatchProblem::rhs(double t, const double* y, double* ydot) {
  const int n = blockCount();
  for (int k = 0; k < n; ++k) {
    double* d = ydot + 6 * k;
    if (active_[k]) {
      grains_[k].rhs(t, y + 6 * k, d);
    } else {
      std::fill(d, d + 6, 0.0);
    }
  }
}

void GrainBatchProblem::blockJacobian(double t, int k, const double* yk, double* jac) {
  if (active_[k]) {
    grains_[k].jacobian(t, yk, jac);
  } else {
    std::fill(jac, jac + 36, 0.0);
  }
}

std::vector<char> GrainBatchProblem::blockPattern() const {
  std::vector<char> p(36, 0);
  auto set = [&](int i, int j) { p[i * 6 + j] = 1; };
  set(kRho, kVRho);
  set(kPhi, kOmega);
  set(kZ, kVZ);
  for (int j : {int(kRho), int(kZ), int(kVRho), int(kOmega)}) {
    set(kVRho, j);
    set(kOmega, j);
  }
  for (int j : {int(kRho), int(kZ), int(kVZ)}) set(kVZ, j);
  return p;
}

void GrainBatchProblem::roots(double t, const double* y, double* g) {
  const int n = blockCount(), m = roots_per_grain_;
  for (int k = 0; k < n; ++k) {
    double* gk = g + static_cast<size_t>(k) * m;
    if (active_[k]) {
      grains_[k].roots(t, y + 6 * k, gk);
    } else {
      std::fill(gk, gk + m, 1.0);  // constant, never zero: no root of an ended grain
    }
  }
}

}  // namespace dustflow
