#pragma once
// The synthetic T Tau disc wind (docs/model.md §5; docs/ttau_wind.md "Synthetic wind"): a
// Kluźniak & Kita (2000) viscous disc with a midplane backflow, a hydrostatic corona, a moving
// coronal density column with fast gas at 20-26 R* and a mild time modulation elsewhere.
// Values are in PLUTO code units: lengths R*, velocities v0 = √(GM*/R*) (= R*/t0), densities
// ρ0 (the physical scale set by the accretion rate), pressures ρ0 v0².

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/io/pluto_reader.h"

namespace dustflow {

struct WindState {
  double rho = 0.0;      // [ρ0]
  double v_r = 0.0;      // [v0]
  double v_theta = 0.0;  // [v0], along θ̂ (toward the midplane for z > 0)
  double v_phi = 0.0;    // [v0]
  double p = 0.0;        // [ρ0 v0²]
  bool in_disc = false;  // the KK disc (not corona or column)
};

class SyntheticWind {
 public:
  SyntheticWind(const WindConfig& wind, const StarConfig& star);

  /// Gas at spherical radius r [R*], colatitude θ [rad], time t [days].
  WindState at(double r, double theta, double t_days) const;
  /// KK disc alone (no corona, column or modulation) at (ϱ, z) [R*]; rho = 0 outside the disc.
  WindState kkDisc(double rho, double z) const;

  /// ρ0 [kg m^-3] from Ṁ = 2π ϱ |∫ ρ v_r dz| at wind.mdot_radius_rstar (P3 Table 1).
  double densityUnit_kg_m3() const { return rho0_kg_m3_; }
  /// KK midplane density at ϱ [kg m^-3] (ρ0 ϱ^-3/2 without modulation).
  double midplaneDensity_kg_m3(double rho) const;
  /// Centre of the coronal density column [R*] at time t [days].
  double columnCentre_rstar(double t_days) const;
  /// The output grid (2-D SPHERICAL, r log-spaced, θ uniform about the midplane).
  PlutoGrid grid() const;
  const WindConfig& config() const { return w_; }

 private:
  double radialBracket(double s) const;  // KK v_r bracket at s = z/ϱ = cot θ
  WindConfig w_;
  UnitSystem units_;
  double lambda_, lambda_radial_;
  double rho0_kg_m3_ = 0.0;
};

}  // namespace dustflow
