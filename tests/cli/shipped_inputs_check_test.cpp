// Every shipped input passes `dustflow check`, every [[variants]] entry included, on the
// repository alone: the optical constants they read at run time are in data/optical/. The T Tau
// inputs read outputs/ttau_wind and outputs/radfield_herbig_ae.nc, which scripts/ttau_figures.sh
// makes: here they are copied into a scratch tree (inputs/, outputs/) with the synthetic wind
// made by `dustflow make-wind` as that script makes it, and the shipped grey Herbig Ae field in
// place of the one it computes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../support/cli_test_util.h"

namespace dustflow::test {
namespace {

std::vector<std::string> shippedInputs(const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(sourceDir() + "/inputs")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".toml" && name.rfind(prefix, 0) == 0) names.push_back(name);
  }
  return names;
}

TEST(ShippedInputsCheck, EveryHerbigAeInputChecks) {
  const std::vector<std::string> names = shippedInputs("herbig_ae_");
  EXPECT_GE(names.size(), 8u);
  for (const std::string& name : names) {
    const CommandResult r = dustflowIn(sourceDir(), "check inputs/" + name);
    EXPECT_EQ(r.exit_code, 0) << name << ":\n" << r.output;
  }
}

TEST(ShippedInputsCheck, EveryTTauInputChecksOnTheSyntheticWind) {
  namespace fs = std::filesystem;
  ScratchDir tree;
  fs::create_directories(tree.path() / "inputs");
  fs::create_directories(tree.path() / "outputs");
  const std::vector<std::string> names = shippedInputs("ttau_");
  EXPECT_GE(names.size(), 8u);
  for (const std::string& name : names)
    fs::copy_file(sourceDir() + "/inputs/" + name, tree.path() / "inputs" / name);
  fs::copy_file(sourceDir() + "/inputs/herbig_ae_rim_field.nc",
                tree.path() / "outputs" / "radfield_herbig_ae.nc");
  const std::string root = tree.path().string();
  const CommandResult made =
      dustflowIn(root, "make-wind inputs/ttau_inner_edge_norad.toml -o outputs/ttau_wind");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  for (const std::string& name : names) {
    const CommandResult r = dustflowIn(root, "check inputs/" + name);
    EXPECT_EQ(r.exit_code, 0) << name << ":\n" << r.output;
  }
}

}  // namespace
}  // namespace dustflow::test
