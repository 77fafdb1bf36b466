// Reading an input text file whole (include/dustflow/core/input_file.h).
#include "dustflow/core/input_file.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "dustflow/core/fnv1a.h"
#include "dustflow/core/input_error.h"

namespace dustflow {
namespace {

std::string bytesText(std::uintmax_t bytes) {
  std::ostringstream s;
  if (bytes < (1u << 20))
    s << bytes << " bytes";
  else
    s << static_cast<double>(bytes) / double(1u << 20) << " MiB";
  return s.str();
}

/// 64-bit FNV-1a of the bytes read from `in` to its end; their number in `bytes`.
std::uint64_t fnv1aStream(std::ifstream& in, std::uintmax_t& bytes) {
  std::uint64_t h = kFnv1a64Basis;
  std::vector<char> block(1u << 20);
  bytes = 0;
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const std::streamsize n = in.gcount();
    h = fnv1a64Update(h, block.data(), static_cast<std::size_t>(n));
    bytes += static_cast<std::uintmax_t>(n);
  }
  return h;
}

}  // namespace

std::string fileStamp(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "not a readable regular file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return "not a readable regular file";
  std::uintmax_t bytes = 0;
  const std::uint64_t h = fnv1aStream(in, bytes);
  std::ostringstream s;
  s << bytes << " bytes, digest " << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

void requireRegularFile(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(path + ": no such file; expected " + what);
  if (fs::is_directory(status)) throw InputError(path + ": is a directory; expected " + what);
  if (!fs::is_regular_file(status))
    throw InputError(path + ": is not a regular file (a device, FIFO or socket); expected " + what);
}

std::string readInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  requireRegularFile(path, what);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read its size (" + ec.message() + "); expected " + what);
  if (size > max_bytes)
    throw InputError(path + ": is " + bytesText(size) + "; expected " + what + " of at most " +
                     bytesText(max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

}  // namespace dustflow
