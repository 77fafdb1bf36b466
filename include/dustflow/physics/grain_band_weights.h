#pragma once
// How one grain feels a multi-band radiation field: P3 eq. 3 with the extinction cross-section
// σ_λ of the grain being moved (docs/model.md §7.1, docs/radiation_field.md "Non-grey field"),
//     f = [ Σ_b Q̄_b P_b e^(-τ k_b) r̂ + Σ_b Q̄_b F_diff,b r²/π ] / Σ_b Q̄_b P_b,
// with Q̄_b the grain's band-mean efficiency, P_b the star's Planck flux fraction in band b,
// F_diff,b r²/π the band's diffuse flux in units of the unattenuated stellar flux, and
// k_b = Q_ext,b/⟨Q_ext⟩* of the field's medium (τ_λ = τ k_b, τ the disc's visual τ).
#include <vector>

#include "dustflow/io/radiation_field_table.h"

namespace dustflow {

struct GrainBandWeights {
  std::vector<double> diffuse;    // Q̄_b / D: weight of band b's diffuse flux
  std::vector<double> stellar;    // Q̄_b P_b / D: the grain's share of the starlight in band b (Σ = 1)
  std::vector<double> tau_scale;  // k_b: τ_b / τ of the stellar ray
  double planck_mean_q = 0.0;     // D = Σ_b Q̄_b P_b / Σ_b P_b, the grain's band-discrete ⟨Q⟩*
};

/// Weights of a grain with band-mean efficiencies q_band [n_b] in the bands of `field`
/// (band_edges_um, medium_q_ext_band, medium_q_ext_star, star_temperature_k). Throws InputError
/// if the field has no bands, the sizes differ, or the grain's efficiencies are not positive.
GrainBandWeights grainBandWeights(const RadiationFieldTable& field, const std::vector<double>& q_band);

/// The grain's field table: f_r, f_θ of `field` with the grey-grain diffuse part Σ_b F_diff,b
/// replaced by the grain's Σ_b (Q̄_b/D) F_diff,b; the stellar part e^-τ and the rest unchanged.
RadiationFieldTable grainFieldTable(const RadiationFieldTable& field, const GrainBandWeights& w);

/// The grain's transmitted starlight T(τ) = Σ_b (Q̄_b P_b/D) e^(-k_b τ) as a function of the
/// visual τ (T(0) = 1; T = e^-τ for a grey medium), tabulated as a cubic Hermite in
/// u = ln(1 + τ) with exact node derivatives (relative error < 1e-9 of T(0) on the table,
/// exact sum beyond τ = kMaxTau).
class StellarTransmission {
 public:
  static constexpr double kMaxTau = 1e6;
  explicit StellarTransmission(const GrainBandWeights& w);
  /// T(τ) and dT/dτ (τ >= 0).
  double value(double tau, double& d_dtau) const;
  /// The exact band sum (tests; beyond the table).
  double exact(double tau, double& d_dtau) const;

 private:
  std::vector<double> a_, k_;
  double du_ = 0.0;
  std::vector<double> t_, dt_du_;  // T and dT/du on the nodes u_i = i du
};

}  // namespace dustflow
