#include "dustflow/engine/grain_optics.h"

#include "dustflow/optics/band_efficiency.h"
#include "dustflow/optics/planck_average.h"

namespace dustflow {

const OpticalConstants& GrainOpticsResolver::table(const std::string& path) {
  auto it = tables_.find(path);
  if (it == tables_.end()) {
    it = tables_.emplace(path, std::make_unique<OpticalConstants>(readLnk(path))).first;
  }
  return *it->second;
}

ResolvedOptics GrainOpticsResolver::resolve(const GrainConfig& grain, double t_star_k) {
  ResolvedOptics out{grain.q_star, grain.density_kg_m3};
  if (grain.density_from_file) {
    const OpticalConstants& oc = table(grain.optical_constants);
    if (!oc.bulk_density_kg_m3) {
      throw InputError(grain.optical_constants +
                       ": density_kg_m3 = \"lnk\" but the file has no bulk density header line");
    }
    out.density_kg_m3 = *oc.bulk_density_kg_m3;
  }
  if (grain.q_star_mie) {
    const auto key = std::make_tuple(grain.optical_constants, grain.radius_um, t_star_k,
                                     static_cast<int>(grain.q_choice));
    auto it = q_cache_.find(key);
    if (it == q_cache_.end()) {
      const QChoice choice = grain.q_choice;
      // ⟨Q⟩* = ∫ Q_λ f*_λ dλ over the Planck spectrum at T* (P3 eq. 5)
      const double q = planckAveragedQ(table(grain.optical_constants), grain.radius_um, t_star_k, choice);
      it = q_cache_.emplace(key, q).first;
    }
    out.q_star = it->second;
  }
  return out;
}

std::vector<double> GrainOpticsResolver::bandEfficiency(const GrainConfig& grain,
                                                        const std::vector<double>& edges_um) {
  const auto key = std::make_tuple(grain.optical_constants, grain.radius_um,
                                   static_cast<int>(grain.q_choice), edges_um);
  auto it = band_cache_.find(key);
  if (it == band_cache_.end()) {
    const auto q = bandMeanEfficiency(table(grain.optical_constants), grain.radius_um, grain.q_choice, edges_um);
    it = band_cache_.emplace(key, q).first;
  }
  return it->second;
}

}  // namespace dustflow
