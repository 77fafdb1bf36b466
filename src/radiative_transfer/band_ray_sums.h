#pragma once
// What the band and the mixture solvers share (band_radiative_transfer.cpp,
// mixture_radiative_transfer.cpp): stage timing and progress, the diffuse moments at a point and
// the luminosity through a sphere enclosing the dust (docs/model.md §7.1).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dustflow/core/units.h"
#include "dustflow/radiative_transfer/band_radiative_transfer.h"
#include "dustflow/radiative_transfer/grey_rt_flux.h"
#include "dustflow/radiative_transfer/grey_rt_lambda.h"

namespace dustflow::rt {

/// Wall time since t0 [s].
inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The stage progress `p` as the progress of one stage `name` (empty without `p`).
inline ProgressFn stageFn(const StageProgress& p, const char* name) {
  if (!p) return {};
  return [p, name](std::size_t done, std::size_t total) { p(name, done, total); };
}

/// J, F_ϱ, F_z at (ϱ, z) [R*] of one band over the directions: I = Σ w_k S(x_k) on each ray,
/// `source(sample)` the band's source function [σT*⁴/π] at a ray sample.
template <class Source>
RadiationMoments rayMoments(const GreyMedium& medium, const MeridionalGrid& grid,
                            const std::vector<Direction>& dirs, const MarchControl& control,
                            double rho, double z, std::vector<RaySample>& scratch,
                            Source&& source) {
  RadiationMoments out;
  for (const Direction& d : dirs) {
    marchRay(medium, &grid, control, rho, z, d.m, scratch);
    double intensity = 0.0;
    for (const RaySample& s : scratch) intensity += s.weight * source(s);
    out.j += d.weight * intensity;
    out.f_rho -= d.weight * intensity * d.m[0];
    out.f_z -= d.weight * intensity * d.m[2];
  }
  out.j /= 4.0 * constants::kPi;
  return out;
}

/// Diffuse luminosity [L*] through the sphere of radius big_r [R*] enclosing the dust,
/// L/L* = (R²/π) ∫_0^1 F_r dμ (both hemispheres): Gauss–Legendre in μ (bs.energy_n_points),
/// stratified directions (bs.energy_n_mu × energy_n_phi); `outward_flux(ϱ, z, dirs, thread)` the
/// flux along the outward normal summed over bands.
template <class OutwardFlux>
double escapedThroughSphere(const BandRTSettings& bs, double big_r, const ProgressFn& progress,
                            OutwardFlux&& outward_flux) {
  const int threads = std::max(1, bs.grid.threads);
  std::vector<double> gx, gw;
  gaussLegendre(bs.energy_n_points, gx, gw);
  std::vector<double> flux(gx.size(), 0.0);
  parallelFor(gx.size(), threads,
              [&](std::size_t q, int tid) {
                const double mu = 0.5 * (gx[q] + 1.0), sn = std::sqrt(1.0 - mu * mu);
                const std::vector<Direction> rd =
                    stratifiedDirections(bs.energy_n_mu, bs.energy_n_phi, 1000003ull * (q + 1));
                flux[q] = outward_flux(big_r * sn, big_r * mu, sn, mu, rd, tid);
              },
              progress);
  double escaped = 0.0;
  for (std::size_t q = 0; q < gx.size(); ++q) escaped += 0.5 * gw[q] * flux[q];
  return escaped * (big_r * big_r / constants::kPi);
}

/// Records `node` in `touched` the first time one operator row's ray samples reach it (`used`
/// marks the nodes so far; the row's finish clears both).
inline void touchNode(std::vector<char>& used, std::vector<std::int32_t>& touched, int node) {
  if (!used[node]) {
    used[node] = 1;
    touched.push_back(node);
  }
}

/// Appends `node` to an operator row's (first node, length) runs: the last run grows when
/// `node` follows it, else a run of one starts.
inline void appendToRuns(std::vector<std::int32_t>& runs, std::int32_t node) {
  if (!runs.empty() && runs[runs.size() - 2] + runs.back() == node) {
    ++runs.back();
  } else {
    runs.push_back(node);
    runs.push_back(1);
  }
}

}  // namespace dustflow::rt
