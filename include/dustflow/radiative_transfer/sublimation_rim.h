#pragma once
// The inner rim shaped by sublimation (docs/radiation_field.md "Grain mixtures and the
// sublimation rim"): the mixture's band field (mixture_radiative_transfer.h) iterated together
// with the dust's presence. Each species is present at
//     W_s = 1 / (1 + exp((T_s/T_sub,s − 1) / w))
// of its reservoir (w the cut's width in T/T_sub), T_sub,s fixed or T_ev = G ρ_gas^γ (Pollack et
// al. 1994, as used by Isella & Natta 2005). From the full reservoir, each iteration solves the
// field for the present W and relaxes W ← W + α (cut(T) − W); α starts at the configured value
// and is halved (down to 1/8) when the largest front move grows, which damps an oscillating
// front, and grows again by 1.5 (up to its first value) while the move shrinks. A species' front on a row s = const of the source grid is the radius where W crosses ½
// inward from the grid's outer edge (linear between nodes). The iteration has converged when
// no front of any species on any row would move by more than the tolerance (relative to its
// radius) under one more unrelaxed iteration W = cut(T). An optional first phase converges the
// fronts with fewer directions (a quarter of the ray cost or less), then the full directions
// take over from its presence and intensities; only the full phase decides convergence.
#include <functional>
#include <vector>

#include "dustflow/radiative_transfer/mixture_radiative_transfer.h"

namespace dustflow::rt {

struct SublimationLaw {
  bool evaporation = false;  // false: t_sub_k; true: T_ev = g_k (ρ_gas / 1 g cm⁻³)^gamma
  double t_sub_k = 1500.0;   // [K]
  double g_k = 2000.0;       // [K]
  double gamma = 0.0195;
  /// T_sub [K] at the gas density rho_gas_g_cm3 [g cm⁻³].
  double temperature_k(double rho_gas_g_cm3) const;
};

struct SublimationStep;

struct SublimationSettings {
  double width = 0.01;       // logistic width of the cut in T/T_sub
  double tolerance = 1e-3;   // largest relative front move of a converged distribution
  double relaxation = 1.0;   // first α
  int max_iterations = 40;   // per phase
  // Directions of a first, coarse phase (0: none): the fronts converge with n_mu × n_phi
  // directions of these counts, then the iteration goes on with the full directions.
  int coarse_n_mu = 0, coarse_n_phi = 0;
  std::function<void(const SublimationStep&)> on_step;  // after each iteration; never throws
};

/// One iteration of the rim: what it changed, and where the rim then was.
struct SublimationStep {
  double max_change = 0.0;   // max |cut(T) − W| over nodes and species
  double front_move = 0.0;   // largest relative front move to cut(T) (the criterion)
  double relaxation = 1.0;   // α applied after it
  double rim_radius = 0.0;   // midplane ϱ [R*] where the mixture's τ_r = 1 (NaN: none)
  int inner_iterations = 0;  // Λ-iterations of its field
  double seconds = 0.0;      // wall time of the step [s]
  int phase = 1;             // 0: the coarse directions, 1: the full ones
};

struct SublimationRimResult {
  MixtureRTResult field;               // the field of the converged (or last) distribution
  std::vector<double> t_sub_k;         // T_sub,s on the source nodes [s * n + i] [K]
  std::vector<SublimationStep> steps;
  bool converged = false;
};

/// The cut W = 1 / (1 + exp((T/T_sub − 1)/width)).
double sublimationCut(double t_k, double t_sub_k, double width);

/// The front [R*] of presence `w` (offset: the species' first node) on row j: where W crosses
/// ½ going inward from the outer edge (NaN if W < ½ there; the inner edge if W ≥ ½ throughout).
double frontRadius(const std::vector<double>& w, const std::vector<double>& rho_nodes,
                   std::size_t n_s, std::size_t offset, std::size_t j);

/// The midplane radius [R*] of the source grid where the mixture's τ_r crosses `level`
/// (interpolated linearly in ϱ along the row s = s_nodes[j]); NaN if it does not.
double sourceTauCrossing(const MixtureRTResult& field, const std::vector<double>& rho_nodes,
                         std::size_t n_s, std::size_t j, double level);

/// The sublimation rim. `gas_density_g_cm3(ϱ, z)` [g cm⁻³] for the density-dependent laws,
/// positions in R*; progress reports the stages of every field solve and ("sublimation", k, max)
/// after each iteration.
SublimationRimResult solveSublimationRim(
    const GreyMedium& reference, const std::vector<MixtureSpecies>& species,
    const std::vector<SublimationLaw>& laws,
    const std::function<double(double rho, double z)>& gas_density_g_cm3,
    const BandRTSettings& settings, const SublimationSettings& sublimation,
    const StageProgress& progress = {});

}  // namespace dustflow::rt
