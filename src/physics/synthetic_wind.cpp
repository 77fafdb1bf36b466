// Synthetic T Tau disc wind (docs/model.md §5; docs/ttau_wind.md "Synthetic wind").
#include "dustflow/physics/synthetic_wind.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dustflow {
namespace {

constexpr double kPi = constants::kPi;
constexpr double kMSun_kg = 1.98847e30;       // IAU 2015 nominal M_sun = GM_sun / G [kg]
constexpr double kYear_s = 365.25 * 86400.0;  // Julian year [s]

/// KK (2000) λ = 2.2 / (1 + 2.56 α²) (docs/model.md §5).
double kkLambda(double alpha) { return 2.2 / (1.0 + 2.56 * alpha * alpha); }

}  // namespace

SyntheticWind::SyntheticWind(const WindConfig& wind, const StarConfig& star)
    : w_(wind),
      units_(star.mass_msun, star.radius_rsun),
      lambda_(kkLambda(wind.alpha_v)),
      lambda_radial_(kkLambda(wind.alpha_v_radial)) {
  // Ṁ = 2π ϱ |∫ ρ v_r dz| at ϱ_ref (P3 Table 1 accretion rate), in code units times
  // ρ0 v0 R*², solved for ρ0. Midpoint rule over the disc column, 4000 steps.
  const double rho_ref = w_.mdot_radius_rstar;
  const double z_top = rho_ref * 3.0 * w_.epsilon;  // beyond the KK surface s = √5 ε
  const int n = 4000;
  double flux = 0.0;
  for (int k = 0; k < n; ++k) {
    const double z = -z_top + (k + 0.5) * 2.0 * z_top / n;
    const WindState d = kkDisc(rho_ref, z);
    const double r = std::hypot(rho_ref, z);
    // Cylindrical radial mass flux ρ v_ϱ, v_ϱ = v_r sinθ (v_θ = 0 in the disc).
    flux += d.rho * d.v_r * (rho_ref / r) * (2.0 * z_top / n);
  }
  const double mdot_kg_s = w_.mdot_msun_yr * kMSun_kg / kYear_s;
  const double code = 2.0 * kPi * rho_ref * std::abs(flux);  // [ρ0 v0 R*²]
  if (!(code > 0.0))
    throw std::invalid_argument("SyntheticWind: no net disc mass flux at mdot_radius");
  rho0_kg_m3_ = mdot_kg_s / (code * units_.velocity_m_s() * units_.length_m() * units_.length_m());
}

// KK v_r bracket 10 - (32/3) λ α² - λ (5 - s²/ε²), with 1/(ε² tan²θ) = s²/ε² (docs/model.md §5).
double SyntheticWind::radialBracket(double s) const {
  const double a = w_.alpha_v_radial, e2 = w_.epsilon * w_.epsilon;
  return 10.0 - 32.0 / 3.0 * lambda_radial_ * a * a - lambda_radial_ * (5.0 - s * s / e2);
}

WindState SyntheticWind::kkDisc(double rho, double z) const {
  WindState out;
  const double e2 = w_.epsilon * w_.epsilon, r = std::hypot(rho, z), s = z / rho;
  // C = (0.4/ε²)[1/r - (1 - 2.5 ε²)/ϱ]; ρ = C^3/2, p = ε² C^5/2 (KK 2000).
  const double c = 0.4 / e2 * (1.0 / r - (1.0 - 2.5 * e2) / rho);
  if (c <= 0.0) return out;
  out.rho = std::pow(c, 1.5);
  out.p = e2 * std::pow(c, 2.5);
  const double a = w_.alpha_v, sqrt_rho = std::sqrt(rho), sin_theta = rho / r;
  out.v_phi =
      (std::sqrt(1.0 - 2.5 * e2) + 2.0 / 3.0 * e2 * a * a * lambda_ * (1.0 - 1.2 * s * s / e2)) /
      sqrt_rho;
  out.v_r = -(w_.alpha_v_radial / sin_theta) * e2 * radialBracket(s) / sqrt_rho;
  out.in_disc = true;
  return out;
}

double SyntheticWind::midplaneDensity_kg_m3(double rho) const {
  return rho0_kg_m3_ * std::pow(rho, -1.5);  // C(ϱ, 0) = 1/ϱ
}

double SyntheticWind::columnCentre_rstar(double t_days) const {
  const double mid = 0.5 * (w_.column_r_min_rstar + w_.column_r_max_rstar);
  const double half = 0.5 * (w_.column_r_max_rstar - w_.column_r_min_rstar);
  return mid + half * std::sin(2.0 * kPi * t_days / w_.column_period_days);
}

WindState SyntheticWind::at(double r, double theta, double t_days) const {
  const double rho = r * std::sin(theta), z = r * std::cos(theta);
  const double az = std::abs(z), s = az / rho;
  // Hydrostatic corona: ρ = ρ_c r^-3/2, p = (2/5) ρ_c r^-5/2, co-rotating with the disc below
  // (v_φ = ϱ^-1/2) [R].
  WindState corona;
  corona.rho = w_.corona_density * std::pow(r, -1.5);
  corona.p = 0.4 * w_.corona_density * std::pow(r, -2.5);
  corona.v_phi = 1.0 / std::sqrt(rho);
  WindState disc = kkDisc(rho, z);
  if (disc.in_disc && disc.p > corona.p) {
    // Mild time modulation of the disc density (phase one radian per R*) [R].
    const double mod = 1.0 + w_.modulation_amplitude *
                                 std::sin(2.0 * kPi * t_days / w_.modulation_period_days + rho);
    disc.rho *= mod;
    disc.p *= mod;
    return disc;
  }
  // Moving coronal density column with fast gas leaving the disc surface (P3 §3.4) [R].
  const double dc = (rho - columnCentre_rstar(t_days)) / w_.column_width_rstar;
  const double top = 1.0 / (1.0 + std::exp((s - w_.column_top) / 0.03));
  const double g = std::exp(-0.5 * dc * dc) * top;
  WindState out = corona;
  out.rho *= 1.0 + w_.column_contrast * g;
  const double v_up = w_.column_speed * g / std::sqrt(rho);  // away from the midplane
  const double v_z = z >= 0.0 ? v_up : -v_up;
  // v_r = v_z cos θ, v_θ = -v_z sin θ (θ̂ = (cos θ, -sin θ) in (ϱ̂, ẑ)).
  out.v_r = v_z * std::cos(theta);
  out.v_theta = -v_z * std::sin(theta);
  return out;
}

PlutoGrid SyntheticWind::grid() const {
  PlutoGrid g;
  g.version = "PLUTO 4.4";
  g.dimensions = 2;
  g.geometry = PlutoGeometry::Spherical;
  const double lr0 = std::log(w_.r_min_rstar), lr1 = std::log(w_.r_max_rstar);
  for (int i = 0; i < w_.n_r; ++i) {
    g.x[0].left.push_back(std::exp(lr0 + (lr1 - lr0) * i / w_.n_r));
    g.x[0].right.push_back(std::exp(lr0 + (lr1 - lr0) * (i + 1) / w_.n_r));
  }
  const double el = w_.elevation_max_deg * kPi / 180.0;
  const double th0 = 0.5 * kPi - el, dth = 2.0 * el / w_.n_theta;
  for (int j = 0; j < w_.n_theta; ++j) {
    g.x[1].left.push_back(th0 + j * dth);
    g.x[1].right.push_back(th0 + (j + 1) * dth);
  }
  g.x[2].left = {0.0};
  g.x[2].right = {2.0 * kPi};
  return g;
}

}  // namespace dustflow
