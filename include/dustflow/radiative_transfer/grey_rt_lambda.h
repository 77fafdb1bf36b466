#pragma once
// Grey radiative transfer (docs/model.md §7), part 3: the Λ operator and its accelerated
// iteration. With a grey opacity and no scattering, radiative equilibrium reads
//     S = J* + J_diff,   J_diff = Λ[S] = (1/4π) ∮ ∫ S e^-τ dτ dΩ,
// with S = (T/T*)⁴. Splitting S = J*(x) + J_d(x), where J*(x) is evaluated exactly along every
// ray and J_d is stored on the nodes of the (ϱ, s) source grid and interpolated bilinearly,
// gives the linear fixed point J_d = j0 + Λ J_d. The rays are marched once; the weights they
// put on each node are kept as a sparse matrix, so every Λ-iteration applies exactly the same
// backward ray integrals at the cost of a matrix-vector product.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "dustflow/core/thread_pool.h"
#include "dustflow/radiative_transfer/grey_rt_medium.h"
#include "dustflow/radiative_transfer/grey_rt_rays.h"

namespace dustflow::rt {

/// Progress of a parallel loop: done out of total work items. The loops themselves run on the
/// thread pool (dustflow/core/thread_pool.h: parallelFor, dynamic scheduling, worker index for
/// the per-thread scratch).
using ProgressFn = LoopProgress;

/// A row of a ray operator: its non-zero weights by increasing node, whose nodes are listed as
/// runs of consecutive indices (a row touches most of the grid in long runs, so the runs cost
/// far less memory than a column index per weight).
struct RunRow {
  std::vector<std::int32_t> runs;  // (first node, length) pairs
  std::vector<double> value;
  /// Appends the weight v of node `node` (nodes in increasing order).
  void append(std::int32_t node, double v) {
    if (!runs.empty() && runs[runs.size() - 2] + runs.back() == node) {
      ++runs.back();
    } else {
      runs.push_back(node);
      runs.push_back(1);
    }
    value.push_back(v);
  }
};

/// The discrete Λ operator on the source-grid nodes (row by row) and the first-emission term j0.
struct LambdaOperator {
  std::vector<RunRow> rows;
  std::vector<double> diagonal;  // Λ_ii (the local operator of the ALI)
  std::vector<double> j0;        // Λ applied to the exact J*(x) along the rays
  long long rays = 0, steps = 0;
  std::size_t non_zeros = 0;

  std::size_t size() const { return diagonal.size(); }
  std::size_t nonZeros() const { return non_zeros; }
  /// y = Λ x.
  void apply(const std::vector<double>& x, std::vector<double>& y) const;
};

/// Marches every direction from every node of `grid`. Parallel over nodes.
LambdaOperator buildLambdaOperator(const GreyMedium& medium, const MeridionalGrid& grid,
                                   const StellarIntensity& star,
                                   const std::vector<Direction>& directions,
                                   const MarchControl& control, int threads,
                                   const ProgressFn& progress);

enum class Acceleration {
  None,   // classical Λ-iteration J_d <- j0 + Λ J_d
  Ali,    // accelerated Λ-iteration with the diagonal (local) operator Λ* (Olson et al. 1986)
  AliNg,  // ALI plus Ng (1974) extrapolation every ng_order + 2 iterations
};

struct IterationOptions {
  Acceleration acceleration = Acceleration::AliNg;
  double tolerance = 1e-5;  // stop when max |ΔT/T| over one plain step falls below this
  int max_iterations = 2000;
  int ng_order = 2;
  int ng_delay = 20;       // plain ALI steps before the first Ng extrapolation
  std::vector<char> mask;  // nodes that count for convergence (empty: all)
  ProgressFn progress;     // after each plain step: (iterations, estimatedIterations())
};

/// The iterations a run will take, estimated after `iterations` steps from the last plain
/// change and the ratio of the last two (the error falls as ratio^k): iterations plus
/// log(tolerance / change) / log(ratio), within max_iterations.
std::size_t estimatedIterations(int iterations, double change, double ratio,
                                const IterationOptions& options);

struct IterationResult {
  std::vector<double> j_diff;  // converged J_d on the nodes
  int iterations = 0;          // operator applications
  int ng_steps = 0;
  bool converged = false;
  double last_change = 0.0;      // max |ΔT/T| of the last plain step (masked nodes)
  double spectral_radius = 0.0;  // ratio of the last two plain changes (error ≈ change ρ/(1-ρ))
  double residual = 0.0;         // max |j0 + Λ J_d - J_d| / (4 S) over masked nodes (≈ |ΔT/T|)
  std::vector<double> change_history;
};

/// Solves J_d = j0 + Λ J_d; j_star holds J* on the nodes (S = J* + J_d defines T).
IterationResult solveLambdaIteration(const LambdaOperator& op, const std::vector<double>& j_star,
                                     const IterationOptions& options,
                                     const std::vector<double>& initial = {});

/// One Ng (1974) acceleration step of the grey and the band iterations (docs/radiation_field.md
/// "Iteration"): the extrapolation of the stored iterates history[0] (newest) ... history[M+1]
/// that minimises the `weight`ed norm of the next difference replaces x if `acceptable` holds
/// for it; the history then restarts from x. True if the extrapolation was taken.
bool ngAccelerate(std::vector<std::vector<double>>& history, const std::vector<double>& weight,
                  const std::function<bool(const std::vector<double>&)>& acceptable,
                  std::vector<double>& x);

/// ngAccelerate() for band intensities x [b * n + i] (nb bands, n nodes) in the relative norm:
/// weight 1/H_i² per node (H_i = heating(i), the node's total heating), accepted only if every
/// extrapolated intensity is finite and >= 0 (the band and the mixture iterations).
bool ngStepWeightedByHeating(std::vector<std::vector<double>>& history, std::size_t n,
                             std::size_t nb, const std::function<double(std::size_t)>& heating,
                             std::vector<double>& x);

/// The accelerated iteration loop of the grey, band and mixture solvers: `step()` makes one plain
/// (ALI) step of `x` and returns its change (max |ΔT/T|); `ng_step(history)` tries an Ng step on
/// the stored iterates (newest first) and returns true when it replaced x. Counts, changes, the
/// spectral radius (the ratio of two plain changes in a row) and the progress go into `res`.
template <class Step, class NgStep>
void acceleratedIteration(const IterationOptions& opt, std::vector<double>& x, Step&& step,
                          NgStep&& ng_step, IterationResult& res) {
  const bool ng = opt.acceleration == Acceleration::AliNg && opt.ng_order >= 1;
  const std::size_t ng_size = static_cast<std::size_t>(opt.ng_order + 2);
  std::vector<std::vector<double>> history;
  double prev = -1.0;  // the last plain change; none after an Ng step
  if (ng) history.push_back(x);
  while (res.iterations < opt.max_iterations) {
    ++res.iterations;
    const double change = step();
    res.change_history.push_back(change);
    if (prev > 0.0) res.spectral_radius = change / prev;
    prev = change;
    res.last_change = change;
    if (opt.progress)
      opt.progress(static_cast<std::size_t>(res.iterations),
                   estimatedIterations(res.iterations, change, res.spectral_radius, opt));
    if (change < opt.tolerance) {
      res.converged = true;
      break;
    }
    if (!ng) continue;
    history.insert(history.begin(), x);
    if (history.size() > ng_size) history.pop_back();
    if (history.size() == ng_size && res.iterations >= opt.ng_delay && ng_step(history)) {
      ++res.ng_steps;
      prev = -1.0;
    }
  }
}

/// The nodes that must converge, τ_r <= tau_converge (empty when there are none); count
/// receives their number (the grey and the band iterations' convergence test).
std::vector<char> convergenceMask(const std::vector<double>& src_tau, double tau_converge,
                                  int& count);

}  // namespace dustflow::rt
