#pragma once
// A radiation-field table whose `tau` is tabulated from the analytic Herbig Ae disc
// (HerbigAeDisc::tau, P3 eq. 2) on an (r/R_in, θ) grid refined at the rim and near the midplane,
// with the radial-only field f = e^-τ r̂ (f_θ = 0), and the a-priori interpolation error of τ
// on that grid.
#include <algorithm>
#include <cmath>
#include <vector>

#include "dustflow/core/units.h"
#include "dustflow/io/radiation_field_table.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow::test {

/// r/R_in: 0.45-0.97 in steps of 0.02, 0.97-1.15 in 0.0005 (a tenth of the rim width 0.005 R_in),
/// then growing by 1 % a node to 2.8. Elevation 0-8 deg in 0.02 deg, then 0.5 deg to 35 deg.
inline RadiationFieldTable analyticTauTable(const HerbigAeDisc& disc) {
  RadiationFieldTable t;
  for (double r = 0.45; r < 0.97 - 1e-9; r += 0.02) t.r.push_back(r);
  for (int i = 0; 0.97 + 0.0005 * i < 1.15 - 1e-9; ++i) t.r.push_back(0.97 + 0.0005 * i);
  for (double r = 1.15; r < 2.8; r *= 1.01) t.r.push_back(r);
  t.r.push_back(2.8);
  std::vector<double> elevation_deg;
  for (int j = 0; j <= 400; ++j) elevation_deg.push_back(0.02 * j);
  for (double e = 8.5; e <= 35.0 + 1e-9; e += 0.5) elevation_deg.push_back(e);
  for (auto it = elevation_deg.rbegin(); it != elevation_deg.rend(); ++it)
    t.theta.push_back(0.5 * constants::kPi - *it * constants::kPi / 180.0);  // increasing θ
  const double r_in = disc.rIn();
  for (double r : t.r)
    for (double th : t.theta) {
      const double rho = r * r_in * std::sin(th), z = std::max(0.0, r * r_in * std::cos(th));
      const double tau = disc.tau(rho, z, 0.0);
      t.tau.push_back(tau);
      t.f_r.push_back(std::exp(-tau));
      t.f_theta.push_back(0.0);
    }
  return t;
}

/// The interpolation error bound of τ on the table's grid where τ lies in [tau_lo, tau_hi] at
/// the nodes of a cell: the linear-interpolation bound h² |∂²τ| / 8 per axis, from the table's
/// own second differences (|τ_{i-1} - 2 τ_i + τ_{i+1}| / 8 on each axis, summed), the worst of
/// the region. A monotone cubic Hermite (Steffen slopes) is at least this accurate on data
/// whose slopes change smoothly; the tests allow twice the bound.
inline double tauInterpolationBound(const RadiationFieldTable& t, double tau_lo, double tau_hi) {
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < t.nR(); ++i)
    for (std::size_t j = 1; j + 1 < t.nTheta(); ++j) {
      const double c = t.at(t.tau, i, j);
      if (c < tau_lo || c > tau_hi) continue;
      const double d2r = t.at(t.tau, i - 1, j) - 2.0 * c + t.at(t.tau, i + 1, j);
      const double d2t = t.at(t.tau, i, j - 1) - 2.0 * c + t.at(t.tau, i, j + 1);
      worst = std::max(worst, (std::abs(d2r) + std::abs(d2t)) / 8.0);
    }
  return worst;
}

}  // namespace dustflow::test
