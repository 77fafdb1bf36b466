#pragma once
// Resolves a configured grain's ⟨Q⟩* and bulk density: the configured numbers, or ⟨Q⟩* by
// Mie theory from optical constants averaged over a Planck spectrum at T* (P3 eq. 5),
// and ρ_grain from the .lnk header. Tables and averages are cached.
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/optics/optical_constants.h"

namespace dustflow {

struct ResolvedOptics {
  double q_star = 0.0;
  double density_kg_m3 = 0.0;
};

class GrainOpticsResolver {
 public:
  /// Throws InputError (naming the .lnk file) for unreadable tables or a missing density.
  ResolvedOptics resolve(const GrainConfig& grain, double t_star_k);
  /// The grain's Mie efficiency (its q_choice) averaged uniformly in ln λ over each band of
  /// edges_um [μm] (bandMeanEfficiency). Needs grain.optical_constants.
  std::vector<double> bandEfficiency(const GrainConfig& grain, const std::vector<double>& edges_um);

 private:
  const OpticalConstants& table(const std::string& path);
  std::map<std::string, std::unique_ptr<OpticalConstants>> tables_;
  std::map<std::tuple<std::string, double, double, int>, double> q_cache_;
  std::map<std::tuple<std::string, double, int, std::vector<double>>, std::vector<double>> band_cache_;
};

}  // namespace dustflow
