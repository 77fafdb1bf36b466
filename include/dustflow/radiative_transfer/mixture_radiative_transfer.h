#pragma once
// Multi-band radiative equilibrium of a mixture of grain species (docs/model.md §7.2;
// docs/radiation_field.md "Grain mixtures and the sublimation rim"). Species s carries, where it
// is fully present, the share x_s of the reference stellar optical depth (P3 eq. 2) and is
// present at the fraction W_s(x) ∈ [0, 1] of that on the source grid (bilinear between nodes):
// in band b its extinction per unit reference opacity is x_s W_s Q_ext,s,b / ⟨Q_ext⟩*_s. Each
// species has its own radiative-equilibrium temperature in the common band field,
//     Σ_b Q_abs,s,b (J_b − B_b(T_s)) = 0,
// which does not depend on W_s (so it is defined also where the species is absent: the
// temperature it would have there). The emission is the sum over species, the scattering that
// of each species' own albedo and g. Splitting S_b along a ray into
//     ω_b(x) J*_b(x) + Σ_s g_s,b(x) A*_s(x) + D_b(x),   A*_s = Σ_c a_s,c J*_c,
// with the exact stellar terms J*_b, A*_s on the ray (each band's stellar τ the sum of the
// species' own radial columns) and the smooth ω_b, g_s,b, D_b interpolated from the source grid,
// keeps the sharp starlight absorption exact, as in the one-species band solver
// (band_radiative_transfer.h), whose result this reproduces for one species present everywhere.
#include <cstddef>
#include <vector>

#include "dustflow/radiative_transfer/band_optics.h"
#include "dustflow/radiative_transfer/band_radiative_transfer.h"

namespace dustflow::rt {

struct MixtureSpecies {
  BandOptics optics;       // band efficiencies and ⟨Q_ext⟩* of the species' grain
  double tau_share = 1.0;  // x_s: stellar-mean τ per unit reference τ where fully present
};

struct MixtureRTResult {
  std::vector<RadialOpticalDepth> columns;  // per species: ∫ κ_ref W_s dl along radial rays
  std::vector<BandCoefficients> coef;       // per species, per unit of its own τ
  std::vector<double> star_fraction;        // f*_b
  // Source grid (node i = i_ϱ n_s + j): ϱ [R*], s, the mixture's stellar-mean τ_r = Σ x_s N_s,
  // T_s/T* and the presence W_s ([s * n + i]).
  std::vector<double> src_rho, src_s, src_tau, src_t_ratio, src_weight;
  std::vector<double> src_j_diff;  // [b * n + i]
  // Output grid, row-major [i_r][j_θ]; per species and per band arrays [s or b][i_r][j_θ].
  std::vector<double> r, theta;
  std::vector<double> f_r, f_theta, tau;            // f (P3 eq. 3 for a grey grain), τ_r
  std::vector<double> temperature_ratio;            // T_s/T* [s][k]
  std::vector<double> weight, reference_opacity;    // W_s [s][k]; κ_ref [1/R*] at k
  std::vector<double> f_r_diff_band, f_theta_diff_band;
  IterationResult iteration;
  std::vector<std::size_t> lambda_nonzeros;  // per band
  long long lambda_rays = 0, lambda_steps = 0;
  BandEnergyBalance energy;
  double seconds_tau = 0, seconds_lambda = 0, seconds_iteration = 0, seconds_output = 0,
         seconds_energy = 0;
  int converge_nodes = 0;
  std::size_t nSpecies() const { return coef.size(); }
};

/// What the mixture solve may skip: the output grid and the energy check (the sublimation
/// iteration needs only the source grid until its front has converged).
struct MixtureStages {
  bool output = true, energy = true;
};

/// The mixture's band field. `weight` holds W_s on the source-grid nodes ([s * n + i], n the
/// nodes of settings.grid); `initial` (optional, [b * n + i]) starts the iteration from earlier
/// diffuse intensities. Every species must share the band edges and the star.
MixtureRTResult solveMixtureRadiativeTransfer(const GreyMedium& reference,
                                              const std::vector<MixtureSpecies>& species,
                                              const std::vector<double>& weight,
                                              const BandRTSettings& settings,
                                              const StageProgress& progress = {},
                                              const std::vector<double>& initial = {},
                                              MixtureStages stages = {});

/// Midplane T_s/T* of the source grid where the mixture's τ_r crosses 1.
double mixtureRimTemperatureRatio(const MixtureRTResult& result, std::size_t species, int n_s);

}  // namespace dustflow::rt
