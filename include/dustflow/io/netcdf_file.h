#pragma once
// A small RAII layer over the netCDF C API. Every nc_* status is checked; a failure throws
// std::runtime_error naming the file, the call and nc_strerror(). AtomicOutput implements
// "write to <final>.tmp-<pid>, rename on success, remove on failure".
#include <netcdf.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "dustflow/core/interrupt.h"

namespace dustflow {

/// Throws std::runtime_error("netCDF: <call> failed for '<path>': <nc_strerror(status)>")
/// unless status == NC_NOERR.
void checkNetcdf(int status, const std::string& call, const std::string& path);

/// One open netCDF dataset (root group only). The destructor closes the file without reporting
/// errors; call close() to have them reported.
class NetcdfFile {
 public:
  /// nc_create(path, NC_NETCDF4 | NC_CLOBBER): a new netCDF-4/HDF5 file in define mode.
  static NetcdfFile create(const std::string& path);

  NetcdfFile(NetcdfFile&& other) noexcept;
  NetcdfFile& operator=(NetcdfFile&& other) noexcept;
  NetcdfFile(const NetcdfFile&) = delete;
  NetcdfFile& operator=(const NetcdfFile&) = delete;
  ~NetcdfFile();

  const std::string& path() const { return path_; }
  int id() const { return ncid_; }
  bool isOpen() const { return ncid_ >= 0; }

  // --- define mode --------------------------------------------------------------------------
  /// Defines a dimension. netCDF has no zero-length fixed dimensions (length 0 means
  /// NC_UNLIMITED), so length == 0 defines an unlimited dimension whose current length is 0.
  int defineDim(const std::string& name, std::size_t length);
  /// Defines a variable over `dim_ids` (outermost first); {} defines a scalar.
  int defineVar(const std::string& name, nc_type type, const std::vector<int>& dim_ids);
  /// Enables the shuffle filter and zlib compression `level` (1..9) for a numeric variable.
  void defineDeflate(int var_id, int level);

  /// Attributes; var_id = NC_GLOBAL for global attributes. Text is stored as NC_CHAR.
  void putTextAttribute(int var_id, const std::string& name, const std::string& value);
  void putDoubleAttribute(int var_id, const std::string& name, double value);
  void putIntAttribute(int var_id, const std::string& name, const std::vector<int>& values);
  void putByteAttribute(int var_id, const std::string& name,
                        const std::vector<signed char>& values);

  /// Leaves define mode (nc_enddef).
  void endDefine();

  // --- data mode ----------------------------------------------------------------------------
  /// Writes a whole 1-D variable: start 0, count values.size() (extends an unlimited
  /// dimension). Nothing is written for an empty vector.
  void putVar(int var_id, const std::vector<double>& values, std::size_t start = 0);
  void putVar(int var_id, const std::vector<int>& values, std::size_t start = 0);
  void putVar(int var_id, const std::vector<long long>& values, std::size_t start = 0);
  void putVar(int var_id, const std::vector<signed char>& values, std::size_t start = 0);
  void putVar(int var_id, const std::vector<std::string>& values,
              std::size_t start = 0);  // NC_STRING variable
  /// Writes a whole 2-D variable of shape [n_outer][n_inner] from row-major `values`.
  void putVar2D(int var_id, std::size_t n_outer, std::size_t n_inner,
                const std::vector<double>& values);

  /// Closes the file (nc_close), reporting errors. Further use is an error.
  void close();

 private:
  NetcdfFile(std::string path, int ncid) : path_(std::move(path)), ncid_(ncid) {}
  void check(int status, const std::string& call) const;
  std::string varCall(const char* call, int var_id) const;
  void requireOpen() const;

  std::string path_;
  int ncid_ = -1;
  std::vector<std::string> var_names_;  // indexed by var id, for error messages
};

/// Writes a file atomically: the data go to tempPath() = "<final>.tmp-<pid>", commit() renames
/// it to finalPath(); without a successful commit() the destructor removes the temporary.
class AtomicOutput {
 public:
  /// Creates the parent directory of `final_path` if missing. Throws std::invalid_argument
  /// for an empty path and std::runtime_error if the directory cannot be created.
  explicit AtomicOutput(std::string final_path);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();

  const std::string& finalPath() const { return final_path_; }
  const std::string& tempPath() const { return temp_path_; }

  /// Renames the temporary onto the final path (replacing it). Throws std::runtime_error on
  /// failure; the temporary is then removed.
  void commit();

 private:
  void removeTemporary() noexcept;

  DeferInterrupts defer_;  // a signal while writing waits until the file is complete or removed
  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
};

}  // namespace dustflow
