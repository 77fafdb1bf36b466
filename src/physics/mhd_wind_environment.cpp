// Time-dependent MHD disc wind environment (P3 §3, eqs. 10-15; docs/model.md §5-6;
// docs/ttau_wind.md "Environment").
#include "dustflow/physics/mhd_wind_environment.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace dustflow {
namespace {

/// Axis stencil on sorted node coordinates: lower index, weight of the upper node and its
/// derivative; clamped (zero derivative) outside the nodes.
void axisStencil(const std::vector<double>& c, double x, std::size_t& i, double& w, double& dw) {
  const std::size_t n = c.size();
  if (x <= c.front()) {
    i = 0, w = 0.0, dw = 0.0;
    return;
  }
  if (x >= c.back()) {
    i = n - 2, w = 1.0, dw = 0.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(c.begin(), c.end(), x) - c.begin()) - 1;
  const double h = c[i + 1] - c[i];
  w = (x - c[i]) / h;
  dw = 1.0 / h;
}

// 4-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                               0.8611363115940526};
constexpr double kGaussW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                               0.3478548451374538};

/// How the meridional node fields are taken from a dump (docs/ttau_wind.md "Geometries"):
/// SPHERICAL (x1 = r, x2 = θ) directly, cell centres as nodes; CYLINDRICAL (x1 = R, x2 = z) and
/// axisymmetric POLAR (x1 = R, one x2 = φ cell, x3 = z) resampled bilinearly onto an (r, θ) grid
/// with twice the cells along each axis, mirrored about the midplane when the series holds only
/// z >= 0 (v_z odd), clamped to the nearest cell outside the (R, z) box, where no gas counts
/// toward τ.
struct MeridionalLayout {
  struct Source {
    std::size_t a = 0, b = 0;   // lower source cell along the R and z axes
    double wa = 0.0, wb = 0.0;  // weights of the upper neighbours
    bool inside = true, mirrored = false;
    // Odd fields (v_z) between the first cell centre z_0 and its mirror image -z_0 are linear
    // through 0: factor |z|/z_0 there (1 elsewhere); even fields are flat there.
    double odd_factor = 1.0;
  };
  bool resampled = false;
  bool z_is_x3 = false;      // POLAR: x2 = φ (v_φ = vx2), x3 = z (v_z = vx3)
  std::size_t stride_b = 0;  // flat index of source cell (a, b) = b * stride_b + a
  std::vector<double> r, theta;
  double r_inner_edge = 0.0;
  std::vector<Source> nodes;  // [j * nr + i] when resampled

  double value(const std::vector<double>& f, std::size_t c) const {
    if (!resampled) return f[c];
    const Source& s = nodes[c];
    const std::size_t k = s.b * stride_b + s.a;
    return (1 - s.wa) * (1 - s.wb) * f[k] + s.wa * (1 - s.wb) * f[k + 1] +
           (1 - s.wa) * s.wb * f[k + stride_b] + s.wa * s.wb * f[k + stride_b + 1];
  }
};

std::vector<double> uniformNodes(double lo, double hi, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = lo + (hi - lo) * static_cast<double>(i) / (n - 1);
  return x;
}

/// SPHERICAL (x1 = r, x2 = θ, one x3 cell): the dump's own cell centres, no resampling.
MeridionalLayout sphericalLayout(const PlutoGrid& g, const std::string& where) {
  if (g.x[2].size() != 1 || g.x[0].size() < 2 || g.x[1].size() < 2)
    throw InputError(where +
                     ": expected a 2-D axisymmetric grid (x1 = r, x2 = theta with >= 2 "
                     "cells each, one x3 cell)");
  MeridionalLayout m;
  m.r = g.x[0].centres();
  m.theta = g.x[1].centres();
  m.r_inner_edge = g.x[0].lower();
  return m;
}

/// The cylindrical radius R and height z axes of a CYLINDRICAL (x1 = R, x2 = z) or POLAR
/// (x1 = R, one x2 = φ cell, x3 = z) meridional plane; sets m.z_is_x3 for POLAR.
std::pair<const PlutoAxis*, const PlutoAxis*> cylindricalAxes(const PlutoGrid& g,
                                                              const std::string& where,
                                                              MeridionalLayout& m) {
  const PlutoAxis* axis_r = nullptr;
  const PlutoAxis* axis_z = nullptr;
  if (g.geometry == PlutoGeometry::Cylindrical && g.x[2].size() == 1) {
    axis_r = &g.x[0], axis_z = &g.x[1];
  } else if (g.geometry == PlutoGeometry::Polar && g.x[1].size() == 1) {
    axis_r = &g.x[0], axis_z = &g.x[2];
    m.z_is_x3 = true;
  } else {
    throw InputError(where + ": GEOMETRY " + toString(g.geometry) + " with " +
                     std::to_string(g.x[0].size()) + " x " + std::to_string(g.x[1].size()) + " x " +
                     std::to_string(g.x[2].size()) +
                     " cells is not a meridional plane: the MHD wind environment needs SPHERICAL "
                     "(x1 = r, x2 = theta), CYLINDRICAL (x1 = R, x2 = z) or POLAR with one phi "
                     "cell (x1 = R, x3 = z); a 2-D POLAR series is the (R, phi) disc plane");
  }
  if (axis_r->size() < 2 || axis_z->size() < 2)
    throw InputError(where + ": expected a 2-D axisymmetric grid (R and z with >= 2 cells each)");
  return {axis_r, axis_z};
}

/// The bilinear source cell of every (r, θ) node in the (R, z) cell centres rc, zc [code
/// length]; with `mirror` the upper half z >= 0 stands for both.
void resampleNodes(MeridionalLayout& m, const PlutoAxis& axis_r, const PlutoAxis& axis_z,
                   const std::vector<double>& rc, const std::vector<double>& zc, bool mirror) {
  m.nodes.resize(m.r.size() * m.theta.size());
  for (std::size_t j = 0; j < m.theta.size(); ++j) {
    for (std::size_t i = 0; i < m.r.size(); ++i) {
      MeridionalLayout::Source& s = m.nodes[j * m.r.size() + i];
      const double big_r = m.r[i] * std::sin(m.theta[j]);
      double z = m.r[i] * std::cos(m.theta[j]);
      s.mirrored = mirror && z < 0.0;
      if (s.mirrored) z = -z;
      double dw = 0.0;
      axisStencil(rc, big_r, s.a, s.wa, dw);
      axisStencil(zc, z, s.b, s.wb, dw);
      if (mirror && z < zc.front()) s.odd_factor = z / zc.front();
      s.inside = big_r >= axis_r.lower() && big_r <= axis_r.upper() && z >= axis_z.lower() &&
                 z <= axis_z.upper();
    }
  }
}

MeridionalLayout meridionalLayout(const PlutoGrid& g, const std::string& where) {
  if (g.geometry == PlutoGeometry::Spherical) return sphericalLayout(g, where);
  MeridionalLayout m;
  const auto [axis_r, axis_z] = cylindricalAxes(g, where, m);
  m.resampled = true;
  m.stride_b =
      g.x[0].size();  // x1 fastest; the z axis is x2 (CYLINDRICAL) or x3 with one x2 cell (POLAR)
  const std::vector<double> rc = axis_r->centres(), zc = axis_z->centres();
  const bool mirror = axis_z->lower() >= 0.0;  // upper half only: mirrored about the midplane
  const double z_lo = mirror ? -zc.back() : zc.front(), z_hi = zc.back();
  const double z_near =
      (z_lo <= 0.0 && z_hi >= 0.0) ? 0.0 : std::min(std::abs(z_lo), std::abs(z_hi));
  const double r_lo = std::hypot(rc.front(), z_near);
  const double r_hi = std::hypot(rc.back(), std::max(std::abs(z_lo), std::abs(z_hi)));
  m.r = uniformNodes(r_lo, r_hi, 2 * rc.size());
  m.theta = uniformNodes(std::atan2(rc.front(), z_hi), std::atan2(rc.front(), z_lo), 2 * zc.size());
  m.r_inner_edge = r_lo;
  resampleNodes(m, *axis_r, *axis_z, rc, zc, mirror);
  return m;
}

}  // namespace

// P3 footnote (update of VČ21 eq. 7): log ξ = log ξ_thick + 5 log(r/R_thin)/log(R_thick/R_thin)
// - 7.
double dustToGasRatio(double r, double xi_thick, double r_thin, double r_thick) {
  if (r < r_thin) return 0.0;
  if (r >= r_thick) return xi_thick;
  return xi_thick * std::pow(10.0, 5.0 * std::log(r / r_thin) / std::log(r_thick / r_thin) - 7.0);
}

double innerThinRadius(const MhdConfig& mhd, const DiscConfig& disc) {
  if (mhd.r_in_thin_rstar > 0.0) return mhd.r_in_thin_rstar;
  return std::sqrt(disc.psi_thin / disc.psi_thick) * mhd.r_in_thick_rstar;  // [R] docs/model.md §5
}

namespace {

/// The code density unit ρ0 [kg m^-3]: mhd.density_unit_kg_m3, else the one the series records.
double densityUnitOf(const MhdSeries& series, const MhdConfig& mhd) {
  const double rho0 =
      mhd.density_unit_kg_m3 > 0.0 ? mhd.density_unit_kg_m3 : series.recordedDensityUnit_kg_m3();
  if (!(rho0 > 0.0)) {
    throw InputError(mhd.directory +
                     (series.singleFile()
                          ? ": mhd.density_unit_kg_m3 is not given and the netCDF file has "
                            "no density_unit_kg_m3 attribute"
                          : ": mhd.density_unit_kg_m3 is not given and the folder has no "
                            "dustflow_wind.toml (written by dustflow make-wind)") +
                     ": give the code density unit rho0 in kg m^-3");
  }
  if (static_cast<std::size_t>(mhd.first_dump) >= series.size()) {
    throw InputError(mhd.directory + ": mhd.first_dump = " + std::to_string(mhd.first_dump) +
                     " but the series has only " + std::to_string(series.size()) + " snapshots");
  }
  return rho0;
}

/// Where one snapshot's node fields go (row-major [j_θ][i_r]); `temperature` is filled in the
/// pressure mode only.
struct NodeFields {
  std::vector<float>&rho, &v_rho, &v_phi, &v_z, &temperature;
};

/// One dump of the series converted to node fields: ρ [kg m^-3], the cylindrical velocity
/// [R*/t0] (docs/model.md §5) and, in the pressure mode, T = (p/ρ) v0² μ_mol m_H / k [K].
class DumpConversion {
 public:
  DumpConversion(const MhdSeries& series, const MeridionalLayout& layout, const MhdConfig& mhd,
                 const std::vector<double>& theta, std::size_t nr, double rho0_kg_m3,
                 double t_unit_k)
      : series_(series),
        layout_(layout),
        mhd_(mhd),
        theta_(theta),
        nr_(nr),
        rho0_(rho0_kg_m3),
        t_unit_k_(t_unit_k) {
    names_ = {mhd.rho_name, mhd.v_r_name, mhd.v_theta_name};
    if (has_v_phi_) names_.push_back(mhd.v_phi_name);
    i_p_ = names_.size();
    if (use_pressure_) names_.push_back(mhd.pressure_name);
  }

  void convert(std::size_t k, NodeFields out) const {
    const std::size_t cells = nr_ * theta_.size();
    const auto f = series_.read(k, names_);
    const std::vector<double> zero =
        has_v_phi_ ? std::vector<double>{} : std::vector<double>(series_.grid().cells(), 0.0);
    // The components named v_r_name, v_theta_name, v_phi_name are those along x1, x2, x3.
    const std::vector<double>& f_x3 = has_v_phi_ ? f[3] : zero;
    const std::vector<double>& f_vz = layout_.z_is_x3 ? f_x3 : f[2];
    const std::vector<double>& f_vphi = layout_.z_is_x3 ? f[2] : f_x3;
    out.rho.resize(cells);
    out.v_rho.resize(cells);
    out.v_phi.resize(cells);
    out.v_z.resize(cells);
    if (use_pressure_) out.temperature.resize(cells);
    for (std::size_t j = 0; j < theta_.size(); ++j) {
      const double st = std::sin(theta_[j]), ct = std::cos(theta_[j]);
      for (std::size_t i = 0; i < nr_; ++i) node(k, f, f_vz, f_vphi, i, j, st, ct, out);
    }
  }

 private:
  void node(std::size_t k, const std::vector<std::vector<double>>& f,
            const std::vector<double>& f_vz, const std::vector<double>& f_vphi, std::size_t i,
            std::size_t j, double st, double ct, NodeFields& out) const {
    const std::size_t c = j * nr_ + i;
    const double dens = layout_.value(f[0], c);
    if (!(dens >= 0.0) || !std::isfinite(dens)) {
      std::ostringstream os;
      os << series_.where(k, mhd_.rho_name) << ": density " << dens << " at node (" << i << ", "
         << j << ") is not a finite value >= 0";
      throw InputError(os.str());
    }
    out.rho[c] = static_cast<float>(dens * rho0_);
    const double v1 = layout_.value(f[1], c);
    if (!layout_.resampled) {
      const double v2 = layout_.value(f[2], c);
      // docs/model.md §5: v_ϱ = v_r sinθ + v_θ cosθ, v_z = v_r cosθ - v_θ sinθ.
      out.v_rho[c] = static_cast<float>(v1 * st + v2 * ct);
      out.v_z[c] = static_cast<float>(v1 * ct - v2 * st);
    } else {  // (v_R, v_z) are already cylindrical; v_z is odd about the midplane
      out.v_rho[c] = static_cast<float>(v1);
      const MeridionalLayout::Source& src = layout_.nodes[c];
      const double vz = layout_.value(f_vz, c) * src.odd_factor;
      out.v_z[c] = static_cast<float>(src.mirrored ? -vz : vz);
    }
    out.v_phi[c] = static_cast<float>(layout_.value(f_vphi, c));
    if (use_pressure_)
      out.temperature[c] =
          static_cast<float>(dens > 0.0 ? layout_.value(f[i_p_], c) / dens * t_unit_k_ : 0.0);
  }

  const MhdSeries& series_;
  const MeridionalLayout& layout_;
  const MhdConfig& mhd_;
  const std::vector<double>& theta_;
  std::size_t nr_;
  double rho0_, t_unit_k_;
  // v_phi_name = "": a series without rotation (v_φ = 0), e.g. a 2-component PLUTO run.
  bool has_v_phi_ = !mhd_.v_phi_name.empty();
  bool use_pressure_ = mhd_.temperature == "pressure";
  std::vector<std::string> names_;
  std::size_t i_p_ = 0;
};

}  // namespace

MhdWindEnvironment::MhdWindEnvironment(const MhdSeries& series, const MhdConfig& mhd,
                                       const DiscConfig& disc, const StarConfig& star, double t_end)
    : mhd_(mhd),
      disc_(disc),
      t_star_k_(star.temperature_k),
      units_(star.mass_msun, star.radius_rsun),
      r_thin_(innerThinRadius(mhd, disc)),
      r_thick_(mhd.r_in_thick_rstar) {
  const std::string where = series.singleFile() ? mhd.directory : mhd.directory + "/grid.out";
  const MeridionalLayout layout = meridionalLayout(series.grid(), where);
  r_ = layout.r;
  theta_ = layout.theta;
  r_inner_edge_ = layout.r_inner_edge;
  if (layout.resampled) {
    outside_.resize(layout.nodes.size());
    for (std::size_t c = 0; c < layout.nodes.size(); ++c) outside_[c] = !layout.nodes[c].inside;
  }
  rho0_kg_m3_ = densityUnitOf(series, mhd);
  // T from p/ρ: T = (p/ρ) v0² μ_mol m_H / k  (code p/ρ in v0² units).
  const double t_unit_k = units_.velocity_m_s() * units_.velocity_m_s() * mhd.mu_mol *
                          constants::kHydrogenMass_kg / constants::kBoltzmann_J_K;
  const DumpConversion dumps(series, layout, mhd, theta_, r_.size(), rho0_kg_m3_, t_unit_k);
  const double t_first = series.time(mhd.first_dump);
  for (std::size_t k = mhd.first_dump; k < series.size(); ++k) {
    const double t = series.time(k) - t_first;  // PLUTO time unit R*/v0 = t0
    Snapshot s;
    dumps.convert(k, {s.rho, s.v_rho, s.v_phi, s.v_z, s.temperature});
    computeTau(s);
    times_.push_back(t);
    snaps_.push_back(std::move(s));
    if (t >= t_end) break;
  }
  if (times_.back() < t_end * (1.0 - 1e-12)) {
    std::ostringstream os;
    os << mhd.directory << ": the MHD series covers " << units_.scaledToDays(times_.back())
       << " d from dump " << mhd.first_dump
       << ", shorter than integrator.t_end_days = " << units_.scaledToDays(t_end) << " d";
    throw InputError(os.str());
  }
}

// τ(r) = ∫ κ ξ(r') ρ_gas(r') dr' from the grid's inner edge along each radial ray, ρ linear
// between nodes (constant inside the first node), sub-intervals split at R_thin and R_thick
// where ξ jumps, 4-point Gauss-Legendre on each piece (docs/model.md §5).
void MhdWindEnvironment::computeTau(Snapshot& s) const {
  const std::size_t nr = r_.size(), nt = theta_.size();
  s.tau.assign(nr * nt, 0.0f);
  const double scale = mhd_.kappa_m2_kg * units_.length_m();  // dl in R* -> m
  auto piece = [&](double a, double b, double ra, double rb, double fa, double fb) {
    double sum = 0.0;
    for (int q = 0; q < 4; ++q) {
      const double x = 0.5 * (a + b) + 0.5 * (b - a) * kGaussX[q];
      const double rho = rb > ra ? fa + (fb - fa) * (x - ra) / (rb - ra) : fa;
      sum += kGaussW[q] * dustToGasRatio(x, mhd_.xi_thick, r_thin_, r_thick_) * rho;
    }
    return 0.5 * (b - a) * sum;
  };
  auto segment = [&](double ra, double rb, double fa, double fb, double lo) {
    // Integrate over [lo, rb] (lo >= ra for the first node) with ρ linear through (ra, fa), (rb,
    // fb).
    double cuts[4] = {lo, r_thin_, r_thick_, rb};
    std::sort(cuts + 1, cuts + 3);
    double sum = 0.0, a = lo;
    for (int c = 1; c < 4; ++c) {
      const double b = std::min(std::max(cuts[c], lo), rb);
      if (b > a) sum += piece(a, b, ra, rb, fa, fb);
      a = std::max(a, b);
    }
    return sum;
  };
  // Outside a resampled (R, z) box there is no gas toward τ (docs/ttau_wind.md "Geometries").
  std::vector<float> inside_rho;
  if (!outside_.empty()) {
    inside_rho = s.rho;
    for (std::size_t c = 0; c < inside_rho.size(); ++c)
      if (outside_[c]) inside_rho[c] = 0.0f;
  }
  const std::vector<float>& rho_tau = outside_.empty() ? s.rho : inside_rho;
  for (std::size_t j = 0; j < nt; ++j) {
    const float* rho = &rho_tau[j * nr];
    double tau = scale * segment(r_inner_edge_, r_[0], rho[0], rho[0], r_inner_edge_);
    s.tau[j * nr] = static_cast<float>(tau);
    for (std::size_t i = 1; i < nr; ++i) {
      tau += scale * segment(r_[i - 1], r_[i], rho[i - 1], rho[i], r_[i - 1]);
      s.tau[j * nr + i] = static_cast<float>(tau);
    }
  }
}

MhdWindEnvironment::Stencil MhdWindEnvironment::stencil(double r, double theta, double t) const {
  Stencil s;
  axisStencil(r_, r, s.i, s.wr, s.dwr);
  axisStencil(theta_, theta, s.j, s.wt, s.dwt);
  // P3 eqs. 11-12: K(t) = K_n (1 - Δt) + K_{n+1} Δt.
  if (times_.size() < 2 || t <= times_.front()) {
    s.n = 0, s.w_time = 0.0;
  } else if (t >= times_.back()) {
    s.n = times_.size() - 2, s.w_time = 1.0;
  } else {
    s.n = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) -
                                   times_.begin()) -
          1;
    s.w_time = (t - times_[s.n]) / (times_[s.n + 1] - times_[s.n]);
  }
  return s;
}

MhdWindEnvironment::Interp MhdWindEnvironment::interpolate(
    const std::vector<float> Snapshot::*field, const Stencil& s) const {
  Interp out;
  const std::size_t nr = r_.size();
  auto one = [&](const Snapshot& snap, double weight) {
    const std::vector<float>& f = snap.*field;
    const double f00 = f[s.j * nr + s.i], f10 = f[s.j * nr + s.i + 1];
    const double f01 = f[(s.j + 1) * nr + s.i], f11 = f[(s.j + 1) * nr + s.i + 1];
    const double wr = s.wr, wt = s.wt;
    out.value += weight * ((1 - wr) * (1 - wt) * f00 + wr * (1 - wt) * f10 + (1 - wr) * wt * f01 +
                           wr * wt * f11);
    out.d_r += weight * s.dwr * ((1 - wt) * (f10 - f00) + wt * (f11 - f01));
    out.d_theta += weight * s.dwt * ((1 - wr) * (f01 - f00) + wr * (f11 - f10));
  };
  one(snaps_[s.n], 1.0 - s.w_time);
  if (s.w_time > 0.0) one(snaps_[s.n + 1], s.w_time);
  return out;
}

// VČ21 §5.2 [R] (docs/model.md §4): T = T* (R*/2r)^1/2 [Ψ_thin + (Ψ_thick - Ψ_thin)(1 - e^-τ)]^1/4.
double MhdWindEnvironment::temperatureLaw_k(double r, double tau, double* dlnt_dtau) const {
  const double dpsi = disc_.psi_thick - disc_.psi_thin;
  const double psi = disc_.psi_thin + dpsi * (1.0 - std::exp(-tau));
  *dlnt_dtau = 0.25 * dpsi * std::exp(-tau) / psi;
  return t_star_k_ * std::sqrt(0.5 / r) * std::pow(psi, 0.25);
}

DiscSample MhdWindEnvironment::sample(double rho, double z, double t) const {
  DiscSample out;
  const double r2 = rho * rho + z * z, r = std::sqrt(r2), theta = std::atan2(rho, z);
  const Stencil st = stencil(r, theta, t);
  // ∂/∂ϱ = ∂_r ϱ/r + ∂_θ z/r², ∂/∂z = ∂_r z/r - ∂_θ ϱ/r² (θ = atan2(ϱ, z)).
  auto grad = [&](const Interp& f, double d[2]) {
    d[0] = f.d_r * rho / r + f.d_theta * z / r2;
    d[1] = f.d_r * z / r - f.d_theta * rho / r2;
  };
  const Interp dens = interpolate(&Snapshot::rho, st);
  out.gas_density = std::max(0.0, dens.value);  // ρ_gas [kg m^-3] (drag, docs/model.md §6)
  grad(dens, out.d_gas_density);
  const Interp tau = interpolate(&Snapshot::tau, st);
  out.tau = std::max(0.0, tau.value);
  grad(tau, out.d_tau);
  if (mhd_.temperature == "pressure") {
    const Interp temp = interpolate(&Snapshot::temperature, st);
    out.temperature_k = std::max(1.0, temp.value);
    grad(temp, out.d_temperature_k);
  } else {
    double dlnt_dtau = 0.0;
    out.temperature_k = temperatureLaw_k(r, out.tau, &dlnt_dtau);
    out.d_temperature_k[0] = out.temperature_k * (-0.5 * rho / r2 + dlnt_dtau * out.d_tau[0]);
    out.d_temperature_k[1] = out.temperature_k * (-0.5 * z / r2 + dlnt_dtau * out.d_tau[1]);
  }
  if (disc_.temperature_cap_k > 0.0 && out.temperature_k > disc_.temperature_cap_k) {
    out.temperature_k = disc_.temperature_cap_k;
    out.d_temperature_k[0] = out.d_temperature_k[1] = 0.0;
  }
  const std::vector<float> Snapshot::*vel[3] = {&Snapshot::v_rho, &Snapshot::v_phi, &Snapshot::v_z};
  for (int k = 0; k < 3; ++k) {
    const Interp v = interpolate(vel[k], st);
    out.gas_velocity[k] = v.value;
    grad(v, out.d_gas_velocity[k]);
  }
  pointMassGravity(rho, z, out);
  return out;
}

double MhdWindEnvironment::tau(double rho, double z, double t) const {
  const Stencil st = stencil(std::hypot(rho, z), std::atan2(rho, z), t);
  return std::max(0.0, interpolate(&Snapshot::tau, st).value);
}

double MhdWindEnvironment::dustDensity(double rho, double z) const {
  const double r = std::hypot(rho, z);
  const Stencil st = stencil(r, std::atan2(rho, z), 0.0);
  return dustToGasRatio(r, mhd_.xi_thick, r_thin_, r_thick_) / mhd_.xi_thick *
         interpolate(&Snapshot::rho, st).value / rho0_kg_m3_;
}

std::vector<double> MhdWindEnvironment::breakpoints() const { return times_; }

double MhdWindEnvironment::nodeTau(std::size_t n, std::size_t i, std::size_t j) const {
  return snaps_.at(n).tau.at(j * r_.size() + i);
}

double MhdWindEnvironment::nodeDensity_kg_m3(std::size_t n, std::size_t i, std::size_t j) const {
  return snaps_.at(n).rho.at(j * r_.size() + i);
}

const std::vector<float>& MhdWindEnvironment::nodeField(std::size_t n,
                                                        const std::string& name) const {
  const Snapshot& s = snaps_.at(n);
  if (name == "rho") return s.rho;
  if (name == "v_rho") return s.v_rho;
  if (name == "v_phi") return s.v_phi;
  if (name == "v_z") return s.v_z;
  if (name == "tau") return s.tau;
  if (name == "temperature") return s.temperature;
  throw std::invalid_argument("MhdWindEnvironment::nodeField: unknown field '" + name + "'");
}

std::size_t MhdWindEnvironment::memoryBytes() const {
  std::size_t b = 0;
  for (const auto& s : snaps_)
    b += sizeof(float) * (s.rho.size() + s.v_rho.size() + s.v_phi.size() + s.v_z.size() +
                          s.tau.size() + s.temperature.size());
  return b;
}

}  // namespace dustflow
