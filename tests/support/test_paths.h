#pragma once
// Paths handed to the tests by CMake.
#include <cstdlib>
#include <string>

namespace dustflow::test {
inline std::string sourceDir() { return DUSTFLOW_SOURCE_DIR; }
inline std::string binary() { return DUSTFLOW_BINARY; }
/// The project's shared data (../shared beside the repository); $DUSTFLOW_SHARED_DIR points the
/// tests elsewhere, e.g. at an absent folder to check that the tests needing it skip.
inline std::string sharedDir() {
  const char* dir = std::getenv("DUSTFLOW_SHARED_DIR");
  return dir != nullptr && *dir != '\0' ? dir : DUSTFLOW_SHARED_DIR;
}
}  // namespace dustflow::test
