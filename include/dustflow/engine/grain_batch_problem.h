#pragma once
// N grains as one block-diagonal BlockOdeSystem for integrator.linear_solver = "klu-batch"
// (docs/performance.md): block k is grain k's GrainProblem (P3 eqs. 6-8), roots are the
// per-grain event roots of docs/model.md §8 in grain order. A grain that has ended (exit event)
// is frozen: its RHS and Jacobian block are zero and its roots constant, so the others go on.
#include <vector>

#include "dustflow/engine/grain_problem.h"
#include "dustflow/numerics/klu_batch_integrator.h"

namespace dustflow {

class GrainBatchProblem final : public BlockOdeSystem {
 public:
  /// `forces[k]` must outlive the problem.
  GrainBatchProblem(const std::vector<const GrainForces*>& forces, const EventsConfig& events);

  int blockCount() const override { return static_cast<int>(grains_.size()); }
  int blockSize() const override { return 6; }
  void rhs(double t, const double* y, double* ydot) override;
  void blockJacobian(double t, int k, const double* yk, double* jac) override;
  /// The structural non-zeros of equationsOfMotionJacobian (rows ϱ̇, φ̇, ż: one entry; ϱ̈, φ̈:
  /// ϱ, z, ϱ̇, φ̇; z̈: ϱ, z, ż).
  std::vector<char> blockPattern() const override;
  int rootCount() const override { return blockCount() * rootsPerGrain(); }
  void roots(double t, const double* y, double* g) override;

  int rootsPerGrain() const { return roots_per_grain_; }
  GrainProblem& grain(int k) { return grains_[k]; }
  bool active(int k) const { return active_[k] != 0; }
  /// Freezes grain k (its state stays where it is); restart the integrator afterwards.
  void freeze(int k) { active_[k] = 0; }
  int activeCount() const;

 private:
  std::vector<GrainProblem> grains_;
  std::vector<char> active_;
  int roots_per_grain_ = 3;
};

}  // namespace dustflow
