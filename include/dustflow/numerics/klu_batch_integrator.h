#pragma once
// CVODE BDF on a batch of uncoupled ODE blocks integrated as ONE block-diagonal system:
// SUNSparseMatrix (CSR) + SUNLinSol_KLU with the blocks' analytic Jacobians
// (integrator.linear_solver = "klu-batch", docs/performance.md). SUNDIALS stays inside
// src/numerics/. All blocks share CVODE's step size and order; the local error test uses the
// largest per-block WRMS norm (not the RMS over the whole batch), so every block meets the
// same rtol/atol as in a per-block integration. Movable, not copyable.
#include <memory>
#include <string>
#include <vector>

#include "dustflow/numerics/cvode_stepper.h"
#include "dustflow/numerics/ode_system.h"

namespace dustflow {

/// N uncoupled blocks of equal size: y = (y_0, ..., y_{N-1}), ẏ_k = f_k(t, y_k).
class BlockOdeSystem {
 public:
  virtual ~BlockOdeSystem() = default;
  virtual int blockCount() const = 0;
  virtual int blockSize() const = 0;
  /// ẏ for the whole batch.
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  /// Dense Jacobian ∂f_k/∂y_k of block k at its state y_k, row-major (blockSize()²).
  virtual void blockJacobian(double t, int k, const double* yk, double* jac) = 0;
  /// Structural non-zeros of every block's Jacobian, row-major blockSize()² flags (1 = may be
  /// non-zero). The diagonal is always added. An entry outside the pattern that is non-zero at
  /// run time is a fatal error.
  virtual std::vector<char> blockPattern() const {
    return std::vector<char>(static_cast<size_t>(blockSize()) * blockSize(), 1);
  }
  virtual int rootCount() const = 0;
  virtual void roots(double t, const double* y, double* g) = 0;
};

/// Compressed sparse row matrix (test and benchmark access to the assembled Jacobian).
struct CsrMatrix {
  int rows = 0;
  std::vector<long> indptr, indices;
  std::vector<double> data;
};

class KluBatchIntegrator final : public CvodeStepper {
 public:
  /// `block_size` must be 6 (the grain state); `blocks` >= 1.
  KluBatchIntegrator(int blocks, int block_size, int n_roots);

  int blocks() const;
  int size() const;
  /// Starts (or restarts with CVodeReInit) at (t, y); atol has size() entries.
  void start(BlockOdeSystem& system, double t, const double* y, double rtol,
             const std::vector<double>& atol, long max_steps);

  /// Assembles the block-diagonal sparse Jacobian of `system` at (t, y) exactly as the CVODE
  /// callback does (for tests and benchmarks).
  static CsrMatrix assembleJacobian(BlockOdeSystem& system, double t, const double* y);

  struct Impl;  // the state with the batch (public only so the C callbacks can reach it)
};

}  // namespace dustflow
