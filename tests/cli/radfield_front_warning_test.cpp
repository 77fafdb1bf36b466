// `dustflow radfield` with the sublimation rim reports where the dust's innermost midplane front
// lies in the source grid and warns when the grid, not sublimation, bounds the dust: with the
// unbounded reservoir from 0.6 R_in and a species that cannot sublimate (T_sub = 10⁵ K) the dust
// reaches the grid's inner edge; with the bounded reservoir the front is P3's R_in, in the
// finest cells, and nothing warns.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "../support/cli_test_util.h"

namespace dustflow::test {
namespace {

const std::string kRim =
    " --set radfield.spectral='\"bands\"' --set radfield.n_bands=2"
    " --set radfield.rim='\"sublimation\"' --set radfield.sublimation_max_iterations=2"
    " --set radfield.sublimation_coarse_n_mu=0 --set radfield.energy_n_mu=0";

CommandResult radfield(const ScratchDir& dir, const std::string& extra) {
  const std::string grid = sourceDir() + "/tests/radiative_transfer/data/tiny_rim.toml";
  return dustflowIn(dir.path().string(), "radfield " + shellQuote(grid) + kRim + extra +
                                             " -o field.nc -q --threads 2");
}

TEST(RadfieldFrontWarning, DustAtTheGridsInnerEdgeNamesRhoMinRin) {
  ScratchDir dir;
  std::ostringstream grid;
  grid << std::ifstream(sourceDir() + "/tests/radiative_transfer/data/tiny_rim.toml").rdbuf()
       << "optical_constants = " << '"' << sourceDir()
       << "/data/optical/ol-mg50-Dorschner1995.lnk" << '"' << "\n"
       << "[[radfield.species]]\nlabel = \"refractory\"\nt_sub_k = 100000.0\n";
  writeText((dir.path() / "edge.toml").string(), grid.str());
  const CommandResult r = dustflowIn(
      dir.path().string(), "radfield edge.toml" + kRim +
                               " --set radfield.reservoir='\"unbounded\"'"
                               " --set radfield.rho_min_rin=0.6 -o field.nc -q --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: the dust reaches the source grid's inner edge "
                          "(radfield.rho_min_rin = 0.6)"),
            std::string::npos)
      << r.output;
}

TEST(RadfieldFrontWarning, TheBoundedRimInTheFinestCellsWarnsOfNothing) {
  ScratchDir dir;
  const CommandResult r = radfield(dir, "");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("inner edge"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rho_focus_rin ="), std::string::npos) << r.output;
}

TEST(RadfieldFrontWarning, AFrontInCoarseCellsNamesRhoFocusRin) {
  ScratchDir dir;  // the finest cells moved far outside the rim: the front at R_in is coarse
  const CommandResult r = radfield(dir, " --set radfield.rho_focus_rin=1.4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("set radfield.rho_focus_rin = "), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dustflow::test
