// Reading an input text file whole (include/dustflow/core/input_file.h).
#include "dustflow/core/input_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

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

}  // namespace

std::string readInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(path + ": no such file; expected " + what);
  if (fs::is_directory(status)) throw InputError(path + ": is a directory; expected " + what);
  if (!fs::is_regular_file(status))
    throw InputError(path + ": is not a regular file (a device, FIFO or socket); expected " + what);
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
