// The data folder that ships with dustflow: the source tree's data/ for a build that is not
// installed, $DUSTFLOW_DATA_DIR when set, and the built-in radfield.optical_constants inside it.
#include "dustflow/config/data_files.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "../support/test_paths.h"
#include "dustflow/config/config.h"

namespace dustflow {
namespace {

TEST(DataFiles, ABuildTreeReadsTheSourceDataFolder) {
  unsetenv("DUSTFLOW_DATA_DIR");
  EXPECT_EQ(std::filesystem::canonical(dataDirectory()),
            std::filesystem::canonical(test::sourceDir() + "/data"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dataFile(kDefaultOpticalConstantsFile)));
}

TEST(DataFiles, TheEnvironmentNamesAnotherDataFolder) {
  setenv("DUSTFLOW_DATA_DIR", "/elsewhere/data", 1);
  EXPECT_EQ(dataFile("optical/x.lnk"), "/elsewhere/data/optical/x.lnk");
  const Config c = parseConfig("[[grains]]\nrho_rstar = 46\ntau = 0.1\n", "/a/b/test.toml");
  EXPECT_EQ(c.radfield.optical_constants, "/elsewhere/data/optical/ol-mg50-Dorschner1995.lnk");
  unsetenv("DUSTFLOW_DATA_DIR");
}

}  // namespace
}  // namespace dustflow
