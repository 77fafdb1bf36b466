// buildEnvironment hands its thread count to the Herbig Ae τ grid (a run's --threads): one thread
// starts none, N start N - 1 through the thread pool, and the grid is bitwise the same.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/thread_pool.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow {
namespace {

// A disc no other test builds (p), so that every environment below computes its τ grid anew.
const char* kConfig = R"(
[disc]
p = 2.07
tau_grid_ns = 41
tau_grid_nr = 801
[events]
r_max_rstar = 70.0
[[grains]]
rho_rstar = 46.0
tau = 0.5
)";

std::vector<double> tauNodes(const Environment& env) {
  const auto* disc = dynamic_cast<const HerbigAeDisc*>(env.disc.get());
  if (!disc) return {};
  const UniformCubicGrid2D& g = disc->tauGrid();
  std::vector<double> out;
  for (int ix = 0; ix < g.nx(); ++ix)
    for (int iy = 0; iy < g.ny(); ++iy) out.push_back(g.node(ix, iy));
  return out;
}

TEST(EnvironmentThreads, TheTauGridTakesTheCallersThreadCount) {
  const Config config = parseConfig(kConfig, "environment_threads_test.toml", {});
  std::vector<double> first;
  {
    const std::size_t before = threadsStarted();
    const Environment env = buildEnvironment(config);  // the default: --threads' default, 1
    EXPECT_EQ(threadsStarted(), before);
    first = tauNodes(env);
  }
  ASSERT_EQ(first.size(), 801u * 41u);
  for (int threads : {1, 2, 4}) {
    const std::size_t before = threadsStarted();
    const Environment env = buildEnvironment(config, threads);
    EXPECT_EQ(threadsStarted() - before, static_cast<std::size_t>(threads - 1)) << threads;
    const std::vector<double> nodes = tauNodes(env);
    ASSERT_EQ(nodes.size(), first.size());
    EXPECT_EQ(std::memcmp(nodes.data(), first.data(), nodes.size() * sizeof(double)), 0)
        << threads << " threads";
  }
}

}  // namespace
}  // namespace dustflow
