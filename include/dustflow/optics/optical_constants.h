#pragma once
// Optical constants (complex refractive index m = n + i k versus wavelength) read from the
// common `.lnk` text format, and their interpolation in wavelength (docs/model.md §3, P3 eq. 5).
//
// `.lnk` format, as in the files under data/optical/ (data/optical/README.md):
//   - comment lines: first non-blank character is '#', '!' or '*'; blank lines are ignored;
//   - optional header = the first data line with exactly two numbers: N_lambda and the bulk
//     density in g cm^-3 (e.g. "109  3.71" in the Dorschner et al. 1995 files);
//   - then one row per wavelength: lambda [um]  n  k, lambda strictly increasing.
// Any violation throws dustflow::InputError "<path>:<line>: <problem>; expected <...>".
#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace dustflow {

struct OpticalConstants {
  std::vector<double> wavelength_um;  // λ [μm], strictly increasing, > 0
  std::vector<double> n;              // real part of the refractive index, ≥ 0
  std::vector<double> k;              // imaginary part (absorption index), ≥ 0
  // Bulk density from the header line, converted from g cm^-3 (as written in the files) to
  // kg m^-3 (×1000). Empty when the file has no header line.
  std::optional<double> bulk_density_kg_m3;
  std::string source;  // the path the constants were read from
};

/// Reads a `.lnk` file (format above). Throws dustflow::InputError naming the file and line.
OpticalConstants readLnk(const std::string& path);

/// Complex refractive index m = n + i k at wavelength_um [μm]. Inside the table n and k are
/// interpolated linearly in ln λ; outside it they are held constant at the first/last row.
std::complex<double> refractiveIndexAt(const OpticalConstants& constants, double wavelength_um);

}  // namespace dustflow
