#pragma once
// The data that ships with dustflow (data/ in the repository, share/dustflow/data when
// installed): measured optical constants in data/optical/ (data/optical/README.md).
#include <string>

namespace dustflow {

/// The data folder: $DUSTFLOW_DATA_DIR when set; else share/dustflow/data beside an installed
/// binary (P/bin/dustflow -> P/share/dustflow/data); else the source tree's data/ folder.
std::string dataDirectory();

/// `relative` inside the data folder, e.g. dataFile("optical/ol-mg50-Dorschner1995.lnk").
std::string dataFile(const std::string& relative);

/// The medium's optical constants when radfield.optical_constants is not given: Dorschner et
/// al. (1995) amorphous olivine MgFeSiO4, the grains of P3 §2.1 (inside the data folder).
inline constexpr const char* kDefaultOpticalConstantsFile = "optical/ol-mg50-Dorschner1995.lnk";

}  // namespace dustflow
