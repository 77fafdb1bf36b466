// Tests of the .lnk reader and the refractive-index interpolation.
#include "dustflow/optics/optical_constants.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "dustflow/config/config.h"
#include "optics_test_paths.h"

namespace dustflow {
namespace {

using test::opticalDataPath;

// Values transcribed from the files themselves; exact up to decimal-to-binary rounding.
constexpr double kTol = 1e-12;

TEST(ReadLnk, DorschnerMg50CountsEndsSpotValuesAndDensity) {
  const std::string path = opticalDataPath(test::kOlivineMg50);
  const OpticalConstants oc = readLnk(path);
  ASSERT_EQ(oc.wavelength_um.size(), 109u);
  ASSERT_EQ(oc.n.size(), 109u);
  ASSERT_EQ(oc.k.size(), 109u);
  EXPECT_NEAR(oc.wavelength_um.front(), 0.2, kTol);
  EXPECT_NEAR(oc.n.front(), 1.639, kTol);
  EXPECT_NEAR(oc.k.front(), 0.2527, kTol);
  EXPECT_NEAR(oc.wavelength_um.back(), 500.0, kTol);
  EXPECT_NEAR(oc.n.back(), 3.1, kTol);
  EXPECT_NEAR(oc.k.back(), 0.058, kTol);
  // File line 69 (row 57): "10.00000    1.385780    0.858723".
  EXPECT_NEAR(oc.wavelength_um[56], 10.0, kTol);
  EXPECT_NEAR(oc.n[56], 1.38578, kTol);
  EXPECT_NEAR(oc.k[56], 0.858723, kTol);
  ASSERT_TRUE(oc.bulk_density_kg_m3.has_value());
  EXPECT_NEAR(*oc.bulk_density_kg_m3, 3710.0, 1e-9);  // header "3.71" g/cm^3
  EXPECT_EQ(oc.source, path);
}

TEST(ReadLnk, DorschnerMg40CountsEndsAndSpotValue) {
  const OpticalConstants oc = readLnk(opticalDataPath(test::kOlivineMg40));
  ASSERT_EQ(oc.wavelength_um.size(), 109u);
  EXPECT_NEAR(oc.wavelength_um.front(), 0.2, kTol);
  EXPECT_NEAR(oc.n.front(), 1.718, kTol);
  EXPECT_NEAR(oc.k.front(), 0.2792, kTol);
  EXPECT_NEAR(oc.wavelength_um.back(), 500.0, kTol);
  EXPECT_NEAR(oc.n.back(), 3.13, kTol);
  EXPECT_NEAR(oc.k.back(), 0.054, kTol);
  EXPECT_NEAR(oc.n[14], 1.81111, kTol);  // 0.55 um
  EXPECT_NEAR(oc.k[14], 0.089232, kTol);
  EXPECT_NEAR(*oc.bulk_density_kg_m3, 3710.0, 1e-9);
}

TEST(ReadLnk, DraineAstrosilCountsEndsAndSpotValue) {
  const OpticalConstants oc = readLnk(opticalDataPath(test::kAstrosil));
  ASSERT_EQ(oc.wavelength_um.size(), 837u);
  EXPECT_NEAR(oc.wavelength_um.front(), 6.1992e-05, 1e-17);
  EXPECT_NEAR(oc.n.front(), 0.9999981, kTol);
  EXPECT_NEAR(oc.k.front(), 1.783e-08, 1e-20);
  EXPECT_NEAR(oc.wavelength_um.back(), 1.23984e5, 1e-7);
  EXPECT_NEAR(oc.n.back(), 3.435, kTol);
  EXPECT_NEAR(oc.k.back(), 1.119e-3, kTol);
  ASSERT_TRUE(oc.bulk_density_kg_m3.has_value());
  EXPECT_NEAR(*oc.bulk_density_kg_m3, 3300.0, 1e-9);  // header "3.3" g/cm^3
  // File row " 9.998710e+00   1.370100e+00   9.391000e-01".
  const std::complex<double> m = refractiveIndexAt(oc, 9.99871);
  EXPECT_NEAR(m.real(), 1.3701, kTol);
  EXPECT_NEAR(m.imag(), 0.9391, kTol);
}

TEST(ReadLnk, AFolderOrADeviceIsRefusedByName) {
  for (const char* path : {"/tmp", "/dev/zero"}) {
    try {
      readLnk(path);
      FAIL() << "expected InputError for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(path) + ": is "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("optical-constants (.lnk) table"), std::string::npos);
    }
  }
}

TEST(ReadLnk, MissingFileThrowsNamingIt) {
  try {
    readLnk("/nonexistent/dir/none.lnk");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/none.lnk"), std::string::npos);
  }
}

/// Writes `content` to a fresh temporary .lnk file and removes it afterwards.
class TempLnk {
 public:
  explicit TempLnk(const std::string& content) {
    static int counter = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("dustflow_optics_test_" + std::to_string(::getpid()) + "_" +
              std::to_string(counter++) + ".lnk"))
                .string();
    std::ofstream(path_) << content;
  }
  ~TempLnk() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Expects readLnk to throw InputError whose message has "<path>:<line>:" and `expected`.
void expectLnkError(const std::string& content, int line, const std::string& expected) {
  const TempLnk file(content);
  try {
    readLnk(file.path());
    ADD_FAILURE() << "no InputError for:\n" << content;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.path() + ":" + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(expected), std::string::npos) << what;
  }
}

TEST(ReadLnk, NonNumericFieldNamesFileAndLine) {
  expectLnkError("# comment\n2 3.0\n0.5 1.7 0.1\n0.6 abc 0.1\n", 4, "expected a finite");
  expectLnkError("0.5 1.7 0.1x\n", 1, "cannot read '0.1x'");
  expectLnkError("0.5 nan 0.1\n", 1, "expected a finite");
}

TEST(ReadLnk, WrongColumnCountNamesFileAndLine) {
  expectLnkError("2 3.0\n0.5 1.7\n0.6 1.7 0.1\n", 2, "expected 3");
  expectLnkError("0.5 1.7 0.1 9\n", 1, "expected 3");
  expectLnkError("0.5 1.7 0.1\n0.6 1.7\n", 2, "expected 3");
  expectLnkError("7\n0.5 1.7 0.1\n", 1, "or a 2-column header");
}

TEST(ReadLnk, NonIncreasingOrNonPositiveWavelengthRejected) {
  expectLnkError("0.5 1.7 0.1\n0.6 1.7 0.1\n0.6 1.7 0.1\n", 3, "expected > 0.6");
  expectLnkError("0.5 1.7 0.1\n0.4 1.7 0.1\n", 2, "not increasing");
  expectLnkError("0 1.7 0.1\n", 1, "expected > 0 um");
  expectLnkError("-1 1.7 0.1\n", 1, "expected > 0 um");
}

TEST(ReadLnk, NonPositiveNOrNegativeKRejected) {
  expectLnkError("0.5 -1.7 0.1\n", 1, "expected 0 < n <= 1e4");
  expectLnkError("0.5 1.7 0.1\n0.6 0 0.1\n", 2, "n = 0; expected 0 < n <= 1e4");
  expectLnkError("! c\n0.5 1.7 0.1\n0.6 1.7 -1e-3\n", 3, "expected 0 <= k <= 1e4");
}

TEST(ReadLnk, HeaderProblemsNameTheHeaderLine) {
  expectLnkError("# c\n3 3.0\n0.5 1.7 0.1\n0.6 1.7 0.1\n", 2, "declares 3 wavelengths");
  expectLnkError("1 3.0\n0.5 1.7 0.1\n0.6 1.7 0.1\n", 1, "has 2 data rows");
  expectLnkError("2.5 3.0\n0.5 1.7 0.1\n", 1, "expected a positive integer");
  expectLnkError("1 -3.0\n0.5 1.7 0.1\n", 1, "expected a positive value");
}

TEST(ReadLnk, EmptyFileRejected) {
  expectLnkError("# only comments\n\n", 2, "expected rows");
  expectLnkError("2 3.0\n", 1, "expected rows");
}

TEST(ReadLnk, AcceptsAllCommentMarkersBlankLinesCrLfAndNoHeader) {
  const TempLnk file(
      "! bang comment\r\n* star comment\r\n  # indented hash\r\n\r\n"
      "0.5 1.7 0.1\r\n1e0 1.8 2.5E-2\r\n");
  const OpticalConstants oc = readLnk(file.path());
  ASSERT_EQ(oc.wavelength_um.size(), 2u);
  EXPECT_FALSE(oc.bulk_density_kg_m3.has_value());
  EXPECT_DOUBLE_EQ(oc.wavelength_um[1], 1.0);
  EXPECT_DOUBLE_EQ(oc.k[1], 0.025);
}

OpticalConstants twoPointTable() {
  OpticalConstants oc;
  oc.wavelength_um = {1.0, 4.0};
  oc.n = {1.5, 2.5};
  oc.k = {0.1, 0.3};
  return oc;
}

TEST(RefractiveIndexAt, ReproducesTableNodes) {
  const OpticalConstants oc = readLnk(opticalDataPath(test::kOlivineMg50));
  for (std::size_t i = 0; i < oc.wavelength_um.size(); ++i) {
    const auto m = refractiveIndexAt(oc, oc.wavelength_um[i]);
    EXPECT_NEAR(m.real(), oc.n[i], 1e-12);
    EXPECT_NEAR(m.imag(), oc.k[i], 1e-12);
  }
}

TEST(RefractiveIndexAt, LinearInLogWavelengthBetweenNodes) {
  const auto m = refractiveIndexAt(twoPointTable(), 2.0);  // geometric midpoint of 1 and 4
  EXPECT_NEAR(m.real(), 2.0, 1e-14);
  EXPECT_NEAR(m.imag(), 0.2, 1e-14);
}

TEST(RefractiveIndexAt, ConstantBeyondTheTable) {
  const OpticalConstants oc = twoPointTable();
  EXPECT_EQ(refractiveIndexAt(oc, 0.05), std::complex<double>(1.5, 0.1));
  EXPECT_EQ(refractiveIndexAt(oc, 1000.0), std::complex<double>(2.5, 0.3));
}

}  // namespace
}  // namespace dustflow
