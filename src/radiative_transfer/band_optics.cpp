#include "dustflow/radiative_transfer/band_optics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dustflow/core/units.h"
#include "dustflow/optics/band_efficiency.h"
#include "dustflow/optics/mie.h"
#include "dustflow/optics/planck_average.h"

namespace dustflow::rt {

namespace {
constexpr double kTailMin_um = 1e-4;  // open outer bands: Planck fractions down to / up to these
constexpr double kTailMax_um = 1e8;
}  // namespace

Scattering parseScattering(const std::string& name) {
  if (name == "none") return Scattering::None;
  if (name == "isotropic") return Scattering::Isotropic;
  if (name == "henyey_greenstein") return Scattering::HenyeyGreenstein;
  throw std::invalid_argument("unknown scattering '" + name + "' (none, isotropic, henyey_greenstein)");
}

const char* toString(Scattering s) {
  switch (s) {
    case Scattering::None: return "none";
    case Scattering::Isotropic: return "isotropic";
    case Scattering::HenyeyGreenstein: return "henyey_greenstein";
  }
  return "?";
}

std::vector<double> logBandEdges(double lo, double hi, int n) {
  if (!(lo > 0.0 && hi > lo && n >= 1)) throw std::invalid_argument("logBandEdges: need 0 < lo < hi, n >= 1");
  std::vector<double> e(n + 1);
  for (int i = 0; i <= n; ++i) e[i] = lo * std::pow(hi / lo, static_cast<double>(i) / n);
  e[0] = lo;
  e[n] = hi;
  return e;
}

BandOptics mieBandOptics(const OpticalConstants& constants, double radius_um, double t_star_k,
                         const std::vector<double>& edges) {
  BandOptics o;
  o.edges_um = edges;
  o.t_star_k = t_star_k;
  o.grain_radius_um = radius_um;
  o.optical_constants = constants.source;
  o.q_ext_star = planckAverage(constants, radius_um, t_star_k).q_ext;
  // The band means every grain uses too (uniform in ln λ, optics/band_efficiency.h).
  const BandMeans m = bandMeans(constants, radius_um, edges);
  o.q_abs = m.q_abs;
  o.q_sca = m.q_sca;
  for (std::size_t b = 0; b < m.q_sca.size(); ++b)
    o.g.push_back(m.q_sca[b] > 0.0 ? m.g_q_sca[b] / m.q_sca[b] : 0.0);
  return o;
}

BandOptics constantBandOptics(const std::vector<double>& edges, double t_star_k, double q_abs,
                              double q_sca, double g) {
  BandOptics o;
  o.edges_um = edges;
  o.t_star_k = t_star_k;
  const std::size_t nb = edges.size() - 1;
  o.q_abs.assign(nb, q_abs);
  o.q_sca.assign(nb, q_sca);
  o.g.assign(nb, g);
  o.q_ext_star = q_abs + q_sca;
  return o;
}


BandCoefficients bandCoefficients(const BandOptics& o, Scattering scattering) {
  BandCoefficients c;
  const std::size_t nb = o.nBands();
  const double norm = 1.0 / o.q_ext_star;
  for (std::size_t b = 0; b < nb; ++b) {
    const double ext = o.qExt(b) * norm;
    double sca = o.q_sca[b] * norm;
    if (scattering == Scattering::HenyeyGreenstein) sca *= 1.0 - o.g[b];  // transport cross-section
    const double ext_rt = scattering == Scattering::HenyeyGreenstein ? o.q_abs[b] * norm + sca : ext;
    c.ext.push_back(ext);
    c.ext_rt.push_back(ext_rt);
    if (scattering == Scattering::None) {
      c.abs.push_back(ext);
      c.albedo.push_back(0.0);
    } else {
      c.abs.push_back(o.q_abs[b] * norm);
      c.albedo.push_back(ext_rt > 0.0 ? sca / ext_rt : 0.0);
    }
  }
  c.star_fraction = dustflow::planckBandFractions(o.t_star_k, o.edges_um);
  return c;
}

PlanckBandTable::PlanckBandTable(const std::vector<double>& edges, const std::vector<double>& kappa,
                                 double t_star_k)
    : kappa_(kappa), t_star_(t_star_k) {
  // T from 2 K to 3 T*, 40 nodes per e-fold; linear interpolation in ln T (error ~1e-5).
  const double t_lo = 2.0, t_hi = 3.0 * t_star_k;
  ln_t0_ = std::log(t_lo / t_star_k);
  n_t_ = static_cast<int>(std::ceil(40.0 * std::log(t_hi / t_lo))) + 1;
  d_ln_t_ = (std::log(t_hi / t_star_k) - ln_t0_) / (n_t_ - 1);
  const std::size_t nb = kappa_.size();
  beta_.resize(static_cast<std::size_t>(n_t_) * nb);
  p_.resize(n_t_);
  for (int i = 0; i < n_t_; ++i) {
    const std::vector<double> f = dustflow::planckBandFractions(t_star_k * std::exp(ln_t0_ + i * d_ln_t_), edges);
    double p = 0.0;
    for (std::size_t b = 0; b < nb; ++b) {
      beta_[i * nb + b] = f[b];
      p += kappa_[b] * f[b];
    }
    p_[i] = p;
  }
}

double PlanckBandTable::fractions(double t_ratio, double* beta) const {
  const std::size_t nb = kappa_.size();
  const double x = (std::log(std::max(t_ratio, 1e-300)) - ln_t0_) / d_ln_t_;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, n_t_ - 2);
  const double u = std::clamp(x - i, 0.0, 1.0);
  double p = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    beta[b] = beta_[i * nb + b] + u * (beta_[(i + 1) * nb + b] - beta_[i * nb + b]);
    p += kappa_[b] * beta[b];
  }
  return p;
}

double PlanckBandTable::meanAt(double t_ratio) const {
  const double x = (std::log(std::max(t_ratio, 1e-300)) - ln_t0_) / d_ln_t_;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, n_t_ - 2);
  const double u = std::clamp(x - i, 0.0, 1.0);
  return p_[i] + u * (p_[i + 1] - p_[i]);
}

double PlanckBandTable::temperatureRatio(double heating, double guess) const {
  if (!(heating > 0.0)) return 0.0;
  // Fixed point t = (H / P(t))^¼: converges since |d ln P / d ln T| < 4.
  double t = guess > 0.0 ? guess : std::pow(heating / std::max(meanAt(0.1), 1e-300), 0.25);
  for (int it = 0; it < 60; ++it) {
    const double tn = std::pow(heating / std::max(meanAt(t), 1e-300), 0.25);
    if (std::abs(tn - t) <= 1e-13 * t) return tn;
    t = tn;
  }
  return t;
}

}  // namespace dustflow::rt
