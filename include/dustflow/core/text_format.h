#pragma once
// printf-style formatting into std::string for the markdown reports (optics, β sweep).
#include <cstdio>
#include <string>

namespace dustflow::text_format {

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  const int size = std::snprintf(nullptr, 0, pattern, args...);
  if (size <= 0) return {};
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), pattern, args...);
  text.resize(static_cast<std::size_t>(size));
  return text;
}

}  // namespace dustflow::text_format
