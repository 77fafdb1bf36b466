#pragma once
// Whether a netCDF input is whole (docs/reliability.md): a file cut short (a copy that stopped,
// a full disc) must be refused, never read as zeros. For netCDF-3 (classic, 64-bit offset,
// CDF-5) the header says where each variable's data end, and the file must reach the last of
// them; for netCDF-4/HDF5 the superblock records the end of the file, and the last value of
// every variable must be readable.
#include <string>

namespace dustflow {

/// "" when `path` is as long as its own header (netCDF-3) or superblock (HDF5) requires, or is
/// neither; otherwise what is missing, e.g. "truncated: variable 'f_r' ends at byte 9216, the
/// file has 7000 bytes". Reads only the file's first bytes and its size.
std::string netcdfTruncation(const std::string& path);

/// Throws InputError("<path>: truncated: ...; expected the whole file") when netcdfTruncation
/// finds the file cut short, or when the last value of a variable of the open dataset `ncid`
/// cannot be read (netCDF-4).
void checkNetcdfWhole(const std::string& path, int ncid);

}  // namespace dustflow
