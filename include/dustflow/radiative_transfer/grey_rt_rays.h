#pragma once
// Grey radiative transfer (docs/model.md §7), part 2: directions and long-characteristic rays.
// A ray starts at a point of the meridional plane y = 0 and is marched backward (against the
// propagation of the light it collects) through the axisymmetric medium in 3-D, so that it
// crosses the disc's inner hole and the far side of the rim as a straight line would. The
// formal solution I = ∫ S e^-τ dτ is returned as weights on sample points: I = Σ w_k S(x_k).
#include <cmath>
#include <vector>

#include "dustflow/radiative_transfer/grey_rt_medium.h"

namespace dustflow::rt {

/// A look direction m̂ (unit vector, Cartesian with the origin's azimuth φ = 0) and its
/// quadrature weight [sr]. Light arrives at the origin travelling along -m̂.
struct Direction {
  double m[3];
  double weight;
};

/// Gauss-Legendre nodes and weights on [-1, 1].
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w);

/// Double-Gauss directions: Gauss-Legendre in μ = cos Θ on each hemisphere (n_mu nodes per
/// hemisphere, so that the grazing directions μ → 0 of the disc plane are resolved) times the
/// midpoint rule in Φ on [0, π] (n_phi nodes). Points of the y = 0 plane are mirror-symmetric in
/// y, so the Φ in (π, 2π) half is folded in by doubling the weights: valid for J, F_ϱ and F_z.
/// The weights sum to 4π.
std::vector<Direction> meridionalDirections(int n_mu_per_hemisphere, int n_phi);

/// Composite-Gauss directions for thin discs: on each hemisphere, |μ| in [0, 1] is cut at
/// `mu_breaks` (increasing, inside (0, 1)) and each segment gets n_mu_per_segment Gauss-Legendre
/// nodes, so the near-grazing directions where a thin disc is seen are resolved; n_phi midpoint
/// nodes in Φ on [0, π], mirror-folded as above. Empty breaks give meridionalDirections().
std::vector<Direction> meridionalDirections(int n_mu_per_segment, int n_phi,
                                            const std::vector<double>& mu_breaks);

/// Step control of the ray marcher.
struct MarchControl {
  double dtau_max = 0.2;       // largest optical-depth increment per step
  double tau_max = 20.0;       // stop once e^-τ is negligible
  double cell_fraction = 0.5;  // largest step as a fraction of the source-grid cell it crosses
  double max_step = 1e30;      // absolute cap [R*] (used when there is no grid)
  double min_step = 1e-5;      // floor when halving steps at sharp opacity rises [R*]
};

struct RaySample {
  double rho, z, weight;  // I += weight * S(ϱ, z)
  int cell_i = -1, cell_j = -1;  // its source-grid cell when the marcher located it (else -1)
};

/// The bilinear stencil of a sample on `grid` (in its recorded cell when it has one).
inline MeridionalGrid::Stencil sampleStencil(const MeridionalGrid& grid, const RaySample& smp) {
  const double s = std::abs(smp.z) / smp.rho;
  return smp.cell_i >= 0 ? grid.stencilIn(smp.cell_i, smp.cell_j, smp.rho, s)
                         : grid.stencil(smp.rho, s);
}

struct RayResult {
  double tau = 0.0;       // optical depth accumulated along the ray
  bool hit_star = false;  // the ray ended on the stellar surface
  int steps = 0;
};

/// Optical depth of the ray (no samples) and whether it ends on the star.
RayResult traceRay(const GreyMedium& medium, const MeridionalGrid* grid, const MarchControl& ctl,
                   double rho0, double z0, const double m[3]);

struct EscapeProbability {
  double escape = 0.0;  // (1/4π) ∮ e^-τ dΩ over rays that leave the dust
  double star = 0.0;    // ... over rays that end on the star
};
/// Stratified random directions over the sphere: one drawn uniformly in each of 2 n_mu × n_phi
/// cells (uniform in μ on [-1, 1], in Φ on [0, π], mirror-folded), each of weight
/// 4π/(2 n_mu n_phi) [sr], from a splitmix64 generator seeded by `seed`.
std::vector<Direction> stratifiedDirections(int n_mu, int n_phi, unsigned long long seed);

/// Escape probabilities of light emitted at (ϱ, z), by reciprocity from the backward rays, by
/// stratified sampling: one direction drawn uniformly in each of 2 n_mu × n_phi
/// cells (uniform in μ on [-1, 1], in Φ on [0, π], mirror-folded), with a generator seeded by
/// `seed`. Unbiased: the sharp edge of the disc's shadow on the sky gives random, not
/// systematic, errors, which average out in volume integrals.
EscapeProbability escapeProbabilityStratified(const GreyMedium& medium, const MeridionalGrid* grid,
                                              const MarchControl& ctl, int n_mu, int n_phi,
                                              unsigned long long seed, double rho, double z);

/// Marches the ray from (ϱ0, 0, z0) along m̂ until τ >= tau_max, the star is hit or the ray
/// leaves the sphere enclosing the dust. Within a step the source function is taken linear in τ
/// between the step ends (exact for linear S; I → S + dS/dτ in thick steps); Δτ of a step is
/// Simpson's rule on the opacity. `grid` (may be null) limits steps to fractions of its cells.
RayResult marchRay(const GreyMedium& medium, const MeridionalGrid* grid, const MarchControl& ctl,
                   double rho0, double z0, const double m[3], std::vector<RaySample>& samples);

}  // namespace dustflow::rt
