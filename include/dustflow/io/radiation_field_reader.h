#pragma once
// Reads a user-supplied radiation-pressure field f(r, θ) (docs/radiation_field.md) into a
// RadiationFieldTable, and writes the same formats (`dustflow radfield`). Building the field
// from the table is engine's (loadRadiationField, engine/simulation.h).
#include <string>

#include "dustflow/io/radiation_field_table.h"

namespace dustflow {

/// Reads a field file, netCDF (detected by its signature) or ASCII table, converting its
/// length unit to r/R_in and its θ convention (colatitude or elevation) to colatitude, the
/// sign of f_θ included. Throws InputError naming the file and the problem (missing variable
/// or metadata, non-monotonic axis, NaN, inconsistent sizes).
RadiationFieldTable readRadiationFieldTable(const std::string& path);

/// Writes `table` as netCDF (dims r, theta; variables r, theta, f_r, f_theta and, when present,
/// tau and temperature), atomically. Metadata: length unit R_in (r:unit_name "R_in"; r:units
/// "<R_in in m> m" when table.r_in_m > 0, else "1"), colatitude in radians, CF axis X (r) and
/// Y (theta). Last, the global attribute dustflow_content_digest (netcdfContentDigest), which
/// readRadiationFieldTable checks.
void writeRadiationFieldNetcdf(const std::string& path, const RadiationFieldTable& table);

/// Writes `table` as the ASCII table format (θ in degrees, colatitude).
void writeRadiationFieldAscii(const std::string& path, const RadiationFieldTable& table);

}  // namespace dustflow
