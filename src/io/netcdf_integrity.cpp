// Whether a netCDF input is whole (include/dustflow/io/netcdf_integrity.h). The netCDF-3 header
// layout is that of the netCDF "Classic Format Specification" (big-endian; CDF-5 widens counts
// to 8 bytes); the HDF5 superblock that of the HDF5 "File Format Specification" (versions 0-3).
// The content digest reads the dataset through the netCDF library, in its canonical order.
#include "dustflow/io/netcdf_integrity.h"

#include <netcdf.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dustflow/core/fnv1a.h"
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
  /// The element count of a list with tag `expected` (0 for ABSENT). More elements than the
  /// bytes left could hold (4 at least each) is a header that runs past the end of the file,
  /// refused before the library allocates room for them.
  std::uint64_t list(std::uint32_t expected) {
    const std::uint32_t t = tag();
    const std::uint64_t n = count();
    if (t != expected && !(t == 0 && n == 0)) throw HeaderUnknown{};
    requireRoom(n, 4);
    return n;
  }
  /// Throws HeaderCut unless `n` items of `each` bytes fit in the bytes left.
  void requireRoom(std::uint64_t n, std::uint64_t each) const {
    if (n > (b_.size() - pos_) / each) throw HeaderCut{};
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
    c.requireRoom(nd, 4);  // the dimension ids, before the library allocates them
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

// --- content digest ---------------------------------------------------------------------------

namespace dustflow {
namespace {

constexpr std::size_t kDigestBlockValues = std::size_t(1) << 20;  // values read at once

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// The FNV-1a 64 digest being built, fed in the canonical encoding.
class DigestStream {
 public:
  void bytes(const void* p, std::size_t n) { h_ = fnv1a64Update(h_, p, n); }
  void count(std::uint64_t v) {
    unsigned char b[8];
    for (int k = 0; k < 8; ++k) b[k] = static_cast<unsigned char>(v >> (8 * k));
    bytes(b, 8);
  }
  void text(const std::string& s) {
    count(s.size());
    bytes(s.data(), s.size());
  }
  /// `n` values of `each` bytes in host order, fed little-endian.
  void values(const unsigned char* p, std::size_t n, std::size_t each) {
    if (each <= 1 || little_) return bytes(p, n * each);
    unsigned char v[8];
    for (std::size_t k = 0; k < n; ++k, p += each) {
      for (std::size_t b = 0; b < each; ++b) v[b] = p[each - 1 - b];
      bytes(v, each);
    }
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = kFnv1a64Basis;
  bool little_ = hostIsLittleEndian();
};

void require(int status, const std::string& call) {
  if (status != NC_NOERR)
    throw std::runtime_error("netCDF: " + call + " failed: " + std::string(nc_strerror(status)));
}

/// Bytes of one value of an atomic type (NC_BYTE .. NC_UINT64); 0 for NC_STRING and user types.
std::size_t atomicBytes(nc_type type) {
  static const std::size_t bytes[] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
  return type >= NC_BYTE && type <= NC_UINT64 ? bytes[type] : 0;
}

/// `n` NC_STRING values from `text`, each a length and its bytes (freed here).
void feedStrings(DigestStream& d, std::vector<char*>& text) {
  for (char* s : text) d.text(s ? std::string(s) : std::string());
  nc_free_string(text.size(), text.data());
}

std::vector<std::string> attributeNames(int ncid, int var) {
  int n = 0;
  require(var == NC_GLOBAL ? nc_inq_natts(ncid, &n) : nc_inq_varnatts(ncid, var, &n),
          "nc_inq_natts");
  std::vector<std::string> names;
  for (int a = 0; a < n; ++a) {
    char name[NC_MAX_NAME + 1] = {0};
    require(nc_inq_attname(ncid, var, a, name), "nc_inq_attname");
    if (var != NC_GLOBAL || std::string(name) != kContentDigestAttribute) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The attributes of `var` (or NC_GLOBAL): count, then each name, type, count and values.
void feedAttributes(DigestStream& d, int ncid, int var) {
  const std::vector<std::string> names = attributeNames(ncid, var);
  d.count(names.size());
  for (const std::string& name : names) {
    nc_type type = NC_NAT;
    std::size_t n = 0;
    require(nc_inq_att(ncid, var, name.c_str(), &type, &n), "nc_inq_att " + name);
    d.text(name);
    d.count(static_cast<std::uint64_t>(type));
    d.count(n);
    if (n == 0) continue;
    if (type == NC_STRING) {
      std::vector<char*> text(n, nullptr);
      require(nc_get_att_string(ncid, var, name.c_str(), text.data()), "nc_get_att " + name);
      feedStrings(d, text);
    } else if (const std::size_t each = atomicBytes(type); each > 0) {
      std::vector<unsigned char> raw(n * each);
      require(nc_get_att(ncid, var, name.c_str(), raw.data()), "nc_get_att " + name);
      d.values(raw.data(), n, each);
    }  // a user-defined type: its name, type id and count only
  }
}

std::vector<std::string> variableNames(int ncid) {
  int n = 0;
  require(nc_inq_nvars(ncid, &n), "nc_inq_nvars");
  std::vector<std::string> names;
  for (int v = 0; v < n; ++v) {
    char name[NC_MAX_NAME + 1] = {0};
    require(nc_inq_varname(ncid, v, name), "nc_inq_varname");
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The dimensions of the root group sorted by name: count, then each name and length.
void feedDimensions(DigestStream& d, int ncid) {
  int n = 0;
  require(nc_inq_ndims(ncid, &n), "nc_inq_ndims");
  std::vector<std::pair<std::string, std::size_t>> dims;
  std::vector<int> ids(static_cast<std::size_t>(std::max(n, 0)));
  require(nc_inq_dimids(ncid, &n, ids.data(), 0), "nc_inq_dimids");
  for (int id : ids) {
    char name[NC_MAX_NAME + 1] = {0};
    std::size_t len = 0;
    require(nc_inq_dim(ncid, id, name, &len), "nc_inq_dim");
    dims.emplace_back(name, len);
  }
  std::sort(dims.begin(), dims.end());
  d.count(dims.size());
  for (const auto& [name, len] : dims) {
    d.text(name);
    d.count(len);
  }
}

/// One block of `n` values of `var` from `start` with `count` (nullptr: the whole variable).
void feedBlock(DigestStream& d, int ncid, int var, nc_type type, const std::size_t* start,
               const std::size_t* count, std::size_t n) {
  if (type == NC_STRING) {
    std::vector<char*> text(n, nullptr);
    require(start ? nc_get_vara_string(ncid, var, start, count, text.data())
                  : nc_get_var_string(ncid, var, text.data()),
            "nc_get_var_string");
    return feedStrings(d, text);
  }
  const std::size_t each = atomicBytes(type);
  if (each == 0) return;  // not an atomic type: its name and shape only
  std::vector<unsigned char> raw(n * each);
  require(
      start ? nc_get_vara(ncid, var, start, count, raw.data()) : nc_get_var(ncid, var, raw.data()),
      "nc_get_var");
  d.values(raw.data(), n, each);
}

/// The values of `var` with dimension lengths `len` in index order, read in blocks of at most
/// kDigestBlockValues values: the innermost dimensions whole, the next one in pieces.
void feedValues(DigestStream& d, int ncid, int var, nc_type type,
                const std::vector<std::size_t>& len) {
  if (type > NC_STRING) return;  // a user-defined type: not a field dustflow writes
  for (std::size_t l : len)
    if (l == 0) return;
  std::size_t k = len.size(), inner = 1;  // dimensions k.. are read whole: `inner` values
  while (k > 0 && len[k - 1] <= kDigestBlockValues / inner) inner *= len[--k];
  if (k == 0) return feedBlock(d, ncid, var, type, nullptr, nullptr, inner);
  const std::size_t split = k - 1, step = std::max<std::size_t>(1, kDigestBlockValues / inner);
  std::vector<std::size_t> start(len.size(), 0), count(len);
  for (std::size_t i = 0; i < split; ++i) count[i] = 1;
  while (true) {
    count[split] = std::min(step, len[split] - start[split]);
    feedBlock(d, ncid, var, type, start.data(), count.data(), count[split] * inner);
    start[split] += count[split];
    std::size_t i = split;  // the odometer over the dimensions up to `split`
    while (start[i] >= len[i]) {
      if (i == 0) return;
      start[i] = 0;
      ++start[--i];
    }
  }
}

/// One variable: name, type, dimension names and lengths, attributes, values.
void feedVariable(DigestStream& d, int ncid, const std::string& name) {
  int var = 0, nd = 0, dims[NC_MAX_VAR_DIMS];
  nc_type type = NC_NAT;
  require(nc_inq_varid(ncid, name.c_str(), &var), "nc_inq_varid " + name);
  require(nc_inq_var(ncid, var, nullptr, &type, &nd, dims, nullptr), "nc_inq_var " + name);
  d.text(name);
  d.count(static_cast<std::uint64_t>(type));
  d.count(static_cast<std::uint64_t>(nd));
  std::vector<std::size_t> len(static_cast<std::size_t>(nd));
  for (int k = 0; k < nd; ++k) {
    char dim[NC_MAX_NAME + 1] = {0};
    require(nc_inq_dim(ncid, dims[k], dim, &len[k]), "nc_inq_dim");
    d.text(dim);
    d.count(len[k]);
  }
  feedAttributes(d, ncid, var);
  feedValues(d, ncid, var, type, len);
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// The recorded digest as text, or what the attribute holds instead.
std::string recordedDigest(int ncid, nc_type type, std::size_t n) {
  if (type != NC_CHAR || n > 64)
    return "an attribute of netCDF type " + std::to_string(type) + " with " + std::to_string(n) +
           " values, not 16 hex digits";
  std::string text(n, '\0');
  if (n > 0)
    require(nc_get_att_text(ncid, NC_GLOBAL, kContentDigestAttribute, text.data()),
            "nc_get_att_text");
  return "'" + text + "'";
}

}  // namespace

std::string netcdfContentDigest(int ncid) {
  const NetcdfLock lock;
  DigestStream d;
  d.text("dustflow content digest 1");
  feedDimensions(d, ncid);
  const std::vector<std::string> names = variableNames(ncid);
  d.count(names.size());
  for (const std::string& name : names) feedVariable(d, ncid, name);
  feedAttributes(d, ncid, NC_GLOBAL);
  return hex16(d.value());
}

void checkNetcdfDigest(const std::string& path, int ncid) {
  const NetcdfLock lock;
  nc_type type = NC_NAT;
  std::size_t n = 0;
  if (nc_inq_att(ncid, NC_GLOBAL, kContentDigestAttribute, &type, &n) != NC_NOERR) return;
  const std::string tail =
      "; expected the file as dustflow wrote it (copy it again, or write it "
      "again with dustflow radfield)";
  std::string recorded, actual;
  try {
    recorded = recordedDigest(ncid, type, n);
    actual = netcdfContentDigest(ncid);
  } catch (const std::runtime_error& e) {
    throw InputError(path + ": damaged: its content cannot be read for its digest (" + e.what() +
                     ")" + tail);
  }
  if (recorded == "'" + actual + "'") return;
  throw InputError(path + ": damaged: its content digest is " + actual + ", the file records " +
                   recorded + tail);
}

}  // namespace dustflow
