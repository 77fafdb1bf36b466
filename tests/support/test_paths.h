#pragma once
// Paths handed to the tests by CMake, and reading a file whole.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace dustflow::test {
inline std::string sourceDir() { return DUSTFLOW_SOURCE_DIR; }
inline std::string binary() { return DUSTFLOW_BINARY; }
/// The folder beside the repository that holds third-party PLUTO outputs (fixtures/pluto/);
/// $DUSTFLOW_SHARED_DIR points the tests elsewhere, e.g. at an absent folder to check that the
/// tests needing it skip.
inline std::string sharedDir() {
  const char* dir = std::getenv("DUSTFLOW_SHARED_DIR");
  return dir != nullptr && *dir != '\0' ? dir : DUSTFLOW_SHARED_DIR;
}
/// A measured optical-constants table of the repository, e.g. "ol-mg50-Dorschner1995.lnk"
/// (data/optical/README.md).
inline std::string opticalDataFile(const std::string& file) {
  return sourceDir() + "/data/optical/" + file;
}
/// The whole content of a file ("" if it cannot be read).
inline std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace dustflow::test
