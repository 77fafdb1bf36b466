// Coverage warnings (docs/reliability.md): an optical-constant table that misses part of the
// stellar spectrum or looks like nm, a field file whose θ looks like radians labelled degree,
// and grains that start or move outside the field table. Also through `dustflow check/run`.
#include "dustflow/engine/coverage_warnings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"
#include "dustflow/io/radiation_field_reader.h"
#include "dustflow/optics/planck_average.h"

namespace dustflow {
namespace {

OpticalConstants table(double lo_um, double hi_um) {
  OpticalConstants c;
  c.source = "t.lnk";
  for (double l = lo_um; l <= hi_um * 1.0000001; l *= 10.0) {
    c.wavelength_um.push_back(l);
    c.n.push_back(1.6);
    c.k.push_back(0.1);
  }
  return c;
}

TEST(CoverageWarnings, AnOpticsTableMustCoverTheStellarSpectrum) {
  EXPECT_EQ(opticsCoverageWarning(table(0.1, 1000.0), 10000.0), "");  // 99.7 % of the flux
  const std::string w = opticsCoverageWarning(table(1.0, 1000.0), 10000.0);
  const double covered = planckBandFraction(10000.0, 1.0, 1000.0);
  ASSERT_LT(covered, 0.99);
  char pct[32];
  std::snprintf(pct, sizeof pct, "%.3g %%", 100.0 * covered);
  EXPECT_NE(w.find("t.lnk"), std::string::npos) << w;
  EXPECT_NE(w.find(pct), std::string::npos) << w << " lacks " << pct;
  EXPECT_EQ(w.find("nm"), std::string::npos) << w;
}

TEST(CoverageWarnings, ATableInNanometresIsRecognised) {
  const std::string w = opticsCoverageWarning(table(100.0, 1e6), 10000.0);  // 0.1-1000 μm in nm
  EXPECT_NE(w.find("look like nm"), std::string::npos) << w;
  EXPECT_NE(w.find("cover"), std::string::npos) << w;
}

TEST(CoverageWarnings, FieldExtentAndExitCounter) {
  const FieldExtent e{20.0, 120.0, (90.0 - 35.0) * M_PI / 180.0, M_PI / 2};
  EXPECT_TRUE(e.contains(50.0, 5.0));
  EXPECT_TRUE(e.contains(50.0, -5.0));  // mirrored about the midplane
  EXPECT_FALSE(e.contains(10.0, 0.0));
  EXPECT_FALSE(e.contains(130.0, 0.0));
  EXPECT_FALSE(e.contains(50.0, 40.0));           // elevation 38.7° > 35°
  const FieldExtent high{20.0, 120.0, 0.1, 1.0};  // a table that stops 33° above the midplane
  EXPECT_FALSE(high.contains(50.0, 1.0));
  EXPECT_TRUE(high.contains(50.0, 50.0));
  EXPECT_NE(high.text().find("elevation 32.7-84.3 deg"), std::string::npos) << high.text();
  FieldExitCounter counter(e);
  Trajectory stays, leaves;
  for (double rho : {50.0, 60.0}) stays.samples.push_back(Sample{0.0, {rho, 0.0, 1.0, 0, 0, 0}});
  for (double rho : {50.0, 150.0}) leaves.samples.push_back(Sample{0.0, {rho, 0.0, 1.0, 0, 0, 0}});
  counter.add(stays);
  EXPECT_EQ(counter.warning(), "");
  counter.add(leaves);
  EXPECT_NE(counter.warning().find("1 of 2 grains moved outside the field table"),
            std::string::npos)
      << counter.warning();
}

TEST(CoverageWarnings, ThetaInRadiansLabelledDegreeIsRecognised) {
  test::ScratchDir dir;
  std::string s =
      "# length_unit = R_in\n# theta_unit = degree\n# theta_convention = colatitude\n"
      "# columns = r theta f_r f_theta tau\n";
  for (double r : {0.8, 1.0, 1.5, 3.0})
    for (double th : {0.9, 1.2, M_PI / 2}) {
      char row[128];
      std::snprintf(row, sizeof row, "%g %.10g 0.5 0.01 0.2\n", r, th);
      s += row;
    }
  test::writeText(dir.file("f.txt"), s);
  const RadiationFieldTable t = readRadiationFieldTable(dir.file("f.txt"));
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_NE(t.warnings[0].find("look like radians"), std::string::npos) << t.warnings[0];
  // The same in degrees: no warning.
  test::writeText(dir.file("f.txt"),
                  "# length_unit = R_in\n# theta_unit = degree\n"
                  "# theta_convention = colatitude\n# columns = r theta f_r f_theta tau\n"
                  "0.8 50 0.5 0 0.2\n0.8 70 0.5 0 0.2\n0.8 90 0.5 0 0.2\n"
                  "3 50 0.5 0 0.2\n3 70 0.5 0 0.2\n3 90 0.5 0 0.2\n");
  EXPECT_TRUE(readRadiationFieldTable(dir.file("f.txt")).warnings.empty());
  // Through `dustflow check` and `run`: stderr and the output's `warnings` attribute.
  test::writeText(dir.file("f.txt"), s);
  test::writeText(dir.file("cfg.toml"),
                  "[radiation]\nmode = \"field\"\nfield_file = \"f.txt\"\n"
                  "[integrator]\nt_end_days = 2.0\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n");
  const auto check = test::runCaptured("cd " + test::shellQuote(dir.path()) + " && " +
                                       test::shellQuote(test::binary()) + " check cfg.toml");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("warning: "), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("look like radians"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("1 of 1 grains start outside the field table"), std::string::npos)
      << check.output;
  const auto run = test::runCaptured("cd " + test::shellQuote(dir.path()) + " && " +
                                     test::shellQuote(test::binary()) + " run cfg.toml -o out.nc");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  test::NcReader nc(dir.file("out.nc"));
  const std::string attr = nc.text("", "warnings");
  EXPECT_NE(attr.find("look like radians"), std::string::npos) << attr;
  EXPECT_NE(attr.find("start outside the field table"), std::string::npos) << attr;
}

}  // namespace
}  // namespace dustflow
