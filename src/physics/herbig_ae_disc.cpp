#include "dustflow/physics/herbig_ae_disc.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "dustflow/core/thread_pool.h"

namespace dustflow {

HerbigAeDisc::HerbigAeDisc(const DiscConfig& disc, const StarConfig& star,
                           const TauGridExtent& extent, int threads)
    : disc_(disc), t_star_k_(star.temperature_k) {
  rim_width_rstar_ = disc_.rim_width_rin * disc_.r_in_rstar;
  buildTauGrid(extent, threads);
}

// P3 eq. 1: D = (ϱ/R_in)^-p exp(-h0 (z/R_in)^2 / (ϱ/R_in)^(2m)).
double HerbigAeDisc::gasDensity(double rho, double z) const {
  const double x = rho / disc_.r_in_rstar, zeta = z / disc_.r_in_rstar;
  return std::pow(x, -disc_.p) * std::exp(-disc_.h0 * zeta * zeta * std::pow(x, -2.0 * disc_.m));
}

// docs/model.md §4: the dust is present only at ϱ >= R_in, here a logistic step of width w.
double HerbigAeDisc::rimStep(double rho) const {
  return 1.0 / (1.0 + std::exp(-(rho - disc_.r_in_rstar) / rim_width_rstar_));
}

double HerbigAeDisc::dustDensity(double rho, double z) const {
  return gasDensity(rho, z) * rimStep(rho);
}

// P3 eq. 2: dτ = 790 (R*/R_in) D dl, with dl in R*, along the ray of slope s = z/ϱ.
double HerbigAeDisc::dtau_dl(double r, double s) const {
  const double rho = r / std::sqrt(1.0 + s * s);
  return disc_.tau_coefficient / disc_.r_in_rstar * dustDensity(rho, s * rho);
}

double HerbigAeDisc::tauByQuadrature(double rho, double z, int steps) const {
  const double s = z / rho, r_end = std::hypot(rho, z);
  const double r_start = std::max(1e-3, disc_.r_in_rstar - 60.0 * rim_width_rstar_);
  if (r_end <= r_start) return 0.0;
  const int n = steps + (steps % 2);
  const double h = (r_end - r_start) / n;
  double sum = dtau_dl(r_start, s) + dtau_dl(r_end, s);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * dtau_dl(r_start + i * h, s);
  return sum * h / 3.0;  // Simpson
}

namespace {

/// Everything computeTauGrid reads: the density of P3 eq. 1 (R_in, p, m, h0), the τ coefficient
/// of P3 eq. 2, the rim width, the grid sizes and the extent; compared bitwise.
using TauGridKey = std::array<double, 12>;

/// The τ grids alive in the process, by key (weak: a grid goes with the last disc holding it).
std::map<TauGridKey, std::weak_ptr<const UniformCubicGrid2D>>& tauGridCache() {
  static std::map<TauGridKey, std::weak_ptr<const UniformCubicGrid2D>> cache;
  return cache;
}
std::mutex& tauGridCacheMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void HerbigAeDisc::buildTauGrid(const TauGridExtent& extent, int threads) {
  const TauGridKey key = {disc_.r_in_rstar,      disc_.p,
                          disc_.m,               disc_.h0,
                          disc_.tau_coefficient, disc_.rim_width_rin,
                          double(disc_.tau_grid_nr), double(disc_.tau_grid_ns),
                          double(disc_.tau_substeps), extent.r_min_rstar,
                          extent.r_max_rstar,    extent.s_max};
  const std::lock_guard<std::mutex> lock(tauGridCacheMutex());
  auto& cache = tauGridCache();
  for (auto it = cache.begin(); it != cache.end();) it = it->second.expired() ? cache.erase(it) : ++it;
  if (auto found = cache.find(key); found != cache.end()) {
    tau_grid_ = found->second.lock();
    return;
  }
  tau_grid_ = computeTauGrid(extent, threads);
  cache[key] = tau_grid_;
}

std::unique_ptr<UniformCubicGrid2D> HerbigAeDisc::computeTauGrid(const TauGridExtent& extent,
                                                                 int threads) const {
  const double r_lo =
      std::max(1e-3, std::min(extent.r_min_rstar, disc_.r_in_rstar - 60.0 * rim_width_rstar_));
  const double r_hi = extent.r_max_rstar * 1.02;
  const double s_hi = extent.s_max * 1.05;
  int nr = disc_.tau_grid_nr;
  if (nr == 0) nr = static_cast<int>(std::ceil((r_hi - r_lo) / (0.25 * rim_width_rstar_))) + 1;
  const int ns = disc_.tau_grid_ns;
  const double dr = (r_hi - r_lo) / (nr - 1), ds = s_hi / (ns - 1);
  const int sub = disc_.tau_substeps;
  std::vector<double> data(static_cast<size_t>(nr) * ns, 0.0);
  // Cumulative Simpson quadrature outward along each ray (P3 §2.2 step 5); rays in parallel,
  // each ray by one worker alone (its column of `data`).
  auto column = [&](int js) {
    const double s = js * ds, h = dr / sub;
    double tau = 0.0;
    for (int i = 1; i < nr; ++i) {
      const double a = r_lo + (i - 1) * dr;
      double sum = dtau_dl(a, s) + dtau_dl(a + dr, s);
      for (int k = 1; k < sub; ++k) sum += (k % 2 ? 4.0 : 2.0) * dtau_dl(a + k * h, s);
      tau += sum * h / 3.0;
      data[static_cast<size_t>(i) * ns + js] = tau;
    }
  };
  parallelFor(static_cast<std::size_t>(ns), threads,
              [&](std::size_t js, int) { column(static_cast<int>(js)); });
  return std::make_unique<UniformCubicGrid2D>(r_lo, r_hi, nr, 0.0, s_hi, ns, std::move(data),
                                              /*even_in_y=*/true);
}

double HerbigAeDisc::tau(double rho, double z, double /*t*/) const {
  const double r = std::hypot(rho, z), s = std::abs(z) / rho;
  return std::max(0.0, tau_grid_->evaluate(r, s).value);
}

DiscConditions HerbigAeDisc::conditions(double rho, double z, double /*t*/) const {
  const double r = std::sqrt(rho * rho + z * z);
  DiscConditions c;
  c.tau = std::max(0.0, tau_grid_->value(r, std::abs(z) / rho));
  const double psi = disc_.psi_thin + (disc_.psi_thick - disc_.psi_thin) * (1.0 - std::exp(-c.tau));
  c.temperature_k = lawTemperature_k(r, psi);
  if (disc_.temperature_cap_k > 0.0 && c.temperature_k > disc_.temperature_cap_k)
    c.temperature_k = disc_.temperature_cap_k;
  return c;
}

// VČ21 §5.2 [R]: T = T* (R*/2r)^1/2 [Ψ_thin + (Ψ_thick - Ψ_thin)(1 - e^-τ)]^1/4.
double HerbigAeDisc::temperature_k(double r, double tau) const {
  const double psi = disc_.psi_thin + (disc_.psi_thick - disc_.psi_thin) * (1.0 - std::exp(-tau));
  double t = t_star_k_ * std::sqrt(0.5 / r) * std::pow(psi, 0.25);
  if (disc_.temperature_cap_k > 0.0) t = std::min(t, disc_.temperature_cap_k);
  return t;
}

DiscSample HerbigAeDisc::sample(double rho, double z, double /*t*/) const {
  DiscSample out;
  const double rin = disc_.r_in_rstar, r2 = rho * rho + z * z, r = std::sqrt(r2);
  // Gas density and its logarithmic gradient (P3 eq. 1).
  // One log and two exps: x^-2m = exp(-2m ln x), D = exp(-p ln x - h0 ζ² x^-2m).
  const double x = rho / rin, ln_x = std::log(x), xm = std::exp(-2.0 * disc_.m * ln_x);
  const double zeta = z / rin;
  const double d = std::exp(-disc_.p * ln_x - disc_.h0 * zeta * zeta * xm);
  const double dlnd_drho = -disc_.p / rho + 2.0 * disc_.m * disc_.h0 * zeta * zeta * xm / rho;
  const double dlnd_dz = -2.0 * disc_.h0 * z / (rin * rin) * xm;
  out.gas_density = d;
  out.d_gas_density[0] = d * dlnd_drho;
  out.d_gas_density[1] = d * dlnd_dz;
  // τ from the grid in (r, |s|), chain rule to (ϱ, z).
  const double sgn = z < 0.0 ? -1.0 : 1.0, s = std::abs(z) / rho;
  const GridValue g = tau_grid_->evaluate(r, s);
  out.tau = std::max(0.0, g.value);
  const double dtau_dr = g.d_dx, dtau_ds = g.d_dy * sgn;  // ∂τ/∂(signed s)
  out.d_tau[0] = dtau_dr * rho / r - dtau_ds * z / (rho * rho);
  out.d_tau[1] = dtau_dr * z / r + dtau_ds / rho;
  if (g.value < 0.0) out.d_tau[0] = out.d_tau[1] = 0.0;
  // Temperature [R] and its gradient through r and τ.
  const double ddpsi = disc_.psi_thick - disc_.psi_thin;
  const double e_tau = std::exp(-out.tau);  // e^-τ, once
  const double psi = disc_.psi_thin + ddpsi * (1.0 - e_tau);
  double temp = lawTemperature_k(r, psi);
  double dlnt_dtau = 0.25 * ddpsi * e_tau / psi;
  double dlnt_drho = -0.5 * rho / r2 + dlnt_dtau * out.d_tau[0];
  double dlnt_dz = -0.5 * z / r2 + dlnt_dtau * out.d_tau[1];
  if (disc_.temperature_cap_k > 0.0 && temp > disc_.temperature_cap_k) {
    temp = disc_.temperature_cap_k;
    dlnt_drho = dlnt_dz = 0.0;
  }
  out.temperature_k = temp;
  out.d_temperature_k[0] = temp * dlnt_drho;
  out.d_temperature_k[1] = temp * dlnt_dz;
  pointMassGravity(rho, z, out);
  // Keplerian gas, v_gas = (0, ϱ^-1/2, 0) (P3 §2.2).
  out.gas_velocity[1] = 1.0 / std::sqrt(rho);
  out.d_gas_velocity[1][0] = -0.5 / (rho * std::sqrt(rho));
  return out;
}

}  // namespace dustflow
