#pragma once
// Physical constants and the scaled unit system of docs/model.md §1.
// Lengths are in stellar radii R*, times in t0 = (R*^3 / G M*)^(1/2), velocities in R*/t0.
#include <cmath>

namespace dustflow {

namespace constants {
inline constexpr double kGMSun_m3_s2 = 1.32712440018e20;  // IAU 2015 nominal G M_sun [m^3 s^-2]
inline constexpr double kRSun_m = 6.957e8;                // IAU 2015 nominal solar radius [m]
inline constexpr double kLSun_W = 3.828e26;               // IAU 2015 nominal solar luminosity [W]
inline constexpr double kAu_m = 1.495978707e11;           // astronomical unit [m]
inline constexpr double kDay_s = 86400.0;                 // day [s]
inline constexpr double kBoltzmann_J_K = 1.380649e-23;    // k_B [J K^-1]
inline constexpr double kHydrogenMass_kg = 1.6735575e-27; // m_H [kg]
inline constexpr double kPi = 3.14159265358979323846;
// The paper's own coefficients (P3), for a grain of the reference bulk density:
inline constexpr double kBetaCoefficient = 0.19;  // B = 0.19 (L/L_sun)(M_sun/M)(1 μm/a)⟨Q⟩* (P3 eq. 4)
inline constexpr double kDragCoefficientP3 = 6.07e-4;  // K = 6.07e-4/a_μm (R_sun/R*) t0[s] (P3 eq. 9)
inline constexpr double kReferenceGrainDensity_kg_m3 = 3000.0;  // ρ of P3 eqs. 4 and 9 [kg m^-3]
}  // namespace constants

/// The scaled unit system fixed by the star (docs/model.md §1).
class UnitSystem {
 public:
  UnitSystem(double mass_msun, double radius_rsun);

  double stellarMass_msun() const { return mass_msun_; }
  double stellarRadius_rsun() const { return radius_rsun_; }
  /// R* in metres.
  double length_m() const { return length_m_; }
  /// t0 = (R*^3 / G M*)^(1/2) in seconds.
  double time_s() const { return time_s_; }
  /// Velocity unit R*/t0 in m/s.
  double velocity_m_s() const { return length_m_ / time_s_; }

  double daysToScaled(double days) const { return days * constants::kDay_s / time_s_; }
  double scaledToDays(double t) const { return t * time_s_ / constants::kDay_s; }
  double auToScaled(double au) const { return au * constants::kAu_m / length_m_; }
  double scaledToAu(double r) const { return r * length_m_ / constants::kAu_m; }
  /// Keplerian orbital period at cylindrical radius rho [R*], in days.
  double keplerPeriod_days(double rho) const {
    return scaledToDays(2.0 * constants::kPi * std::pow(rho, 1.5));
  }

 private:
  double mass_msun_;
  double radius_rsun_;
  double length_m_;
  double time_s_;
};

}  // namespace dustflow
