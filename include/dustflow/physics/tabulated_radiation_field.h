#pragma once
// An imported or computed radiation-pressure field f = f_r r̂ + f_θ θ̂ (P3 eq. 3) on an (r, θ)
// table, placed on the disc and interpolated smoothly (docs/radiation_field.md):
//   f(ϱ, z) = e^-τ(ϱ, z) r̂ + scale · w(ϱ, z) · f_diff(ϱ, z)
// - e^-τ r̂ is the stellar part: the disc's own radial optical depth when a disc is given,
//   otherwise the table's `tau` variable;
// - f_diff = f_table - e^-τ_table r̂ is the diffuse part, interpolated by a monotone bicubic
//   Hermite (Steffen slopes) in (ln r, θ), mirrored about the midplane (f_r even, f_θ odd);
// - w is a C² blend weight, 1 inside the table and 0 at and beyond its edges, so that outside
//   the table f is exactly the radial-only limit e^-τ r̂ and no kink appears.
#include <memory>
#include <vector>

#include "dustflow/io/radiation_field_table.h"
#include "dustflow/numerics/cubic_grid.h"
#include "dustflow/physics/disc_environment.h"
#include "dustflow/physics/grain_band_weights.h"
#include "dustflow/physics/radiation_field.h"

namespace dustflow {

/// Steffen (1990) monotone slopes of y(x) on a non-uniform axis: no overshoot, C¹ interpolant.
std::vector<double> steffenSlopes(const std::vector<double>& x, const std::vector<double>& y);

/// Bicubic Hermite interpolation on a non-uniform tensor grid with Steffen slopes along each
/// axis (and the cross derivative from the slopes of the slopes). C¹; monotone along each axis
/// line through the nodes. Queries outside the grid are clamped to it.
class MonotoneBicubic {
 public:
  /// values row-major [ix * ny + iy].
  MonotoneBicubic(std::vector<double> x, std::vector<double> y, std::vector<double> values);
  GridValue evaluate(double x, double y) const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_, f_, fx_, fy_, fxy_;
};

struct FieldPlacement {
  double r_in_rstar = 0.0;      // dustflow radius [R*] of the field's R_in (must be > 0)
  double scale = 1.0;           // multiplies the diffuse part
  double blend_fraction = 0.05; // blend band, as a fraction of each table axis
};

/// A scalar table variable that is even about the midplane (τ, a temperature [K]), values
/// row-major [i_r][j_θ] of `table`, interpolated as the field's own variables are: a monotone
/// bicubic in (ln r [ln R*], θ [rad]) over the table mirrored about the midplane, placed by
/// `placement`. Outside the table it holds the nearest edge value (zero gradient across it).
class MirroredTableScalar {
 public:
  MirroredTableScalar(const RadiationFieldTable& table, const FieldPlacement& placement,
                      const std::vector<double>& values);
  /// The value at (ϱ, z) [R*]; grad [per R*] (∂/∂ϱ, ∂/∂z) when not null.
  double evaluate(double rho, double z, double grad[2]) const;
  const MonotoneBicubic& grid() const { return grid_; }  // axes ln(r/R*), θ [rad]

 private:
  MonotoneBicubic grid_;
};

/// The species whose radius [μm] equals radius_um (relative 1e-9), else the nearest in
/// ln(radius); `radii_um` must be non-empty and positive.
std::size_t nearestSpecies(const std::vector<double>& radii_um, double radius_um);

class TabulatedRadiationField final : public RadiationField {
 public:
  /// `disc` may be null: then the table must hold `tau`. Throws InputError for unusable tables.
  TabulatedRadiationField(const RadiationFieldTable& table, const FieldPlacement& placement,
                          const DiscEnvironment* disc);

  RadiationFieldValue evaluate(double rho, double z, double t) const override;
  /// With a disc, τ and ∇τ are the disc's at (ϱ, z, t) (no second sample); without one the
  /// table's τ is used, as in evaluate().
  RadiationFieldValue evaluateWithTau(double rho, double z, double t, double tau,
                                      const double* d_tau) const override;

  /// With a disc: the stellar part becomes the grain's band-attenuated T(τ) instead of e^-τ
  /// (P3 eq. 3 with the grain's σ_λ, docs/model.md §7.1). Null restores e^-τ.
  void setStellarTransmission(std::shared_ptr<const StellarTransmission> transmission) {
    transmission_ = std::move(transmission);
  }

  /// Whether the table holds the dust temperature (written by `dustflow radfield`).
  bool hasTemperature() const { return has_temperature_; }
  /// The table's temperature blended into a fallback law: on entry t_k [K] and d_t_k [K/R*]
  /// (∂/∂ϱ, ∂/∂z) hold the law at (ϱ, z); on return T = w T_table + (1 - w) T_law with the
  /// same C² weight w as the diffuse part, so the law holds exactly outside the table.
  void blendTemperature(double rho, double z, double& t_k, double d_t_k[2]) const;

  /// Grain species of a multi-species file with a dust temperature each (radii [μm]); empty
  /// for a file of one species or without species_temperature.
  const std::vector<double>& speciesRadii_um() const { return species_radius_um_; }
  /// As blendTemperature, with the temperature [K] of species `k` (index into speciesRadii_um).
  void blendSpeciesTemperature(std::size_t k, double rho, double z, double& t_k,
                               double d_t_k[2]) const;

  /// Blend weight of the diffuse part at (ϱ, z): 1 well inside the table, 0 outside.
  double blendWeight(double rho, double z) const;
  /// Extent of the placed table: r in [R*], colatitude of its upper-hemisphere edge [rad].
  double rMin() const { return r_min_; }
  double rMax() const { return r_max_; }
  double thetaMin() const { return theta_min_; }
  /// Largest colatitude [rad] of the table's data in the upper hemisphere (π/2: it reaches the
  /// midplane). Between it and the midplane the mirrored table is interpolated through the gap.
  double thetaDataMax() const { return theta_data_max_; }

 private:
  void weight(double x, double th, double& w, double& dw_dx, double& dw_dth) const;
  void blend(const MonotoneBicubic& table_k, double rho, double z, double& t_k,
             double d_t_k[2]) const;
  double theta_data_max_ = 0.0;

  double r_min_ = 0, r_max_ = 0, theta_min_ = 0;
  double x_lo_ = 0, x_hi_ = 0, th_lo_ = 0, th_hi_ = 0;  // ln r [ln R*], θ of the mirrored table
  double band_x_ = 0, band_th_ = 0;
  double scale_ = 1.0;
  const DiscEnvironment* disc_;
  MonotoneBicubic diff_r_, f_theta_, stellar_, temperature_;
  bool has_temperature_ = false;
  std::vector<double> species_radius_um_;
  std::vector<MirroredTableScalar> species_temperature_;  // [K], one per species
  std::shared_ptr<const StellarTransmission> transmission_;
};

}  // namespace dustflow
