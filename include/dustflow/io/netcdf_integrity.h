#pragma once
// Whether a netCDF input is whole (docs/reliability.md): a file cut short (a copy that stopped,
// a full disc) must be refused, never read as zeros. For netCDF-3 (classic, 64-bit offset,
// CDF-5) the header says where each variable's data end, and the file must reach the last of
// them; for netCDF-4/HDF5 the superblock records the end of the file, and the last value of
// every variable must be readable. A file dustflow writes also records a digest of its content,
// so that a damaged byte inside the data (which neither check sees) is refused too.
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

/// The global text attribute in which dustflow records a file's content digest.
inline constexpr const char* kContentDigestAttribute = "dustflow_content_digest";

/// The 16 lower-case hex digits of the 64-bit FNV-1a digest of the root group of the open
/// dataset `ncid`, in a canonical order independent of the storage format (netCDF-3 or
/// netCDF-4) and of the order of definition: "dustflow content digest 1", then every dimension
/// sorted by name (name, length), every variable sorted by name (name, type, dimension names
/// and lengths, its attributes sorted by name, its values), then the global attributes sorted
/// by name apart from kContentDigestAttribute. An attribute is its name, type, count and
/// values; numbers are little-endian whatever the host, each count and length 8 bytes.
/// Throws std::runtime_error when the library cannot read the dataset.
std::string netcdfContentDigest(int ncid);

/// Throws InputError("<path>: damaged: its content digest is X, the file records Y; ...") when
/// the dataset `ncid` records kContentDigestAttribute and it differs from netcdfContentDigest
/// (or the data cannot be read for it). Nothing when the attribute is absent (files written
/// elsewhere, or by an older dustflow): those are checked for truncation, NaN and ranges only.
void checkNetcdfDigest(const std::string& path, int ncid);

}  // namespace dustflow
