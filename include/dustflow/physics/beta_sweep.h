#pragma once
// Grain-size sweep of ⟨Q⟩* and the radiation-pressure strength B (docs/model.md §3):
//   B = 0.19 (L/L_sun)(M_sun/M)(3000 kg m^-3 / ρ)(1 μm / a) ⟨Q⟩*,
// rendered as the markdown document docs/optics_beta_sweep.md.
#include <string>
#include <vector>

#include "dustflow/optics/optical_constants.h"

namespace dustflow {

struct BetaSweepStar {
  std::string name;
  double luminosity_lsun = 0.0;  // L in B [L_sun] (for T Tau: L* + L_acc, P3 eq. 10)
  double mass_msun = 0.0;        // M* [M_sun]
  double t_star_k = 0.0;         // T* of the Planck spectrum [K]
};

/// Markdown document: one table per star with ⟨Q_ext⟩*, β_ext, ⟨Q_pr⟩*, β_pr for each radius,
/// then a paragraph listing the radii with β > 1 and a note on how the file was generated.
std::string betaSweepMarkdown(const OpticalConstants& constants,
                              const std::vector<BetaSweepStar>& stars,
                              const std::vector<double>& radii_um, double density_kg_m3);

}  // namespace dustflow
