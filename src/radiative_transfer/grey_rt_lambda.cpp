#include "dustflow/radiative_transfer/grey_rt_lambda.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dustflow/core/units.h"

namespace dustflow::rt {

void LambdaOperator::apply(const std::vector<double>& x, std::vector<double>& y) const {
  const std::size_t n = size();
  y.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const RunRow& row = rows[i];
    double sum = 0.0;
    std::size_t k = 0;
    for (std::size_t r = 0; r < row.runs.size(); r += 2) {
      const std::int32_t end = row.runs[r] + row.runs[r + 1];
      for (std::int32_t col = row.runs[r]; col < end; ++col, ++k) sum += row.value[k] * x[col];
    }
    y[i] = sum;
  }
}

namespace {

// A row of Λ under construction: the weights of the nodes' S in J_i = (1/4π) ∮ I dΩ, and j0_i,
// the rays' integral of J*.
struct LambdaRow {
  RunRow weights;
  double diag = 0.0, j0 = 0.0;
  long long steps = 0;
};

// A thread's accumulators over the source grid's nodes and its ray samples.
struct LambdaScratch {
  std::vector<double> acc;
  std::vector<std::int32_t> touched;
  std::vector<RaySample> samples;
};

// Adds one ray's samples, of direction weight wd = w_d/4π, to the node weights (bilinear
// stencil) and to j0.
void addRaySamples(const MeridionalGrid& grid, const StellarIntensity& star, double wd,
                   LambdaScratch& sc, LambdaRow& row) {
  for (const RaySample& smp : sc.samples) {
    const double w = wd * smp.weight;
    row.j0 += w * star.meanIntensity(smp.rho, smp.z);
    const auto st = sampleStencil(grid, smp);
    for (int k = 0; k < 4; ++k) {
      if (st.weight[k] == 0.0) continue;
      const int node = st.node[k];
      if (sc.acc[node] == 0.0) sc.touched.push_back(node);
      sc.acc[node] += w * st.weight[k];
    }
  }
}

// Moves the accumulated weights of row idx into the row, by node; zero weights are dropped.
void finishRow(std::size_t idx, LambdaScratch& sc, LambdaRow& row) {
  std::sort(sc.touched.begin(), sc.touched.end());
  row.weights.value.reserve(sc.touched.size());
  for (std::int32_t node : sc.touched) {
    const double v = sc.acc[node];
    sc.acc[node] = 0.0;
    if (node == static_cast<std::int32_t>(idx)) row.diag = v;
    if (v == 0.0) continue;
    row.weights.append(node, v);
  }
  row.weights.runs.shrink_to_fit();
  sc.touched.clear();
}

// Row idx of Λ: the backward rays from node idx [R*] in all directions.
void buildLambdaRow(const GreyMedium& medium, const MeridionalGrid& grid,
                    const StellarIntensity& star, const std::vector<Direction>& directions,
                    const MarchControl& control, std::size_t idx, LambdaScratch& sc,
                    LambdaRow& row) {
  const double inv4pi = 1.0 / (4.0 * constants::kPi);
  const int i = static_cast<int>(idx) / grid.nS(), j = static_cast<int>(idx) % grid.nS();
  const double rho0 = grid.rhoNodes()[i], z0 = grid.sNodes()[j] * rho0;
  for (const Direction& d : directions) {
    const RayResult rr = marchRay(medium, &grid, control, rho0, z0, d.m, sc.samples);
    row.steps += rr.steps;
    addRaySamples(grid, star, d.weight * inv4pi, sc, row);
  }
  finishRow(idx, sc, row);
}

// The operator of the finished rows (their weights moved, not copied), with its diagonal and j0.
LambdaOperator assembleLambdaOperator(std::vector<LambdaRow>& rows) {
  const std::size_t n = rows.size();
  LambdaOperator op;
  op.rows.resize(n);
  op.diagonal.resize(n);
  op.j0.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    op.non_zeros += rows[i].weights.value.size();
    op.rows[i] = std::move(rows[i].weights);
    op.diagonal[i] = rows[i].diag;
    op.j0[i] = rows[i].j0;
    op.steps += rows[i].steps;
  }
  return op;
}

}  // namespace

LambdaOperator buildLambdaOperator(const GreyMedium& medium, const MeridionalGrid& grid,
                                   const StellarIntensity& star,
                                   const std::vector<Direction>& directions,
                                   const MarchControl& control, int threads,
                                   const ProgressFn& progress) {
  const int n = grid.size();
  const int nt = std::max(1, threads);
  std::vector<LambdaRow> rows(n);
  std::vector<LambdaScratch> scratch(nt);
  for (auto& s : scratch) s.acc.assign(n, 0.0);
  parallelFor(
      static_cast<std::size_t>(n), nt,
      [&](std::size_t idx, int tid) {
        buildLambdaRow(medium, grid, star, directions, control, idx, scratch[tid], rows[idx]);
      },
      progress);
  LambdaOperator op = assembleLambdaOperator(rows);
  op.rays = static_cast<long long>(n) * static_cast<long long>(directions.size());
  return op;
}

namespace {

// Ng (1974) extrapolation from the iterates x[0] (newest) ... x[M+1]: minimise the weighted
// norm of d0 - Σ c_k (d0 - d_k), d_k = x[k] - x[k+1], and return (1 - Σc) x0 + Σ c_k x_k.
bool ngExtrapolate(const std::vector<std::vector<double>>& x, const std::vector<double>& weight,
                   std::vector<double>& out) {
  const int m = static_cast<int>(x.size()) - 2;
  if (m < 1) return false;
  const std::size_t n = x[0].size();
  std::vector<double> a(static_cast<std::size_t>(m) * m, 0.0), rhs(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight[i];
    if (w == 0.0) continue;
    const double d0 = x[0][i] - x[1][i];
    for (int p = 0; p < m; ++p) {
      const double qp = d0 - (x[p + 1][i] - x[p + 2][i]);
      rhs[p] += w * d0 * qp;
      for (int q = 0; q < m; ++q) a[p * m + q] += w * qp * (d0 - (x[q + 1][i] - x[q + 2][i]));
    }
  }
  for (int col = 0; col < m; ++col) {
    int piv = col;
    for (int r = col + 1; r < m; ++r)
      if (std::abs(a[r * m + col]) > std::abs(a[piv * m + col])) piv = r;
    if (!(std::abs(a[piv * m + col]) > 0.0)) return false;
    if (piv != col) {
      for (int q = 0; q < m; ++q) std::swap(a[col * m + q], a[piv * m + q]);
      std::swap(rhs[col], rhs[piv]);
    }
    for (int r = col + 1; r < m; ++r) {
      const double f = a[r * m + col] / a[col * m + col];
      for (int q = col; q < m; ++q) a[r * m + q] -= f * a[col * m + q];
      rhs[r] -= f * rhs[col];
    }
  }
  std::vector<double> coef(m);
  for (int col = m - 1; col >= 0; --col) {
    double s = rhs[col];
    for (int q = col + 1; q < m; ++q) s -= a[col * m + q] * coef[q];
    coef[col] = s / a[col * m + col];
    if (!std::isfinite(coef[col])) return false;
  }
  double csum = 0.0;
  for (double cc : coef) csum += cc;
  out.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double v = (1.0 - csum) * x[0][i];
    for (int k = 0; k < m; ++k) v += coef[k] * x[k + 1][i];
    out[i] = v;
  }
  return true;
}

// max |ΔT/T| = |ΔS|/(4S) from the iterate b to a (S = J* + b, units σT*⁴/π) over the
// nodes of the mask (all when it is empty).
double relativeChange(const std::vector<double>& a, const std::vector<double>& b,
                      const std::vector<double>& j_star, const std::vector<char>& mask) {
  const bool use_mask = !mask.empty();
  double worst = 0.0;
  for (std::size_t i = 0; i < j_star.size(); ++i) {
    if (use_mask && !mask[i]) continue;
    const double s = std::max(j_star[i] + b[i], 1e-300);
    worst = std::max(worst, 0.25 * std::abs(a[i] - b[i]) / s);  // |ΔT/T| = |ΔS|/(4S)
  }
  return worst;
}

// One Λ-iteration step x -> xn = j0 + Λ x; with ALI the diagonal of Λ is taken implicitly.
void lambdaStep(const LambdaOperator& op, const std::vector<double>& x, bool ali,
                std::vector<double>& lx, std::vector<double>& xn) {
  op.apply(x, lx);
  for (std::size_t i = 0; i < op.size(); ++i) {
    const double full = op.j0[i] + lx[i];
    xn[i] = ali ? (full - op.diagonal[i] * x[i]) / (1.0 - op.diagonal[i]) : full;
  }
}

// Ng step in the relative norm (weights 1/S²) over all nodes; rejected if it makes some S <= 0.
bool ngStep(std::vector<std::vector<double>>& history, const std::vector<double>& j_star,
            std::vector<double>& x) {
  const std::size_t n = j_star.size();
  std::vector<double> weight(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = j_star[i] + x[i];
    weight[i] = s > 0.0 ? 1.0 / (s * s) : 0.0;  // relative norm over all nodes
  }
  return ngAccelerate(
      history, weight,
      [&](const std::vector<double>& acc) {
        for (std::size_t i = 0; i < n; ++i)
          if (!(std::isfinite(acc[i]) && j_star[i] + acc[i] > 0.0)) return false;
        return true;
      },
      x);
}

// Residual of x: max |j0 + Λ x − x| / (4 S) over the nodes of the mask (≈ |ΔT/T|).
double lambdaResidual(const LambdaOperator& op, const std::vector<double>& j_star,
                      const std::vector<double>& x, const std::vector<char>& mask) {
  const bool use_mask = !mask.empty();
  std::vector<double> lx;
  op.apply(x, lx);
  double worst = 0.0;
  for (std::size_t i = 0; i < op.size(); ++i) {
    if (use_mask && !mask[i]) continue;
    const double s = std::max(j_star[i] + x[i], 1e-300);
    worst = std::max(worst, 0.25 * std::abs(op.j0[i] + lx[i] - x[i]) / s);
  }
  return worst;
}

}  // namespace

bool ngAccelerate(std::vector<std::vector<double>>& history, const std::vector<double>& weight,
                  const std::function<bool(const std::vector<double>&)>& acceptable,
                  std::vector<double>& x) {
  std::vector<double> acc;
  const bool taken = ngExtrapolate(history, weight, acc) && acceptable(acc);
  if (taken) x.swap(acc);
  history.clear();
  history.push_back(x);
  return taken;
}

std::size_t estimatedIterations(int iterations, double change, double ratio,
                                const IterationOptions& opt) {
  double left = 1.0;
  if (change > opt.tolerance && ratio > 0.0 && ratio < 1.0)
    left = std::ceil(std::log(opt.tolerance / change) / std::log(ratio));
  const double total = std::min<double>(opt.max_iterations, iterations + std::max(left, 1.0));
  return static_cast<std::size_t>(std::max<double>(total, iterations));
}

IterationResult solveLambdaIteration(const LambdaOperator& op, const std::vector<double>& j_star,
                                     const IterationOptions& opt,
                                     const std::vector<double>& initial) {
  const std::size_t n = op.size();
  if (j_star.size() != n) throw std::invalid_argument("solveLambdaIteration: J* size mismatch");
  const bool use_mask = !opt.mask.empty();
  if (use_mask && opt.mask.size() != n)
    throw std::invalid_argument("solveLambdaIteration: mask size");
  IterationResult res;
  std::vector<double> x = initial.empty() ? op.j0 : initial, lx, xn(n);
  const bool ali = opt.acceleration != Acceleration::None;
  acceleratedIteration(
      opt, x,
      [&] {
        lambdaStep(op, x, ali, lx, xn);
        const double change = relativeChange(xn, x, j_star, opt.mask);
        x.swap(xn);
        return change;
      },
      [&](std::vector<std::vector<double>>& history) { return ngStep(history, j_star, x); }, res);
  res.residual = lambdaResidual(op, j_star, x, opt.mask);
  res.j_diff = std::move(x);
  return res;
}

bool ngStepWeightedByHeating(std::vector<std::vector<double>>& history, std::size_t n,
                             std::size_t nb, const std::function<double(std::size_t)>& heating,
                             std::vector<double>& x) {
  std::vector<double> weight(nb * n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = heating(i);
    for (std::size_t b = 0; b < nb; ++b) weight[b * n + i] = h > 0.0 ? 1.0 / (h * h) : 0.0;
  }
  return ngAccelerate(
      history, weight,
      [](const std::vector<double>& acc) {
        for (double v : acc)
          if (!(std::isfinite(v) && v >= 0.0)) return false;
        return true;
      },
      x);
}

// The nodes that must converge, τ_r <= tau_converge (empty when there are none); count
// receives their number.
std::vector<char> convergenceMask(const std::vector<double>& src_tau, double tau_converge,
                                  int& count) {
  std::vector<char> mask(src_tau.size(), 0);
  for (std::size_t k = 0; k < src_tau.size(); ++k) {
    mask[k] = src_tau[k] <= tau_converge ? 1 : 0;
    count += mask[k];
  }
  if (count == 0) mask.clear();
  return mask;
}

}  // namespace dustflow::rt
