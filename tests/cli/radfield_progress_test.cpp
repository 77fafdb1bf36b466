// `dustflow radfield` shows its stages on stderr as `dustflow run` shows its grains (the same
// progress display: counts, rate and the time left), and `-q` silences them.
#include <gtest/gtest.h>

#include <string>

#include "../support/cli_test_util.h"

namespace dustflow::test {
namespace {

std::string smallGrid() { return sourceDir() + "/tests/radiative_transfer/data/tiny_rim.toml"; }

CommandResult radfield(const ScratchDir& dir, const std::string& extra) {
  return dustflowIn(dir.path().string(), "radfield " + shellQuote(smallGrid()) + extra +
                                             " -o field.nc --threads 2");
}

void expectStages(const std::string& output) {
  for (const char* stage : {"radfield lambda: ", "radfield iterate: ", "radfield output: ",
                            "radfield energy: "})
    EXPECT_NE(output.find(stage), std::string::npos) << stage << " missing in:\n" << output;
  EXPECT_NE(output.find(" iterations done ("), std::string::npos) << output;
  EXPECT_NE(output.find("ETA "), std::string::npos) << output;
}

TEST(RadfieldProgress, GreyStagesAppear) {
  ScratchDir dir;
  const CommandResult r = radfield(dir, "");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectStages(r.output);
}

TEST(RadfieldProgress, BandStagesAppear) {
  ScratchDir dir;
  const CommandResult r =
      radfield(dir, " --set radfield.spectral='\"bands\"' --set radfield.n_bands=3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectStages(r.output);
}

TEST(RadfieldProgress, QuietShowsNoStage) {
  ScratchDir dir;
  const CommandResult r = radfield(dir, " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("radfield lambda"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("ETA"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dustflow::test
