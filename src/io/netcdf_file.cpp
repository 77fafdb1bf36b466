#include <algorithm>
#include "dustflow/io/netcdf_file.h"
#include "dustflow/io/netcdf_lock.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace dustflow {

void checkNetcdf(int status, const std::string& call, const std::string& path) {
  if (status == NC_NOERR) return;
  throw std::runtime_error("netCDF: " + call + " failed for '" + path +
                           "': " + nc_strerror(status));
}

std::recursive_mutex& netcdfMutex() {
  static std::recursive_mutex m;
  return m;
}

// --- NetcdfFile -------------------------------------------------------------------------------

NetcdfFile NetcdfFile::create(const std::string& path) {
  const NetcdfLock lock;
  int ncid = -1;
  checkNetcdf(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid), "nc_create", path);
  return NetcdfFile(path, ncid);
}

NetcdfFile::NetcdfFile(NetcdfFile&& other) noexcept
    : path_(std::move(other.path_)),
      ncid_(std::exchange(other.ncid_, -1)),
      var_names_(std::move(other.var_names_)) {}

NetcdfFile& NetcdfFile::operator=(NetcdfFile&& other) noexcept {
  const NetcdfLock lock;
  if (this != &other) {
    if (ncid_ >= 0) nc_close(ncid_);
    path_ = std::move(other.path_);
    ncid_ = std::exchange(other.ncid_, -1);
    var_names_ = std::move(other.var_names_);
  }
  return *this;
}

namespace {
// Files on which a netCDF call failed. After a failed write (disk full, file-size limit),
// netCDF 4.9 / HDF5 1.10 cannot close or abort the file safely: nc_close and nc_abort crash
// (or leave HDF5 state that crashes its exit handler). Such a file is left to HDF5's own
// clean-up at exit; the AtomicOutput owning it removes the temporary by name.
std::mutex g_failed_mutex;
std::set<int> g_failed_ids;
bool hasFailed(int ncid) {
  std::lock_guard<std::mutex> lock(g_failed_mutex);
  return g_failed_ids.count(ncid) > 0;
}
}  // namespace

NetcdfFile::~NetcdfFile() {
  const NetcdfLock lock;
  // Still open: an error is being handled (close() was not reached).
  if (ncid_ >= 0 && !hasFailed(ncid_)) nc_close(ncid_);
}

void NetcdfFile::check(int status, const std::string& call) const {
  if (status != NC_NOERR && ncid_ >= 0) {
    std::lock_guard<std::mutex> lock(g_failed_mutex);
    g_failed_ids.insert(ncid_);
  }
  checkNetcdf(status, call, path_);
}

std::string NetcdfFile::varCall(const char* call, int var_id) const {
  const bool known = var_id >= 0 && static_cast<std::size_t>(var_id) < var_names_.size();
  return std::string(call) + "(" + (known ? var_names_[var_id] : std::to_string(var_id)) + ")";
}

void NetcdfFile::requireOpen() const {
  if (ncid_ < 0) throw std::logic_error("NetcdfFile: '" + path_ + "' is not open");
}

int NetcdfFile::defineDim(const std::string& name, std::size_t length) {
  const NetcdfLock lock;
  requireOpen();
  int dim_id = -1;
  check(nc_def_dim(ncid_, name.c_str(), length == 0 ? NC_UNLIMITED : length, &dim_id),
        "nc_def_dim(" + name + ")");
  return dim_id;
}

int NetcdfFile::defineVar(const std::string& name, nc_type type, const std::vector<int>& dim_ids) {
  const NetcdfLock lock;
  requireOpen();
  int var_id = -1;
  check(nc_def_var(ncid_, name.c_str(), type, static_cast<int>(dim_ids.size()),
                   dim_ids.empty() ? nullptr : dim_ids.data(), &var_id),
        "nc_def_var(" + name + ")");
  if (static_cast<std::size_t>(var_id) >= var_names_.size()) var_names_.resize(var_id + 1);
  var_names_[var_id] = name;
  return var_id;
}

void NetcdfFile::defineDeflate(int var_id, int level) {
  const NetcdfLock lock;
  requireOpen();
  check(nc_def_var_deflate(ncid_, var_id, /*shuffle=*/1, /*deflate=*/1, level),
        varCall("nc_def_var_deflate", var_id));
  // Bounded memory for long files: 1-D variables in chunks of at most 64 Ki values, and a
  // 1 MiB chunk cache per variable (the default cache per variable made a 100 000-grain
  // file cost ~1 GB of memory while writing).
  int ndims = 0;
  check(nc_inq_varndims(ncid_, var_id, &ndims), varCall("nc_inq_varndims", var_id));
  if (ndims == 1) {
    int dim = 0;
    std::size_t length = 0;
    check(nc_inq_vardimid(ncid_, var_id, &dim), varCall("nc_inq_vardimid", var_id));
    check(nc_inq_dimlen(ncid_, dim, &length), "nc_inq_dimlen");
    const std::size_t chunk = std::max<std::size_t>(1, std::min<std::size_t>(length, 65536));
    check(nc_def_var_chunking(ncid_, var_id, NC_CHUNKED, &chunk),
          varCall("nc_def_var_chunking", var_id));
  }
  check(nc_set_var_chunk_cache(ncid_, var_id, 1 << 20, 521, 0.75f),
        varCall("nc_set_var_chunk_cache", var_id));
}

void NetcdfFile::putTextAttribute(int var_id, const std::string& name, const std::string& value) {
  const NetcdfLock lock;
  requireOpen();
  check(nc_put_att_text(ncid_, var_id, name.c_str(), value.size(), value.c_str()),
        varCall("nc_put_att_text", var_id) + " " + name);
}

void NetcdfFile::putDoubleAttribute(int var_id, const std::string& name, double value) {
  const NetcdfLock lock;
  requireOpen();
  check(nc_put_att_double(ncid_, var_id, name.c_str(), NC_DOUBLE, 1, &value),
        varCall("nc_put_att_double", var_id) + " " + name);
}

void NetcdfFile::putIntAttribute(int var_id, const std::string& name,
                                 const std::vector<int>& values) {
  const NetcdfLock lock;
  requireOpen();
  check(nc_put_att_int(ncid_, var_id, name.c_str(), NC_INT, values.size(), values.data()),
        varCall("nc_put_att_int", var_id) + " " + name);
}

void NetcdfFile::putByteAttribute(int var_id, const std::string& name,
                                  const std::vector<signed char>& values) {
  const NetcdfLock lock;
  requireOpen();
  check(nc_put_att_schar(ncid_, var_id, name.c_str(), NC_BYTE, values.size(), values.data()),
        varCall("nc_put_att_schar", var_id) + " " + name);
}

void NetcdfFile::endDefine() {
  const NetcdfLock lock;
  requireOpen();
  check(nc_enddef(ncid_), "nc_enddef");
}

void NetcdfFile::putVar(int var_id, const std::vector<double>& values, std::size_t start) {
  const NetcdfLock lock;
  requireOpen();
  if (values.empty()) return;
  const std::size_t count = values.size();
  check(nc_put_vara_double(ncid_, var_id, &start, &count, values.data()),
        varCall("nc_put_vara_double", var_id));
}

void NetcdfFile::putVar(int var_id, const std::vector<int>& values, std::size_t start) {
  const NetcdfLock lock;
  requireOpen();
  if (values.empty()) return;
  const std::size_t count = values.size();
  check(nc_put_vara_int(ncid_, var_id, &start, &count, values.data()),
        varCall("nc_put_vara_int", var_id));
}

void NetcdfFile::putVar(int var_id, const std::vector<long long>& values, std::size_t start) {
  const NetcdfLock lock;
  requireOpen();
  if (values.empty()) return;
  const std::size_t count = values.size();
  check(nc_put_vara_longlong(ncid_, var_id, &start, &count, values.data()),
        varCall("nc_put_vara_longlong", var_id));
}

void NetcdfFile::putVar(int var_id, const std::vector<signed char>& values, std::size_t start) {
  const NetcdfLock lock;
  requireOpen();
  if (values.empty()) return;
  const std::size_t count = values.size();
  check(nc_put_vara_schar(ncid_, var_id, &start, &count, values.data()),
        varCall("nc_put_vara_schar", var_id));
}

void NetcdfFile::putVar(int var_id, const std::vector<std::string>& values, std::size_t start) {
  const NetcdfLock lock;
  requireOpen();
  if (values.empty()) return;
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const std::string& s : values) pointers.push_back(s.c_str());
  const std::size_t count = values.size();
  check(nc_put_vara_string(ncid_, var_id, &start, &count, pointers.data()),
        varCall("nc_put_vara_string", var_id));
}

void NetcdfFile::putVar2D(int var_id, std::size_t n_outer, std::size_t n_inner,
                          const std::vector<double>& values) {
  const NetcdfLock lock;
  requireOpen();
  if (values.size() != n_outer * n_inner) {
    throw std::invalid_argument("NetcdfFile::putVar2D: " + varCall("", var_id) + " has " +
                                std::to_string(values.size()) + " values, expected " +
                                std::to_string(n_outer * n_inner));
  }
  if (values.empty()) return;
  const std::size_t start[2] = {0, 0};
  const std::size_t count[2] = {n_outer, n_inner};
  check(nc_put_vara_double(ncid_, var_id, start, count, values.data()),
        varCall("nc_put_vara_double", var_id));
}

void NetcdfFile::close() {
  const NetcdfLock lock;
  requireOpen();
  const int status = nc_close(ncid_);
  ncid_ = -1;  // the id is invalid after nc_close, even when it failed
  check(status, "nc_close");
}

// --- AtomicOutput -----------------------------------------------------------------------------

AtomicOutput::AtomicOutput(std::string final_path) : final_path_(std::move(final_path)) {
  if (final_path_.empty()) throw std::invalid_argument("AtomicOutput: empty output path");
  temp_path_ = final_path_ + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  const std::filesystem::path parent = std::filesystem::path(final_path_).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    throw std::runtime_error("cannot create directory '" + parent.string() + "' for output '" +
                             final_path_ + "': " + ec.message());
  }
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) removeTemporary();
}

void AtomicOutput::removeTemporary() noexcept {
  std::error_code ec;
  std::filesystem::remove(temp_path_, ec);  // nothing to report from cleanup
}

void AtomicOutput::commit() {
  if (committed_) return;
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    removeTemporary();
    throw std::runtime_error("cannot rename '" + temp_path_ + "' to '" + final_path_ +
                             "': " + reason);
  }
  committed_ = true;
}

}  // namespace dustflow
