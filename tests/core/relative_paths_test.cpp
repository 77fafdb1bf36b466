// Absolute paths in recorded text made relative to a folder (src/core/relative_paths.cpp).
#include "dustflow/core/relative_paths.h"

#include <gtest/gtest.h>

namespace dustflow {
namespace {

TEST(RelativePaths, OnePath) {
  EXPECT_EQ(relativeTo("/work/main/inputs/field.nc", "/work/main"), "inputs/field.nc");
  EXPECT_EQ(relativeTo("/work/shared/data/x.lnk", "/work/main"), "../shared/data/x.lnk");
  EXPECT_EQ(relativeTo("/work/main", "/work/main"), ".");
  EXPECT_EQ(relativeTo("/work/main/./a/../b.nc", "/work/main/"), "b.nc");
  EXPECT_EQ(relativeTo("inputs/field.nc", "/work/main"), "inputs/field.nc");
}

TEST(RelativePaths, PathsInACommandLineAndInToml) {
  EXPECT_EQ(relativePathsInText("/usr/bin/dustflow radfield /w/m/in.toml -o /w/out.nc -q", "/w/m"),
            "../../usr/bin/dustflow radfield in.toml -o ../out.nc -q");
  EXPECT_EQ(
      relativePathsInText("field_file = \"/w/m/inputs/f.nc\"\nlist = [\"/w/a\",\"/w/b\"]", "/w/m"),
      "field_file = \"inputs/f.nc\"\nlist = [\"../a\",\"../b\"]");
  EXPECT_EQ(relativePathsInText("--set radfield.optical_constants=/w/x.lnk", "/w/m"),
            "--set radfield.optical_constants=../x.lnk");
  EXPECT_EQ(relativePathsInText("2 um grains of /w/d/ol.lnk, <Q_ext>* = 2.2\n", "/w/m"),
            "2 um grains of ../d/ol.lnk, <Q_ext>* = 2.2\n");
}

TEST(RelativePaths, RecordedCommandLine) {
  EXPECT_EQ(recordedCommandLine("/opt/b/dustflow radfield /w/m/rf.toml -o /w/m/f.nc", "/w/m"),
            "dustflow radfield rf.toml -o f.nc");
  EXPECT_EQ(recordedCommandLine("./build/dustflow radfield rf.toml", "/w/m"),
            "./build/dustflow radfield rf.toml");
  EXPECT_EQ(recordedCommandLine("/opt/b/dustflow", "/w/m"), "dustflow");
}

TEST(RelativePaths, OtherSlashesStay) {
  const std::string text = "time R*/v0 = t0; f = exp(-tau_r) r-hat + F_diff r^2/pi; max|dT/T|";
  EXPECT_EQ(relativePathsInText(text, "/w/m"), text);
  EXPECT_EQ(relativePathsInText("", "/w/m"), "");
}

}  // namespace
}  // namespace dustflow
