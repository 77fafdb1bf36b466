#include "dustflow/optics/band_efficiency.h"

#include <algorithm>
#include <cmath>

#include "dustflow/config/config.h"

namespace dustflow {

namespace {
void checkEdges(const std::vector<double>& edges_um) {
  if (edges_um.size() < 2) throw InputError("band edges: expected at least two edges [um]");
  for (std::size_t b = 0; b < edges_um.size(); ++b) {
    if (!(edges_um[b] > 0.0) || !std::isfinite(edges_um[b]) || (b > 0 && !(edges_um[b] > edges_um[b - 1])))
      throw InputError("band edges: expected positive, strictly increasing wavelengths [um]");
  }
}
}  // namespace

int bandMeanNodes(double lo_um, double hi_um) {
  const double la = std::log(lo_um), lb = std::log(hi_um);
  return std::max(8, static_cast<int>(std::ceil(100.0 * (lb - la) / std::log(10.0))));
}

BandMeans bandMeans(const OpticalConstants& constants, double radius_um,
                    const std::vector<double>& edges_um) {
  checkEdges(edges_um);
  BandMeans m;
  for (std::size_t b = 0; b + 1 < edges_um.size(); ++b) {
    const int n = bandMeanNodes(edges_um[b], edges_um[b + 1]);
    const double la = std::log(edges_um[b]), lb = std::log(edges_um[b + 1]);
    std::vector<double> lambda;
    for (int k = 0; k < n; ++k) lambda.push_back(std::exp(la + (k + 0.5) * (lb - la) / n));
    double ext = 0.0, abs = 0.0, sca = 0.0, gsca = 0.0;
    for (const SpectralEfficiency& q : spectralEfficiencies(constants, radius_um, lambda)) {
      ext += q.q.q_ext;
      abs += q.q.q_abs;
      sca += q.q.q_sca;
      gsca += q.q.g * q.q.q_sca;
    }
    m.q_ext.push_back(ext / n);
    m.q_abs.push_back(abs / n);
    m.q_sca.push_back(sca / n);
    m.g_q_sca.push_back(gsca / n);
  }
  return m;
}

std::vector<double> bandMeanEfficiency(const OpticalConstants& constants, double radius_um,
                                       QChoice choice, const std::vector<double>& edges_um) {
  BandMeans m = bandMeans(constants, radius_um, edges_um);
  if (choice == QChoice::Extinction) return m.q_ext;
  for (std::size_t b = 0; b < m.q_ext.size(); ++b) m.q_ext[b] -= m.g_q_sca[b];  // Q_pr = Q_ext - g Q_sca
  return m.q_ext;
}

std::vector<double> planckBandFractions(double temperature_k, const std::vector<double>& edges_um) {
  checkEdges(edges_um);
  constexpr double kTailMin_um = 1e-4, kTailMax_um = 1e8;  // the open outer bands
  std::vector<double> out;
  const std::size_t nb = edges_um.size() - 1;
  for (std::size_t b = 0; b < nb; ++b) {
    const double lo = b == 0 ? kTailMin_um : edges_um[b];
    const double hi = b + 1 == nb ? kTailMax_um : edges_um[b + 1];
    out.push_back(std::max(0.0, planckBandFraction(temperature_k, lo, hi)));
  }
  return out;
}

}  // namespace dustflow
