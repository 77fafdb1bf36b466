#pragma once
// A time series of MHD snapshots as the T Tau wind environment reads it (docs/model.md §5;
// docs/ttau_wind.md "netCDF series"): either a PLUTO output folder (pluto_reader.h) or the same
// series in one netCDF file with a time dimension. Both give the same grid, times and values
// (code units), so MhdWindEnvironment builds identical snapshots from either.
//
// netCDF layout (dustflow_format = "mhd_series 1"):
//   dimensions  time (unlimited), x3, x2, x1 (PLUTO cell counts)
//   time(time)            float64  with the code time unit t0 recorded (global time_unit_s):
//                           elapsed days t t0 / 86400, units "days since 2000-01-01 00:00:00"
//                           (CF-1.8 section 4.4; the epoch is arbitrary and marks t = 0), axis T;
//                           without t0: code time, units "1", no axis (not a CF time coordinate)
//   code_time(time)       float64  code time (PLUTO's dbl.out / flt.out column 2), written with
//                           t0; the reader takes it first, else `time` (code time, or days
//                           converted with time_unit_s)
//   dump_index(time)      int32    PLUTO dump number (optional)
//   x<a>_left(x<a>), x<a>_right(x<a>)  float64  cell edges of grid.out (a = 1, 2, 3)
//   <var>(time, x3, x2, x1)  float32 or float64 (x1 fastest, as in a PLUTO dump)
//   global attributes: pluto_geometry (CARTESIAN | CYLINDRICAL | POLAR | SPHERICAL; files
//     written before it was renamed say geometry, which CF-1.8 reserves for a variable attribute,
//     and are read too), dimensions (int), pluto_version (optional), density_unit_kg_m3
//     (optional: the code density unit ρ0), time_unit_s (optional: the code time unit t0)
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "dustflow/io/pluto_reader.h"

namespace dustflow {

class MhdSeries {
 public:
  virtual ~MhdSeries() = default;
  /// The folder or file.
  virtual const std::string& source() const = 0;
  /// True for a netCDF series file, false for a PLUTO folder.
  virtual bool singleFile() const = 0;
  virtual const PlutoGrid& grid() const = 0;
  virtual std::size_t size() const = 0;
  virtual double time(std::size_t k) const = 0;  // code units
  virtual int dumpIndex(std::size_t k) const = 0;
  /// Variables of snapshot k, in storage order.
  virtual std::vector<std::string> variables(std::size_t k) const = 0;
  virtual bool singlePrecision() const = 0;
  /// Reads the named variables of snapshot k (grid().cells() values each, x1 fastest); throws
  /// InputError naming the file and what is wrong.
  virtual std::vector<std::vector<double>> read(std::size_t k,
                                                const std::vector<std::string>& names) const = 0;
  /// Where variable `name` of snapshot k lives, for messages (a dump file, or "FILE.nc[k]").
  virtual std::string where(std::size_t k, const std::string& name) const = 0;
  /// The code density unit ρ0 recorded with the series [kg m^-3]; 0 when none is recorded
  /// (PLUTO: DIR/dustflow_wind.toml of `dustflow make-wind`; netCDF: the global attribute).
  virtual double recordedDensityUnit_kg_m3() const = 0;
  /// The code time unit t0 = R*/v0 recorded with the series [s]; 0 when none is recorded
  /// (PLUTO: time_unit_s in DIR/dustflow_wind.toml; netCDF: the global attribute time_unit_s).
  virtual double recordedTimeUnit_s() const = 0;
};

/// A PLUTO folder ("dbl", "flt" or "auto").
std::unique_ptr<MhdSeries> openPlutoMhdSeries(const std::string& directory,
                                              const std::string& format = "auto");

/// A netCDF series file. Throws InputError naming the file for a file that is not netCDF, a
/// missing dimension, variable or attribute, non-increasing times, non-finite values, or a
/// variable whose shape does not match (time, x3, x2, x1).
std::unique_ptr<MhdSeries> openNetcdfMhdSeries(const std::string& path);

/// `format` "netcdf" -> netCDF; "dbl" / "flt" -> PLUTO; "auto" -> netCDF when `path` is a
/// regular file, otherwise the PLUTO folder (dbl first).
std::unique_ptr<MhdSeries> openMhdSeries(const std::string& path, const std::string& format);

/// Writes snapshots [first, last) of `series` (all by default) as one netCDF file, atomically,
/// keeping the storage precision (float32 stays float32, so values are bit-identical).
/// density_unit_kg_m3 <= 0: the series' recorded unit (omitted if none). Returns the number of
/// snapshots written. Throws InputError for unreadable snapshots.
std::size_t writeMhdNetcdf(const std::string& path, const MhdSeries& series,
                           double density_unit_kg_m3 = 0.0, const std::string& history = "");

}  // namespace dustflow
