// CVODE BDF + SUNSparseMatrix + SUNLinSol_KLU for a batch of uncoupled blocks (SUNDIALS 6.4).
// The SUNDIALS users are src/numerics/ only: this file, cvode_integrator.cpp and cvode_stepper.cpp.
#include "dustflow/numerics/klu_batch_integrator.h"

#include "cvode_common.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dustflow {
namespace {

constexpr int kBlock = 6;

// The local error and Newton convergence norm: the largest WRMS norm of any 6-block, so that
// each grain meets its own tolerance (the plain WRMS over 6N components would let one grain's
// error be diluted by the others by up to sqrt(N)). Installed in the ops of the state vector;
// CVODE's internal vectors are clones and inherit it.
realtype blockMaxWrmsNorm(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const realtype* xd = NV_DATA_S(x);
  const realtype* wd = NV_DATA_S(w);
  realtype worst = 0.0;
  for (sunindextype b = 0; b + kBlock <= n; b += kBlock) {
    realtype s = 0.0;
    for (int i = 0; i < kBlock; ++i) {
      const realtype p = xd[b + i] * wd[b + i];
      s += p * p;
    }
    worst = std::max(worst, s);
  }
  return std::sqrt(worst / kBlock);
}

}  // namespace

struct KluBatchIntegrator::Impl final : cvode_detail::SolverState {
  int blocks = 0, bs = kBlock;
  BlockOdeSystem* system = nullptr;
  std::vector<std::vector<int>> row_cols;  // pattern per block row (diagonal included)
  std::vector<char> pattern;
  long nnz_per_block = 0;
  std::vector<double> jac_buffer;

  void setPattern(const std::vector<char>& p) {
    if (p.size() != static_cast<size_t>(bs) * bs)
      throw std::invalid_argument("KluBatchIntegrator: block pattern has the wrong size");
    pattern = p;
    row_cols.assign(bs, {});
    nnz_per_block = 0;
    for (int i = 0; i < bs; ++i) {
      for (int j = 0; j < bs; ++j) {
        if (i == j || p[static_cast<size_t>(i) * bs + j]) {
          row_cols[i].push_back(j);
          ++nnz_per_block;
        }
      }
    }
  }
  // Fills CSR arrays (whole structure: SUNMatZero also clears the index arrays).
  template <typename Index>
  void fill(double t, const double* y, Index* ptr, Index* idx, double* data) {
    long nz = 0;
    for (int k = 0; k < blocks; ++k) {
      system->blockJacobian(t, k, y + static_cast<size_t>(k) * bs, jac_buffer.data());
      for (int i = 0; i < bs; ++i) {
        const int row = k * bs + i;
        ptr[row] = static_cast<Index>(nz);
        for (int j = 0; j < bs; ++j) {
          const double v = jac_buffer[static_cast<size_t>(i) * bs + j];
          if (v != 0.0 && i != j && !pattern[static_cast<size_t>(i) * bs + j]) {
            throw std::logic_error("KluBatchIntegrator: Jacobian entry (" + std::to_string(i) +
                                   ", " + std::to_string(j) + ") outside the block pattern");
          }
        }
        for (int j : row_cols[i]) {
          idx[nz] = static_cast<Index>(k * bs + j);
          data[nz] = jac_buffer[static_cast<size_t>(i) * bs + j];
          ++nz;
        }
      }
    }
    ptr[n] = static_cast<Index>(nz);
  }
  static Impl& self(void* user_data) { return cvode_detail::stateOf<Impl>(user_data); }
};

namespace {

using cvode_detail::guarded;

int rhsCallback(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& impl = KluBatchIntegrator::Impl::self(user_data);
  return guarded(impl, [&] {
    impl.system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    const double* d = N_VGetArrayPointer(ydot);
    for (int i = 0; i < impl.n; ++i) {
      if (!std::isfinite(d[i])) {
        throw std::runtime_error("non-finite RHS component " + std::to_string(i % impl.bs) +
                                 " of batch block " + std::to_string(i / impl.bs) +
                                 " at t = " + std::to_string(t) + " (scaled units)");
      }
    }
    return 0;
  });
}

int jacCallback(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
                N_Vector, N_Vector, N_Vector) {
  auto& impl = KluBatchIntegrator::Impl::self(user_data);
  return guarded(impl, [&] {
    impl.fill(t, N_VGetArrayPointer(y), SUNSparseMatrix_IndexPointers(jac),
              SUNSparseMatrix_IndexValues(jac), SUNSparseMatrix_Data(jac));
    return 0;
  });
}

int rootCallback(realtype t, N_Vector y, realtype* gout, void* user_data) {
  auto& impl = KluBatchIntegrator::Impl::self(user_data);
  return guarded(impl, [&] {
    impl.system->roots(t, N_VGetArrayPointer(y), gout);
    return 0;
  });
}

std::unique_ptr<cvode_detail::SolverState> newSolverState(int blocks, int block_size, int n_roots) {
  if (block_size != kBlock) throw std::invalid_argument("KluBatchIntegrator: block size must be 6");
  if (blocks < 1) throw std::invalid_argument("KluBatchIntegrator: need at least one block");
  auto m = std::make_unique<KluBatchIntegrator::Impl>();
  m->blocks = blocks;
  m->jac_buffer.assign(static_cast<size_t>(block_size) * block_size, 0.0);
  m->create(blocks * block_size, n_roots, CV_BDF);
  m->has_linear_solver = true;
  // Installed before CVODE clones the state vector, so every clone uses the block norm.
  // The fused vector-array WRMS operations are cleared, so that any use of them falls back to
  // the block norm (SUNDIALS loops over nvwrmsnorm when the array operation is absent).
  for (N_Vector v : {m->y.get(), m->atol.get()}) {
    v->ops->nvwrmsnorm = blockMaxWrmsNorm;
    v->ops->nvwrmsnormvectorarray = nullptr;
    v->ops->nvwrmsnormmaskvectorarray = nullptr;
  }
  return m;
}

}  // namespace

KluBatchIntegrator::KluBatchIntegrator(int blocks, int block_size, int n_roots)
    : CvodeStepper(newSolverState(blocks, block_size, n_roots), "CVode (klu-batch)") {}

int KluBatchIntegrator::blocks() const { return static_cast<const Impl&>(solverState()).blocks; }
int KluBatchIntegrator::size() const { return solverState().n; }

void KluBatchIntegrator::start(BlockOdeSystem& system, double t, const double* y, double rtol,
                               const std::vector<double>& atol, long max_steps) {
  Impl& m = static_cast<Impl&>(solverState());
  if (system.blockCount() != m.blocks || system.blockSize() != m.bs ||
      system.rootCount() != m.n_roots) {
    throw std::invalid_argument("KluBatchIntegrator::start: block count, size or roots mismatch");
  }
  if (m.system != &system || !m.initialised) m.setPattern(system.blockPattern());
  m.system = &system;
  if (m.load(rhsCallback, t, y, atol)) {
    void* mem = m.mem.get();
    m.matrix.reset(SUNSparseMatrix(m.n, m.n, m.nnz_per_block * m.blocks, CSR_MAT, m.ctx.get()));
    if (!m.matrix) throw std::runtime_error("SUNSparseMatrix failed");
    m.linsol.reset(SUNLinSol_KLU(m.y.get(), m.matrix.get(), m.ctx.get()));
    if (!m.linsol) throw std::runtime_error("SUNLinSol_KLU failed");
    m.check(CVodeSetLinearSolver(mem, m.linsol.get(), m.matrix.get()), "CVodeSetLinearSolver");
    m.check(CVodeSetJacFn(mem, jacCallback), "CVodeSetJacFn");
    m.finishFirstStart(rootCallback);
  }
  m.setTolerances(rtol, max_steps);
  applyPendingOptions();
  invalidateSetters();
}

CsrMatrix KluBatchIntegrator::assembleJacobian(BlockOdeSystem& system, double t, const double* y) {
  Impl m;
  m.blocks = system.blockCount();
  m.bs = system.blockSize();
  m.n = m.blocks * m.bs;
  m.system = &system;
  m.jac_buffer.assign(static_cast<size_t>(m.bs) * m.bs, 0.0);
  m.setPattern(system.blockPattern());
  CsrMatrix out;
  out.rows = m.n;
  out.indptr.assign(static_cast<size_t>(m.n) + 1, 0);
  out.indices.assign(static_cast<size_t>(m.nnz_per_block) * m.blocks, 0);
  out.data.assign(out.indices.size(), 0.0);
  m.fill(t, y, out.indptr.data(), out.indices.data(), out.data.data());
  return out;
}

}  // namespace dustflow
