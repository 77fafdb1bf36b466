#pragma once
// The measured optical constants of the repository (data/optical/, data/optical/README.md).
#include <string>

#include "../support/test_paths.h"

namespace dustflow::test {

inline std::string opticalDataPath(const std::string& file) { return opticalDataFile(file); }

inline const char* kOlivineMg50 = "ol-mg50-Dorschner1995.lnk";
inline const char* kOlivineMg40 = "ol-mg40-Dorschner1995.lnk";
inline const char* kAstrosil = "astrosil-Draine2003.lnk";

}  // namespace dustflow::test
