// Every shipped input passes `dustflow check` on the repository alone: the optical constants
// they read at run time are in data/optical/. The T Tau inputs read the synthetic wind, made
// here with `dustflow make-wind` as scripts/ttau_figures.sh makes it, and the full-radiation
// input the shipped grey Herbig Ae field instead of the one that script computes.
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
  ScratchDir dir;
  const std::string wind = dir.file("ttau_wind");
  const CommandResult made =
      dustflowIn(sourceDir(), "make-wind inputs/ttau_inner_edge_norad.toml -o " + shellQuote(wind));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const std::vector<std::string> names = shippedInputs("ttau_");
  EXPECT_GE(names.size(), 8u);
  const std::string field = sourceDir() + "/inputs/herbig_ae_rim_field.nc";
  for (const std::string& name : names) {
    std::string args = "check inputs/" + name + " --set " + shellQuote("mhd.directory=\"" + wind + "\"");
    if (name.find("_full") != std::string::npos)
      args += " --set " + shellQuote("radiation.field_file=\"" + field + "\"");
    const CommandResult r = dustflowIn(sourceDir(), args);
    EXPECT_EQ(r.exit_code, 0) << name << ":\n" << r.output;
  }
}

}  // namespace
}  // namespace dustflow::test
