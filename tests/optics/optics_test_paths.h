#pragma once
// Location of the measured optical constants shared with the project (never copied into the
// repository). The CMake build defines DUSTFLOW_SHARED_DIR; a direct build run from the
// repository root uses the relative path ../shared.
#include <string>

#include "../support/shared_data.h"

namespace dustflow::test {

inline std::string opticalDataPath(const std::string& file) {
#ifdef DUSTFLOW_SHARED_DIR
  return std::string(DUSTFLOW_SHARED_DIR) + "/data/optical/" + file;
#else
  return "../shared/data/optical/" + file;
#endif
}

inline const char* kOlivineMg50 = "ol-mg50-Dorschner1995.lnk";
inline const char* kOlivineMg40 = "ol-mg40-Dorschner1995.lnk";
inline const char* kAstrosil = "astrosil-Draine2003.lnk";

}  // namespace dustflow::test
