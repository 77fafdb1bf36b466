// PLUTO reader on small PLUTO output folders that the tests write themselves (no shared data):
// grid.out in the PLUTO 4.3 and 4.4 header styles, dbl.out / flt.out as PLUTO's WriteData prints
// them ("%d %12.6e %12.6e %ld single_file little var var ... \n", a blank after every name) and
// as the real fixtures carry them (no trailing blank), and single_file little-endian dumps
// data.NNNN.dbl (float64) / data.NNNN.flt (float32) encoded here byte by byte, independently of
// src/io/pluto_writer.cpp. Cylindrical (R, z), polar (R, phi) and spherical (r, theta, phi)
// grids; grid edges, times and every value are compared exactly.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "../support/netcdf_test_util.h"
#include "dustflow/core/input_error.h"
#include "dustflow/io/pluto_reader.h"
#include "dustflow/io/pluto_writer.h"

namespace dustflow {
namespace {

using test::writeText;

// One axis of grid.out as PLUTO prints it: " i   x_left    x_right" with %.12e.
std::string axisText(const std::vector<double>& edges) {
  std::string s = std::to_string(edges.size() - 1) + "\n";
  char line[96];
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    std::snprintf(line, sizeof line, " %zu   %.12e    %.12e\n", i + 1, edges[i], edges[i + 1]);
    s += line;
  }
  return s;
}

// grid.out with the header of PLUTO 4.3 ("# PLUTO 4.3 Grid File") or of PLUTO 4.4
// ("# PLUTO 4.4-patch3 (Sep 2024) Grid File"), as in the real fixtures.
std::string gridText(const std::string& version_line, int dimensions, const char* geometry,
                     const std::vector<std::vector<double>>& edges) {
  std::string s =
      "# ******************************************************\n# " + version_line +
      "\n# Generated on  Fri Jan  3 10:57:14 2025\n#\n# DIMENSIONS: " + std::to_string(dimensions) +
      "\n# GEOMETRY:   " + geometry + "\n";
  for (int a = 0; a < dimensions; ++a) {
    char line[128];
    std::snprintf(line, sizeof line, "# X%d: [ %f,  %f], %zu point(s), 2 ghosts\n", a + 1,
                  edges[a].front(), edges[a].back(), edges[a].size() - 1);
    s += line;
  }
  s += "# ******************************************************\n";
  for (const auto& e : edges) s += axisText(e);
  return s;
}

// One line of dbl.out / flt.out in PLUTO's format; `trailing_blank`: PLUTO's WriteData prints
// "%s " after every variable name, the real fixtures end the line with the last name.
std::string listLine(int index, double time, double dt, long step,
                     const std::vector<std::string>& vars, bool trailing_blank) {
  char head[96];
  std::snprintf(head, sizeof head, "%d %12.6e %12.6e %ld single_file little ", index, time, dt,
                step);
  std::string s = head;
  for (std::size_t v = 0; v < vars.size(); ++v)
    s += vars[v] + (trailing_blank || v + 1 < vars.size() ? " " : "");
  return s + "\n";
}

// The little-endian bytes of `values` as float64 or float32 words (independent of the host).
std::vector<unsigned char> littleEndian(const std::vector<double>& values, bool single) {
  std::vector<unsigned char> out;
  for (double x : values) {
    std::uint64_t bits = 0;
    std::size_t n = 8;
    if (single) {
      const float f = static_cast<float>(x);
      std::uint32_t b32 = 0;
      std::memcpy(&b32, &f, 4);
      bits = b32;
      n = 4;
    } else {
      std::memcpy(&bits, &x, 8);
    }
    for (std::size_t k = 0; k < n; ++k) out.push_back(static_cast<unsigned char>(bits >> (8 * k)));
  }
  return out;
}

void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

// Value of variable v at cell (i, j, k) of dump d: distinct, and exact in float32 too.
double cellValue(int d, int v, std::size_t i, std::size_t j, std::size_t k) {
  return 1000.0 * d + 100.0 * v + 16.0 * static_cast<double>(k) + 4.0 * static_cast<double>(j) +
         static_cast<double>(i) + 0.25;
}

// A single_file dump: every variable after the other, x1 fastest, then x2, then x3.
std::vector<double> dumpValues(int d, int n_vars, std::size_t n1, std::size_t n2, std::size_t n3) {
  std::vector<double> all;
  for (int v = 0; v < n_vars; ++v)
    for (std::size_t k = 0; k < n3; ++k)
      for (std::size_t j = 0; j < n2; ++j)
        for (std::size_t i = 0; i < n1; ++i) all.push_back(cellValue(d, v, i, j, k));
  return all;
}

void expectAxis(const PlutoAxis& axis, const std::vector<double>& edges) {
  ASSERT_EQ(axis.size(), edges.size() - 1);
  for (std::size_t i = 0; i < axis.size(); ++i) {
    EXPECT_EQ(axis.left[i], edges[i]) << i;
    EXPECT_EQ(axis.right[i], edges[i + 1]) << i;
  }
}

// Every value of every variable of dump k read back through the reader.
void expectDump(const PlutoSeries& s, std::size_t k, int d, const std::vector<std::string>& vars) {
  const PlutoGrid& g = s.grid();
  const std::size_t n1 = g.x[0].size(), n2 = g.x[1].size(), n3 = g.x[2].size();
  const auto values = s.read(k, vars);
  for (std::size_t v = 0; v < vars.size(); ++v)
    for (std::size_t c = 0; c < g.cells(); ++c)
      ASSERT_EQ(values[v][c], cellValue(d, static_cast<int>(v), c % n1, c / n1 % n2, c / (n1 * n2)))
          << vars[v] << " cell " << c << " of " << n1 << " x " << n2 << " x " << n3;
}

// A folder with grid.out, the list and the dumps of `times`.
struct Folder {
  std::string dir;
  std::vector<std::vector<double>> edges;
  std::vector<std::string> vars;
  std::vector<double> times;
};

void writeFolder(const Folder& f, const std::string& version_line, int dimensions,
                 const char* geometry, bool single, bool trailing_blank) {
  std::vector<std::vector<double>> edges = f.edges;
  // PLUTO's one cell of an absent axis: [0, 1] in the 4.3 fixture, [-1, 1] in the 4.4 one.
  const bool v44 = version_line.rfind("PLUTO 4.4", 0) == 0;
  while (edges.size() < 3)
    edges.push_back(v44 ? std::vector<double>{-1.0, 1.0} : std::vector<double>{0.0, 1.0});
  writeText(f.dir + "/grid.out", gridText(version_line, dimensions, geometry, edges));
  std::string list;
  for (std::size_t d = 0; d < f.times.size(); ++d)
    list += listLine(static_cast<int>(d), f.times[d], 1.0e-4 * (d + 1), 100 * static_cast<long>(d),
                     f.vars, trailing_blank);
  writeText(f.dir + (single ? "/flt.out" : "/dbl.out"), list);
  for (std::size_t d = 0; d < f.times.size(); ++d) {
    char name[32];
    std::snprintf(name, sizeof name, "/data.%04zu.%s", d, single ? "flt" : "dbl");
    writeBytes(
        f.dir + name,
        littleEndian(dumpValues(static_cast<int>(d), static_cast<int>(f.vars.size()),
                                edges[0].size() - 1, edges[1].size() - 1, edges[2].size() - 1),
                     single));
  }
}

class PlutoWrittenFixture : public ::testing::Test {
 protected:
  test::ScratchDir scratch;
};

// PLUTO 4.3, CYLINDRICAL (R, z), float64, WriteData's list lines (a blank after every name).
TEST_F(PlutoWrittenFixture, Pluto43CylindricalDouble) {
  const Folder f{scratch.path().string(),
                 {{0.0, 0.2, 0.4, 0.6}, {0.0, 0.5, 1.0}},
                 {"rho", "vx1", "vx2", "prs"},
                 {0.0, 4.994092, 9.98998}};
  writeFolder(f, "PLUTO 4.3 Grid File", 2, "CYLINDRICAL", false, true);
  const PlutoSeries s = PlutoSeries::open(f.dir);
  EXPECT_EQ(s.grid().version, "PLUTO 4.3");
  EXPECT_EQ(s.grid().dimensions, 2);
  EXPECT_EQ(s.grid().geometry, PlutoGeometry::Cylindrical);
  expectAxis(s.grid().x[0], f.edges[0]);
  expectAxis(s.grid().x[1], f.edges[1]);
  expectAxis(s.grid().x[2], {0.0, 1.0});
  EXPECT_EQ(s.precision(), PlutoPrecision::Double);
  ASSERT_EQ(s.size(), 3u);
  for (std::size_t d = 0; d < 3; ++d) {
    EXPECT_EQ(s.list().dumps[d].time, f.times[d]);
    EXPECT_EQ(s.list().dumps[d].step, 100 * static_cast<long>(d));
    EXPECT_EQ(s.list().dumps[d].variables, f.vars);  // the trailing blank names no variable
    EXPECT_FALSE(s.list().dumps[d].big_endian);
    EXPECT_FALSE(s.list().dumps[d].multiple_files);
    expectDump(s, d, static_cast<int>(d), f.vars);
  }
  EXPECT_EQ(s.list().dumps[1].dt, 2.0e-4);
}

// PLUTO 4.4, POLAR (R, phi), float32, the list lines of the real 4.4 fixture.
TEST_F(PlutoWrittenFixture, Pluto44PolarSingle) {
  const Folder f{scratch.path().string(),
                 {{0.4, 0.408203125, 0.41640625}, {0.0, 2.094395102, 4.188790205, 6.283185307}},
                 {"rho", "vx1", "vx2", "vx3"},
                 {0.0, 0.9998343, 2.0}};
  writeFolder(f, "PLUTO 4.4-patch3 (Sep 2024) Grid File", 2, "POLAR", true, false);
  const PlutoSeries s = PlutoSeries::open(f.dir);
  EXPECT_EQ(s.grid().version, "PLUTO 4.4-patch3 (Sep 2024)");
  EXPECT_EQ(s.grid().geometry, PlutoGeometry::Polar);
  expectAxis(s.grid().x[0], f.edges[0]);
  expectAxis(s.grid().x[1], f.edges[1]);
  expectAxis(s.grid().x[2], {-1.0, 1.0});
  EXPECT_EQ(s.precision(), PlutoPrecision::Single);
  ASSERT_EQ(s.size(), 3u);
  for (std::size_t d = 0; d < 3; ++d) {
    EXPECT_EQ(s.list().dumps[d].time, f.times[d]);
    expectDump(s, d, static_cast<int>(d), f.vars);
  }
  // Variables by name, in any order.
  const auto picked = s.read(2, {"vx3", "rho"});
  EXPECT_EQ(picked[0][5], cellValue(2, 3, 1, 2, 0));
  EXPECT_EQ(picked[1][0], cellValue(2, 0, 0, 0, 0));
}

// PLUTO 4.4, SPHERICAL (r, theta, phi) in three dimensions, float64 and float32: x3 is the
// slowest index of a dump.
TEST_F(PlutoWrittenFixture, Pluto44Spherical3dBothPrecisions) {
  for (bool single : {false, true}) {
    SCOPED_TRACE(single ? "flt" : "dbl");
    const Folder f{scratch.file(single ? "flt" : "dbl"),
                   {{1.0, 1.5, 2.25, 3.375},
                    {1.2, 1.5707963268, 1.9415926536},
                    {0.0, 3.1415926536, 6.2831853072}},
                   {"rho", "vx1", "vx2", "vx3", "prs"},
                   {0.0, 1.5e-3, 3.0e-3}};
    std::filesystem::create_directories(f.dir);
    writeFolder(f, "PLUTO 4.4-patch3 (Sep 2024) Grid File", 3, "SPHERICAL", single, true);
    const PlutoSeries s = PlutoSeries::open(f.dir, single ? "flt" : "dbl");
    EXPECT_EQ(s.grid().dimensions, 3);
    EXPECT_EQ(s.grid().geometry, PlutoGeometry::Spherical);
    for (int a = 0; a < 3; ++a) expectAxis(s.grid().x[a], f.edges[a]);
    EXPECT_EQ(s.grid().cells(), 3u * 2u * 2u);
    for (std::size_t d = 0; d < 3; ++d) {
      EXPECT_EQ(s.list().dumps[d].time, f.times[d]);
      expectDump(s, d, static_cast<int>(d), f.vars);
    }
  }
}

// PLUTO 4.3, SPHERICAL (r, theta), float32: values that float32 cannot hold come back as the
// nearest float32, widened exactly.
TEST_F(PlutoWrittenFixture, Pluto43SphericalSingleRoundsToFloat32) {
  const std::string dir = scratch.path().string();
  writeText(dir + "/grid.out", gridText("PLUTO 4.3 Grid File", 2, "SPHERICAL",
                                        {{1.0, 2.0, 3.0}, {0.5, 1.0}, {0.0, 1.0}}));
  writeText(dir + "/flt.out", listLine(0, 12.5, 1.0e-3, 7, {"rho"}, true));
  writeBytes(dir + "/data.0000.flt", littleEndian({0.1, 1.0e-30}, true));
  const PlutoSeries s = PlutoSeries::open(dir);
  const auto v = s.read(0, {"rho"});
  EXPECT_EQ(v[0][0], 0.100000001490116119384765625);  // float32(0.1)
  EXPECT_EQ(v[0][1], static_cast<double>(1.0e-30f));
  EXPECT_EQ(s.list().dumps[0].time, 12.5);
  EXPECT_EQ(s.list().dumps[0].step, 7);
}

// dustflow's own writer (the 4.4 header style make-wind writes) for the cylindrical and polar
// grids the existing round trips do not cover: same edges, times and values back.
TEST_F(PlutoWrittenFixture, WriterCylindricalAndPolar) {
  for (PlutoGeometry geometry : {PlutoGeometry::Cylindrical, PlutoGeometry::Polar}) {
    SCOPED_TRACE(toString(geometry));
    PlutoGrid g;
    g.dimensions = 2;
    g.geometry = geometry;
    g.x[0].left = {0.5, 0.75};
    g.x[0].right = {0.75, 1.0};
    g.x[1].left = {0.0, 0.125, 0.25};
    g.x[1].right = {0.125, 0.25, 0.375};
    g.x[2].left = {0.0};
    g.x[2].right = {1.0};
    const std::string dir = scratch.file(toString(geometry));
    PlutoSeriesWriter w(dir, g, PlutoPrecision::Double, {"rho", "prs"});
    const std::vector<double> rho = {1, 2, 3, 4, 5, 6}, prs = {0.5, 0.25, 0.125, 1e-9, 7.5, 3};
    w.writeDump(0.0, {rho, prs});
    w.writeDump(0.1, {prs, rho});
    w.finish();
    const PlutoSeries s = PlutoSeries::open(dir);
    EXPECT_EQ(s.grid().geometry, geometry);
    EXPECT_EQ(s.grid().x[0].left, g.x[0].left);
    EXPECT_EQ(s.grid().x[1].right, g.x[1].right);
    EXPECT_EQ(s.list().dumps[1].time, 0.1);
    EXPECT_EQ(s.read(0, {"prs"})[0], prs);
    EXPECT_EQ(s.read(1, {"prs", "rho"})[1], prs);
  }
}

// The reader's checks hold on these folders too: a dump one float32 word short is named.
TEST_F(PlutoWrittenFixture, ShortFloatDumpIsNamed) {
  const std::string dir = scratch.path().string();
  writeText(dir + "/grid.out", gridText("PLUTO 4.4-patch3 (Sep 2024) Grid File", 2, "POLAR",
                                        {{1.0, 2.0, 3.0}, {0.0, 3.0, 6.0}, {0.0, 1.0}}));
  writeText(dir + "/flt.out", listLine(0, 0.0, 1.0e-4, 0, {"rho", "vx1"}, false));
  writeBytes(dir + "/data.0000.flt", littleEndian(std::vector<double>(7, 1.0), true));
  try {
    PlutoSeries::open(dir).read(0, {"rho"});
    FAIL() << "a short dump was read";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("data.0000.flt: truncated dump: 28 bytes, expected 32"), std::string::npos)
        << msg;
  }
}

// grid.out or a dump list that is a folder, or a FIFO with no writer, is refused by name (not
// waited on).
TEST_F(PlutoWrittenFixture, AGridFileOrListThatIsNotARegularFileIsNamed) {
  const std::string dir = scratch.path().string();
  std::filesystem::create_directory(dir + "/grid.out");
  ASSERT_EQ(::mkfifo((dir + "/list.out").c_str(), 0600), 0);
  for (const auto& [call, needle] :
       std::vector<std::pair<std::function<void()>, std::string>>{
           {[&] { readPlutoGrid(dir + "/grid.out"); }, "grid.out: is a directory"},
           {[&] { readPlutoOutputList(dir + "/list.out", PlutoPrecision::Double); },
            "list.out: is not a regular file"}}) {
    try {
      call();
      ADD_FAILURE() << "accepted; expected '" << needle << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace dustflow
