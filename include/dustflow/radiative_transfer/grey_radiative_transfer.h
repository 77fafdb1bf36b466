#pragma once
// Grey radiative equilibrium of the disc's dust around a point-source star, without scattering
// (docs/model.md §7), and the scaled radiation-pressure vector it implies (P3 eq. 3):
//     f = e^-τ_r r̂ + F_diff r²/π   (F in units of σT*⁴/π, so the unattenuated stellar flux is π/r²).
// Pipeline: stellar optical-depth table -> Λ operator from backward rays on the (ϱ, s) source
// grid -> accelerated Λ-iteration for (T/T*)⁴ -> diffuse moments on the (r, θ) output grid ->
// energy balance. docs/radiation_field.md describes the method and its convergence study.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/radiative_transfer/grey_rt_flux.h"
#include "dustflow/radiative_transfer/grey_rt_lambda.h"
#include "dustflow/radiative_transfer/grey_rt_medium.h"
#include "dustflow/radiative_transfer/grey_rt_rays.h"

namespace dustflow {
class HerbigAeDisc;
}

namespace dustflow::rt {

struct GreyRTSettings {
  std::vector<double> rho_nodes, s_nodes;  // source grid: ϱ [R*], s = |z|/ϱ
  std::vector<double> out_r;               // output grid: r [R*], increasing
  std::vector<double> out_theta;           // colatitude [rad], increasing, upper hemisphere
  int n_mu = 8, n_phi = 16;                // μ nodes per segment, Φ nodes on [0, π]
  std::vector<double> mu_breaks;           // composite-Gauss breaks in |μ| (empty: double Gauss)
  MarchControl march;
  double tau_table_drho = 0.02;            // [R*]
  int tau_table_ns = 601;
  int tau_table_substeps = 4;
  IterationOptions iteration;              // the mask is set from tau_converge
  double tau_converge = 10.0;              // T must converge where τ_r <= this
  bool star = true;                        // false: no star (J* = 0)
  int threads = 1;
  int energy_n_mu = 8, energy_n_phi = 8;   // stratified escape-probability sampling (0: off)
  unsigned long long energy_seed = 1;
};

/// Luminosities in units of L*, integrated along the radial rows s = const of the source grid
/// (dV = r² dr dΩ, κρ dr = dτ_r): the stellar luminosity the dust absorbs, ∫ 4πκρ J* dV, and
/// the luminosity it re-emits that leaves the dust, ∫ 4πκρ S P dV, with P the escape
/// probability (reciprocity: the transmission of the backward rays), sampled by stratified
/// random directions so that its errors are unbiased. In radiative equilibrium the two balance.
struct EnergyBalance {
  double absorbed = 0.0;   // stellar luminosity absorbed by the dust
  double escaped = 0.0;    // re-emitted luminosity that escapes to infinity
  double into_star = 0.0;  // re-emitted luminosity that ends on the star
  double relativeError() const { return absorbed > 0 ? (escaped + into_star) / absorbed - 1.0 : 0.0; }
};

struct GreyRTResult {
  RadialOpticalDepth tau_table;  // the stellar τ_r used throughout
  // Source grid (node index i*n_s + j).
  std::vector<double> src_rho, src_s, src_j_star, src_j_diff, src_tau;
  // Output grid, row-major [i_r][j_theta].
  std::vector<double> r, theta;
  std::vector<double> f_r, f_theta, tau, temperature_ratio, j_diff, f_r_diff;
  IterationResult iteration;
  std::size_t lambda_nonzeros = 0;
  long long lambda_rays = 0, lambda_steps = 0;
  EnergyBalance energy;
  double seconds_tau = 0, seconds_lambda = 0, seconds_iteration = 0, seconds_output = 0,
         seconds_energy = 0;
  int converge_nodes = 0;  // source nodes with τ_r <= tau_converge

  /// T/T* on the source node (i, j).
  double sourceTemperatureRatio(std::size_t node) const;
};

/// stage: "lambda", "iterate", "output"; done/total of that stage.
using StageProgress = std::function<void(const std::string& stage, std::size_t done, std::size_t total)>;

/// The energy balance of a solution (see EnergyBalance), parallel over rows.
EnergyBalance energyBalance(const GreyMedium& medium, const GreyRTSettings& settings,
                            const GreyRTResult& result, const ProgressFn& progress = {});

GreyRTResult solveGreyRadiativeTransfer(const GreyMedium& medium, const GreyRTSettings& settings,
                                        const StageProgress& progress = {});

/// Diffuse moments at an arbitrary point from a finished solution (tests, diagnostics).
RadiationMoments momentsAt(const GreyMedium& medium, const GreyRTSettings& settings,
                           const GreyRTResult& result, double rho, double z, int n_mu, int n_phi);

/// The Herbig Ae disc's dust as a grey medium: κρ = (C/R_in) D_dust (P3 eq. 2) in the wedge
/// ϱ ∈ [rho_min_rin, rho_max_rin] R_in, |z|/ϱ <= s_max of `rf`; without `rim_step`, D of P3
/// eq. 1 continues inward to the wedge's edge (the unbounded reservoir of the sublimation rim).
GreyMedium herbigAeMedium(const HerbigAeDisc& disc, const RadfieldConfig& rf,
                           bool rim_step = true);

/// Grids, directions, steps and iteration options of [radfield].
GreyRTSettings radfieldSettings(const RadfieldConfig& rf, double r_in_rstar, int threads);

Acceleration parseAcceleration(const std::string& name);

}  // namespace dustflow::rt
