// grid.out parser (PLUTO 4.3 and 4.4 header styles; docs/ttau_wind.md "Reading MHD output").
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "dustflow/core/input_error.h"
#include "dustflow/core/input_file.h"
#include "dustflow/io/pluto_reader.h"

namespace dustflow {

const char* toString(PlutoGeometry g) {
  switch (g) {
    case PlutoGeometry::Cartesian:
      return "CARTESIAN";
    case PlutoGeometry::Cylindrical:
      return "CYLINDRICAL";
    case PlutoGeometry::Polar:
      return "POLAR";
    case PlutoGeometry::Spherical:
      return "SPHERICAL";
  }
  return "?";
}

std::vector<double> PlutoAxis::centres() const {
  std::vector<double> c(size());
  for (std::size_t i = 0; i < size(); ++i) c[i] = centre(i);
  return c;
}

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

[[noreturn]] void gridError(const std::string& origin, int line, const std::string& what) {
  throw InputError(origin + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

PlutoGeometry geometryFromName(const std::string& name, const std::string& origin, int line) {
  if (name == "CARTESIAN") return PlutoGeometry::Cartesian;
  if (name == "CYLINDRICAL") return PlutoGeometry::Cylindrical;
  if (name == "POLAR") return PlutoGeometry::Polar;
  if (name == "SPHERICAL") return PlutoGeometry::Spherical;
  gridError(
      origin, line,
      "unknown GEOMETRY '" + name + "' (expected CARTESIAN, CYLINDRICAL, POLAR or SPHERICAL)");
}

/// "# KEY: value" header lines; both PLUTO 4.3 ("# PLUTO 4.3 Grid File") and 4.4
/// ("# PLUTO 4.4-patch3 (Sep 2024) Grid File") carry the same keys; the version line differs.
void parseHeaderLine(const std::string& text, PlutoGrid& grid, bool& have_geometry,
                     const std::string& origin, int line) {
  std::string body = trim(text.substr(1));
  if (body.rfind("PLUTO", 0) == 0) {
    const auto pos = body.find(" Grid File");
    grid.version = trim(pos == std::string::npos ? body : body.substr(0, pos));
    return;
  }
  const auto colon = body.find(':');
  if (colon == std::string::npos) return;
  const std::string key = trim(body.substr(0, colon)), value = trim(body.substr(colon + 1));
  if (key == "DIMENSIONS") {
    std::istringstream is(value);
    if (!(is >> grid.dimensions) || grid.dimensions < 1 || grid.dimensions > 3)
      gridError(origin, line, "DIMENSIONS: expected 1, 2 or 3, got '" + value + "'");
  } else if (key == "GEOMETRY") {
    std::istringstream is(value);
    std::string name;
    is >> name;
    grid.geometry = geometryFromName(name, origin, line);
    have_geometry = true;
  }
}

/// grid.out read line by line: the header, then per axis its cell count and its cells.
struct GridParser {
  explicit GridParser(const std::string& file) : origin(file) {}
  const std::string& origin;
  PlutoGrid grid;
  bool have_geometry = false;
  int axis = -1;             // axis being read
  std::size_t expected = 0;  // cells announced for it

  /// A line with one column: the cell count of the next axis.
  void count(const std::string& word, int line) {
    if (axis >= 0 && grid.x[axis].size() != expected)
      gridError(origin, line,
                "x" + std::to_string(axis + 1) + " lists " + std::to_string(grid.x[axis].size()) +
                    " cells, announced " + std::to_string(expected));
    if (axis == 2) gridError(origin, line, "more than three axes");
    ++axis;
    try {
      std::size_t used = 0;
      const long n = std::stol(word, &used);
      if (used != word.size() || n < 1) throw std::invalid_argument("count");
      expected = static_cast<std::size_t>(n);
    } catch (const std::exception&) {
      gridError(
          origin, line,
          "expected the number of cells of x" + std::to_string(axis + 1) + ", got '" + word + "'");
    }
  }

  /// A cell line 'i x_left x_right' of the current axis.
  void cell(const std::vector<std::string>& cols, const std::string& t, int line) {
    if (axis < 0) gridError(origin, line, "cell line before the cell count of x1");
    if (cols.size() != 3)
      gridError(origin, line,
                "expected 'i x_left x_right', got " + std::to_string(cols.size()) + " columns");
    double xl = 0.0, xr = 0.0;
    long idx = 0;
    try {
      idx = std::stol(cols[0]);
      xl = std::stod(cols[1]);
      xr = std::stod(cols[2]);
    } catch (const std::exception&) {
      gridError(origin, line, "expected 'i x_left x_right' numbers, got '" + t + "'");
    }
    if (!std::isfinite(xl) || !std::isfinite(xr))
      gridError(origin, line, "non-finite cell edge in '" + t + "'; expected finite numbers");
    PlutoAxis& ax = grid.x[axis];
    if (ax.size() >= expected)
      gridError(origin, line,
                "x" + std::to_string(axis + 1) + " has more than the announced " +
                    std::to_string(expected) + " cells");
    if (idx != static_cast<long>(ax.size()) + 1)
      gridError(
          origin, line,
          "cell index " + std::to_string(idx) + ", expected " + std::to_string(ax.size() + 1));
    if (!(xr > xl)) gridError(origin, line, "cell with x_right <= x_left");
    if (!ax.left.empty() && xl < ax.right.back() - 1e-9 * std::abs(xl))
      gridError(origin, line, "cell edges not increasing");
    ax.left.push_back(xl);
    ax.right.push_back(xr);
  }

  /// The end of the file: every announced cell listed, dummy cells for absent axes, a geometry
  /// and DIMENSIONS consistent with the axes that have more than one cell.
  PlutoGrid finish() {
    if (axis < 0) gridError(origin, 0, "no cell lists found (is this a PLUTO grid.out?)");
    for (int a = 0; a <= axis; ++a) {
      const std::size_t want = a == axis ? expected : grid.x[a].size();
      if (grid.x[a].size() != want || grid.x[a].size() == 0)
        gridError(origin, 0,
                  "x" + std::to_string(a + 1) + " lists " + std::to_string(grid.x[a].size()) +
                      " cells, announced " + std::to_string(want) + " (truncated file?)");
    }
    for (int a = axis + 1; a < 3; ++a) {  // absent axes: one dummy cell
      grid.x[a].left = {0.0};
      grid.x[a].right = {1.0};
    }
    if (!have_geometry) gridError(origin, 0, "no '# GEOMETRY:' header line");
    int active = 0;
    for (const auto& ax : grid.x) active += ax.size() > 1 ? 1 : 0;
    if (grid.dimensions == 0) grid.dimensions = std::max(1, active);
    if (active > grid.dimensions)
      gridError(origin, 0,
                "DIMENSIONS: " + std::to_string(grid.dimensions) + " but " +
                    std::to_string(active) + " axes have more than one cell");
    return grid;
  }
};

}  // namespace

PlutoGrid parsePlutoGrid(std::istream& in, const std::string& origin) {
  GridParser p(origin);
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::string t = trim(text);
    if (t.empty()) continue;
    if (t[0] == '#') {
      if (p.axis >= 0) gridError(origin, line, "header line after the cell lists");
      parseHeaderLine(t, p.grid, p.have_geometry, origin, line);
      continue;
    }
    std::istringstream is(t);
    std::vector<std::string> cols;
    for (std::string c; is >> c;) cols.push_back(c);
    if (cols.size() == 1) {
      p.count(cols[0], line);
    } else {
      p.cell(cols, t, line);
    }
  }
  return p.finish();
}

PlutoGrid readPlutoGrid(const std::string& path) {
  std::istringstream in(readInputFile(path, "a PLUTO grid file (grid.out)", kMaxTextInputBytes));
  return parsePlutoGrid(in, path);
}

}  // namespace dustflow
