#pragma once
// The T Tau star's time-dependent MHD disc wind as a DiscEnvironment (P3 §3, docs/model.md §5;
// docs/ttau_wind.md): a series of 2-D axisymmetric snapshots — SPHERICAL (r, θ), or CYLINDRICAL
// (R, z) / axisymmetric POLAR resampled onto (r, θ) — interpolated
// bilinearly in (r, θ) and linearly in time (P3 eqs. 11-12), with per-snapshot τ (radial
// integral of κ ξ ρ_gas), ε = e^-τ, T, and gas velocity in cylindrical components.
#include <memory>
#include <string>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/io/mhd_series.h"
#include "dustflow/physics/disc_environment.h"

namespace dustflow {

/// Dust-to-gas ratio ξ(r) of the P3 footnote updating VČ21 eq. 7 (docs/model.md §5):
/// 0 inside R_in^thin; ξ_thick 10^(5 log(r/R_thin)/log(R_thick/R_thin) - 7) up to R_in^thick;
/// ξ_thick beyond.
double dustToGasRatio(double r, double xi_thick, double r_thin, double r_thick);

/// The resolved R_in^thin [R*]: mhd.r_in_thin_rstar, or √(Ψ_thin/Ψ_thick) R_in^thick [R].
double innerThinRadius(const MhdConfig& mhd, const DiscConfig& disc);

class MhdWindEnvironment final : public DiscEnvironment {
 public:
  /// Builds the snapshots from the dumps of the opened `series` (mhd.directory, opened by
  /// engine's loadMhdWindEnvironment) from mhd.first_dump up to the first dump at or after
  /// t_end [t0]. Throws InputError for unusable series (geometry, missing variables or dumps,
  /// too short for t_end).
  MhdWindEnvironment(const MhdSeries& series, const MhdConfig& mhd, const DiscConfig& disc,
                     const StarConfig& star, double t_end);

  DiscSample sample(double rho, double z, double t) const override;
  double tau(double rho, double z, double t) const override;
  double dustDensity(double rho, double z) const override;
  std::vector<double> breakpoints() const override;  // snapshot times [t0]

  std::size_t snapshots() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }  // [t0], first = 0
  const std::vector<double>& rCentres() const { return r_; }
  const std::vector<double>& thetaCentres() const { return theta_; }
  /// Node values of snapshot n (row-major [j_θ][i_r]).
  double nodeTau(std::size_t n, std::size_t i, std::size_t j) const;
  double nodeDensity_kg_m3(std::size_t n, std::size_t i, std::size_t j) const;
  /// All node values of one field of snapshot n, row-major [j_θ][i_r] (float32 as held):
  /// "rho" [kg m^-3], "v_rho", "v_phi", "v_z" [R*/t0], "tau", "temperature" [K, pressure mode].
  const std::vector<float>& nodeField(std::size_t n, const std::string& name) const;
  double densityUnit_kg_m3() const { return rho0_kg_m3_; }
  double rThin() const { return r_thin_; }
  double rThick() const { return r_thick_; }
  /// Memory held by the snapshot fields [bytes] (shared by all workers).
  std::size_t memoryBytes() const;

 private:
  struct Snapshot {
    // float32 node fields [j * nr + i]: ρ [kg m^-3], v_ϱ, v_φ, v_z [R*/t0], τ, T [K] (pressure).
    std::vector<float> rho, v_rho, v_phi, v_z, tau, temperature;
  };
  struct Stencil {
    std::size_t i = 0, j = 0;
    double wr = 0.0, wt = 0.0;    // weights of the upper neighbours
    double dwr = 0.0, dwt = 0.0;  // d(wr)/dr, d(wt)/dθ (0 where clamped)
    std::size_t n = 0;            // earlier snapshot
    double w_time = 0.0;          // weight of snapshot n+1
  };
  struct Interp {
    double value = 0.0, d_r = 0.0, d_theta = 0.0;
  };
  Stencil stencil(double r, double theta, double t) const;
  Interp interpolate(const std::vector<float> Snapshot::*field, const Stencil& s) const;
  void computeTau(Snapshot& snap) const;
  double temperatureLaw_k(double r, double tau, double* dlnt_dtau) const;

  MhdConfig mhd_;
  DiscConfig disc_;
  double t_star_k_;
  UnitSystem units_;
  double rho0_kg_m3_ = 0.0;
  double r_thin_, r_thick_;
  std::vector<double> r_, theta_;  // node (cell-centre) coordinates
  double r_inner_edge_ = 0.0;      // grid.out x1 lower edge: τ starts there
  std::vector<char> outside_;      // resampled (R, z) series: node outside the box (no τ gas)
  std::vector<double> times_;      // [t0]
  std::vector<Snapshot> snaps_;
};

}  // namespace dustflow
