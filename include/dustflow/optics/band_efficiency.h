#pragma once
// A grain's efficiencies averaged over the wavelength bands of a multi-band radiation field
// (docs/radiation_field.md "Non-grey field"): uniformly in ln λ over each band, the band-mean
// convention of the field file, and the star's Planck flux per band.
#include <vector>

#include "dustflow/optics/optical_constants.h"
#include "dustflow/optics/planck_average.h"

namespace dustflow {

/// Nodes of the ln λ midpoint rule over a band [lo_um, hi_um]: at least 8, 100 per decade.
int bandMeanNodes(double lo_um, double hi_um);

/// Mie efficiencies of a sphere averaged uniformly in ln λ over each band (bandMeanNodes nodes,
/// midpoint rule): Q_ext, Q_abs, Q_sca and g Q_sca, n_b values each.
struct BandMeans {
  std::vector<double> q_ext, q_abs, q_sca, g_q_sca;
};
BandMeans bandMeans(const OpticalConstants& constants, double radius_um,
                    const std::vector<double>& edges_um);

/// Q̄_b = (1/Δln λ_b) ∫_b Q_λ d ln λ for b = 0 … n_b − 1, band edges edges_um [μm] (increasing,
/// n_b + 1 of them), a sphere of radius_um [μm], Q = Q_ext or Q_pr (`choice`). Midpoint rule
/// with bandMeanNodes nodes. Throws InputError for edges that are not positive and increasing.
std::vector<double> bandMeanEfficiency(const OpticalConstants& constants, double radius_um,
                                       QChoice choice, const std::vector<double>& edges_um);

/// Fraction of the blackbody flux ∫ B_λ(T) dλ in each band (analytic, planckBandFraction), the
/// first and last bands open: they take the tails below and above the outer edges.
std::vector<double> planckBandFractions(double temperature_k, const std::vector<double>& edges_um);

}  // namespace dustflow
