// The shipped inputs (inputs/*.toml) parse, and the seeded ensembles hold the grains their
// headers and the README state.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../support/test_paths.h"
#include "dustflow/config/config.h"
#include "dustflow/core/input_error.h"

namespace dustflow {
namespace {

std::string input(const std::string& name) { return test::sourceDir() + "/inputs/" + name; }

TEST(ShippedInputs, EveryInputParses) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() + "/inputs")) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    try {
      const Config c = loadConfig(e.path().string());
      EXPECT_FALSE(c.grains.empty()) << e.path();
    } catch (const InputError& err) {
      ADD_FAILURE() << e.path() << ": " << err.what();
    }
  }
  EXPECT_GE(n, 16);  // every inputs/*.toml
}

TEST(ShippedInputs, FateEnsemblesHoldTheStatedGrains) {
  const Config herbig = loadConfig(input("herbig_ae_fates.toml"));
  EXPECT_EQ(herbig.grains.size(), 14u * (10 + 13 + 13));
  EXPECT_EQ(herbig.variants.size(), 2u);
  const Config ttau = loadConfig(input("ttau_fates.toml"));
  EXPECT_EQ(ttau.grains.size(), 12u * 3 * 8);
  EXPECT_EQ(ttau.variants.size(), 3u);
  const Config deep = loadConfig(input("herbig_ae_deep_settling.toml"));
  EXPECT_EQ(deep.grains.size(), 1000u);
  for (const GrainStart& g : deep.grains) {
    ASSERT_TRUE(g.tau.has_value());
    EXPECT_GE(*g.tau, 10.0 * (1 - 1e-12));  // every start at or below the τ = 10 surface
    EXPECT_GE(g.grain.radius_um, 0.1 * (1 - 1e-12));
    EXPECT_LE(g.grain.radius_um, 10.0 * (1 + 1e-12));
  }
  EXPECT_DOUBLE_EQ(deep.integrator.t_end_days, 1e4);
}

}  // namespace
}  // namespace dustflow
