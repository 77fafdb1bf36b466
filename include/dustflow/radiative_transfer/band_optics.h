#pragma once
// Non-grey radiative transfer (docs/model.md §7, §7.1), part 1: the medium's optics in wavelength
// bands. Band means of the Mie efficiencies are taken uniformly in ln λ over each band (the
// convention of the band field file, docs/radiation_field.md "Non-grey field"). Opacities are
// relative to the disc's stellar optical depth τ (P3 eq. 2): τ_λ = τ Q_ext,λ / ⟨Q_ext⟩*.
#include <cstddef>
#include <string>
#include <vector>

#include "dustflow/optics/optical_constants.h"

namespace dustflow::rt {

enum class Scattering {
  None,              // no scattering: the whole extinction absorbs (as the grey solver)
  Isotropic,         // S = (1 - ω) B + ω J with the Mie albedo
  HenyeyGreenstein,  // transport scaling: σ' = (1 - g) σ, forward-scattered light kept radial
};
Scattering parseScattering(const std::string& name);
const char* toString(Scattering s);

/// Band optics of the medium grain and the star.
struct BandOptics {
  std::vector<double> edges_um;   // n_b + 1 band edges [μm], increasing
  std::vector<double> q_abs, q_sca, g;  // band means (uniform in ln λ); g = ⟨g Q_sca⟩/⟨Q_sca⟩
  double q_ext_star = 1.0;        // ⟨Q_ext⟩* (Planck mean at T*, P3 eq. 5)
  double t_star_k = 0.0;          // T* [K]
  double grain_radius_um = 0.0;   // medium grain radius [μm] (0: not a Mie medium)
  std::string optical_constants;  // the .lnk file of the medium ("" for a synthetic medium)

  std::size_t nBands() const { return q_abs.size(); }
  double qExt(std::size_t b) const { return q_abs[b] + q_sca[b]; }
};

/// n log-spaced bands between lambda_min_um and lambda_max_um (n + 1 edges).
std::vector<double> logBandEdges(double lambda_min_um, double lambda_max_um, int n);

/// Mie band optics of a sphere of radius_um [μm]: Q_abs, Q_sca and g averaged uniformly in ln λ
/// over each band (bandMeans: at least 8 nodes per band, 100 per decade), ⟨Q_ext⟩* from planckAverage.
BandOptics mieBandOptics(const OpticalConstants& constants, double radius_um, double t_star_k,
                         const std::vector<double>& edges_um);

/// A wavelength-independent medium: Q_abs = q_abs, Q_sca = q_sca, g in every band.
BandOptics constantBandOptics(const std::vector<double>& edges_um, double t_star_k, double q_abs,
                              double q_sca, double g);

/// The relative band coefficients of the transfer problem (per unit stellar τ).
struct BandCoefficients {
  std::vector<double> ext;        // Q_ext,b / ⟨Q_ext⟩*: the band's true extinction per unit τ
  std::vector<double> ext_rt;     // extinction the rays use (transport-scaled for HG)
  std::vector<double> abs;        // absorption per unit τ (= ext_rt for Scattering::None)
  std::vector<double> albedo;     // ω_b of the rays' extinction (0 for None)
  std::vector<double> star_fraction;  // f*_b: the star's Planck flux fraction in the band
                                      // (the first and last bands take the tails below / above)
  std::size_t nBands() const { return ext.size(); }
};
BandCoefficients bandCoefficients(const BandOptics& optics, Scattering scattering);

/// β_b(T) (the Planck fractions) tabulated in ln T, and the solution of the energy balance
///     (T/T*)⁴ Σ_b κ_abs,b β_b(T) = Σ_b κ_abs,b J_b   (J in units of σT*⁴/π),
/// i.e. ∫ κ_abs,λ (J_λ − B_λ(T)) dλ = 0 in the band discretisation.
class PlanckBandTable {
 public:
  PlanckBandTable(const std::vector<double>& edges_um, const std::vector<double>& kappa_abs,
                  double t_star_k);
  std::size_t nBands() const { return kappa_.size(); }
  /// β_b(T) for all bands into `beta` (size n_b); returns P(T) = Σ κ_abs,b β_b(T).
  double fractions(double t_ratio, double* beta) const;
  /// T/T* with (T/T*)⁴ P(T) = heating (> 0); `guess` > 0 speeds up the solve.
  double temperatureRatio(double heating, double guess) const;

 private:
  std::vector<double> kappa_;
  double t_star_ = 0.0, ln_t0_ = 0.0, d_ln_t_ = 0.0;
  int n_t_ = 0;
  std::vector<double> beta_;  // [i_T * n_b + b]
  std::vector<double> p_;     // P at the nodes
  double meanAt(double t_ratio) const;
};

}  // namespace dustflow::rt
