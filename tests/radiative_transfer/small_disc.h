#pragma once
// What the band and mixture radiative-transfer tests share: the small Herbig Ae disc ([radfield]
// on coarse grids over 0.95-1.5 R_in and a few directions, a solve in about a second) and an
// independent Planck mean.
#include <cmath>
#include <vector>

#include "dustflow/config/config.h"

namespace dustflow::test {

inline RadfieldConfig smallDiscRadfield() {
  RadfieldConfig rf;
  rf.rho_max_rin = 1.5;
  rf.drho_min_rin = 0.003;
  rf.rho_growth = 1.18;
  rf.ds = 0.01;
  rf.s_fine_max = 0.08;
  rf.s_growth = 1.4;
  rf.r_min_rin = 0.9;
  rf.r_max_rin = 1.4;
  rf.dr_min_rin = 0.02;
  rf.r_growth = 1.4;
  rf.elevation_max_deg = 20.0;
  rf.delevation_deg = 2.0;
  rf.elevation_fine_max_deg = 6.0;
  rf.elevation_growth = 1.6;
  rf.n_mu = 3;
  rf.n_phi = 6;
  rf.energy_n_mu = 4;
  rf.energy_n_phi = 4;
  return rf;
}

/// Independent Planck mean of a piecewise-constant Q(λ) over bands with these edges [μm] (open
/// outer bands: 1e-3 ... 1e7 μm) at t_k [K], by Simpson's rule in ln λ (2000 intervals per band).
inline double planckMeanQ(const std::vector<double>& edges, const std::vector<double>& q,
                          double t_k) {
  const double c2 = 14387.7688;  // hc/k [μm K]
  const std::size_t nb = q.size();
  double num = 0.0, den = 0.0;
  for (std::size_t band = 0; band < nb; ++band) {
    const double a = std::log(band == 0 ? 1e-3 : edges[band]);
    const double b = std::log(band + 1 == nb ? 1e7 : edges[band + 1]);
    const int m = 2000;
    const double h = (b - a) / m;
    double sum = 0.0;
    for (int i = 0; i <= m; ++i) {
      const double lam = std::exp(a + i * h), x = c2 / (lam * t_k);
      const double bl = x > 700 ? 0.0 : 1.0 / (std::pow(lam, 4) * std::expm1(x));  // λ B_λ
      sum += ((i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0)) * bl;
    }
    num += q[band] * sum * h / 3.0;
    den += sum * h / 3.0;
  }
  return num / den;
}

}  // namespace dustflow::test
