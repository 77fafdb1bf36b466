#include "dustflow/radiative_transfer/sublimation_rim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace dustflow::rt {

double SublimationLaw::temperature_k(double rho_gas_g_cm3) const {
  if (!evaporation) return t_sub_k;
  return g_k * std::pow(std::max(rho_gas_g_cm3, 1e-300), gamma);
}

double sublimationCut(double t_k, double t_sub_k, double width) {
  const double x = (t_k / t_sub_k - 1.0) / width;
  if (x > 700.0) return 0.0;
  return 1.0 / (1.0 + std::exp(x));
}

double sourceTauCrossing(const MixtureRTResult& f, const std::vector<double>& rho_nodes,
                         std::size_t n_s, std::size_t j, double level) {
  for (std::size_t i = 1; i < rho_nodes.size(); ++i) {
    const double t0 = f.src_tau[(i - 1) * n_s + j], t1 = f.src_tau[i * n_s + j];
    if (t0 <= level && t1 > level) {
      const double u = (level - t0) / (t1 - t0);
      return rho_nodes[i - 1] + u * (rho_nodes[i] - rho_nodes[i - 1]);
    }
  }
  return std::nan("");
}

double frontRadius(const std::vector<double>& w, const std::vector<double>& rho_nodes,
                   std::size_t n_s, std::size_t offset, std::size_t j) {
  const std::size_t nr = rho_nodes.size();
  if (w[offset + (nr - 1) * n_s + j] < 0.5) return std::nan("");
  for (std::size_t i = nr - 1; i-- > 0;) {
    const double w0 = w[offset + i * n_s + j], w1 = w[offset + (i + 1) * n_s + j];
    if (w0 < 0.5) return rho_nodes[i] + (0.5 - w0) / (w1 - w0) * (rho_nodes[i + 1] - rho_nodes[i]);
  }
  return rho_nodes.front();
}

namespace {

// T_sub,s [K] at every source node.
std::vector<double> nodeSublimationTemperatures(
    const std::vector<SublimationLaw>& laws, const GreyRTSettings& st,
    const std::function<double(double, double)>& gas_density_g_cm3) {
  const std::size_t nr = st.rho_nodes.size(), nz = st.s_nodes.size(), n = nr * nz;
  std::vector<double> t(laws.size() * n);
  for (std::size_t s = 0; s < laws.size(); ++s) {
    for (std::size_t i = 0; i < nr; ++i) {
      for (std::size_t j = 0; j < nz; ++j) {
        const double rho = st.rho_nodes[i], z = st.s_nodes[j] * rho;
        const double gas = laws[s].evaporation ? gas_density_g_cm3(rho, z) : 0.0;
        t[s * n + i * nz + j] = laws[s].temperature_k(gas);
      }
    }
  }
  return t;
}

// max |cut(T) − W| and the relaxed presence W + α (cut(T) − W).
double relaxPresence(const MixtureRTResult& f, const std::vector<double>& t_sub, double t_star_k,
                     double width, double alpha, std::vector<double>& w) {
  double worst = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double target = sublimationCut(f.src_t_ratio[k] * t_star_k, t_sub[k], width);
    worst = std::max(worst, std::abs(target - w[k]));
    w[k] += alpha * (target - w[k]);
  }
  return worst;
}

// The largest relative move of a front between two presences: over species and s rows, the
// change of frontRadius() divided by the front's radius (a front that appears or vanishes
// counts as 1).
double frontMove(const std::vector<double>& a, const std::vector<double>& b,
                 const GreyRTSettings& st, std::size_t ns) {
  const std::size_t nz = st.s_nodes.size(), n = st.rho_nodes.size() * nz;
  double worst = 0.0;
  for (std::size_t s = 0; s < ns; ++s) {
    for (std::size_t j = 0; j < nz; ++j) {
      const double ra = frontRadius(a, st.rho_nodes, nz, s * n, j);
      const double rb = frontRadius(b, st.rho_nodes, nz, s * n, j);
      if (std::isnan(ra) != std::isnan(rb)) return 1.0;
      if (!std::isnan(ra)) worst = std::max(worst, std::abs(ra - rb) / rb);
    }
  }
  return worst;
}

}  // namespace

namespace {

// Iterates W and the field with the settings `bs` from W and x until the fronts have converged
// or the iteration limit is reached; appends its steps to out.steps (phase 0: coarse, 1: fine).
bool iterateFronts(const GreyMedium& reference, const std::vector<MixtureSpecies>& species,
                   const BandRTSettings& bs, const SublimationSettings& sub, int phase,
                   const StageProgress& progress, std::vector<double>& w, std::vector<double>& x,
                   SublimationRimResult& out) {
  const GreyRTSettings& st = bs.grid;
  const double t_star = species.front().optics.t_star_k;
  double alpha = sub.relaxation, prev = -1.0;
  for (int it = 1; it <= sub.max_iterations; ++it) {
    const auto t0 = std::chrono::steady_clock::now();
    const MixtureRTResult f = solveMixtureRadiativeTransfer(reference, species, w, bs, progress, x,
                                                            MixtureStages{false, false});
    x = f.src_j_diff;
    SublimationStep step;
    step.phase = phase;
    std::vector<double> target = w, w_next = w;
    step.max_change = relaxPresence(f, out.t_sub_k, t_star, sub.width, 1.0, target);
    relaxPresence(f, out.t_sub_k, t_star, sub.width, alpha, w_next);
    step.front_move = frontMove(target, w, st, species.size());
    step.rim_radius = sourceTauCrossing(f, st.rho_nodes, st.s_nodes.size(), 0, 1.0);
    step.inner_iterations = f.iteration.iterations;
    // Damped where the front move grows (an oscillating front), undamped again as it shrinks.
    if (prev > 0.0)
      alpha = step.front_move > prev ? std::max(alpha * 0.5, 1.0 / 8.0)
                                     : std::min(alpha * 1.5, sub.relaxation);
    step.relaxation = alpha;
    prev = step.front_move;
    step.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.steps.push_back(step);
    if (sub.on_step) sub.on_step(step);
    if (progress)
      progress("sublimation", static_cast<std::size_t>(it),
               static_cast<std::size_t>(sub.max_iterations));
    if (step.front_move < sub.tolerance) return true;
    w.swap(w_next);
  }
  return false;
}

}  // namespace

SublimationRimResult solveSublimationRim(
    const GreyMedium& reference, const std::vector<MixtureSpecies>& species,
    const std::vector<SublimationLaw>& laws,
    const std::function<double(double, double)>& gas_density_g_cm3, const BandRTSettings& bs,
    const SublimationSettings& sub, const StageProgress& progress) {
  if (laws.size() != species.size())
    throw std::invalid_argument("sublimation rim: one law per species");
  const GreyRTSettings& st = bs.grid;
  const std::size_t n = st.rho_nodes.size() * st.s_nodes.size();
  SublimationRimResult out;
  out.t_sub_k = nodeSublimationTemperatures(laws, st, gas_density_g_cm3);
  std::vector<double> w(species.size() * n, 1.0), x;  // the full reservoir; no field yet
  const bool coarse = sub.coarse_n_mu > 0 && sub.coarse_n_phi > 0 &&
                      (sub.coarse_n_mu < st.n_mu || sub.coarse_n_phi < st.n_phi);
  if (coarse) {
    BandRTSettings cs = bs;
    cs.grid.n_mu = std::min(sub.coarse_n_mu, st.n_mu);
    cs.grid.n_phi = std::min(sub.coarse_n_phi, st.n_phi);
    iterateFronts(reference, species, cs, sub, 0, progress, w, x, out);
  }
  out.converged = iterateFronts(reference, species, bs, sub, 1, progress, w, x, out);
  // The field of the converged (or last) distribution, with the output grid and the energy
  // check, from the last diffuse intensities.
  out.field = solveMixtureRadiativeTransfer(reference, species, w, bs, progress, x);
  return out;
}

}  // namespace dustflow::rt
