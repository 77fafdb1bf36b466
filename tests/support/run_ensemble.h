#pragma once
// The tests' whole-ensemble run: integrateGrains (engine/simulation.h) collecting the
// trajectories in grain order.
#include <unordered_map>
#include <utility>
#include <vector>

#include "dustflow/engine/simulation.h"

namespace dustflow::test {

inline std::vector<Trajectory> runEnsemble(const Config& config, const UnitSystem& units,
                                           const Environment& env,
                                           std::vector<PreparedGrain> grains, int threads) {
  std::vector<Trajectory> results(grains.size());
  std::unordered_map<int, size_t> slot;  // completion order depends on the threads
  for (size_t i = 0; i < grains.size(); ++i) slot[grains[i].trajectory.id] = i;
  integrateGrains(config, units, env, std::move(grains), threads,
                  [&](Trajectory&& t) { results[slot.at(t.id)] = std::move(t); });
  return results;
}

}  // namespace dustflow::test
