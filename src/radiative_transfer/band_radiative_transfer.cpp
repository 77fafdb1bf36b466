#include "dustflow/radiative_transfer/band_radiative_transfer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "dustflow/core/units.h"
#include "dustflow/radiative_transfer/grey_rt_lambda.h"
#include "band_ray_sums.h"

namespace dustflow::rt {

namespace {

/// The medium of band b: the reference opacity scaled by the band's relative extinction.
GreyMedium bandMedium(const GreyMedium& ref, double scale) { return GreyMedium(ref, scale); }

/// a(τ) = Σ_c κ_abs,c f*_c e^(−κ_c τ), tabulated in u = ln(1 + τ): A*(x) = a(τ_r(x)) / (4 r²).
class StellarAbsorption {
 public:
  explicit StellarAbsorption(const BandCoefficients& c) : c_(c) {
    const double u_max = std::log1p(1e7);
    n_ = 20000;
    du_ = u_max / (n_ - 1);
    table_.resize(n_);
    for (int i = 0; i < n_; ++i) table_[i] = exact(std::expm1(i * du_));
  }
  double operator()(double tau) const {
    const double x = std::log1p(tau) / du_;
    const int i = std::min(static_cast<int>(x), n_ - 2);
    const double u = std::min(x - i, 1.0);
    return table_[i] + u * (table_[i + 1] - table_[i]);
  }
  double exact(double tau) const {
    double a = 0.0;
    for (std::size_t b = 0; b < c_.nBands(); ++b)
      a += c_.abs[b] * c_.star_fraction[b] * std::exp(-c_.ext_rt[b] * tau);
    return a;
  }

 private:
  const BandCoefficients& c_;
  int n_ = 0;
  double du_ = 1.0;
  std::vector<double> table_;
};

/// A row of the band operators: the weights of the nodes' D_b (Λ_b) and of their γ_b times A*
/// (M_b), by increasing node, whose nodes are listed as runs of consecutive indices (a row
/// touches most of the grid in long runs, so the runs cost far less memory than a column per
/// entry); the diagonal of Λ_b, j0 (the rays' integral of J*_b) and the ray steps.
struct BandRow {
  std::vector<std::int32_t> runs;  // (first node, length) pairs
  std::vector<float> lam, star;
  double diag = 0.0, j0 = 0.0;
  long long steps = 0;
};

/// The operators of one band on the source grid, row by row: Λ_b weights the interpolated D_b,
/// M_b the interpolated γ_b times the exact A*(x) on the rays; j0 the rays' integral of J*_b(x).
struct BandOperator {
  std::vector<BandRow> rows;
  std::vector<double> diagonal, j0;
  long long steps = 0;
  std::size_t non_zeros = 0;
  std::size_t nonZeros() const { return non_zeros; }
};

struct RayContext {
  const MeridionalGrid& grid;
  const RadialOpticalDepth& tau;
  const StellarAbsorption& absorption;
  double star_fraction, ext_rt;
  bool star;
  // J*_b(x) and A*(x) at a ray sample.
  void stellar(double rho, double z, double& j_b, double& a) const {
    if (!star) {
      j_b = a = 0.0;
      return;
    }
    const double t = tau.tau(rho, z), inv = 1.0 / (4.0 * (rho * rho + z * z));
    j_b = star_fraction * std::exp(-ext_rt * t) * inv;
    a = absorption(t) * inv;
  }
};

// A thread's accumulators over the source grid's nodes and its ray samples.
struct BandScratch {
  std::vector<double> acc_l, acc_m;
  std::vector<char> used;
  std::vector<std::int32_t> touched;
  std::vector<RaySample> samples;
};

// Adds one ray's samples, of direction weight wd = w_d/4π, to the node weights (bilinear
// stencil) of Λ_b and M_b, and to j0.
void addBandRaySamples(const RayContext& ctx, double wd, BandScratch& sc, BandRow& row) {
  for (const RaySample& smp : sc.samples) {
    const double w = wd * smp.weight;
    double jb = 0.0, a = 0.0;
    ctx.stellar(smp.rho, smp.z, jb, a);
    row.j0 += w * jb;
    const auto st = sampleStencil(ctx.grid, smp);
    for (int k = 0; k < 4; ++k) {
      if (st.weight[k] == 0.0) continue;
      const int node = st.node[k];
      touchNode(sc.used, sc.touched, node);
      sc.acc_l[node] += w * st.weight[k];
      sc.acc_m[node] += w * st.weight[k] * a;
    }
  }
}

// Moves the accumulated weights of row idx into the row (as float), by node, with the nodes as
// runs of consecutive indices.
void finishBandRow(std::size_t idx, BandScratch& sc, BandRow& row) {
  std::sort(sc.touched.begin(), sc.touched.end());
  row.lam.reserve(sc.touched.size());
  row.star.reserve(sc.touched.size());
  std::size_t n_runs = 0;
  for (std::size_t k = 0; k < sc.touched.size(); ++k)
    if (k == 0 || sc.touched[k] != sc.touched[k - 1] + 1) ++n_runs;
  row.runs.reserve(2 * n_runs);
  for (std::int32_t node : sc.touched) {
    if (node == static_cast<std::int32_t>(idx)) row.diag = sc.acc_l[node];
    appendToRuns(row.runs, node);
    row.lam.push_back(static_cast<float>(sc.acc_l[node]));
    row.star.push_back(static_cast<float>(sc.acc_m[node]));
    sc.acc_l[node] = sc.acc_m[node] = 0.0;
    sc.used[node] = 0;
  }
  sc.touched.clear();
}

// Row idx of the band's operators: the backward rays from node idx [R*] in all directions.
void buildBandRow(const GreyMedium& medium, const RayContext& ctx,
                  const std::vector<Direction>& dirs, const MarchControl& control, std::size_t idx,
                  BandScratch& sc, BandRow& row) {
  const MeridionalGrid& grid = ctx.grid;
  const double inv4pi = 1.0 / (4.0 * constants::kPi);
  const int i = static_cast<int>(idx) / grid.nS(), j = static_cast<int>(idx) % grid.nS();
  const double rho0 = grid.rhoNodes()[i], z0 = grid.sNodes()[j] * rho0;
  for (const Direction& d : dirs) {
    row.steps += marchRay(medium, &grid, control, rho0, z0, d.m, sc.samples).steps;
    addBandRaySamples(ctx, d.weight * inv4pi, sc, row);
  }
  finishBandRow(idx, sc, row);
}

// The operator of the finished rows (kept as they are: no copy), with its diagonal and j0.
BandOperator assembleBandOperator(std::vector<BandRow>&& rows) {
  const std::size_t n = rows.size();
  BandOperator op;
  op.diagonal.resize(n);
  op.j0.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    op.diagonal[i] = rows[i].diag;
    op.j0[i] = rows[i].j0;
    op.steps += rows[i].steps;
    op.non_zeros += rows[i].lam.size();
  }
  op.rows = std::move(rows);
  return op;
}

// Λ_b, M_b and j0_b of one band from backward rays on the source grid (parallel over rows).
BandOperator buildBandOperator(const GreyMedium& medium, const RayContext& ctx,
                               const std::vector<Direction>& dirs, const MarchControl& control,
                               int threads, const ProgressFn& progress) {
  const int n = ctx.grid.size(), nt = std::max(1, threads);
  std::vector<BandRow> rows(n);
  std::vector<BandScratch> scratch(nt);
  for (auto& s : scratch) {
    s.acc_l.assign(n, 0.0);
    s.acc_m.assign(n, 0.0);
    s.used.assign(n, 0);
  }
  parallelFor(
      static_cast<std::size_t>(n), nt,
      [&](std::size_t idx, int tid) {
        buildBandRow(medium, ctx, dirs, control, idx, scratch[tid], rows[idx]);
      },
      progress);
  return assembleBandOperator(std::move(rows));
}

/// The node state implied by the diffuse intensities X (the unknowns): temperature, the
/// emission shape γ_b, the smooth source part D_b and the coefficients of its linearisation
/// D_b = u_b (κ_abs · X) + ω_b X_b (+ const for a fixed temperature).
struct NodeState {
  std::vector<double> t_ratio, gamma, d;  // gamma, d: [b * n + i]
  std::vector<double> u;                  // [b * n + i]
  std::vector<double> d_lin;              // the part of D linear in X: u (κ_abs · X) + ω X
};

class BandSystem {
 public:
  BandSystem(const BandCoefficients& c, const PlanckBandTable& planck,
             const std::vector<double>& j_star, std::size_t n, double fixed_t)
      : c_(c), planck_(planck), j_star_(j_star), n_(n), nb_(c.nBands()), fixed_t_(fixed_t) {}

  /// Heating H = Σ κ_abs,b J_b at node i.
  double heating(const std::vector<double>& x, std::size_t i) const {
    double h = 0.0;
    for (std::size_t b = 0; b < nb_; ++b) h += c_.abs[b] * (j_star_[b * n_ + i] + x[b * n_ + i]);
    return h;
  }
  double temperature(const std::vector<double>& x, std::size_t i, double guess) const {
    return fixed_t_ > 0.0 ? fixed_t_ : planck_.temperatureRatio(heating(x, i), guess);
  }
  void state(const std::vector<double>& x, NodeState& s) const {
    if (s.t_ratio.size() != n_) s.t_ratio.assign(n_, 0.0);
    s.gamma.assign(nb_ * n_, 0.0);
    s.d.assign(nb_ * n_, 0.0);
    s.u.assign(nb_ * n_, 0.0);
    s.d_lin.assign(nb_ * n_, 0.0);
    std::vector<double> beta(nb_);
    for (std::size_t i = 0; i < n_; ++i) {
      const double t = temperature(x, i, s.t_ratio[i]);
      s.t_ratio[i] = t;
      const double p = planck_.fractions(t, beta.data());
      double qx = 0.0;
      for (std::size_t b = 0; b < nb_; ++b) qx += c_.abs[b] * x[b * n_ + i];
      const double t4 = t * t * t * t;
      for (std::size_t b = 0; b < nb_; ++b) {
        const std::size_t k = b * n_ + i;
        const double om = c_.albedo[b];
        if (fixed_t_ > 0.0) {
          s.d_lin[k] = om * x[k];
          s.d[k] = (1.0 - om) * beta[b] * t4 + s.d_lin[k];
        } else {
          const double u = p > 0.0 ? (1.0 - om) * beta[b] / p : 0.0;
          s.gamma[k] = u;
          s.u[k] = u;
          s.d[k] = s.d_lin[k] = u * qx + om * x[k];
        }
      }
    }
  }
  std::size_t n() const { return n_; }
  std::size_t nBands() const { return nb_; }
  bool fixedTemperature() const { return fixed_t_ > 0.0; }
  const BandCoefficients& coefficients() const { return c_; }

 private:
  const BandCoefficients& c_;
  const PlanckBandTable& planck_;
  const std::vector<double>& j_star_;
  std::size_t n_, nb_;
  double fixed_t_;
};

/// full_b = ω_b j0_b + M_b γ_b + Λ_b D_b for every band (parallel over bands).
void applyOperators(const std::vector<BandOperator>& ops, const BandCoefficients& c,
                    const NodeState& s, std::size_t n, int threads, std::vector<double>& full) {
  full.assign(ops.size() * n, 0.0);
  parallelFor(ops.size(), threads,
              [&](std::size_t b, int) {
                const BandOperator& op = ops[b];
                const double* g = s.gamma.data() + b * n;
                const double* d = s.d.data() + b * n;
                for (std::size_t i = 0; i < n; ++i) {
                  const BandRow& row = op.rows[i];
                  double sum = c.albedo[b] * op.j0[i];
                  std::size_t k = 0;
                  for (std::size_t r = 0; r < row.runs.size(); r += 2) {
                    const std::int32_t end = row.runs[r] + row.runs[r + 1];
                    for (std::int32_t col = row.runs[r]; col < end; ++col, ++k)
                      sum += static_cast<double>(row.star[k]) * g[col] +
                             static_cast<double>(row.lam[k]) * d[col];
                  }
                  full[b * n + i] = sum;
                }
              },
              {});
}

/// One ALI step: X_b ← full_b − L_b D_b(X) + L_b D_b(X_new), with D_b linear in X_new at the
/// node (u, ω frozen; a constant part, the thermal emission at a fixed T, cancels), solved per
/// node by Sherman–Morrison:
///   (1 − L_b ω_b) X_b − L_b u_b (κ_abs · X) = r_b.
void aliStep(const std::vector<BandOperator>& ops, const BandCoefficients& c, const NodeState& s,
             const std::vector<double>& full, bool ali, std::size_t n, std::vector<double>& xn) {
  const std::size_t nb = ops.size();
  xn.assign(nb * n, 0.0);
  std::vector<double> y(nb), z(nb);
  for (std::size_t i = 0; i < n; ++i) {
    if (!ali) {
      for (std::size_t b = 0; b < nb; ++b) xn[b * n + i] = full[b * n + i];
      continue;
    }
    double qy = 0.0, qz = 0.0;
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t k = b * n + i;
      const double l = ops[b].diagonal[i];
      const double a = 1.0 - l * c.albedo[b];
      y[b] = (full[k] - l * s.d_lin[k]) / a;
      z[b] = l * s.u[k] / a;
      qy += c.abs[b] * y[b];
      qz += c.abs[b] * z[b];
    }
    const double sm = qz < 1.0 ? qy / (1.0 - qz) : 0.0;
    for (std::size_t b = 0; b < nb; ++b) xn[b * n + i] = y[b] + z[b] * sm;
  }
}

/// With a fixed temperature: out_i = 1 + ΔH/(4H) of the step a -> b (H the heating).
void heatingRatio(const BandSystem& sys, const std::vector<double>& a, const std::vector<double>& b,
                  std::vector<double>& out) {
  for (std::size_t i = 0; i < sys.n(); ++i) {
    const double ha = sys.heating(a, i), hb = sys.heating(b, i);
    out[i] = hb > 0.0 ? 1.0 + 0.25 * (ha - hb) / hb
                      : (ha > 0.0 ? 2.0 : 1.0);  // from zero: not converged
  }
}

// max |a_i − b_i| / b_i (T/T*, or the heating ratio against ones) over the nodes of the mask
// (all when it is empty).
double maskedChange(const std::vector<double>& a, const std::vector<double>& b, std::size_t n,
                    const std::vector<char>& mask) {
  const bool use_mask = !mask.empty();
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (use_mask && !mask[i]) continue;
    if (b[i] > 0.0) worst = std::max(worst, std::abs(a[i] - b[i]) / b[i]);
  }
  return worst;
}

// The start from the stellar emission alone: X_b = ω_b j0_b (the first step adds M_b γ_b).
void startingIntensities(const std::vector<BandOperator>& ops, const BandSystem& sys,
                         std::vector<double>& x) {
  const std::size_t n = sys.n(), nb = sys.nBands();
  const BandCoefficients& c = sys.coefficients();
  x.assign(nb * n, 0.0);
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t i = 0; i < n; ++i) x[b * n + i] = c.albedo[b] * ops[b].j0[i];
}

// Work arrays of the band iteration: full_b, the next X, T/T* before the step, ones.
struct BandIterationWork {
  std::vector<double> full, xn, t_old, ones;
};

// One plain (ALI) step X -> X_new with the node state s updated; returns max |ΔT/T| over the
// mask (with a fixed temperature ΔH/(4H) stands in for ΔT/T).
double plainStep(const std::vector<BandOperator>& ops, const BandSystem& sys, bool ali,
                 const std::vector<char>& mask, std::vector<double>& x, NodeState& s,
                 BandIterationWork& w) {
  const std::size_t n = sys.n(), nb = sys.nBands();
  const BandCoefficients& c = sys.coefficients();
  applyOperators(ops, c, s, n, static_cast<int>(std::min<std::size_t>(nb, 64)), w.full);
  aliStep(ops, c, s, w.full, ali, n, w.xn);
  w.t_old = s.t_ratio;
  if (sys.fixedTemperature()) heatingRatio(sys, w.xn, x, w.t_old);  // ΔH/(4H) stands in for ΔT/T
  x.swap(w.xn);
  sys.state(x, s);
  return maskedChange(sys.fixedTemperature() ? w.t_old : s.t_ratio,
                      sys.fixedTemperature() ? w.ones : w.t_old, n, mask);
}

// Residual: max |ΔT/T| (fixed T: ΔH/(4H)) of one more plain step from the returned solution.
double bandResidual(const std::vector<BandOperator>& ops, const BandSystem& sys,
                    const std::vector<char>& mask, const std::vector<double>& x,
                    const NodeState& s) {
  const std::size_t n = sys.n(), nb = sys.nBands();
  std::vector<double> full;
  applyOperators(ops, sys.coefficients(), s, n, static_cast<int>(nb), full);
  NodeState s2 = s;
  if (sys.fixedTemperature()) {
    std::vector<double> hr(n);
    heatingRatio(sys, full, x, hr);
    return maskedChange(hr, std::vector<double>(n, 1.0), n, mask);
  }
  sys.state(full, s2);
  return maskedChange(s2.t_ratio, s.t_ratio, n, mask);
}

// The accelerated iteration for the diffuse intensities x = X [b * n + i] and their node
// state s (ALI, optionally with Ng steps), as the grey solver's; the balance per cell is
// ∫ κ_abs,λ J_λ dλ = ∫ κ_abs,λ B_λ(T) dλ (docs/model.md §7.1).
IterationResult iterate(const std::vector<BandOperator>& ops, const BandSystem& sys,
                        const IterationOptions& opt, std::vector<double>& x, NodeState& s) {
  const bool ali = opt.acceleration != Acceleration::None;
  IterationResult res;
  startingIntensities(ops, sys, x);
  sys.state(x, s);
  BandIterationWork work;
  work.ones.assign(sys.n(), 1.0);
  acceleratedIteration(
      opt, x, [&] { return plainStep(ops, sys, ali, opt.mask, x, s, work); },
      [&](std::vector<std::vector<double>>& history) {
        if (!ngStepWeightedByHeating(history, sys.n(), sys.nBands(),
                                     [&](std::size_t i) { return sys.heating(x, i); }, x))
          return false;
        sys.state(x, s);
        return true;
      },
      res);
  res.residual = bandResidual(ops, sys, opt.mask, x, s);
  return res;
}

}  // namespace

namespace {

struct BandFields {
  const MeridionalGrid& grid;
  const NodeState& state;
  std::size_t n;
  // S_b(x) at a ray sample of band b: ω_b J*_b(x) + γ_b(x) A*(x) + D_b(x).
  double source(const RayContext& ctx, double albedo, std::size_t b, const RaySample& smp) const {
    double jb = 0.0, a = 0.0;
    ctx.stellar(smp.rho, smp.z, jb, a);
    const auto st = sampleStencil(grid, smp);
    double g = 0.0, d = 0.0;
    for (int k = 0; k < 4; ++k) {
      if (st.weight[k] == 0.0) continue;
      g += st.weight[k] * state.gamma[b * n + st.node[k]];
      d += st.weight[k] * state.d[b * n + st.node[k]];
    }
    return albedo * jb + g * a + d;
  }
};

/// Diffuse moments of band b at (ϱ, z) for the given directions.
RadiationMoments bandMoments(const GreyMedium& medium, const BandFields& fields,
                             const RayContext& ctx, double albedo, std::size_t b,
                             const std::vector<Direction>& dirs, const MarchControl& control,
                             double rho, double z, std::vector<RaySample>& scratch) {
  return rayMoments(medium, fields.grid, dirs, control, rho, z, scratch,
                    [&](const RaySample& s) { return fields.source(ctx, albedo, b, s); });
}

// What the stages after the operators read: the source grid, each band's medium and ray
// context, the directions and the settings.
struct BandStages {
  const MeridionalGrid& grid;
  const std::vector<GreyMedium>& media;
  const std::vector<RayContext>& ctx;
  const std::vector<Direction>& dirs;
  const BandRTSettings& bs;
};

// Each band's ray context (J*_b and A* on the rays, star on or off) and medium (the reference
// opacity times the band's relative extinction).
void bandRays(const MeridionalGrid& grid, const GreyMedium& reference,
              const StellarAbsorption& absorption, bool star, const BandRTResult& res,
              std::vector<RayContext>& ctx, std::vector<GreyMedium>& media) {
  const BandCoefficients& c = res.coef;
  for (std::size_t b = 0; b < c.nBands(); ++b) {
    ctx.push_back({grid, res.tau_table, absorption, c.star_fraction[b], c.ext_rt[b], star});
    media.push_back(bandMedium(reference, c.ext_rt[b]));
  }
}

// The source nodes' ϱ [R*], s and stellar τ_r, and each band's J*_b [σT*⁴/π] on them
// (j_star[b * n + k]).
void bandSourceNodes(const MeridionalGrid& grid, const std::vector<RayContext>& ctx,
                     BandRTResult& res, std::vector<double>& j_star) {
  const std::size_t nb = ctx.size(), n = static_cast<std::size_t>(grid.size());
  res.src_rho.resize(n);
  res.src_s.resize(n);
  res.src_tau.resize(n);
  j_star.assign(nb * n, 0.0);
  for (int i = 0; i < grid.nRho(); ++i) {
    for (int j = 0; j < grid.nS(); ++j) {
      const std::size_t k = static_cast<std::size_t>(grid.index(i, j));
      const double rho = grid.rhoNodes()[i], z = grid.sNodes()[j] * rho;
      res.src_rho[k] = rho;
      res.src_s[k] = grid.sNodes()[j];
      res.src_tau[k] = res.tau_table.tau(rho, z);
      for (std::size_t b = 0; b < nb; ++b) {
        double a = 0.0;
        ctx[b].stellar(rho, z, j_star[b * n + k], a);
      }
    }
  }
}

// Progress of band b's rows as a part of the "lambda" stage over all nb bands.
ProgressFn bandProgress(const StageProgress& progress, std::size_t b, std::size_t nb) {
  if (!progress) return {};
  return [progress, b, nb](std::size_t d, std::size_t t) { progress("lambda", b * t + d, nb * t); };
}

// The operators of every band on the n source nodes (progress "lambda" over all bands).
std::vector<BandOperator> bandOperators(const std::vector<GreyMedium>& media,
                                        const std::vector<RayContext>& ctx,
                                        const std::vector<Direction>& dirs,
                                        const GreyRTSettings& st, const StageProgress& progress,
                                        std::size_t n, BandRTResult& res) {
  const std::size_t nb = ctx.size();
  const int threads = std::max(1, st.threads);
  std::vector<BandOperator> ops;
  for (std::size_t b = 0; b < nb; ++b) {
    ops.push_back(buildBandOperator(media[b], ctx[b], dirs, st.march, threads,
                                    bandProgress(progress, b, nb)));
    res.lambda_nonzeros.push_back(ops.back().nonZeros());
    res.lambda_steps += ops.back().steps;
    res.lambda_rays += static_cast<long long>(n * dirs.size());
  }
  return ops;
}

// f, τ_r, each band's diffuse flux and T/T* at the output point k of (r [R*], θ [rad])
// (docs/model.md §7.1).
void bandOutputPoint(const BandStages& p, const BandFields& fields, const PlanckBandTable& planck,
                     std::size_t k, std::vector<RaySample>& scratch, BandRTResult& res) {
  const GreyRTSettings& st = p.bs.grid;
  const BandCoefficients& c = res.coef;
  const std::size_t nb = c.nBands(), nt = res.theta.size(), nout = res.r.size() * nt;
  const double r = res.r[k / nt], th = res.theta[k % nt];
  const double sn = std::sin(th), cs = std::cos(th), rho = r * sn, z = r * cs;
  const double tau = res.tau_table.tau(rho, z), scale = r * r / constants::kPi;
  double heating = 0.0, fr = 0.0, ft = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    const RadiationMoments m = bandMoments(p.media[b], fields, p.ctx[b], c.albedo[b], b, p.dirs,
                                           st.march, rho, z, scratch);
    double jb = 0.0, a = 0.0;
    p.ctx[b].stellar(rho, z, jb, a);
    heating += c.abs[b] * (jb + m.j);
    // Light scattered into the forward peak (transport scaling) travels with the starlight:
    // in the file's convention it is diffuse, radial.
    const double forward =
        st.star ? c.star_fraction[b] * (std::exp(-c.ext_rt[b] * tau) - std::exp(-c.ext[b] * tau))
                : 0.0;
    const double frb = (m.f_rho * sn + m.f_z * cs) * scale + forward;
    const double ftb = (m.f_rho * cs - m.f_z * sn) * scale;  // θ̂ = (cos θ, −sin θ) in (ϱ, z)
    res.f_r_diff_band[b * nout + k] = frb;
    res.f_theta_diff_band[b * nout + k] = ftb;
    fr += frb;
    ft += ftb;
  }
  res.tau[k] = tau;
  res.f_r[k] = (st.star ? std::exp(-tau) : 0.0) + fr;
  res.f_theta[k] = ft;
  res.temperature_ratio[k] = p.bs.fixed_temperature_ratio > 0.0
                                 ? p.bs.fixed_temperature_ratio
                                 : planck.temperatureRatio(heating, 0.0);
}

// Band fluxes and temperature on the (r, θ) output grid (parallel over the points).
void bandOutputField(const BandStages& p, const BandFields& fields, const PlanckBandTable& planck,
                     const StageProgress& progress, BandRTResult& res) {
  const GreyRTSettings& st = p.bs.grid;
  const int threads = std::max(1, st.threads);
  const std::size_t nb = res.coef.nBands();
  res.r = st.out_r;
  res.theta = st.out_theta;
  const std::size_t nr = res.r.size(), nt = res.theta.size(), nout = nr * nt;
  for (auto* v : {&res.f_r, &res.f_theta, &res.tau, &res.temperature_ratio}) v->assign(nout, 0.0);
  res.f_r_diff_band.assign(nb * nout, 0.0);
  res.f_theta_diff_band.assign(nb * nout, 0.0);
  std::vector<std::vector<RaySample>> scratch(threads);
  parallelFor(
      nout, threads,
      [&](std::size_t k, int tid) { bandOutputPoint(p, fields, planck, k, scratch[tid], res); },
      stageFn(progress, "output"));
}

// Diffuse luminosity [L*] through the sphere of radius big_r [R*] enclosing the dust,
// L/L* = (R²/π) ∫_0^1 F_r dμ (both hemispheres): Gauss–Legendre in μ, stratified directions.
double escapedLuminosity(const BandStages& p, const BandFields& fields, const BandCoefficients& c,
                         double big_r, const ProgressFn& progress) {
  std::vector<std::vector<RaySample>> scratch(std::max(1, p.bs.grid.threads));
  return escapedThroughSphere(
      p.bs, big_r, progress,
      [&](double rho, double z, double sn, double mu, const std::vector<Direction>& rd, int tid) {
        double f = 0.0;
        for (std::size_t b = 0; b < c.nBands(); ++b) {
          const RadiationMoments m = bandMoments(p.media[b], fields, p.ctx[b], c.albedo[b], b, rd,
                                                 p.bs.grid.march, rho, z, scratch[tid]);
          f += m.f_rho * sn + m.f_z * mu;
        }
        return f;
      });
}

// Starlight [L*] removed from the direct beam: Σ_b f*_b ∫_0^μ_hi (1 − e^(−κ_b τ)) dμ over the
// dust wedge (both hemispheres), trapezoidal in μ.
double extinctedLuminosity(const GreyMedium& reference, const BandCoefficients& c,
                           const RadialOpticalDepth& tau_table) {
  const double s_hi = reference.bounds().s_hi, mu_hi = s_hi / std::sqrt(1.0 + s_hi * s_hi);
  const int m = 20000;
  double extincted = 0.0;
  for (std::size_t b = 0; b < c.nBands(); ++b) {
    double sum = 0.0;
    for (int q = 0; q <= m; ++q) {
      const double mu = mu_hi * q / m, s = mu / std::sqrt(1.0 - mu * mu);
      const double v =
          -std::expm1(-c.ext_rt[b] * tau_table.columnTau(std::min(s, s_hi * (1.0 - 1e-12))));
      sum += (q == 0 || q == m ? 0.5 : 1.0) * v;
    }
    extincted += c.star_fraction[b] * sum * mu_hi / m;
  }
  return extincted;
}

// Energy check [L*] (docs/model.md §7.1): the diffuse luminosity through a sphere enclosing the
// dust (1.02 times the enclosing radius) against the starlight removed from the direct beam.
BandEnergyBalance bandEnergyBalance(const GreyMedium& reference, const BandStages& p,
                                    const BandFields& fields, const BandRTResult& res,
                                    const ProgressFn& progress) {
  BandEnergyBalance e;
  const double big_r = reference.bounds().enclosingRadius() * 1.02;
  e.escaped = escapedLuminosity(p, fields, res.coef, big_r, progress);
  e.extincted = extinctedLuminosity(reference, res.coef, res.tau_table);
  return e;
}

}  // namespace

double rimTemperatureRatioAtTau1(const BandRTResult& res, int n_s) {
  for (std::size_t k = n_s; k < res.src_tau.size(); k += n_s) {
    const double t0 = res.src_tau[k - n_s], t1 = res.src_tau[k];
    if (t0 <= 1.0 && t1 > 1.0) {
      const double u = (1.0 - t0) / (t1 - t0);
      return res.src_t_ratio[k - n_s] + u * (res.src_t_ratio[k] - res.src_t_ratio[k - n_s]);
    }
  }
  return std::nan("");
}

BandRTResult solveBandRadiativeTransfer(const GreyMedium& reference, const BandOptics& optics,
                                        const BandRTSettings& bs, const StageProgress& progress) {
  const GreyRTSettings& st = bs.grid;
  BandRTResult res;
  res.coef = bandCoefficients(optics, bs.scattering);
  const BandCoefficients& c = res.coef;
  const MeridionalGrid grid(st.rho_nodes, st.s_nodes);
  const std::size_t n = static_cast<std::size_t>(grid.size());

  auto t0 = std::chrono::steady_clock::now();
  if (st.star)
    res.tau_table =
        RadialOpticalDepth(reference, st.tau_table_drho, st.tau_table_ns, st.tau_table_substeps);
  const StellarAbsorption absorption(c);
  std::vector<RayContext> ctx;
  std::vector<GreyMedium> media;
  bandRays(grid, reference, absorption, st.star, res, ctx, media);
  std::vector<double> j_star;
  bandSourceNodes(grid, ctx, res, j_star);
  res.seconds_tau = secondsSince(t0);

  // Operators per band.
  t0 = std::chrono::steady_clock::now();
  const std::vector<Direction> dirs = meridionalDirections(st.n_mu, st.n_phi, st.mu_breaks);
  std::vector<BandOperator> ops = bandOperators(media, ctx, dirs, st, progress, n, res);
  res.seconds_lambda = secondsSince(t0);

  // Iteration.
  t0 = std::chrono::steady_clock::now();
  const PlanckBandTable planck(optics.edges_um, c.abs, optics.t_star_k);
  const BandSystem sys(c, planck, j_star, n, bs.fixed_temperature_ratio);
  IterationOptions opts = st.iteration;
  opts.mask = convergenceMask(res.src_tau, st.tau_converge, res.converge_nodes);
  opts.progress = stageFn(progress, "iterate");
  NodeState state;
  res.iteration = iterate(ops, sys, opts, res.src_j_diff, state);
  res.src_t_ratio = state.t_ratio;
  res.seconds_iteration = secondsSince(t0);
  if (progress)
    progress("iterate", static_cast<std::size_t>(res.iteration.iterations),
             static_cast<std::size_t>(res.iteration.iterations));
  { std::vector<BandOperator>().swap(ops); }

  // Band fluxes and temperature on the output grid.
  t0 = std::chrono::steady_clock::now();
  const BandFields fields{grid, state, n};
  const BandStages stages{grid, media, ctx, dirs, bs};
  bandOutputField(stages, fields, planck, progress, res);
  res.seconds_output = secondsSince(t0);

  // Energy check.
  if (st.star && bs.energy_n_mu > 0 && bs.energy_n_points > 0) {
    t0 = std::chrono::steady_clock::now();
    res.energy = bandEnergyBalance(reference, stages, fields, res, stageFn(progress, "energy"));
    res.seconds_energy = secondsSince(t0);
  }
  return res;
}

}  // namespace dustflow::rt
