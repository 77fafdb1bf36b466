// `dustflow radfield` records its command line, summary and effective configuration in the
// field file's global attributes with the paths relative to the current directory: a field made
// from absolute paths (configuration, optical constants, output) names none of them.
#include <gtest/gtest.h>

#include <string>

#include "../support/cli_test_util.h"

namespace dustflow::test {
namespace {

// A small source and output grid (seconds of CPU), as in tests/io/cf_conventions_test.cpp.
const char* const kTinyRadfield = R"(
[[grains]]
rho_rstar = 46.0
tau = 0.1
[radfield]
rho_max_rin = 1.5
drho_min_rin = 0.003
rho_growth = 1.18
ds = 0.01
s_fine_max = 0.08
s_growth = 1.4
r_min_rin = 0.9
r_max_rin = 1.4
dr_min_rin = 0.02
r_growth = 1.4
elevation_max_deg = 20.0
delevation_deg = 2.0
elevation_fine_max_deg = 6.0
elevation_growth = 1.6
n_mu = 3
n_phi = 6
energy_n_mu = 4
energy_n_phi = 4
)";

// The word positions where an absolute path would start: '/' after a blank, a quote or '='.
std::size_t absolutePathAt(const std::string& text) {
  for (std::size_t k = 0; k < text.size(); ++k)
    if (text[k] == '/' &&
        (k == 0 || std::string(" \t\n\"'=").find(text[k - 1]) != std::string::npos))
      return k;
  return std::string::npos;
}

void expectNoAbsolutePath(const NcReader& nc, const char* attribute, const ScratchDir& dir) {
  const std::string text = nc.text("", attribute);
  EXPECT_EQ(text.find(dir.path().string()), std::string::npos) << attribute << ": " << text;
  const std::size_t at = absolutePathAt(text);
  EXPECT_EQ(at, std::string::npos)
      << attribute << ": " << text.substr(at == std::string::npos ? 0 : at, 80);
}

TEST(RadfieldPaths, GreyFieldFromAbsolutePaths) {
  ScratchDir dir;
  writeText(dir.file("rf.toml"), kTinyRadfield);
  const CommandResult r =
      dustflowIn(dir.path().string(), "radfield " + shellQuote(dir.file("rf.toml")) + " -o " +
                                          shellQuote(dir.file("grey.nc")) + " -q --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const NcReader nc(dir.file("grey.nc"));
  for (const char* a : {"history", "radfield_summary", "dustflow_config"})
    expectNoAbsolutePath(nc, a, dir);
  const std::string history = nc.text("", "history");
  EXPECT_NE(history.find(" radfield rf.toml -o grey.nc -q --threads 2"), std::string::npos)
      << history;
}

TEST(RadfieldPaths, BandFieldFromAbsoluteOpticalConstants) {
  ScratchDir dir;
  const std::string lnk = sourceDir() + "/data/optical/ol-mg50-Dorschner1995.lnk";
  writeText(dir.file("rf.toml"), std::string(kTinyRadfield) +
                                     "spectral = \"bands\"\nn_bands = 3\n" +
                                     "optical_constants = \"" + lnk + "\"\n");
  const CommandResult r =
      dustflowIn(dir.path().string(),
                 "radfield " + shellQuote(dir.file("rf.toml")) + " -o bands.nc -q --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const NcReader nc(dir.file("bands.nc"));
  for (const char* a : {"history", "radfield_summary", "dustflow_config"})
    expectNoAbsolutePath(nc, a, dir);
  EXPECT_NE(nc.text("", "radfield_summary").find("data/optical/ol-mg50-Dorschner1995.lnk"),
            std::string::npos);
}

}  // namespace
}  // namespace dustflow::test
