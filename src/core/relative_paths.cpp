// Absolute paths in recorded text made relative to a folder
// (include/dustflow/core/relative_paths.h).
#include "dustflow/core/relative_paths.h"

#include <cstring>

namespace dustflow {

std::string relativeTo(const std::string& path, const std::filesystem::path& base) {
  const std::filesystem::path p(path);
  if (!p.is_absolute()) return path;
  const std::filesystem::path rel =
      p.lexically_normal().lexically_relative(base.lexically_normal());
  return rel.empty() ? path : rel.string();
}

std::string relativePathsInText(const std::string& text, const std::filesystem::path& base) {
  std::string out;
  std::size_t k = 0;
  while (k < text.size()) {
    const bool starts =
        text[k] == '/' && (k == 0 || std::strchr(" \t\n\"'=", text[k - 1]) != nullptr);
    if (!starts) {
      out += text[k++];
      continue;
    }
    std::size_t end = k;
    while (end < text.size() && std::strchr(" \t\r\n\"',]", text[end]) == nullptr) ++end;
    out += relativeTo(text.substr(k, end - k), base);
    k = end;
  }
  return out;
}

std::string recordedCommandLine(const std::string& command_line,
                                const std::filesystem::path& base) {
  const std::size_t end = command_line.find(' ');
  const std::string program = command_line.substr(0, end);
  const std::string rest = end == std::string::npos ? "" : command_line.substr(end);
  const std::string name = std::filesystem::path(program).is_absolute()
                               ? std::filesystem::path(program).filename().string()
                               : program;
  return name + relativePathsInText(rest, base);
}

}  // namespace dustflow
