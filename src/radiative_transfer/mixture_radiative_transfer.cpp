#include "dustflow/radiative_transfer/mixture_radiative_transfer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "dustflow/core/units.h"
#include "dustflow/radiative_transfer/grey_rt_flux.h"
#include "dustflow/radiative_transfer/grey_rt_lambda.h"
#include "band_ray_sums.h"

namespace dustflow::rt {

namespace {

// Presence below this counts as this in the ratios that define ω_b and g_s,b at a node, so
// that an empty node carries the source function the dust would have there (continuous across
// a sublimation front) while its opacity stays zero.
constexpr double kPresenceFloor = 1e-9;

/// The medium κ_ref(x) m(x) with m bilinear on the source grid (node values `m`).
GreyMedium scaledByNodes(const GreyMedium& reference, const MeridionalGrid& grid,
                         std::vector<double> m) {
  struct Data {
    GreyMedium reference;
    MeridionalGrid grid;
    std::vector<double> m;
  };
  auto d = std::make_shared<Data>(Data{reference, grid, std::move(m)});
  return GreyMedium(
      [d](double rho, double abs_z) {
        const double k = d->reference.opacity(rho, abs_z);
        return k > 0.0 ? k * d->grid.interpolate(d->m, rho, abs_z / rho) : 0.0;
      },
      reference.bounds(), reference.starRadius());
}

/// The mixture's optics, its stellar terms and the presence on the nodes.
class Mixture {
 public:
  Mixture(const std::vector<MixtureSpecies>& species, const std::vector<double>& weight,
          std::size_t n, Scattering scattering)
      : ns_(species.size()), nb_(species.front().optics.nBands()), n_(n), weight_(weight) {
    for (const MixtureSpecies& sp : species) {
      if (sp.optics.edges_um != species.front().optics.edges_um ||
          sp.optics.t_star_k != species.front().optics.t_star_k)
        throw std::invalid_argument("mixture: every species must share the bands and the star");
      coef_.push_back(bandCoefficients(sp.optics, scattering));
      x_.push_back(sp.tau_share);
    }
    if (weight_.size() != ns_ * n_) throw std::invalid_argument("mixture: presence size");
  }
  std::size_t nSpecies() const { return ns_; }
  std::size_t nBands() const { return nb_; }
  std::size_t n() const { return n_; }
  const BandCoefficients& coef(std::size_t s) const { return coef_[s]; }
  const std::vector<BandCoefficients>& coefs() const { return coef_; }
  double share(std::size_t s) const { return x_[s]; }
  double presence(std::size_t s, std::size_t i) const { return weight_[s * n_ + i]; }
  /// Node values of band b's ray extinction per unit reference opacity, Σ_s x_s W_s ext_rt.
  std::vector<double> bandExtinction(std::size_t b) const {
    std::vector<double> m(n_, 0.0);
    for (std::size_t s = 0; s < ns_; ++s)
      for (std::size_t i = 0; i < n_; ++i) m[i] += x_[s] * coef_[s].ext_rt[b] * presence(s, i);
    return m;
  }

 private:
  std::size_t ns_, nb_, n_;
  std::vector<BandCoefficients> coef_;
  std::vector<double> x_;
  const std::vector<double>& weight_;
};

/// The star seen through the mixture: each band's stellar τ is Σ_s x_s ext_s,b N_s(x) with the
/// species' radial columns N_s; J*_b = f*_b e^-τ_b / (4 r²), A*_s = Σ_c a_s,c J*_c.
class MixtureStar {
 public:
  MixtureStar(const Mixture& mix, const std::vector<RadialOpticalDepth>& columns, bool enabled)
      : mix_(mix), columns_(columns), enabled_(enabled) {}
  bool enabled() const { return enabled_; }
  /// Σ_s x_s N_s(x): the mixture's stellar-mean τ_r.
  double tauMix(double rho, double z) const {
    if (!enabled_) return 0.0;
    double t = 0.0;
    for (std::size_t s = 0; s < mix_.nSpecies(); ++s)
      t += mix_.share(s) * columns_[s].tau(rho, z);
    return t;
  }
  /// The species' columns N_s at (ϱ, z) into `col`.
  void columns(double rho, double z, double* col) const {
    for (std::size_t s = 0; s < mix_.nSpecies(); ++s) col[s] = columns_[s].tau(rho, z);
  }
  /// The species' whole columns along the ray of slope s beyond the dust (ϱ >= ϱ_hi).
  void columnsFar(double s_slope, double* col) const {
    for (std::size_t s = 0; s < mix_.nSpecies(); ++s)
      col[s] = enabled_ ? columns_[s].columnTau(s_slope) : 0.0;
  }
  /// τ of band b from the columns, the rays' (transport) extinction or the true one.
  double bandTau(const double* col, std::size_t b, bool transport) const {
    double t = 0.0;
    for (std::size_t s = 0; s < mix_.nSpecies(); ++s)
      t += mix_.share(s) * (transport ? mix_.coef(s).ext_rt[b] : mix_.coef(s).ext[b]) * col[s];
    return t;
  }
  /// J*_b for every band into `j` and A*_s for every species into `a` at (ϱ, z) [σT*⁴/π].
  void at(double rho, double z, double* j, double* a) const {
    const std::size_t nb = mix_.nBands(), ns = mix_.nSpecies();
    if (!enabled_) {
      std::fill(j, j + nb, 0.0);
      std::fill(a, a + ns, 0.0);
      return;
    }
    double col[16];
    columns(rho, z, col);
    const double inv = 1.0 / (4.0 * (rho * rho + z * z));
    const std::vector<double>& f = mix_.coef(0).star_fraction;
    for (std::size_t b = 0; b < nb; ++b) j[b] = f[b] * std::exp(-bandTau(col, b, true)) * inv;
    for (std::size_t s = 0; s < ns; ++s) {
      double sum = 0.0;
      for (std::size_t b = 0; b < nb; ++b) sum += mix_.coef(s).abs[b] * j[b];
      a[s] = sum;
    }
  }

 private:
  const Mixture& mix_;
  const std::vector<RadialOpticalDepth>& columns_;
  bool enabled_;
};

/// A row of band b's operators: per touched node (runs of consecutive indices) the channels
/// [Λ on D_b, the rays' J*_b on ω_b, A*_s on g_s,b for each species] (stride 2 + n_s).
struct MixtureRow {
  std::vector<std::int32_t> runs;
  std::vector<float> value;
  double diag = 0.0;
  long long steps = 0;
};

struct MixtureOperator {
  std::vector<MixtureRow> rows;
  std::vector<double> diagonal;
  long long steps = 0;
  std::size_t non_zeros = 0;
};

struct MixtureScratch {
  std::vector<double> acc;  // [node * channels + c]
  std::vector<char> used;
  std::vector<std::int32_t> touched;
  std::vector<RaySample> samples;
  std::vector<double> j, a;
};

// Adds one ray's samples (direction weight wd = w_d/4π) to the row's node channels.
void addMixtureSamples(const MeridionalGrid& grid, const MixtureStar& star, std::size_t b,
                       std::size_t channels, double wd, MixtureScratch& sc) {
  for (const RaySample& smp : sc.samples) {
    const double w = wd * smp.weight;
    star.at(smp.rho, smp.z, sc.j.data(), sc.a.data());
    const auto st = sampleStencil(grid, smp);
    for (int k = 0; k < 4; ++k) {
      if (st.weight[k] == 0.0) continue;
      const int node = st.node[k];
      touchNode(sc.used, sc.touched, node);
      double* acc = sc.acc.data() + static_cast<std::size_t>(node) * channels;
      const double ws = w * st.weight[k];
      acc[0] += ws;
      acc[1] += ws * sc.j[b];
      for (std::size_t s = 0; s + 2 < channels; ++s) acc[2 + s] += ws * sc.a[s];
    }
  }
}

// Moves the accumulated channels into row idx (float, by node, in runs).
void finishMixtureRow(std::size_t idx, std::size_t channels, MixtureScratch& sc, MixtureRow& row) {
  std::sort(sc.touched.begin(), sc.touched.end());
  row.value.reserve(sc.touched.size() * channels);
  for (std::int32_t node : sc.touched) {
    double* acc = sc.acc.data() + static_cast<std::size_t>(node) * channels;
    if (node == static_cast<std::int32_t>(idx)) row.diag = acc[0];
    appendToRuns(row.runs, node);
    for (std::size_t c = 0; c < channels; ++c) {
      row.value.push_back(static_cast<float>(acc[c]));
      acc[c] = 0.0;
    }
    sc.used[node] = 0;
  }
  sc.touched.clear();
}

struct OperatorInputs {
  const MeridionalGrid& grid;
  const MixtureStar& star;
  const std::vector<Direction>& dirs;
  const MarchControl& control;
  int threads;
};

// Band b's operators from backward rays from every source node (parallel over rows).
MixtureOperator buildMixtureOperator(const OperatorInputs& in, const GreyMedium& medium,
                                     std::size_t b, std::size_t ns, const ProgressFn& progress) {
  const std::size_t n = static_cast<std::size_t>(in.grid.size()), channels = 2 + ns;
  const int nt = std::max(1, in.threads);
  const double inv4pi = 1.0 / (4.0 * constants::kPi);
  std::vector<MixtureRow> rows(n);
  std::vector<MixtureScratch> scratch(nt);
  for (auto& s : scratch) {
    s.acc.assign(n * channels, 0.0);
    s.used.assign(n, 0);
    s.j.resize(64);
    s.a.resize(16);
  }
  parallelFor(
      n, nt,
      [&](std::size_t idx, int tid) {
        MixtureScratch& sc = scratch[tid];
        const int i = static_cast<int>(idx) / in.grid.nS(), j = static_cast<int>(idx) % in.grid.nS();
        const double rho0 = in.grid.rhoNodes()[i], z0 = in.grid.sNodes()[j] * rho0;
        for (const Direction& d : in.dirs) {
          rows[idx].steps += marchRay(medium, &in.grid, in.control, rho0, z0, d.m, sc.samples).steps;
          addMixtureSamples(in.grid, in.star, b, channels, d.weight * inv4pi, sc);
        }
        finishMixtureRow(idx, channels, sc, rows[idx]);
      },
      progress);
  MixtureOperator op;
  op.diagonal.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    op.diagonal[i] = rows[i].diag;
    op.steps += rows[i].steps;
    op.non_zeros += rows[i].value.size() / channels;
  }
  op.rows = std::move(rows);
  return op;
}

/// The node state implied by the diffuse intensities X: T_s, the band albedo ω_b, the emission
/// shapes g_s,b ([(s nb + b) n + i]), the smooth source part D_b and its part linear in X.
struct MixtureState {
  std::vector<double> t_ratio;  // [s * n + i]
  std::vector<double> omega;    // [b * n + i]
  std::vector<double> g;        // [(s * nb + b) * n + i]
  std::vector<double> d;        // [b * n + i]
};

class MixtureSystem {
 public:
  MixtureSystem(const Mixture& mix, const std::vector<PlanckBandTable>& planck,
                const std::vector<double>& j_star)
      : mix_(mix), planck_(planck), j_star_(j_star) {}
  std::size_t n() const { return mix_.n(); }
  std::size_t nBands() const { return mix_.nBands(); }
  std::size_t nSpecies() const { return mix_.nSpecies(); }
  const Mixture& mixture() const { return mix_; }

  /// q_s = Σ_b a_s,b X_b (the diffuse heating of species s per unit of its τ).
  double diffuseHeating(const std::vector<double>& x, std::size_t s, std::size_t i) const {
    double q = 0.0;
    for (std::size_t b = 0; b < nBands(); ++b) q += mix_.coef(s).abs[b] * x[b * n() + i];
    return q;
  }
  double starHeating(std::size_t s, std::size_t i) const {
    double q = 0.0;
    for (std::size_t b = 0; b < nBands(); ++b) q += mix_.coef(s).abs[b] * j_star_[b * n() + i];
    return q;
  }
  /// Σ_s of the species' total heating (the weights of the Ng norm).
  double heating(const std::vector<double>& x, std::size_t i) const {
    double h = 0.0;
    for (std::size_t s = 0; s < nSpecies(); ++s)
      h += starHeating(s, i) + diffuseHeating(x, s, i);
    return h;
  }
  void state(const std::vector<double>& x, MixtureState& st) const;

 private:
  void nodeState(const std::vector<double>& x, std::size_t i, MixtureState& st,
                 std::vector<double>& beta) const;
  const Mixture& mix_;
  const std::vector<PlanckBandTable>& planck_;
  const std::vector<double>& j_star_;
};

void MixtureSystem::nodeState(const std::vector<double>& x, std::size_t i, MixtureState& st,
                              std::vector<double>& beta) const {
  const std::size_t nb = nBands(), ns = nSpecies(), nn = n();
  for (std::size_t b = 0; b < nb; ++b) {
    double ext = 0.0, sca = 0.0;
    for (std::size_t s = 0; s < ns; ++s) {
      const double w = mix_.share(s) * std::max(mix_.presence(s, i), kPresenceFloor);
      ext += w * mix_.coef(s).ext_rt[b];
      sca += w * mix_.coef(s).ext_rt[b] * mix_.coef(s).albedo[b];
    }
    st.omega[b * nn + i] = ext > 0.0 ? sca / ext : 0.0;
    st.d[b * nn + i] = st.omega[b * nn + i] * x[b * nn + i];
    for (std::size_t s = 0; s < ns; ++s) st.g[(s * nb + b) * nn + i] = ext;  // held: 1/ext below
  }
  for (std::size_t s = 0; s < ns; ++s) {
    const double q = diffuseHeating(x, s, i), h = starHeating(s, i) + q;
    const std::size_t ks = s * nn + i;
    st.t_ratio[ks] = planck_[s].temperatureRatio(h, st.t_ratio[ks]);
    const double p = planck_[s].fractions(st.t_ratio[ks], beta.data());
    const double w = mix_.share(s) * std::max(mix_.presence(s, i), kPresenceFloor);
    for (std::size_t b = 0; b < nb; ++b) {
      double& g = st.g[(s * nb + b) * nn + i];
      g = (g > 0.0 && p > 0.0) ? w * mix_.coef(s).abs[b] * beta[b] / p / g : 0.0;
      st.d[b * nn + i] += g * q;
    }
  }
}

void MixtureSystem::state(const std::vector<double>& x, MixtureState& st) const {
  const std::size_t nb = nBands(), ns = nSpecies(), nn = n();
  if (st.t_ratio.size() != ns * nn) st.t_ratio.assign(ns * nn, 0.0);
  st.omega.assign(nb * nn, 0.0);
  st.g.assign(ns * nb * nn, 0.0);
  st.d.assign(nb * nn, 0.0);
  std::vector<double> beta(nb);
  for (std::size_t i = 0; i < nn; ++i) nodeState(x, i, st, beta);
}

/// full_b = Σ (Λ_b D_b + J_b ω_b + Σ_s M_s,b g_s,b) for every band (parallel over bands).
void applyMixture(const std::vector<MixtureOperator>& ops, const MixtureSystem& sys,
                  const MixtureState& st, std::vector<double>& full) {
  const std::size_t n = sys.n(), nb = sys.nBands(), ns = sys.nSpecies(), channels = 2 + ns;
  full.assign(nb * n, 0.0);
  parallelFor(nb, static_cast<int>(nb),
              [&](std::size_t b, int) {
                const double* d = st.d.data() + b * n;
                const double* om = st.omega.data() + b * n;
                for (std::size_t i = 0; i < n; ++i) {
                  const MixtureRow& row = ops[b].rows[i];
                  double sum = 0.0;
                  const float* v = row.value.data();
                  for (std::size_t r = 0; r < row.runs.size(); r += 2) {
                    const std::int32_t end = row.runs[r] + row.runs[r + 1];
                    for (std::int32_t col = row.runs[r]; col < end; ++col, v += channels) {
                      sum += static_cast<double>(v[0]) * d[col] + static_cast<double>(v[1]) * om[col];
                      for (std::size_t s = 0; s < ns; ++s)
                        sum += static_cast<double>(v[2 + s]) * st.g[(s * nb + b) * n + col];
                    }
                  }
                  full[b * n + i] = sum;
                }
              },
              {});
}

// Solves the n×n system a q = rhs in place (Gaussian elimination, partial pivoting); false if
// singular.
bool solveSmall(std::vector<double>& a, std::vector<double>& rhs, std::size_t n) {
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[p * n + c])) p = r;
    if (!(std::abs(a[p * n + c]) > 0.0)) return false;
    if (p != c) {
      for (std::size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[p * n + k]);
      std::swap(rhs[c], rhs[p]);
    }
    for (std::size_t r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      for (std::size_t k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      rhs[r] -= f * rhs[c];
    }
  }
  for (std::size_t c = n; c-- > 0;) {
    for (std::size_t k = c + 1; k < n; ++k) rhs[c] -= a[c * n + k] * rhs[k];
    rhs[c] /= a[c * n + c];
  }
  return true;
}

/// One ALI step at every node: (1 − L_b ω_b) X_b − L_b Σ_s g_s,b q_s(X) = full_b − L_b D_b(X_old),
/// with q_s = Σ_b a_s,b X_b; X = y + Σ_s z_s q_s reduces it to an n_s × n_s system for q.
void mixtureAliStep(const std::vector<MixtureOperator>& ops, const MixtureSystem& sys,
                    const MixtureState& st, const std::vector<double>& full, bool ali,
                    std::vector<double>& xn) {
  const std::size_t n = sys.n(), nb = sys.nBands(), ns = sys.nSpecies();
  xn = full;
  if (!ali) return;
  std::vector<double> y(nb), z(ns * nb), m(ns * ns), q(ns);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t k = b * n + i;
      const double l = ops[b].diagonal[i], den = 1.0 - l * st.omega[k];
      y[b] = (full[k] - l * st.d[k]) / den;
      for (std::size_t s = 0; s < ns; ++s) z[s * nb + b] = l * st.g[(s * nb + b) * n + i] / den;
    }
    for (std::size_t s = 0; s < ns; ++s) {
      const std::vector<double>& a = sys.mixture().coef(s).abs;
      q[s] = 0.0;
      for (std::size_t b = 0; b < nb; ++b) q[s] += a[b] * y[b];
      for (std::size_t t = 0; t < ns; ++t) {
        double sum = 0.0;
        for (std::size_t b = 0; b < nb; ++b) sum += a[b] * z[t * nb + b];
        m[s * ns + t] = (s == t ? 1.0 : 0.0) - sum;
      }
    }
    if (!solveSmall(m, q, ns)) continue;  // keep the plain step at this node
    for (std::size_t b = 0; b < nb; ++b) {
      double v = y[b];
      for (std::size_t s = 0; s < ns; ++s) v += z[s * nb + b] * q[s];
      xn[b * n + i] = v;
    }
  }
}

// max |a − b| / b over the masked nodes of every species' T_s.
double speciesChange(const std::vector<double>& a, const std::vector<double>& b, std::size_t n,
                     const std::vector<char>& mask) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!mask.empty() && !mask[k % n]) continue;
    if (b[k] > 0.0) worst = std::max(worst, std::abs(a[k] - b[k]) / b[k]);
  }
  return worst;
}

struct MixtureProblem {
  const std::vector<MixtureOperator>& ops;
  const MixtureSystem& sys;
  const IterationOptions& opt;
};

// One plain (ALI) step X -> X_new with the state updated; returns max |ΔT_s/T_s| (mask).
double mixturePlainStep(const MixtureProblem& p, std::vector<double>& x, MixtureState& st,
                        std::vector<double>& full, std::vector<double>& xn) {
  applyMixture(p.ops, p.sys, st, full);
  mixtureAliStep(p.ops, p.sys, st, full, p.opt.acceleration != Acceleration::None, xn);
  const std::vector<double> t_old = st.t_ratio;
  x.swap(xn);
  p.sys.state(x, st);
  return speciesChange(st.t_ratio, t_old, p.sys.n(), p.opt.mask);
}

// The accelerated iteration (ALI, optionally Ng), as the one-species band solver's; x starts
// from `x` when it has the right size, else from the stellar terms alone.
IterationResult iterateMixture(const MixtureProblem& p, std::vector<double>& x,
                               MixtureState& st) {
  IterationResult res;
  if (x.size() != p.sys.nBands() * p.sys.n()) x.assign(p.sys.nBands() * p.sys.n(), 0.0);
  p.sys.state(x, st);
  std::vector<double> full, xn;
  acceleratedIteration(
      p.opt, x, [&] { return mixturePlainStep(p, x, st, full, xn); },
      [&](std::vector<std::vector<double>>& history) {
        if (!ngStepWeightedByHeating(history, p.sys.n(), p.sys.nBands(),
                                     [&](std::size_t i) { return p.sys.heating(x, i); }, x))
          return false;
        p.sys.state(x, st);
        return true;
      },
      res);
  std::vector<double> x2 = x;
  MixtureState st2 = st;
  res.residual = mixturePlainStep(p, x2, st2, full, xn);
  return res;
}

/// S_b at a ray sample: ω_b J*_b + Σ_s g_s,b A*_s + D_b (node values bilinear).
struct MixtureFields {
  const MeridionalGrid& grid;
  const MixtureState& state;
  const MixtureStar& star;
  std::size_t n, nb, ns;
  double source(std::size_t b, const RaySample& smp, double* j, double* a) const {
    star.at(smp.rho, smp.z, j, a);
    const auto st = sampleStencil(grid, smp);
    double v = 0.0;
    for (int k = 0; k < 4; ++k) {
      if (st.weight[k] == 0.0) continue;
      const std::size_t node = static_cast<std::size_t>(st.node[k]);
      double s_node = state.omega[b * n + node] * j[b] + state.d[b * n + node];
      for (std::size_t s = 0; s < ns; ++s) s_node += state.g[(s * nb + b) * n + node] * a[s];
      v += st.weight[k] * s_node;
    }
    return v;
  }
};

/// Diffuse moments of band b at (ϱ, z) over the directions.
RadiationMoments mixtureMoments(const GreyMedium& medium, const MixtureFields& f, std::size_t b,
                                const std::vector<Direction>& dirs, const MarchControl& control,
                                double rho, double z, std::vector<RaySample>& scratch) {
  double j[64], a[16];
  return rayMoments(medium, f.grid, dirs, control, rho, z, scratch,
                    [&](const RaySample& s) { return f.source(b, s, j, a); });
}

struct OutputInputs {
  const GreyMedium& reference;
  const std::vector<GreyMedium>& media;
  const MixtureFields& fields;
  const std::vector<PlanckBandTable>& planck;
  const std::vector<Direction>& dirs;
  const MarchControl& control;
  const Mixture& mix;
  const std::vector<std::vector<double>>& presence;  // W_s on the nodes, per species
};

// f, τ_r, each band's diffuse flux, each species' T_s and W_s at output point k.
void mixtureOutputPoint(const OutputInputs& in, std::size_t k, std::vector<RaySample>& scratch,
                        MixtureRTResult& res) {
  const std::size_t nb = in.mix.nBands(), ns = in.mix.nSpecies(), nt = res.theta.size(),
                    nout = res.r.size() * nt;
  const double r = res.r[k / nt], th = res.theta[k % nt];
  const double sn = std::sin(th), cs = std::cos(th), rho = r * sn, z = r * cs;
  const double scale = r * r / constants::kPi;
  double j[64], a[16], col[16], heat[16] = {0.0}, fr = 0.0, ft = 0.0;
  in.fields.star.at(rho, z, j, a);
  if (in.fields.star.enabled()) in.fields.star.columns(rho, z, col);
  for (std::size_t b = 0; b < nb; ++b) {
    const RadiationMoments m = mixtureMoments(in.media[b], in.fields, b, in.dirs, in.control, rho,
                                              z, scratch);
    for (std::size_t s = 0; s < ns; ++s) heat[s] += in.mix.coef(s).abs[b] * (j[b] + m.j);
    // Light scattered into the forward peak travels with the starlight: diffuse, radial.
    const double f_star = in.mix.coef(0).star_fraction[b];
    const double forward = in.fields.star.enabled()
                               ? f_star * (std::exp(-in.fields.star.bandTau(col, b, true)) -
                                           std::exp(-in.fields.star.bandTau(col, b, false)))
                               : 0.0;
    const double frb = (m.f_rho * sn + m.f_z * cs) * scale + forward;
    const double ftb = (m.f_rho * cs - m.f_z * sn) * scale;
    res.f_r_diff_band[b * nout + k] = frb;
    res.f_theta_diff_band[b * nout + k] = ftb;
    fr += frb;
    ft += ftb;
  }
  const double tau = in.fields.star.tauMix(rho, z);
  res.tau[k] = tau;
  res.f_r[k] = (in.fields.star.enabled() ? std::exp(-tau) : 0.0) + fr;
  res.f_theta[k] = ft;
  const double s_coord = std::abs(z) / std::max(rho, 1e-300);
  const bool inside = in.reference.bounds().contains(rho, std::abs(z));
  res.reference_opacity[k] = in.reference.opacity(rho, z);
  for (std::size_t s = 0; s < ns; ++s) {
    res.temperature_ratio[s * nout + k] = in.planck[s].temperatureRatio(heat[s], 0.0);
    res.weight[s * nout + k] =
        inside ? in.fields.grid.interpolate(in.presence[s], rho, s_coord) : 0.0;
  }
}

// The output grid (parallel over points).
void mixtureOutputField(const OutputInputs& in, const GreyRTSettings& st,
                        const StageProgress& progress, MixtureRTResult& res) {
  const int threads = std::max(1, st.threads);
  const std::size_t nb = in.mix.nBands(), ns = in.mix.nSpecies();
  res.r = st.out_r;
  res.theta = st.out_theta;
  const std::size_t nout = res.r.size() * res.theta.size();
  for (auto* v : {&res.f_r, &res.f_theta, &res.tau, &res.reference_opacity}) v->assign(nout, 0.0);
  res.temperature_ratio.assign(ns * nout, 0.0);
  res.weight.assign(ns * nout, 0.0);
  res.f_r_diff_band.assign(nb * nout, 0.0);
  res.f_theta_diff_band.assign(nb * nout, 0.0);
  std::vector<std::vector<RaySample>> scratch(threads);
  parallelFor(
      nout, threads, [&](std::size_t k, int tid) { mixtureOutputPoint(in, k, scratch[tid], res); },
      stageFn(progress, "output"));
}

// Diffuse luminosity [L*] through the sphere of radius big_r [R*] (as the band solver's check)
// against the starlight removed from the direct beam, Σ_b f*_b ∫ (1 − e^-τ_b) dμ over the wedge.
BandEnergyBalance mixtureEnergy(const OutputInputs& in, const BandRTSettings& bs,
                                const ProgressFn& progress) {
  const double big_r = in.reference.bounds().enclosingRadius() * 1.02;
  std::vector<std::vector<RaySample>> scratch(std::max(1, bs.grid.threads));
  BandEnergyBalance e;
  e.escaped = escapedThroughSphere(
      bs, big_r, progress,
      [&](double rho, double z, double sn, double mu, const std::vector<Direction>& rd, int tid) {
        double f = 0.0;
        for (std::size_t b = 0; b < in.mix.nBands(); ++b) {
          const RadiationMoments m =
              mixtureMoments(in.media[b], in.fields, b, rd, in.control, rho, z, scratch[tid]);
          f += m.f_rho * sn + m.f_z * mu;
        }
        return f;
      });
  const double s_hi = in.reference.bounds().s_hi, mu_hi = s_hi / std::sqrt(1.0 + s_hi * s_hi);
  const int m = 20000;
  double col[16];
  for (int q = 0; q <= m; ++q) {
    const double mu = mu_hi * q / m, s = std::min(mu / std::sqrt(1.0 - mu * mu), s_hi * (1.0 - 1e-12));
    in.fields.star.columnsFar(s, col);
    double v = 0.0;
    for (std::size_t b = 0; b < in.mix.nBands(); ++b)
      v += in.mix.coef(0).star_fraction[b] * -std::expm1(-in.fields.star.bandTau(col, b, true));
    e.extincted += (q == 0 || q == m ? 0.5 : 1.0) * v * mu_hi / m;
  }
  return e;
}

// The species' radial columns N_s = ∫ κ_ref W_s dl (empty tables without a star).
std::vector<RadialOpticalDepth> speciesColumns(const GreyMedium& reference,
                                               const MeridionalGrid& grid,
                                               const std::vector<std::vector<double>>& presence,
                                               const GreyRTSettings& st) {
  std::vector<RadialOpticalDepth> out;
  for (std::size_t s = 0; s < presence.size(); ++s) {
    if (!st.star) {
      out.emplace_back();
    } else if (s > 0 && presence[s] == presence[s - 1]) {
      out.push_back(out.back());  // the same presence: the same column
    } else {
      out.emplace_back(scaledByNodes(reference, grid, presence[s]), st.tau_table_drho,
                       st.tau_table_ns, st.tau_table_substeps);
    }
  }
  return out;
}

// The source nodes' ϱ, s, mixture τ_r and each band's J*_b ([b * n + k]).
void mixtureSourceNodes(const MeridionalGrid& grid, const MixtureStar& star, std::size_t nb,
                        MixtureRTResult& res, std::vector<double>& j_star) {
  const std::size_t n = static_cast<std::size_t>(grid.size());
  res.src_rho.resize(n);
  res.src_s.resize(n);
  res.src_tau.resize(n);
  j_star.assign(nb * n, 0.0);
  double j[64], a[16];
  for (int i = 0; i < grid.nRho(); ++i) {
    for (int jj = 0; jj < grid.nS(); ++jj) {
      const std::size_t k = static_cast<std::size_t>(grid.index(i, jj));
      const double rho = grid.rhoNodes()[i], z = grid.sNodes()[jj] * rho;
      res.src_rho[k] = rho;
      res.src_s[k] = grid.sNodes()[jj];
      res.src_tau[k] = star.tauMix(rho, z);
      star.at(rho, z, j, a);
      for (std::size_t b = 0; b < nb; ++b) j_star[b * n + k] = j[b];
    }
  }
}

void checkMixture(const std::vector<MixtureSpecies>& species, const BandRTSettings& bs) {
  if (species.empty() || species.size() > 16)
    throw std::invalid_argument("mixture: 1 to 16 species");
  if (species.front().optics.nBands() > 64) throw std::invalid_argument("mixture: at most 64 bands");
  if (bs.fixed_temperature_ratio > 0.0)
    throw std::invalid_argument("mixture: a fixed temperature is not supported");
}

}  // namespace

MixtureRTResult solveMixtureRadiativeTransfer(const GreyMedium& reference,
                                              const std::vector<MixtureSpecies>& species,
                                              const std::vector<double>& weight,
                                              const BandRTSettings& bs,
                                              const StageProgress& progress,
                                              const std::vector<double>& initial,
                                              MixtureStages stages) {
  checkMixture(species, bs);
  const GreyRTSettings& st = bs.grid;
  const MeridionalGrid grid(st.rho_nodes, st.s_nodes);
  const std::size_t n = static_cast<std::size_t>(grid.size()), ns = species.size();
  const Mixture mix(species, weight, n, bs.scattering);
  const std::size_t nb = mix.nBands();
  MixtureRTResult res;
  res.coef = mix.coefs();
  res.star_fraction = mix.coef(0).star_fraction;
  res.src_weight = weight;
  std::vector<std::vector<double>> presence(ns);
  for (std::size_t s = 0; s < ns; ++s) presence[s].assign(weight.begin() + s * n, weight.begin() + (s + 1) * n);

  auto t0 = std::chrono::steady_clock::now();
  res.columns = speciesColumns(reference, grid, presence, st);
  const MixtureStar star(mix, res.columns, st.star);
  std::vector<GreyMedium> media;
  for (std::size_t b = 0; b < nb; ++b) media.push_back(scaledByNodes(reference, grid, mix.bandExtinction(b)));
  std::vector<double> j_star;
  mixtureSourceNodes(grid, star, nb, res, j_star);
  res.seconds_tau = secondsSince(t0);

  t0 = std::chrono::steady_clock::now();
  const std::vector<Direction> dirs = meridionalDirections(st.n_mu, st.n_phi, st.mu_breaks);
  std::vector<MixtureOperator> ops;
  const OperatorInputs oin{grid, star, dirs, st.march, std::max(1, st.threads)};
  for (std::size_t b = 0; b < nb; ++b) {
    const ProgressFn pf = progress ? ProgressFn([&progress, b, nb](std::size_t d, std::size_t t) {
      progress("lambda", b * t + d, nb * t);
    })
                                   : ProgressFn{};
    ops.push_back(buildMixtureOperator(oin, media[b], b, ns, pf));
    res.lambda_nonzeros.push_back(ops.back().non_zeros);
    res.lambda_steps += ops.back().steps;
    res.lambda_rays += static_cast<long long>(n * dirs.size());
  }
  res.seconds_lambda = secondsSince(t0);

  t0 = std::chrono::steady_clock::now();
  std::vector<PlanckBandTable> planck;
  for (std::size_t s = 0; s < ns; ++s)
    planck.emplace_back(species[s].optics.edges_um, mix.coef(s).abs, species[s].optics.t_star_k);
  const MixtureSystem sys(mix, planck, j_star);
  IterationOptions opts = st.iteration;
  opts.mask = convergenceMask(res.src_tau, st.tau_converge, res.converge_nodes);
  opts.progress = stageFn(progress, "iterate");
  MixtureState state;
  res.src_j_diff = initial;
  res.iteration = iterateMixture({ops, sys, opts}, res.src_j_diff, state);
  res.src_t_ratio = state.t_ratio;
  res.seconds_iteration = secondsSince(t0);
  if (progress)
    progress("iterate", static_cast<std::size_t>(res.iteration.iterations),
             static_cast<std::size_t>(res.iteration.iterations));
  { std::vector<MixtureOperator>().swap(ops); }

  const MixtureFields fields{grid, state, star, n, nb, ns};
  const OutputInputs oin2{reference, media, fields, planck, dirs, st.march, mix, presence};
  if (stages.output) {
    t0 = std::chrono::steady_clock::now();
    mixtureOutputField(oin2, st, progress, res);
    res.seconds_output = secondsSince(t0);
  }
  if (stages.energy && st.star && bs.energy_n_mu > 0 && bs.energy_n_points > 0) {
    t0 = std::chrono::steady_clock::now();
    res.energy = mixtureEnergy(oin2, bs, stageFn(progress, "energy"));
    res.seconds_energy = secondsSince(t0);
  }
  return res;
}

double mixtureRimTemperatureRatio(const MixtureRTResult& res, std::size_t species, int n_s) {
  const std::size_t n = res.src_tau.size();
  for (std::size_t k = n_s; k < n; k += n_s) {
    const double t0 = res.src_tau[k - n_s], t1 = res.src_tau[k];
    if (t0 <= 1.0 && t1 > 1.0) {
      const double u = (1.0 - t0) / (t1 - t0);
      const double a = res.src_t_ratio[species * n + k - n_s], b = res.src_t_ratio[species * n + k];
      return a + u * (b - a);
    }
  }
  return std::nan("");
}

}  // namespace dustflow::rt
