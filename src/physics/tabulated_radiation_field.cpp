#include "dustflow/physics/tabulated_radiation_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "dustflow/core/input_error.h"
#include "dustflow/core/units.h"

namespace dustflow {

std::vector<double> steffenSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  std::vector<double> h(n - 1), s(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    s[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) {
    d[0] = d[1] = s[0];
    return d;
  }
  auto sgn = [](double v) { return (v > 0.0) - (v < 0.0); };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double p = (s[i - 1] * h[i] + s[i] * h[i - 1]) / (h[i - 1] + h[i]);
    d[i] = (sgn(s[i - 1]) + sgn(s[i])) *
           std::min({std::abs(s[i - 1]), std::abs(s[i]), 0.5 * std::abs(p)});
  }
  auto end = [&](double s0, double s1, double h0, double h1) {
    const double p = s0 * (1.0 + h0 / (h0 + h1)) - s1 * h0 / (h0 + h1);
    if (p * s0 <= 0.0) return 0.0;
    if (std::abs(p) > 2.0 * std::abs(s0)) return 2.0 * s0;
    return p;
  };
  d[0] = end(s[0], s[1], h[0], h[1]);
  d[n - 1] = end(s[n - 2], s[n - 3], h[n - 2], h[n - 3]);
  return d;
}

// --- MonotoneBicubic --------------------------------------------------------------------------

MonotoneBicubic::MonotoneBicubic(std::vector<double> x, std::vector<double> y, std::vector<double> v)
    : x_(std::move(x)), y_(std::move(y)), f_(std::move(v)) {
  const std::size_t nx = x_.size(), ny = y_.size();
  if (nx < 2 || ny < 2 || f_.size() != nx * ny) {
    throw std::invalid_argument("MonotoneBicubic: need >= 2 x 2 nodes and nx*ny values");
  }
  fx_.assign(nx * ny, 0.0);
  fy_.assign(nx * ny, 0.0);
  fxy_.assign(nx * ny, 0.0);
  std::vector<double> col(nx), row(ny);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) col[i] = f_[i * ny + j];
    const auto d = steffenSlopes(x_, col);
    for (std::size_t i = 0; i < nx; ++i) fx_[i * ny + j] = d[i];
  }
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j < ny; ++j) row[j] = f_[i * ny + j];
    auto d = steffenSlopes(y_, row);
    for (std::size_t j = 0; j < ny; ++j) fy_[i * ny + j] = d[j];
    for (std::size_t j = 0; j < ny; ++j) row[j] = fx_[i * ny + j];
    d = steffenSlopes(y_, row);
    for (std::size_t j = 0; j < ny; ++j) fxy_[i * ny + j] = d[j];
  }
}

GridValue MonotoneBicubic::evaluate(double xq, double yq) const {
  const std::size_t ny = y_.size();
  const bool clamp_x = xq < x_.front() || xq > x_.back();
  const bool clamp_y = yq < y_.front() || yq > y_.back();
  xq = std::clamp(xq, x_.front(), x_.back());
  yq = std::clamp(yq, y_.front(), y_.back());
  const auto ix = std::clamp<std::ptrdiff_t>(std::upper_bound(x_.begin(), x_.end(), xq) - x_.begin() - 1, 0,
                                             static_cast<std::ptrdiff_t>(x_.size()) - 2);
  const auto iy = std::clamp<std::ptrdiff_t>(std::upper_bound(y_.begin(), y_.end(), yq) - y_.begin() - 1, 0,
                                             static_cast<std::ptrdiff_t>(ny) - 2);
  const double hx = x_[ix + 1] - x_[ix], hy = y_[iy + 1] - y_[iy];
  const double u = (xq - x_[ix]) / hx, v = (yq - y_[iy]) / hy;
  // Hermite basis: value basis h0 (node 0), h1 (node 1); slope basis g0, g1; and derivatives.
  auto basis = [](double t, double b[4], double db[4]) {
    const double t2 = t * t, t3 = t2 * t;
    b[0] = 2 * t3 - 3 * t2 + 1;  db[0] = 6 * t2 - 6 * t;
    b[1] = -2 * t3 + 3 * t2;     db[1] = -6 * t2 + 6 * t;
    b[2] = t3 - 2 * t2 + t;      db[2] = 3 * t2 - 4 * t + 1;
    b[3] = t3 - t2;              db[3] = 3 * t2 - 2 * t;
  };
  double bu[4], dbu[4], bv[4], dbv[4];
  basis(u, bu, dbu);
  basis(v, bv, dbv);
  GridValue g;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const std::size_t k = static_cast<std::size_t>(ix + a) * ny + static_cast<std::size_t>(iy + b);
      const double f = f_[k], fx = fx_[k] * hx, fy = fy_[k] * hy, fxy = fxy_[k] * hx * hy;
      const double pu = bu[a], su = bu[2 + a], dpu = dbu[a], dsu = dbu[2 + a];
      const double pv = bv[b], sv = bv[2 + b], dpv = dbv[b], dsv = dbv[2 + b];
      g.value += f * pu * pv + fx * su * pv + fy * pu * sv + fxy * su * sv;
      g.d_dx += (f * dpu * pv + fx * dsu * pv + fy * dpu * sv + fxy * dsu * sv) / hx;
      g.d_dy += (f * pu * dpv + fx * su * dpv + fy * pu * dsv + fxy * su * dsv) / hy;
    }
  }
  if (clamp_x) g.d_dx = 0.0;
  if (clamp_y) g.d_dy = 0.0;
  return g;
}

// --- TabulatedRadiationField ------------------------------------------------------------------

namespace {

constexpr double kHalfPi = 0.5 * constants::kPi;

// Quintic smoothstep: 0 at t <= 0, 1 at t >= 1, C² at both ends.
void smoothstep(double t, double& w, double& dw) {
  if (t <= 0.0) { w = 0.0; dw = 0.0; return; }
  if (t >= 1.0) { w = 1.0; dw = 0.0; return; }
  w = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
  dw = 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

struct HalfTable {  // upper hemisphere, θ increasing to at most π/2
  std::vector<double> theta;
  std::vector<std::size_t> column;  // source column in the file table
  bool flip = false;                // from the lower hemisphere: f_θ changes sign
};

HalfTable upperHemisphere(const RadiationFieldTable& t) {
  HalfTable h;
  const double eps = 1e-9;
  const bool all_lower = t.theta.front() >= kHalfPi - eps;
  if (all_lower) {
    h.flip = true;
    for (std::size_t j = t.nTheta(); j-- > 0;) {
      h.theta.push_back(constants::kPi - t.theta[j]);
      h.column.push_back(j);
    }
  } else {
    for (std::size_t j = 0; j < t.nTheta(); ++j) {
      if (t.theta[j] > kHalfPi + eps) break;
      h.theta.push_back(std::min(t.theta[j], kHalfPi));
      h.column.push_back(j);
    }
  }
  if (h.theta.size() < 2) {
    throw InputError("radiation field: fewer than two θ nodes in one hemisphere");
  }
  return h;
}

void checkTable(const RadiationFieldTable& t, const FieldPlacement& pl,
                const DiscEnvironment* disc) {
  if (!(pl.r_in_rstar > 0.0)) throw InputError("radiation field: the placement radius must be > 0");
  if (t.nR() < 2 || t.nTheta() < 2)
    throw InputError("radiation field: the table needs >= 2 x 2 nodes");
  if (t.tau.empty() && !disc) {
    throw InputError(
        "radiation field: the table has no 'tau' variable, and no disc was given to "
        "supply the stellar part e^-tau (the radial-only limit)");
  }
}

/// The mirrored θ axis [rad]: θ_0 .. π/2 .. π - θ_0 (the midplane node is not duplicated), with
/// the table column and whether it is mirrored for each node.
struct MirroredTheta {
  std::vector<double> theta;
  std::vector<std::pair<std::size_t, bool>> source;  // (column, mirrored)
  double data_max = 0.0;                             // largest tabulated θ, at most π/2 [rad]
};

MirroredTheta mirroredTheta(const HalfTable& half) {
  MirroredTheta m;
  const bool has_mid = std::abs(half.theta.back() - kHalfPi) < 1e-9;
  m.data_max = has_mid ? kHalfPi : half.theta.back();
  m.theta = half.theta;
  for (std::size_t k = 0; k < half.column.size(); ++k) m.source.push_back({half.column[k], false});
  for (std::size_t k = half.theta.size() - (has_mid ? 1 : 0); k-- > 0;) {
    m.theta.push_back(constants::kPi - half.theta[k]);
    m.source.push_back({half.column[k], true});
  }
  return m;
}

/// Node values [i * nθ + k] of the four interpolated fields: the diffuse radial part f_r - e^-τ,
/// f_θ (odd about the midplane), the stellar part e^-τ and the dust temperature [K] (even).
struct NodeValues {
  std::vector<double> diff_r, f_theta, stellar, temperature_k;
};

NodeValues nodeValues(const RadiationFieldTable& t, const FieldPlacement& pl,
                      const DiscEnvironment* disc, const HalfTable& half, const MirroredTheta& m,
                      bool has_temperature) {
  const std::size_t nr = t.nR(), nth = m.theta.size();
  NodeValues v;
  v.diff_r.resize(nr * nth);
  v.f_theta.resize(nr * nth);
  v.stellar.resize(nr * nth);
  if (has_temperature) v.temperature_k.resize(nr * nth);
  for (std::size_t i = 0; i < nr; ++i) {
    for (std::size_t k = 0; k < nth; ++k) {
      const auto [col, mirrored] = m.source[k];
      const double r_rstar = t.r[i] * pl.r_in_rstar;
      const double rho = r_rstar * std::sin(m.theta[k]), z = r_rstar * std::cos(m.theta[k]);
      const double tau = !t.tau.empty() ? t.at(t.tau, i, col) : disc->tau(rho, std::abs(z), 0.0);
      const double star = std::exp(-tau);
      double ft = t.at(t.f_theta, i, col) * (half.flip ? -1.0 : 1.0) * (mirrored ? -1.0 : 1.0);
      if (std::abs(m.theta[k] - kHalfPi) < 1e-9) ft = 0.0;  // f_θ is odd about the midplane
      const std::size_t q = i * nth + k;
      v.diff_r[q] = t.at(t.f_r, i, col) - star;
      v.f_theta[q] = ft;
      v.stellar[q] = star;
      if (has_temperature) v.temperature_k[q] = t.at(t.temperature_k, i, col);
    }
  }
  return v;
}

/// The even node values of `values` [i_r][j_θ] on the mirrored θ axis [i * nθ_mirrored + k].
std::vector<double> mirroredEven(const RadiationFieldTable& t, const MirroredTheta& m,
                                 const std::vector<double>& values) {
  const std::size_t nth = m.theta.size();
  std::vector<double> out(t.nR() * nth);
  for (std::size_t i = 0; i < t.nR(); ++i)
    for (std::size_t k = 0; k < nth; ++k) out[i * nth + k] = t.at(values, i, m.source[k].first);
  return out;
}

MonotoneBicubic mirroredEvenGrid(const RadiationFieldTable& t, const FieldPlacement& pl,
                                 const std::vector<double>& values) {
  if (!(pl.r_in_rstar > 0.0)) throw InputError("radiation field: the placement radius must be > 0");
  if (t.nR() < 2 || t.nTheta() < 2 || values.size() != t.nR() * t.nTheta())
    throw InputError("radiation field: a table variable needs n_r x n_theta >= 2 x 2 values");
  const MirroredTheta m = mirroredTheta(upperHemisphere(t));
  std::vector<double> x(t.nR());  // ln(r / R*)
  for (std::size_t i = 0; i < t.nR(); ++i) x[i] = std::log(t.r[i] * pl.r_in_rstar);
  return MonotoneBicubic(std::move(x), m.theta, mirroredEven(t, m, values));
}

}  // namespace

MirroredTableScalar::MirroredTableScalar(const RadiationFieldTable& t, const FieldPlacement& pl,
                                         const std::vector<double>& values)
    : grid_(mirroredEvenGrid(t, pl, values)) {}

double MirroredTableScalar::evaluate(double rho, double z, double grad[2]) const {
  const double r2 = rho * rho + z * z;
  const GridValue g = grid_.evaluate(0.5 * std::log(r2), std::atan2(rho, z));
  if (grad) {  // chain rule through ∂(ln r, θ)/∂(ϱ, z)
    grad[0] = g.d_dx * rho / r2 + g.d_dy * z / r2;
    grad[1] = g.d_dx * z / r2 - g.d_dy * rho / r2;
  }
  return g.value;
}

TabulatedRadiationField::TabulatedRadiationField(const RadiationFieldTable& t,
                                                 const FieldPlacement& pl,
                                                 const DiscEnvironment* disc)
    : scale_(pl.scale),
      disc_(disc),
      diff_r_({0, 1}, {0, 1}, {0, 0, 0, 0}),
      f_theta_({0, 1}, {0, 1}, {0, 0, 0, 0}),
      stellar_({0, 1}, {0, 1}, {0, 0, 0, 0}),
      temperature_({0, 1}, {0, 1}, {0, 0, 0, 0}),
      has_temperature_(!t.temperature_k.empty()) {
  checkTable(t, pl, disc);
  const HalfTable half = upperHemisphere(t);
  MirroredTheta mirrored = mirroredTheta(half);
  theta_data_max_ = mirrored.data_max;
  std::vector<double> x(t.nR());  // ln(r / R*)
  for (std::size_t i = 0; i < t.nR(); ++i) x[i] = std::log(t.r[i] * pl.r_in_rstar);
  NodeValues v = nodeValues(t, pl, disc, half, mirrored, has_temperature_);
  const std::vector<double>& th = mirrored.theta;
  diff_r_ = MonotoneBicubic(x, th, std::move(v.diff_r));
  f_theta_ = MonotoneBicubic(x, th, std::move(v.f_theta));
  stellar_ = MonotoneBicubic(x, th, std::move(v.stellar));
  if (has_temperature_) temperature_ = MonotoneBicubic(x, th, std::move(v.temperature_k));
  x_lo_ = x.front();
  x_hi_ = x.back();
  th_lo_ = th.front();
  th_hi_ = th.back();
  r_min_ = std::exp(x_lo_);
  r_max_ = std::exp(x_hi_);
  theta_min_ = th_lo_;
  band_x_ = pl.blend_fraction * (x_hi_ - x_lo_);
  // The θ band is a fraction of the hemisphere's extent; a table that reaches the midplane has no
  // edge there (it is mirrored), so only the outer edges θ_0 and π - θ_0 blend.
  band_th_ = pl.blend_fraction * (kHalfPi - th_lo_);
  if (!(band_th_ > 0.0)) band_th_ = 1e-12;
  if (!t.species_temperature_k.empty()) {  // a multi-species file: each species' own T [K]
    const std::size_t n = t.nR() * t.nTheta();
    species_radius_um_ = t.species_radius_um;
    for (std::size_t k = 0; k < t.nSpecies(); ++k) {
      const std::vector<double> slab(t.species_temperature_k.begin() + k * n,
                                     t.species_temperature_k.begin() + (k + 1) * n);
      species_temperature_.emplace_back(t, pl, slab);
    }
  }
}

void TabulatedRadiationField::weight(double x, double th, double& w, double& dw_dx,
                                     double& dw_dth) const {
  double wx, dwx, wt, dwt;
  const double dx_lo = x - x_lo_, dx_hi = x_hi_ - x;
  if (dx_lo < dx_hi) {
    smoothstep(dx_lo / band_x_, wx, dwx);
    dwx /= band_x_;
  } else {
    smoothstep(dx_hi / band_x_, wx, dwx);
    dwx = -dwx / band_x_;
  }
  const double dt_lo = th - th_lo_, dt_hi = th_hi_ - th;
  if (dt_lo < dt_hi) {
    smoothstep(dt_lo / band_th_, wt, dwt);
    dwt /= band_th_;
  } else {
    smoothstep(dt_hi / band_th_, wt, dwt);
    dwt = -dwt / band_th_;
  }
  w = wx * wt;
  dw_dx = dwx * wt;
  dw_dth = wx * dwt;
}

double TabulatedRadiationField::blendWeight(double rho, double z) const {
  double w, a, b;
  weight(std::log(std::hypot(rho, z)), std::atan2(rho, z), w, a, b);
  return w;
}

RadiationFieldValue TabulatedRadiationField::evaluate(double rho, double z, double t) const {
  if (disc_) {
    const DiscSample s = disc_->sample(rho, z, t);
    return evaluateWithTau(rho, z, t, s.tau, s.d_tau);
  }
  return evaluateWithTau(rho, z, t, 0.0, nullptr);
}

RadiationFieldValue TabulatedRadiationField::evaluateWithTau(double rho, double z, double /*t*/,
                                                             double tau, const double* d_tau) const {
  RadiationFieldValue out;
  const double r2 = rho * rho + z * z, r = std::sqrt(r2);
  const double x = std::log(r), th = std::atan2(rho, z);
  // ∂(ln r, θ)/∂(ϱ, z)
  const double dx[2] = {rho / r2, z / r2}, dth[2] = {z / r2, -rho / r2};
  // Stellar part e^-τ: the disc's τ, or without a disc the table's.
  double att = 0.0, d_att[2] = {0.0, 0.0};
  if (disc_ && d_tau) {
    double d_att_dtau = 0.0;
    if (transmission_) {
      att = transmission_->value(tau, d_att_dtau);
    } else {
      att = std::exp(-tau);
      d_att_dtau = -att;
    }
    for (int j = 0; j < 2; ++j) d_att[j] = d_att_dtau * d_tau[j];
  } else {
    const GridValue g = stellar_.evaluate(x, th);  // held at the edge value outside the table
    att = std::clamp(g.value, 0.0, 1.0);
    for (int j = 0; j < 2; ++j) d_att[j] = g.d_dx * dx[j] + g.d_dy * dth[j];
  }
  out.f_r = att;
  for (int j = 0; j < 2; ++j) out.d_f_r[j] = d_att[j];
  // Diffuse part, blended to zero at the table edges.
  double w, dw_dx, dw_dth;
  weight(x, th, w, dw_dx, dw_dth);
  if (w > 0.0 && scale_ != 0.0) {
    const GridValue gr = diff_r_.evaluate(x, th), gt = f_theta_.evaluate(x, th);
    out.f_r += scale_ * w * gr.value;
    out.f_theta = scale_ * w * gt.value;
    for (int j = 0; j < 2; ++j) {
      const double dwj = dw_dx * dx[j] + dw_dth * dth[j];
      out.d_f_r[j] += scale_ * (w * (gr.d_dx * dx[j] + gr.d_dy * dth[j]) + gr.value * dwj);
      out.d_f_theta[j] = scale_ * (w * (gt.d_dx * dx[j] + gt.d_dy * dth[j]) + gt.value * dwj);
    }
  }
  return out;
}

void TabulatedRadiationField::blendTemperature(double rho, double z, double& t_k,
                                               double d_t_k[2]) const {
  if (!has_temperature_) return;
  blend(temperature_, rho, z, t_k, d_t_k);
}

void TabulatedRadiationField::blendSpeciesTemperature(std::size_t k, double rho, double z,
                                                      double& t_k, double d_t_k[2]) const {
  blend(species_temperature_.at(k).grid(), rho, z, t_k, d_t_k);
}

std::size_t nearestSpecies(const std::vector<double>& radii_um, double radius_um) {
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < radii_um.size(); ++k) {
    if (std::abs(radii_um[k] / radius_um - 1.0) <= 1e-9) return k;  // the grain's own species
    const double d = std::abs(std::log(radii_um[k] / radius_um));
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

void TabulatedRadiationField::blend(const MonotoneBicubic& temperature_k, double rho, double z,
                                    double& t_k, double d_t_k[2]) const {
  const double r2 = rho * rho + z * z;
  const double x = 0.5 * std::log(r2), th = std::atan2(rho, z);
  const double dx[2] = {rho / r2, z / r2}, dth[2] = {z / r2, -rho / r2};
  double w, dw_dx, dw_dth;
  weight(x, th, w, dw_dx, dw_dth);
  if (w <= 0.0) return;
  const GridValue g = temperature_k.evaluate(x, th);
  const double law = t_k;
  t_k = w * g.value + (1.0 - w) * law;
  for (int j = 0; j < 2; ++j) {
    const double dwj = dw_dx * dx[j] + dw_dth * dth[j];
    d_t_k[j] = w * (g.d_dx * dx[j] + g.d_dy * dth[j]) + (1.0 - w) * d_t_k[j] + (g.value - law) * dwj;
  }
}

}  // namespace dustflow
