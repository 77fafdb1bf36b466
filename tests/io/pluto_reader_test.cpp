// PLUTO reader on the real fixtures in ../shared/fixtures/pluto (PLUTO 4.3 double, 4.4 single)
// against values read independently with numpy (np.fromfile(..., '<f8'/'<f4').reshape(nvar,
// nx2, nx1)), plus round trips of the writer (big-endian, multiple_files) and bad input.
#include "dustflow/io/pluto_reader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/shared_data.h"
#include "../support/test_paths.h"
#include "dustflow/config/config.h"
#include "dustflow/io/pluto_writer.h"

namespace dustflow {
namespace {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) {
  const std::string dir = test::sharedDir() + "/fixtures/pluto/" + name;
  // Each test names its fixture in DUSTFLOW_NEEDS_SHARED first (skipped when absent, a failure
  // under DUSTFLOW_REQUIRE_SHARED=1, as in scripts/run_tests.sh).
  EXPECT_TRUE(fs::is_directory(dir)) << "missing PLUTO fixture " << dir;
  return dir;
}

std::size_t cell(const PlutoGrid& g, std::size_t i1, std::size_t i2) {
  return i2 * g.x[0].size() + i1;  // x1 fastest
}

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlutoReader, CylindricalPluto43Grid) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/cylindrical-2d-dbl");
  const PlutoGrid g = readPlutoGrid(fixture("cylindrical-2d-dbl") + "/grid.out");
  EXPECT_EQ(g.version, "PLUTO 4.3");
  EXPECT_EQ(g.dimensions, 2);
  EXPECT_EQ(g.geometry, PlutoGeometry::Cylindrical);
  ASSERT_EQ(g.x[0].size(), 50u);
  ASSERT_EQ(g.x[1].size(), 90u);
  ASSERT_EQ(g.x[2].size(), 1u);
  EXPECT_DOUBLE_EQ(g.x[0].lower(), 0.0);
  EXPECT_DOUBLE_EQ(g.x[0].upper(), 10.0);
  EXPECT_DOUBLE_EQ(g.x[0].right[0], 0.2);
  EXPECT_DOUBLE_EQ(g.x[1].right[0], 4.444444444444e-01);
  EXPECT_DOUBLE_EQ(g.x[1].left[89], 3.955555555556e+01);
  EXPECT_DOUBLE_EQ(g.x[1].upper(), 40.0);
}

TEST(PlutoReader, PolarPluto44Grid) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/polar-2d-flt");
  const PlutoGrid g = readPlutoGrid(fixture("polar-2d-flt") + "/grid.out");
  EXPECT_EQ(g.version, "PLUTO 4.4-patch3 (Sep 2024)");
  EXPECT_EQ(g.geometry, PlutoGeometry::Polar);
  ASSERT_EQ(g.x[0].size(), 256u);
  ASSERT_EQ(g.x[1].size(), 768u);
  EXPECT_DOUBLE_EQ(g.x[0].lower(), 0.4);
  EXPECT_DOUBLE_EQ(g.x[0].left[255], 2.491796875);
  EXPECT_DOUBLE_EQ(g.x[1].right[0], 8.181230868490e-03);
  EXPECT_DOUBLE_EQ(g.x[1].upper(), 6.283185307);
  EXPECT_DOUBLE_EQ(g.x[2].lower(), -1.0);
}

TEST(PlutoReader, CylindricalDumpTimesAndValues) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/cylindrical-2d-dbl");
  const PlutoSeries s = PlutoSeries::open(fixture("cylindrical-2d-dbl"));
  EXPECT_EQ(s.precision(), PlutoPrecision::Double);
  ASSERT_EQ(s.size(), 4u);
  const double times[] = {0.0, 4.994092, 9.989980, 15.0};
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(s.list().dumps[k].time, times[k]);
  EXPECT_EQ(s.list().dumps[2].step, 591);
  EXPECT_EQ(s.list().dumps[0].variables, (std::vector<std::string>{"rho", "vx1", "vx2", "prs"}));
  const auto v = s.read(2, {"rho", "vx1", "vx2", "prs"});
  const PlutoGrid& g = s.grid();
  // Independent numpy reads (exact float64).
  EXPECT_DOUBLE_EQ(v[0][cell(g, 7, 20)], 0.15809793174454584);
  EXPECT_DOUBLE_EQ(v[1][cell(g, 5, 10)], 0.08372695304031444);
  EXPECT_DOUBLE_EQ(v[2][cell(g, 25, 45)], 0.10406721796186626);
  EXPECT_DOUBLE_EQ(v[3][cell(g, 12, 33)], 1.1182317797709662);
  // Picking variables by name, in any order.
  const auto w = s.read(3, {"prs", "rho"});
  EXPECT_DOUBLE_EQ(w[0][cell(g, 12, 33)], 0.7973759277760494);
  EXPECT_DOUBLE_EQ(w[1][cell(g, 7, 20)], 0.12369714235712928);
  EXPECT_DOUBLE_EQ(*std::max_element(w[0].begin(), w[0].end()), 4.953094730240582);
}

TEST(PlutoReader, PolarSinglePrecisionDumpValues) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/polar-2d-flt");
  const PlutoSeries s = PlutoSeries::open(fixture("polar-2d-flt"));
  EXPECT_EQ(s.precision(), PlutoPrecision::Single);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s.list().dumps[1].time, 9.998343e-01);
  EXPECT_FALSE(s.dumpExists(0));
  EXPECT_TRUE(s.dumpExists(2));
  const auto v = s.read(2, {"rho", "vx1", "vx2", "vx3"});
  const PlutoGrid& g = s.grid();
  EXPECT_DOUBLE_EQ(v[0][cell(g, 0, 0)], 3.545442581176758);
  EXPECT_DOUBLE_EQ(v[1][cell(g, 17, 100)], 0.08199407160282135);
  EXPECT_DOUBLE_EQ(v[2][cell(g, 200, 400)], 4.383316516876221);
  EXPECT_DOUBLE_EQ(v[0][cell(g, 128, 383)], 0.459128201007843);
  EXPECT_DOUBLE_EQ(*std::min_element(v[1].begin(), v[1].end()), -1.039957880973816);
}

TEST(PlutoReader, MissingListedDumpIsAClearError) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/polar-2d-flt");
  const PlutoSeries s = PlutoSeries::open(fixture("polar-2d-flt"));
  const std::string msg = errorOf([&] { s.read(0, {"rho"}); });
  EXPECT_NE(msg.find("dump 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("is listed but its file"), std::string::npos) << msg;
  EXPECT_NE(msg.find("data.0000.flt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("flt.out:1"), std::string::npos) << msg;
}

TEST(PlutoReader, MissingVariableIsAClearError) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/cylindrical-2d-dbl");
  const PlutoSeries s = PlutoSeries::open(fixture("cylindrical-2d-dbl"));
  const std::string msg = errorOf([&] { s.read(1, {"rho", "vx3"}); });
  EXPECT_NE(msg.find("variable 'vx3' is not in dump 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rho vx1 vx2 prs"), std::string::npos) << msg;
}

class PlutoScratch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dustflow_pluto_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static PlutoGrid smallGrid() {
    PlutoGrid g;
    g.dimensions = 2;
    g.geometry = PlutoGeometry::Spherical;
    for (int i = 0; i < 3; ++i) g.x[0].left.push_back(1.0 + i), g.x[0].right.push_back(2.0 + i);
    for (int j = 0; j < 2; ++j)
      g.x[1].left.push_back(0.5 * j), g.x[1].right.push_back(0.5 * j + 0.5);
    g.x[2].left = {0.0};
    g.x[2].right = {6.283185307};
    return g;
  }
  std::string dir() const { return dir_.string(); }
  fs::path dir_;
};

TEST_F(PlutoScratch, RoundTripBigEndianAndMultipleFiles) {
  for (bool big : {false, true}) {
    for (bool multiple : {false, true}) {
      for (PlutoPrecision p : {PlutoPrecision::Double, PlutoPrecision::Single}) {
        const std::string d = dir() + "/s" + std::to_string(big) + std::to_string(multiple) +
                              (p == PlutoPrecision::Double ? "d" : "f");
        PlutoSeriesWriter w(d, smallGrid(), p, {"rho", "vx1"}, multiple, big);
        const std::vector<double> rho = {1, 2, 3, 4, 5, 6.25}, vr = {-1, -0.5, 0, 0.5, 1, 1.5};
        w.writeDump(0.0, {rho, vr});
        w.writeDump(0.5, {vr, rho});
        w.finish();
        const PlutoSeries s = PlutoSeries::open(d);
        ASSERT_EQ(s.size(), 2u);
        EXPECT_EQ(s.list().dumps[1].big_endian, big);
        EXPECT_EQ(s.list().dumps[1].multiple_files, multiple);
        EXPECT_EQ(s.grid().geometry, PlutoGeometry::Spherical);
        EXPECT_EQ(s.read(0, {"vx1"})[0], vr);
        EXPECT_EQ(s.read(1, {"vx1", "rho"})[1], vr);
        EXPECT_DOUBLE_EQ(s.list().dumps[1].time, 0.5);
      }
    }
  }
}

TEST_F(PlutoScratch, TruncatedAndOversizedDumps) {
  PlutoSeriesWriter w(dir(), smallGrid(), PlutoPrecision::Double, {"rho", "vx1"});
  w.writeDump(0.0, {std::vector<double>(6, 1.0), std::vector<double>(6, 2.0)});
  w.finish();
  const std::string file = dir() + "/data.0000.dbl";
  fs::resize_file(file, 90);
  std::string msg = errorOf([&] { PlutoSeries::open(dir()).read(0, {"rho"}); });
  EXPECT_NE(msg.find("truncated dump: 90 bytes, expected 96"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 variables x 3 x 2 x 1 cells"), std::string::npos) << msg;
  fs::resize_file(file, 104);
  msg = errorOf([&] { PlutoSeries::open(dir()).read(0, {"rho"}); });
  EXPECT_NE(msg.find("size mismatch: 104 bytes, expected 96"), std::string::npos) << msg;
}

TEST(PlutoReader, GridErrors) {
  auto parse = [](const std::string& text) {
    std::istringstream in(text);
    return errorOf([&] { parsePlutoGrid(in, "g.out"); });
  };
  const std::string head = "# DIMENSIONS: 2\n# GEOMETRY:   SPHERICAL\n";
  EXPECT_NE(parse(head + "2\n 1 1 2\n").find("x1 lists 1 cells, announced 2"), std::string::npos);
  EXPECT_NE(parse("# GEOMETRY: TORUS\n1\n 1 0 1\n").find("unknown GEOMETRY 'TORUS'"),
            std::string::npos);
  EXPECT_NE(parse(head + "2\n 1 1 2\n 3 2 3\n").find("cell index 3, expected 2"),
            std::string::npos);
  EXPECT_NE(parse("2\n 1 1 2\n 2 2 3\n").find("no '# GEOMETRY:'"), std::string::npos);
  EXPECT_EQ(parse(head + "2\n 1 1 2\n 2 2 3\n1\n 1 0 1\n1\n 1 0 1\n"), "");
}

TEST(PlutoReader, DumpListErrors) {
  auto parse = [](const std::string& text) {
    std::istringstream in(text);
    return errorOf([&] { parsePlutoOutputList(in, "dbl.out", PlutoPrecision::Double); });
  };
  EXPECT_NE(parse("0 0 1e-4 0 single_file little rho\n1 0 1e-4 5 single_file little rho\n")
                .find("dbl.out:2: dump times must increase"),
            std::string::npos);
  EXPECT_NE(parse("0 0 1e-4 0 single_file middle rho\n").find("endianness"), std::string::npos);
  EXPECT_NE(parse("0 0 1e-4 0 one_file little rho\n").find("single_file or multiple_files"),
            std::string::npos);
  EXPECT_NE(parse("0 0 1e-4 0 single_file little\n").find("columns"), std::string::npos);
  EXPECT_NE(parse("").find("lists no dumps"), std::string::npos);
}

}  // namespace
}  // namespace dustflow
