#pragma once
// The radiation-pressure field table as read from a field file (io/radiation_field_reader.h):
// plain data, from which physics builds its TabulatedRadiationField.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace dustflow {

/// A radiation-pressure field table in dustflow's conventions: r in units of the field's own
/// inner rim R_in, θ the colatitude [rad], f_θ the component along θ̂ (toward the midplane for
/// z > 0). Values are row-major [i_r][j_θ].
struct RadiationFieldTable {
  std::vector<double> r;      // r / R_in, strictly increasing, > 0
  std::vector<double> theta;  // colatitude [rad], strictly increasing, in [0, π]
  std::vector<double> f_r, f_theta;
  std::vector<double> tau;            // optional: radial optical depth of the stellar part e^-τ
  std::vector<double> temperature_k;  // optional: dust temperature [K]

  // Optional spectral part (a multi-band field, docs/radiation_field.md "Non-grey field"):
  // n_b wavelength bands with edges band_edges_um [μm] (n_b + 1, increasing). For band b,
  // f_r_diff_band / f_theta_diff_band hold the band's diffuse flux F_diff,b r²/π in units of the
  // star's total unattenuated flux at r (so their sum over b is the diffuse part of f for a
  // grain with a wavelength-independent Q), row-major [b][i_r][j_θ]. A grain's band
  // efficiency is its Q_λ averaged uniformly in ln λ over the band. medium_q_ext_band [n_b] is
  // the medium grain's band-mean Q_ext and medium_q_ext_star its ⟨Q_ext⟩* at T*: the stellar
  // part's τ_λ = τ Q_ext,b / ⟨Q_ext⟩* (docs/model.md §7.1). Empty: a grey file.
  std::vector<double> band_edges_um;
  std::vector<double> f_r_diff_band, f_theta_diff_band;
  std::vector<double> medium_q_ext_band;
  double medium_q_ext_star = 0.0;
  double star_temperature_k = 0.0;  // T* [K] of the solution (the stellar Planck spectrum)

  // Optional grain species of a mixture field (docs/radiation_field.md "Grain species"): n_s
  // species with a label, grain radius species_radius_um [μm] (positive, distinct), the share
  // x_s of the reference τ where fully present, each with its own dust temperature
  // species_temperature_k [K] and dust density species_dust (relative to D of P3 eq. 1: the
  // reservoir times the species' presence W_s), row-major [s][i_r][j_θ]. Empty: one species.
  std::vector<std::string> species_label;
  std::vector<double> species_radius_um, species_tau_share;
  std::vector<double> species_temperature_k, species_dust;
  std::vector<double> species_presence;  // optional: W_s, the fraction of the reservoir present
  std::size_t nSpecies() const { return species_radius_um.size(); }

  double r_in_m = 0.0;  // R_in [m] of the solution, for the UDUNITS units of r; 0: unknown

  std::size_t nBands() const { return band_edges_um.empty() ? 0 : band_edges_um.size() - 1; }
  std::map<std::string, std::string> attributes;  // provenance written as global attributes
  std::vector<std::string> warnings;  // what the reader found suspicious (e.g. the θ unit)

  std::size_t nR() const { return r.size(); }
  std::size_t nTheta() const { return theta.size(); }
  double at(const std::vector<double>& v, std::size_t ir, std::size_t jt) const {
    return v[ir * theta.size() + jt];
  }
};

}  // namespace dustflow
