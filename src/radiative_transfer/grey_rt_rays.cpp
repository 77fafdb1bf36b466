#include "dustflow/radiative_transfer/grey_rt_rays.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dustflow/core/units.h"

namespace dustflow::rt {

void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  if (n < 1) throw std::invalid_argument("gaussLegendre: n >= 1");
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(constants::kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0;
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  if (n == 1) {
    x[0] = 0.0;
    w[0] = 2.0;
  }
}

std::vector<Direction> meridionalDirections(int n_mu, int n_phi) {
  return meridionalDirections(n_mu, n_phi, {});
}

std::vector<Direction> meridionalDirections(int n_mu, int n_phi, const std::vector<double>& breaks) {
  if (n_mu < 1 || n_phi < 1) throw std::invalid_argument("meridionalDirections: n >= 1");
  std::vector<double> edges = {0.0};
  for (double b : breaks) {
    if (!(b > edges.back() && b < 1.0)) throw std::invalid_argument("meridionalDirections: mu_breaks must increase inside (0, 1)");
    edges.push_back(b);
  }
  edges.push_back(1.0);
  std::vector<double> gx, gw, mus, wmus;
  gaussLegendre(n_mu, gx, gw);
  for (size_t seg = 0; seg + 1 < edges.size(); ++seg) {
    const double a = edges[seg], b = edges[seg + 1];
    for (int k = 0; k < n_mu; ++k) {
      mus.push_back(a + 0.5 * (gx[k] + 1.0) * (b - a));
      wmus.push_back(0.5 * gw[k] * (b - a));
    }
  }
  std::vector<Direction> dirs;
  dirs.reserve(2 * mus.size() * n_phi);
  for (int hemi = -1; hemi <= 1; hemi += 2) {
    for (size_t k = 0; k < mus.size(); ++k) {
      const double mu = hemi * mus[k], wmu = wmus[k];
      const double st = std::sqrt(std::max(0.0, 1.0 - mu * mu));
      for (int p = 0; p < n_phi; ++p) {
        const double phi = (p + 0.5) * constants::kPi / n_phi;
        Direction d;
        d.m[0] = st * std::cos(phi);
        d.m[1] = st * std::sin(phi);
        d.m[2] = mu;
        d.weight = wmu * 2.0 * constants::kPi / n_phi;  // Φ ∈ [0, π], doubled for the mirror half
        dirs.push_back(d);
      }
    }
  }
  return dirs;
}

namespace {

// Largest step inside the grid: a fraction of the cell crossed along the ray, with a curvature
// bound for ϱ(l), which is not linear in l for rays with an azimuthal component.
// (x, y, z) [R*] with rho = hypot(x, y) [R*] given by the caller; cell receives the grid cell
// (i, j) of the point (left as it is when ϱ = 0).
double cellStep(const MeridionalGrid& grid, double frac, double x, double y, double z, double rho,
                const double m[3], int cell[2]) {
  if (!(rho > 0.0)) return 1e30;
  const double az = std::abs(z), s = az / rho;
  grid.locate(rho, s, cell[0], cell[1]);
  const std::vector<double>& rn = grid.rhoNodes();
  const std::vector<double>& sn = grid.sNodes();
  const double d_rho = rn[cell[0] + 1] - rn[cell[0]], d_s = sn[cell[1] + 1] - sn[cell[1]];
  const double v_rho = (x * m[0] + y * m[1]) / rho;
  const double v_az = (z < 0.0 ? -m[2] : m[2]);
  const double v_s = (v_az - s * v_rho) / rho;
  double h = 1e30;
  if (std::abs(v_rho) > 1e-300) h = std::min(h, frac * d_rho / std::abs(v_rho));
  if (std::abs(v_s) > 1e-300) h = std::min(h, frac * d_s / std::abs(v_s));
  const double curv = (m[0] * m[0] + m[1] * m[1] - v_rho * v_rho) / rho;  // d²ϱ/dl²
  if (curv > 1e-300) h = std::min(h, std::sqrt(2.0 * frac * d_rho / curv));
  return h;
}

}  // namespace

namespace {

// A point of a ray: Cartesian position and ϱ = hypot(x, y) [R*], kept so that the step that
// ends there and the step that starts there compute it once.
struct RayPoint {
  double x, y, z, rho;
};

// The ray x(l) = (ϱ0, 0, z0) + l m̂ (l, coordinates [R*]), its medium and its samples (may be null).
struct Ray {
  const GreyMedium& medium;
  double rho0, z0;
  const double* m;
  std::vector<RaySample>* samples;
  // The point at path length ll [R*].
  RayPoint at(double ll) const {
    RayPoint p;
    p.x = rho0 + ll * m[0];
    p.y = ll * m[1];
    p.z = z0 + ll * m[2];
    p.rho = std::hypot(p.x, p.y);
    return p;
  }
  // Opacity κρ [1/R*] at the point p.
  double opacity(const RayPoint& p) const { return medium.opacity(p.rho, p.z); }
  // Opacity κρ [1/R*] at path length ll [R*].
  double opacityAt(double ll) const { return opacity(at(ll)); }
  // Records the sample weight w (of S there) at the point p, in its grid cell (-1: unknown).
  void push(const RayPoint& p, double w, const int cell[2]) const {
    if (!samples || !(w > 0.0)) return;
    samples->push_back({p.rho, p.z, w, cell[0], cell[1]});
  }
};

// The path [l, l_end] [R*] inside the sphere of radius rb [R*] enclosing all dust, from
// b = x0·m̂ and c = |x0|² [R*²]; false when the ray misses it.
bool enclosedPath(double b, double c, double rb, double& l, double& l_end) {
  const double disc = b * b - (c - rb * rb);
  if (disc <= 0.0) return false;
  const double sq = std::sqrt(disc);
  l_end = -b + sq;
  if (l_end <= 0.0) return false;
  l = std::max(0.0, -b - sq);
  return true;
}

// The ray ends on the stellar surface (radius rs [R*]) when it meets it before l_end [R*].
bool endsOnStar(double b, double c, double rs, double& l_end) {
  if (!(rs > 0.0 && c > rs * rs)) return false;
  const double ds = b * b - (c - rs * rs);
  if (!(ds > 0.0)) return false;
  const double l_hit = -b - std::sqrt(ds);
  if (!(l_hit > 0.0 && l_hit < l_end)) return false;
  l_end = l_hit;
  return true;
}

// Step [R*] in empty space: (a lower bound of) the distance to the dust wedge, but never less
// than a grid-cell step, so that rays grazing the wedge do not stall.
double emptySpaceStep(const DustBounds& bounds, const MeridionalGrid* grid, double frac, double cap,
                      double x, double y, double z, const double m[3]) {
  const double rho = std::hypot(x, y), az = std::abs(z);
  double floor_h = cap;
  if (grid) {
    const double cr = std::clamp(rho, bounds.rho_lo, bounds.rho_hi);
    const double cz = std::min(az, bounds.s_hi * cr) * (z < 0.0 ? -1.0 : 1.0);
    const double sc = rho > 0.0 ? cr / rho : 1.0;
    const double xs = x * sc, ys = y * sc;
    int cell[2] = {-1, -1};  // of the nearest wedge point, not of the ray's
    floor_h = std::min(floor_h, cellStep(*grid, frac, xs, ys, cz, std::hypot(xs, ys), m, cell));
  }
  return std::max(bounds.distanceTo(rho, az), floor_h);
}

// Trial step [R*] at the point p, path length l [R*], with opacity k0 [1/R*] there; rb [R*]
// the enclosing radius, l_end [R*] the end of the ray. cell receives p's grid cell when the
// step bound located it (else it stays {-1, -1}).
double trialStep(const Ray& ray, const MeridionalGrid* grid, const MarchControl& ctl, double rb,
                 const RayPoint& p, double l, double l_end, double k0, int cell[2]) {
  const DustBounds& bounds = ray.medium.bounds();
  const double az = std::abs(p.z);
  const double geometric_cap = std::min(ctl.max_step, 0.02 * rb);
  double h;
  if (bounds.contains(p.rho, az)) {
    h = geometric_cap;
    if (grid)
      h = std::min(h, cellStep(*grid, ctl.cell_fraction, p.x, p.y, p.z, p.rho, ray.m, cell));
    if (k0 > 0.0) h = std::min(h, ctl.dtau_max / k0);
  } else {
    h = emptySpaceStep(bounds, grid, ctl.cell_fraction, geometric_cap, p.x, p.y, p.z, ray.m);
  }
  return std::max(std::min(h, l_end - l), 0.0);
}

// Δτ of the step h [R*] from l [R*] by Simpson's rule on the opacity (k0 at l, k1 at l + h
// [1/R*]), halving h while Δτ > 2 dtau_max and h > min_step; p1 receives the point l + h.
double stepOpticalDepth(const Ray& ray, const MarchControl& ctl, double l, double k0, double& h,
                        double& k1, RayPoint& p1) {
  double dtau = 0.0;
  p1 = ray.at(l + h);
  k1 = ray.opacity(p1);
  for (;;) {
    const RayPoint pm = ray.at(l + 0.5 * h);
    const double km = ray.opacity(pm);
    dtau = h * (k0 + 4.0 * km + k1) / 6.0;
    if (dtau > 2.0 * ctl.dtau_max && h > ctl.min_step) {
      h *= 0.5;  // the new end l + h is the old midpoint (0.5 h is exact)
      p1 = pm;
      k1 = km;
      continue;
    }
    break;
  }
  return dtau;
}

// Weights of the step's ends for I = ∫_0^Δ S(t) e^-t dt with S linear between them:
// S0 (1-e-q) + S1 q, attenuated by att = e^-τ of the path before; a_cur carries the weight of
// the step's start, which is recorded at its point p (in the grid cell `cell`).
void depositStep(const Ray& ray, const RayPoint& p, const int cell[2], double dtau, double& att,
                 double& a_cur) {
  if (dtau > 0.0) {
    const double e = std::exp(-dtau), one_m_e = -std::expm1(-dtau);
    const double q =
        dtau < 1e-4 ? dtau * (0.5 - dtau * (1.0 / 3.0 - dtau / 8.0)) : (one_m_e - dtau * e) / dtau;
    a_cur += att * (one_m_e - q);
    ray.push(p, a_cur, cell);
    a_cur = att * q;
    att *= e;
  } else {
    ray.push(p, a_cur, cell);
    a_cur = 0.0;
  }
}

// The ray from (ϱ0, 0, z0) [R*] along m̂, in steps of Δτ <= dtau_max within grid cells, to
// τ >= tau_max, the star or the enclosing sphere.
RayResult march(const GreyMedium& medium, const MeridionalGrid* grid, const MarchControl& ctl,
                double rho0, double z0, const double m[3], std::vector<RaySample>* samples) {
  if (samples) samples->clear();
  RayResult res;
  const Ray ray{medium, rho0, z0, m, samples};
  const double b = rho0 * m[0] + z0 * m[2], c = rho0 * rho0 + z0 * z0;
  const double rb = medium.bounds().enclosingRadius() * (1.0 + 1e-9);
  double l = 0.0, l_end = 0.0;
  if (!enclosedPath(b, c, rb, l, l_end)) return res;
  if (endsOnStar(b, c, medium.starRadius(), l_end)) res.hit_star = true;
  RayPoint p = ray.at(l), p1;
  double k0 = ray.opacity(p), tau = 0.0, att = 1.0, a_cur = 0.0;
  while (l < l_end && tau < ctl.tau_max) {
    int cell[2] = {-1, -1};
    double h = trialStep(ray, grid, ctl, rb, p, l, l_end, k0, cell);
    if (h <= 0.0) break;
    double k1 = 0.0;
    const double dtau = stepOpticalDepth(ray, ctl, l, k0, h, k1, p1);
    depositStep(ray, p, cell, dtau, att, a_cur);
    tau += dtau;
    l += h;  // the point l + h is p1
    p = p1;
    k0 = k1;
    ++res.steps;
  }
  const int unknown[2] = {-1, -1};
  ray.push(p, a_cur, unknown);
  res.tau = tau;
  return res;
}

}  // namespace

RayResult marchRay(const GreyMedium& medium, const MeridionalGrid* grid, const MarchControl& ctl,
                   double rho0, double z0, const double m[3], std::vector<RaySample>& samples) {
  return march(medium, grid, ctl, rho0, z0, m, &samples);
}

RayResult traceRay(const GreyMedium& medium, const MeridionalGrid* grid, const MarchControl& ctl,
                   double rho0, double z0, const double m[3]) {
  return march(medium, grid, ctl, rho0, z0, m, nullptr);
}

std::vector<Direction> stratifiedDirections(int n_mu, int n_phi, unsigned long long seed) {
  auto next = [&seed]() {  // splitmix64
    seed += 0x9E3779B97F4A7C15ull;
    unsigned long long x = seed;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    x ^= x >> 31;
    return (x >> 11) * (1.0 / 9007199254740992.0);
  };
  std::vector<Direction> dirs;
  const double dmu = 1.0 / n_mu, dphi = constants::kPi / n_phi,
               w = 4.0 * constants::kPi / (2.0 * n_mu * n_phi);
  for (int k = 0; k < 2 * n_mu; ++k) {
    for (int q = 0; q < n_phi; ++q) {
      const double mu = -1.0 + (k + next()) * dmu, phi = (q + next()) * dphi;
      const double st = std::sqrt(std::max(0.0, 1.0 - mu * mu));
      dirs.push_back({{st * std::cos(phi), st * std::sin(phi), mu}, w});
    }
  }
  return dirs;
}

EscapeProbability escapeProbabilityStratified(const GreyMedium& medium, const MeridionalGrid* grid,
                                              const MarchControl& ctl, int n_mu, int n_phi,
                                              unsigned long long seed, double rho, double z) {
  EscapeProbability p;
  for (const Direction& d : stratifiedDirections(n_mu, n_phi, seed)) {
    const RayResult rr = traceRay(medium, grid, ctl, rho, z, d.m);
    if (rr.tau >= ctl.tau_max) continue;
    (rr.hit_star ? p.star : p.escape) += std::exp(-rr.tau);
  }
  const double norm = 1.0 / (2.0 * n_mu * n_phi);  // each cell has solid angle 4π/(2 n_mu n_phi)
  p.escape *= norm;
  p.star *= norm;
  return p;
}

}  // namespace dustflow::rt
