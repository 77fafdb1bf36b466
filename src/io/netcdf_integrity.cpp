// Whether a netCDF input is whole (include/dustflow/io/netcdf_integrity.h). The netCDF-3 header
// layout is that of the netCDF "Classic Format Specification" (big-endian; CDF-5 widens counts
// to 8 bytes); the HDF5 superblock that of the HDF5 "File Format Specification" (versions 0-3).
#include "dustflow/io/netcdf_integrity.h"

#include <netcdf.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "dustflow/core/input_error.h"
#include "dustflow/io/netcdf_lock.h"

namespace dustflow {
namespace {

constexpr std::uint64_t kMaxHeaderBytes = 64ull << 20;  // read at most this much of a header
constexpr std::uint32_t kDimensionTag = 0x0A, kVariableTag = 0x0B, kAttributeTag = 0x0C;

/// The header runs past the bytes read: cut short when those were the whole file.
struct HeaderCut {};
/// Not a header this reader understands: left to the netCDF library to report.
struct HeaderUnknown {};

std::uint64_t pad4(std::uint64_t n) { return (n + 3) / 4 * 4; }

/// Bytes of one value of netCDF-3 external type `type` (NC_BYTE .. NC_UINT64).
std::uint64_t typeBytes(std::uint32_t type) {
  static const std::uint64_t bytes[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
  if (type == 0 || type >= sizeof bytes / sizeof bytes[0]) throw HeaderUnknown{};
  return bytes[type];
}

class HeaderCursor {
 public:
  HeaderCursor(const std::string& bytes, char version)
      : b_(bytes), wide_(version == 5), offset64_(version != 1) {}
  std::uint64_t word(std::size_t n) {
    if (n > b_.size() - pos_) throw HeaderCut{};
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < n; ++k) v = v << 8 | static_cast<unsigned char>(b_[pos_ + k]);
    pos_ += n;
    return v;
  }
  std::uint32_t tag() { return static_cast<std::uint32_t>(word(4)); }
  std::uint64_t count() { return word(wide_ ? 8 : 4); }  // nelems, lengths, dim ids, vsize
  std::uint64_t offset() { return word(offset64_ ? 8 : 4); }
  void skip(std::uint64_t n) {
    if (n > b_.size() - pos_) throw HeaderCut{};
    pos_ += n;
  }
  std::string name() {
    const std::uint64_t n = count();
    if (n > b_.size() - pos_) throw HeaderCut{};
    std::string s = b_.substr(pos_, n);
    skip(pad4(n));
    return s;
  }
  /// The element count of a list with tag `expected` (0 for ABSENT).
  std::uint64_t list(std::uint32_t expected) {
    const std::uint32_t t = tag();
    const std::uint64_t n = count();
    if (t != expected && !(t == 0 && n == 0)) throw HeaderUnknown{};
    return n;
  }
  void attributes() {
    for (std::uint64_t a = list(kAttributeTag); a > 0; --a) {
      name();
      const std::uint64_t each = typeBytes(tag());
      const std::uint64_t n = count();
      if (n > b_.size()) throw HeaderCut{};
      skip(pad4(n * each));
    }
  }

 private:
  const std::string& b_;
  std::size_t pos_ = 4;  // after the magic number
  bool wide_, offset64_;
};

struct Var3 {
  std::string name;
  bool record = false;
  std::uint64_t begin = 0, bytes = 0;  // bytes of the whole variable, or of one record
};

/// The variables of a netCDF-3 header, with where their data begin; `numrecs` the record count.
std::vector<Var3> readHeader3(const std::string& bytes, std::uint64_t& numrecs) {
  HeaderCursor c(bytes, bytes[3]);
  numrecs = c.count();
  std::vector<std::uint64_t> dims;
  for (std::uint64_t d = c.list(kDimensionTag); d > 0; --d) {
    c.name();
    dims.push_back(c.count());  // 0: the record dimension
  }
  c.attributes();
  std::vector<Var3> vars;
  for (std::uint64_t v = c.list(kVariableTag); v > 0; --v) {
    Var3 var;
    var.name = c.name();
    std::uint64_t values = 1;
    const std::uint64_t nd = c.count();
    for (std::uint64_t k = 0; k < nd; ++k) {
      const std::uint64_t id = c.count();
      if (id >= dims.size()) throw HeaderUnknown{};
      if (k == 0 && dims[id] == 0) var.record = true;
      else values *= dims[id];
    }
    c.attributes();
    var.bytes = values * typeBytes(c.tag());
    c.count();  // vsize: recomputed above, as the library does
    var.begin = c.offset();
    vars.push_back(var);
  }
  return vars;
}

/// Where the data of a netCDF-3 file end, and the variable that ends last.
std::string truncation3(const std::string& bytes, std::uint64_t file_bytes) {
  std::uint64_t numrecs = 0;
  const std::vector<Var3> vars = readHeader3(bytes, numrecs);
  std::uint64_t record_bytes = 0, records = 0;
  for (const Var3& v : vars)
    if (v.record) record_bytes += pad4(v.bytes), ++records;
  if (records == 1)
    for (const Var3& v : vars)
      if (v.record) record_bytes = v.bytes;  // a lone record variable is not padded
  const bool streaming = numrecs == 0xFFFFFFFFull || numrecs == ~0ull;
  for (const Var3& v : vars) {
    if (v.record && (streaming || numrecs == 0)) continue;
    const std::uint64_t end =
        v.record ? v.begin + (numrecs - 1) * record_bytes + v.bytes : v.begin + v.bytes;
    if (end > file_bytes)
      return "truncated: variable '" + v.name + "' ends at byte " + std::to_string(end) +
             ", the file has " + std::to_string(file_bytes) + " bytes";
  }
  return "";
}

std::uint64_t littleEndian(const std::string& b, std::size_t at, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t k = n; k > 0; --k) v = v << 8 | static_cast<unsigned char>(b[at + k - 1]);
  return v;
}

/// The end of file that an HDF5 superblock at offset 0 records, against the file's size.
std::string truncationHdf5(const std::string& b, std::uint64_t file_bytes) {
  const int version = static_cast<unsigned char>(b.at(8));
  const std::size_t size_at = version >= 2 ? 9 : 13;          // "size of offsets"
  const std::size_t addresses = version >= 2 ? 12 : (version == 1 ? 28 : 24);
  if (version > 3 || b.size() <= size_at) return "";
  const std::size_t o = static_cast<unsigned char>(b[size_at]);
  if (o != 4 && o != 8) return "";
  if (b.size() < addresses + 3 * o) return "truncated: the HDF5 superblock is cut short";
  const std::uint64_t base = littleEndian(b, addresses, o);
  const std::uint64_t eof = littleEndian(b, addresses + 2 * o, o);
  if (base + eof <= file_bytes) return "";
  return "truncated: its HDF5 superblock records " + std::to_string(base + eof) +
         " bytes, the file has " + std::to_string(file_bytes);
}

}  // namespace

std::string netcdfTruncation(const std::string& path) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return "";
  std::ifstream in(path, std::ios::binary);
  std::string b(static_cast<std::size_t>(std::min(size, kMaxHeaderBytes)), '\0');
  in.read(b.data(), static_cast<std::streamsize>(b.size()));
  b.resize(static_cast<std::size_t>(in.gcount()));
  if (b.size() >= 4 && b.compare(0, 3, "CDF") == 0 && (b[3] == 1 || b[3] == 2 || b[3] == 5)) {
    try {
      return truncation3(b, size);
    } catch (const HeaderCut&) {
      return b.size() == size ? "truncated: the header is cut short at byte " + std::to_string(size)
                              : "";
    } catch (const HeaderUnknown&) {
      return "";
    }
  }
  if (b.size() >= 9 && b.compare(0, 8, "\x89HDF\r\n\x1a\n") == 0) return truncationHdf5(b, size);
  return "";
}

namespace {

/// Reads the last value of variable `var`; NC_NOERR for an empty or non-atomic variable.
int readLastValue(int ncid, int var, std::string& name) {
  char buf[NC_MAX_NAME + 1] = {0};
  nc_type type = NC_NAT;
  int nd = 0, dims[NC_MAX_VAR_DIMS];
  if (int st = nc_inq_var(ncid, var, buf, &type, &nd, dims, nullptr); st != NC_NOERR) return st;
  name = buf;
  std::size_t index[NC_MAX_VAR_DIMS];
  for (int k = 0; k < nd; ++k) {
    std::size_t len = 0;
    if (int st = nc_inq_dimlen(ncid, dims[k], &len); st != NC_NOERR) return st;
    if (len == 0) return NC_NOERR;
    index[k] = len - 1;
  }
  if (type == NC_STRING) {
    char* text = nullptr;
    const int st = nc_get_var1_string(ncid, var, index, &text);
    if (st == NC_NOERR) nc_free_string(1, &text);
    return st;
  }
  if (type > NC_STRING) return NC_NOERR;  // a user-defined type: not a field dustflow reads
  alignas(8) unsigned char value[8];
  return nc_get_var1(ncid, var, index, value);
}

}  // namespace

void checkNetcdfWhole(const std::string& path, int ncid) {
  const NetcdfLock lock;
  const std::string cut = netcdfTruncation(path);
  if (!cut.empty())
    throw InputError(path + ": " + cut + "; expected the whole file (was it copied in full?)");
  int format = 0, nvars = 0;
  if (nc_inq_format(ncid, &format) != NC_NOERR) return;
  if (format != NC_FORMAT_NETCDF4 && format != NC_FORMAT_NETCDF4_CLASSIC) return;
  if (nc_inq_nvars(ncid, &nvars) != NC_NOERR) return;
  for (int v = 0; v < nvars; ++v) {
    std::string name = std::to_string(v);
    const int st = readLastValue(ncid, v, name);
    if (st != NC_NOERR)
      throw InputError(path + ": truncated or damaged: the last value of variable '" + name +
                       "' cannot be read (" + nc_strerror(st) + "); expected the whole file");
  }
}

}  // namespace dustflow
