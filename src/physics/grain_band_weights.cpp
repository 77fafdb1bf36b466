#include "dustflow/physics/grain_band_weights.h"

#include <cmath>
#include <string>

#include "dustflow/core/input_error.h"
#include "dustflow/optics/band_efficiency.h"

namespace dustflow {

GrainBandWeights grainBandWeights(const RadiationFieldTable& field, const std::vector<double>& q_band) {
  const std::size_t nb = field.nBands();
  if (nb == 0) throw InputError("the radiation field has no wavelength bands (a grey field)");
  if (q_band.size() != nb || field.medium_q_ext_band.size() != nb)
    throw InputError("the grain's band efficiencies do not match the field's " + std::to_string(nb) + " bands");
  if (!(field.medium_q_ext_star > 0.0) || !(field.star_temperature_k > 0.0))
    throw InputError("the multi-band field lacks medium_q_ext_star or star_temperature_k");
  const std::vector<double> p = planckBandFractions(field.star_temperature_k, field.band_edges_um);
  GrainBandWeights w;
  double num = 0.0, den = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    if (!(q_band[b] > 0.0) || !std::isfinite(q_band[b]))
      throw InputError("the grain's band-mean efficiency of band " + std::to_string(b) + " is not positive");
    num += q_band[b] * p[b];
    den += p[b];
  }
  w.planck_mean_q = num / den;
  for (std::size_t b = 0; b < nb; ++b) {
    w.diffuse.push_back(q_band[b] / w.planck_mean_q);
    w.stellar.push_back(q_band[b] * p[b] / num);
    w.tau_scale.push_back(field.medium_q_ext_band[b] / field.medium_q_ext_star);
  }
  return w;
}

RadiationFieldTable grainFieldTable(const RadiationFieldTable& field, const GrainBandWeights& w) {
  RadiationFieldTable t = field;
  const std::size_t n = field.nR() * field.nTheta();
  for (std::size_t b = 0; b < field.nBands(); ++b) {
    const double extra = w.diffuse[b] - 1.0;  // the file's f holds each band with weight 1
    for (std::size_t q = 0; q < n; ++q) {
      t.f_r[q] += extra * field.f_r_diff_band[b * n + q];
      t.f_theta[q] += extra * field.f_theta_diff_band[b * n + q];
    }
  }
  return t;
}

namespace {
constexpr int kTransmissionNodes = 2048;
}

StellarTransmission::StellarTransmission(const GrainBandWeights& w)
    : a_(w.stellar), k_(w.tau_scale), du_(std::log1p(kMaxTau) / (kTransmissionNodes - 1)) {
  for (int i = 0; i < kTransmissionNodes; ++i) {
    const double tau = std::expm1(i * du_);
    double d = 0.0;
    t_.push_back(exact(tau, d));
    dt_du_.push_back(d * (1.0 + tau));  // dτ/du = 1 + τ
  }
}

double StellarTransmission::exact(double tau, double& d_dtau) const {
  double v = 0.0;
  d_dtau = 0.0;
  for (std::size_t b = 0; b < a_.size(); ++b) {
    const double e = a_[b] * std::exp(-k_[b] * tau);
    v += e;
    d_dtau -= k_[b] * e;
  }
  return v;
}

double StellarTransmission::value(double tau, double& d_dtau) const {
  if (!(tau < kMaxTau)) return exact(tau, d_dtau);
  const double u = std::log1p(std::max(tau, 0.0)), s = u / du_;
  const auto i = std::min(static_cast<std::size_t>(s), t_.size() - 2);
  const double x = s - static_cast<double>(i), h = du_;
  // Cubic Hermite on [u_i, u_i+1] with the exact node derivatives.
  const double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x);
  const double h01 = x * x * (3 - 2 * x), h11 = x * x * (x - 1);
  const double v = h00 * t_[i] + h10 * h * dt_du_[i] + h01 * t_[i + 1] + h11 * h * dt_du_[i + 1];
  const double d00 = 6 * x * x - 6 * x, d10 = 3 * x * x - 4 * x + 1, d01 = -d00, d11 = 3 * x * x - 2 * x;
  const double dv_du = (d00 * t_[i] + d01 * t_[i + 1]) / h + d10 * dt_du_[i] + d11 * dt_du_[i + 1];
  d_dtau = dv_du / (1.0 + tau);
  return v;
}

}  // namespace dustflow
