// The data folder that ships with dustflow (include/dustflow/config/data_files.h).
#include "dustflow/config/data_files.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace dustflow {
namespace {

// This executable's folder ("" when /proc is unavailable).
std::string executableFolder() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return "";
  return std::filesystem::path(std::string(buf.data(), static_cast<std::size_t>(n)))
      .parent_path()
      .string();
}

}  // namespace

std::string dataDirectory() {
  if (const char* env = std::getenv("DUSTFLOW_DATA_DIR"); env != nullptr && *env != '\0') return env;
  const std::string bin = executableFolder();
  if (!bin.empty()) {
    const std::filesystem::path installed =
        std::filesystem::path(bin) / ".." / "share" / "dustflow" / "data";
    std::error_code ec;
    if (std::filesystem::is_directory(installed, ec))
      return installed.lexically_normal().string();
  }
  return DUSTFLOW_SOURCE_DATA_DIR;
}

std::string dataFile(const std::string& relative) {
  return (std::filesystem::path(dataDirectory()) / relative).lexically_normal().string();
}

}  // namespace dustflow
