#pragma once
// Non-grey (multi-band) radiative equilibrium of the disc's dust around a Planck point-source
// star, with optional scattering (docs/model.md §7, §7.1; docs/radiation_field.md "Non-grey
// field"). Per band b the rays of the grey solver are marched through the medium scaled to the
// band's extinction κ_b = κ_ref Q_ext,b/⟨Q_ext⟩*; the source function is
//     S_b = ω_b J_b + (1 − ω_b) B_b(T),    J_b = J*_b + J_d,b,
// and each cell satisfies Σ_b κ_abs,b (J_b − B_b(T)) = 0 (∫ κ_abs,λ (J_λ − B_λ) dλ = 0).
// Intensities in units of σT*⁴/π. Splitting S_b along a ray into
//     ω_b J*_b(x) + γ_b(x) A*(x) + D_b(x),   A* = Σ_c κ_abs,c J*_c,   γ_b = (1−ω_b) β_b(T)/P(T),
// with the exact stellar terms J*_b(x), A*(x) evaluated on the ray and the smooth γ_b, D_b
// interpolated from the source grid, keeps the sharp starlight absorption at the rim face exact
// (as the grey solver's J*). Per band two sparse operators (Λ_b on D_b, M_b on γ_b) are built
// once; the iteration is an ALI with the local operators and the frequency-integrated energy
// balance solved implicitly per node (Sherman–Morrison), plus Ng extrapolation.
#include <cstddef>
#include <vector>

#include "dustflow/radiative_transfer/grey_radiative_transfer.h"
#include "dustflow/radiative_transfer/band_optics.h"

namespace dustflow::rt {

struct BandRTSettings {
  GreyRTSettings grid;  // grids, directions, steps, iteration options, threads (as the grey solver)
  Scattering scattering = Scattering::Isotropic;
  double fixed_temperature_ratio = 0.0;  // > 0: T/T* held fixed everywhere (test enclosures)
  int energy_n_mu = 8, energy_n_phi = 8, energy_n_points = 96;  // outer-sphere flux check (0: off)
};

struct BandEnergyBalance {
  double extincted = 0.0;  // stellar luminosity removed from the direct beam [L*]
  double escaped = 0.0;    // diffuse luminosity through a sphere enclosing the dust [L*]
  double relativeError() const { return extincted > 0 ? escaped / extincted - 1.0 : 0.0; }
};

struct BandRTResult {
  RadialOpticalDepth tau_table;  // the stellar (reference) τ_r
  BandCoefficients coef;
  // Source grid (node index i*n_s + j).
  std::vector<double> src_rho, src_s, src_tau, src_t_ratio;
  std::vector<double> src_j_diff;  // [b * n + node]
  // Output grid, row-major [i_r][j_θ]; band arrays [b][i_r][j_θ].
  std::vector<double> r, theta;
  std::vector<double> f_r, f_theta, tau, temperature_ratio;
  std::vector<double> f_r_diff_band, f_theta_diff_band;
  IterationResult iteration;  // j_diff unused (see src_j_diff); change: max |ΔT/T|
  std::vector<std::size_t> lambda_nonzeros;  // per band
  long long lambda_rays = 0, lambda_steps = 0;
  BandEnergyBalance energy;
  double seconds_tau = 0, seconds_lambda = 0, seconds_iteration = 0, seconds_output = 0,
         seconds_energy = 0;
  int converge_nodes = 0;
};

BandRTResult solveBandRadiativeTransfer(const GreyMedium& reference, const BandOptics& optics,
                                        const BandRTSettings& settings,
                                        const StageProgress& progress = {});

/// Midplane temperature of the source grid where τ_r crosses 1 (the face-on rim) [T*].
double rimTemperatureRatioAtTau1(const BandRTResult& result, int n_s);

}  // namespace dustflow::rt
