#pragma once
// Reader for PLUTO fluid output (docs/model.md §5): grid.out (PLUTO 4.3 and 4.4 header styles),
// the dump lists dbl.out / flt.out, and the binary dumps data.NNNN.dbl (float64) /
// data.NNNN.flt (float32), in single_file and multiple_files modes, little- and big-endian.
// Values stay in PLUTO code units; the caller converts. Every failure is an InputError naming
// the file and what was expected (docs/ttau_wind.md "Reading MHD output").
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace dustflow {

/// The file that marks a PLUTO folder as an incomplete series: PlutoSeriesWriter
/// (io/pluto_writer.h) creates it before anything else and removes it in finish();
/// PlutoSeries::open refuses a folder that has it (an interrupted or failed make-wind).
constexpr const char* kIncompleteSeriesMarker = "dustflow_incomplete_series";

enum class PlutoGeometry { Cartesian, Cylindrical, Polar, Spherical };
const char* toString(PlutoGeometry g);

/// One grid direction: cell edges from grid.out (left and right face of every active cell).
struct PlutoAxis {
  std::vector<double> left, right;
  std::size_t size() const { return left.size(); }
  double centre(std::size_t i) const { return 0.5 * (left[i] + right[i]); }
  std::vector<double> centres() const;
  double lower() const { return left.empty() ? 0.0 : left.front(); }
  double upper() const { return right.empty() ? 0.0 : right.back(); }
};

struct PlutoGrid {
  std::string version;  // e.g. "PLUTO 4.3" or "PLUTO 4.4-patch3 (Sep 2024)"; may be empty
  int dimensions = 0;   // DIMENSIONS: header value (number of axes with > 1 cell if absent)
  PlutoGeometry geometry = PlutoGeometry::Cartesian;
  PlutoAxis x[3];
  std::size_t cells() const { return x[0].size() * x[1].size() * x[2].size(); }
};

/// Parses grid.out text. Header lines start with '#' ("# DIMENSIONS: 2", "# GEOMETRY: ..."),
/// then for each of x1, x2, x3: the cell count and one "i x_left x_right" line per cell.
PlutoGrid parsePlutoGrid(std::istream& in, const std::string& origin);
PlutoGrid readPlutoGrid(const std::string& path);

enum class PlutoPrecision { Double, Single };  // .dbl (float64) / .flt (float32)

/// One line of dbl.out / flt.out: "index time dt step mode endianness var1 var2 ...".
struct PlutoDumpEntry {
  int index = 0;
  double time = 0.0;  // code time units
  double dt = 0.0;
  long step = 0;
  bool multiple_files = false;  // "multiple_files": one file per variable
  bool big_endian = false;
  std::vector<std::string> variables;
  int line = 0;  // line in the list file, for messages
};

struct PlutoOutputList {
  PlutoPrecision precision = PlutoPrecision::Double;
  std::string path;  // the list file
  std::vector<PlutoDumpEntry> dumps;
};

/// Parses a dump list; times must increase strictly from line to line.
PlutoOutputList parsePlutoOutputList(std::istream& in, const std::string& origin,
                                     PlutoPrecision precision);
PlutoOutputList readPlutoOutputList(const std::string& path, PlutoPrecision precision);

/// A PLUTO output directory: grid and dump list, and access to the dumps.
class PlutoSeries {
 public:
  /// `format`: "dbl", "flt" or "auto" (whichever of dbl.out / flt.out exists; dbl first).
  static PlutoSeries open(const std::string& directory, const std::string& format = "auto");

  const std::string& directory() const { return directory_; }
  const PlutoGrid& grid() const { return grid_; }
  const PlutoOutputList& list() const { return list_; }
  PlutoPrecision precision() const { return list_.precision; }
  std::size_t size() const { return list_.dumps.size(); }

  /// The file holding `variable` of dump `k` (single_file: data.NNNN.dbl; multiple_files:
  /// data.NNNN.<variable>.dbl).
  std::string dumpPath(std::size_t k, const std::string& variable) const;
  /// True when every file of dump k exists.
  bool dumpExists(std::size_t k) const;
  /// Reads the named variables of dump k (each grid().cells() values, x1 fastest). Throws
  /// InputError for a variable not listed, a missing file, or a file whose size does not
  /// match the grid (truncated or too long).
  std::vector<std::vector<double>> read(std::size_t k, const std::vector<std::string>& names) const;

 private:
  std::string directory_;
  PlutoGrid grid_;
  PlutoOutputList list_;
};

}  // namespace dustflow
