#pragma once
// The Herbig Ae inner-rim disc of P3 §2 (docs/model.md §4): density D (P3 eq. 1) with a smooth
// rim step for the dust, τ (P3 eq. 2) by cumulative radial quadrature on an (r, s = z/ϱ) grid,
// the [R] temperature law (VČ21 §5.2) and Keplerian gas.
#include <cmath>
#include <memory>

#include "dustflow/config/config.h"
#include "dustflow/numerics/cubic_grid.h"
#include "dustflow/physics/disc_environment.h"

namespace dustflow {

struct TauGridExtent {
  double r_min_rstar;  // innermost spherical radius to tabulate [R*]
  double r_max_rstar;  // outermost [R*]
  double s_max;        // largest |z|/ϱ to tabulate
};

class HerbigAeDisc final : public DiscEnvironment {
 public:
  /// Builds the τ grid over `extent` with `threads` workers of the thread pool (a run's and
  /// radfield's --threads; 1, the default, builds it on the calling thread). Every ray of the
  /// grid is computed by the same code whichever worker takes it: the grid is bitwise the same
  /// for any thread count.
  HerbigAeDisc(const DiscConfig& disc, const StarConfig& star, const TauGridExtent& extent,
               int threads = 1);

  DiscSample sample(double rho, double z, double t) const override;
  double tau(double rho, double z, double t) const override;
  /// T and τ with sample()'s arithmetic (bitwise equal), without the gas, gravity and gradients.
  DiscConditions conditions(double rho, double z, double t) const override;
  double dustDensity(double rho, double z) const override;

  /// Gas density D(ϱ, z) of P3 eq. 1 (no rim step: the gas continues inside R_in).
  double gasDensity(double rho, double z) const;
  /// Logistic rim step S(ϱ) in [0, 1] (docs/model.md §4, width disc.rim_width_rin · R_in).
  double rimStep(double rho) const;
  /// Temperature law [R] (VČ21 §5.2) at spherical radius r [R*] and optical depth τ, in K.
  double temperature_k(double r, double tau) const;
  /// Optical depth by direct quadrature along the ray through (ϱ, z), independent of the grid.
  double tauByQuadrature(double rho, double z, int steps) const;

  const DiscConfig& config() const { return disc_; }
  double rIn() const { return disc_.r_in_rstar; }
  const UniformCubicGrid2D& tauGrid() const { return *tau_grid_; }

 private:
  /// The law's T [K] at spherical radius r [R*] from ψ = Ψ_thin + (Ψ_thick − Ψ_thin)(1 − e^-τ),
  /// before the cap: T* (R*/2r)^1/2 ψ^1/4.
  double lawTemperature_k(double r, double psi) const {
    return t_star_k_ * std::sqrt(0.5 / r) * std::sqrt(std::sqrt(psi));  // ψ^(1/4)
  }
  double dtau_dl(double r, double s) const;  // dτ/dl along a ray [1/R*] (P3 eq. 2)
  /// The τ grid of this disc and extent: shared with every other HerbigAeDisc of the process
  /// that has the same density, τ coefficient, rim, grid sizes and extent (the variants of a run
  /// that change only the grain build it once and hold one copy; the numbers are identical).
  void buildTauGrid(const TauGridExtent& extent, int threads);
  std::unique_ptr<UniformCubicGrid2D> computeTauGrid(const TauGridExtent& extent, int threads) const;

  DiscConfig disc_;
  double t_star_k_;
  double rim_width_rstar_;
  std::shared_ptr<const UniformCubicGrid2D> tau_grid_;  // τ(r, |s|)
};

}  // namespace dustflow
