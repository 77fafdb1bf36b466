#pragma once
// Writes a PLUTO-format output folder (grid.out, dbl.out / flt.out, data.NNNN.dbl|flt), the
// format the PLUTO reader reads; used by `dustflow make-wind` (docs/ttau_wind.md).
#include <string>
#include <vector>

#include "dustflow/io/pluto_reader.h"

namespace dustflow {

/// Writes grid.out in the PLUTO 4.4 header style.
void writePlutoGrid(const std::string& path, const PlutoGrid& grid);

/// Incremental writer of one series: call writeDump once per snapshot, in time order, then
/// finish(). The list file is rewritten after every dump; the folder is marked incomplete
/// (kIncompleteSeriesMarker) until finish().
class PlutoSeriesWriter {
 public:
  PlutoSeriesWriter(std::string directory, PlutoGrid grid, PlutoPrecision precision,
                    std::vector<std::string> variables, bool multiple_files = false,
                    bool big_endian = false);
  /// `fields[v]` holds grid.cells() values of variables[v], x1 fastest. Time in code units.
  void writeDump(double time, const std::vector<std::vector<double>>& fields);
  int dumpsWritten() const { return static_cast<int>(entries_.size()); }
  /// Marks the series complete (removes the marker). Call after the last file of the folder.
  void finish();

 private:
  std::string directory_;
  PlutoGrid grid_;
  PlutoPrecision precision_;
  std::vector<std::string> variables_;
  bool multiple_files_, big_endian_;
  std::vector<PlutoDumpEntry> entries_;
};

}  // namespace dustflow
