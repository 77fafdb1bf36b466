// PLUTO binary dumps (.dbl float64, .flt float32), single_file / multiple_files, either
// endianness (docs/ttau_wind.md "Reading MHD output").
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "dustflow/core/input_error.h"
#include "dustflow/io/pluto_reader.h"
#include "dustflow/io/byte_order.h"

namespace dustflow {
namespace {

std::string fourDigits(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d", index);
  return buf;
}

const char* extension(PlutoPrecision p) { return p == PlutoPrecision::Double ? "dbl" : "flt"; }
std::size_t wordSize(PlutoPrecision p) { return p == PlutoPrecision::Double ? 8 : 4; }

/// Decodes `count` words starting at `bytes` into doubles, swapping bytes when the file's
/// endianness differs from the host's.
void decode(const char* bytes, std::size_t count, PlutoPrecision p, bool swap, double* out) {
  const std::size_t w = wordSize(p);
  char word[8];
  for (std::size_t i = 0; i < count; ++i) {
    std::memcpy(word, bytes + i * w, w);
    if (swap) std::reverse(word, word + w);
    if (p == PlutoPrecision::Double) {
      double v;
      std::memcpy(&v, word, 8);
      out[i] = v;
    } else {
      float v;
      std::memcpy(&v, word, 4);
      out[i] = v;
    }
  }
}

std::vector<char> readWhole(const std::string& path, std::size_t expected_bytes,
                            const std::string& layout) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path + ": dump file not found (listed in the dump list)");
  const auto size = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  if (ec) throw InputError(path + ": cannot determine the file size");
  if (size != expected_bytes) {
    throw InputError(path + ": " + (size < expected_bytes ? "truncated dump" : "size mismatch") +
                     ": " + std::to_string(size) + " bytes, expected " +
                     std::to_string(expected_bytes) + " (" + layout + ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<char> buf(size);
  if (!in.read(buf.data(), static_cast<std::streamsize>(size)))
    throw InputError(path + ": read error");
  return buf;
}

/// NaN or Inf in a dump is bad input: names the file, the variable and the cell (x1, x2, x3).
void checkFiniteDump(const std::vector<double>& v, const PlutoGrid& grid, const std::string& path,
                     const std::string& variable) {
  for (std::size_t c = 0; c < v.size(); ++c) {
    if (std::isfinite(v[c])) continue;
    const std::size_t n1 = grid.x[0].size(), n2 = grid.x[1].size();
    char buf[160];
    std::snprintf(buf, sizeof buf, "non-finite value %g of variable '%s' at cell (%zu, %zu, %zu)",
                  v[c], variable.c_str(), c % n1 + 1, c / n1 % n2 + 1, c / (n1 * n2) + 1);
    throw InputError(path + ": " + buf + "; expected finite numbers");
  }
}

}  // namespace

PlutoSeries PlutoSeries::open(const std::string& directory, const std::string& format) {
  namespace fs = std::filesystem;
  std::error_code ec;  // a symbolic-link loop or a name too long: the reason, not an exception
  if (!fs::is_directory(directory, ec))
    throw InputError(directory + ": " + (ec ? ec.message() : std::string("not a directory")) +
                     " (expected a PLUTO output folder)");
  if (fs::exists(directory + "/" + kIncompleteSeriesMarker, ec))
    throw InputError(directory + ": an incomplete series (" + directory + "/" +
                     kIncompleteSeriesMarker +
                     " is present: its writer was interrupted or failed); expected a complete "
                     "series: write it again with dustflow make-wind");
  PlutoSeries s;
  s.directory_ = directory;
  s.grid_ = readPlutoGrid(directory + "/grid.out");
  PlutoPrecision precision;
  if (format == "dbl") {
    precision = PlutoPrecision::Double;
  } else if (format == "flt") {
    precision = PlutoPrecision::Single;
  } else if (format == "auto") {
    if (fs::exists(directory + "/dbl.out", ec)) {
      precision = PlutoPrecision::Double;
    } else if (fs::exists(directory + "/flt.out", ec)) {
      precision = PlutoPrecision::Single;
    } else {
      throw InputError(directory + ": neither dbl.out nor flt.out found");
    }
  } else {
    throw InputError("PLUTO format '" + format + "': expected \"dbl\", \"flt\" or \"auto\"");
  }
  s.list_ = readPlutoOutputList(directory + "/" + extension(precision) + ".out", precision);
  return s;
}

std::string PlutoSeries::dumpPath(std::size_t k, const std::string& variable) const {
  const PlutoDumpEntry& e = list_.dumps.at(k);
  std::string name = "data." + fourDigits(e.index) + ".";
  if (e.multiple_files) name += variable + ".";
  return directory_ + "/" + name + extension(list_.precision);
}

bool PlutoSeries::dumpExists(std::size_t k) const {
  const PlutoDumpEntry& e = list_.dumps.at(k);
  if (!e.multiple_files) return std::filesystem::exists(dumpPath(k, ""));
  for (const auto& v : e.variables)
    if (!std::filesystem::exists(dumpPath(k, v))) return false;
  return true;
}

std::vector<std::vector<double>> PlutoSeries::read(std::size_t k,
                                                   const std::vector<std::string>& names) const {
  if (k >= list_.dumps.size())
    throw InputError(list_.path + ": no dump number " + std::to_string(k) + " in the list");
  const PlutoDumpEntry& e = list_.dumps[k];
  const std::size_t n = grid_.cells(), w = wordSize(list_.precision);
  const bool swap = e.big_endian != hostIsBigEndian();
  std::vector<std::size_t> slots;
  for (const auto& name : names) {
    const auto it = std::find(e.variables.begin(), e.variables.end(), name);
    if (it == e.variables.end()) {
      std::string have;
      for (const auto& v : e.variables) have += (have.empty() ? "" : " ") + v;
      throw InputError(list_.path + ":" + std::to_string(e.line) + ": variable '" + name +
                       "' is not in dump " + std::to_string(e.index) + " (it has: " + have + ")");
    }
    slots.push_back(static_cast<std::size_t>(it - e.variables.begin()));
  }
  const std::string cells =
      std::to_string(grid_.x[0].size()) + " x " + std::to_string(grid_.x[1].size()) + " x " +
      std::to_string(grid_.x[2].size()) + " cells of grid.out x " + std::to_string(w) + " bytes";
  for (const auto& name : e.multiple_files ? names : std::vector<std::string>{""}) {
    const std::string path = dumpPath(k, name);
    if (!std::filesystem::exists(path)) {
      throw InputError(list_.path + ":" + std::to_string(e.line) + ": dump " +
                       std::to_string(e.index) + " (t = " + std::to_string(e.time) +
                       ") is listed but its file " + path + " does not exist");
    }
  }
  std::vector<std::vector<double>> out(names.size(), std::vector<double>(n));
  if (!e.multiple_files) {
    const std::string path = dumpPath(k, "");
    const std::vector<char> buf =
        readWhole(path, e.variables.size() * n * w,
                  std::to_string(e.variables.size()) + " variables x " + cells);
    for (std::size_t v = 0; v < names.size(); ++v) {
      decode(buf.data() + slots[v] * n * w, n, list_.precision, swap, out[v].data());
      checkFiniteDump(out[v], grid_, path, names[v]);
    }
  } else {
    for (std::size_t v = 0; v < names.size(); ++v) {
      const std::vector<char> buf = readWhole(dumpPath(k, names[v]), n * w, cells);
      decode(buf.data(), n, list_.precision, swap, out[v].data());
      checkFiniteDump(out[v], grid_, dumpPath(k, names[v]), names[v]);
    }
  }
  return out;
}

}  // namespace dustflow
