#pragma once
// Lagrangian cells (P3 §2.3, Fig. 4): four grains at the corners of a quadrilateral in the
// (ϱ, z) plane. The cell's volume is that of the ring it sweeps around the axis,
// V = 2π ϱ_c A (Pappus), with A the quadrilateral's area and ϱ_c its area centroid.
#include <array>
#include <functional>
#include <vector>

#include "dustflow/core/trajectory.h"
#include "dustflow/core/units.h"
#include "dustflow/io/trajectory_file_info.h"

namespace dustflow {

struct Point2 {
  double rho = 0.0, z = 0.0;  // [R*]
};

/// Area [R*²] (absolute) of the quadrilateral with corners in order (shoelace formula).
double quadrilateralArea(const std::array<Point2, 4>& p);

/// V = 2π ϱ_c A [R*³], ϱ_c the area centroid of the quadrilateral (Pappus's theorem).
double ringVolume(const std::array<Point2, 4>& p);

/// The path (ϱ, z) [R*] of trajectory `t` on the time axis k * cadence_days [d], up to its
/// first sample off that axis (the end of the grain).
std::vector<Point2> cadencePath(const Trajectory& t, const UnitSystem& units, double cadence_days);

/// The cells of the given corner grains (global trajectory indices, counter-clockwise) on the
/// time axis 0, cadence_days, ... <= t_end_days [d]: V0 [R*³] and V/V0, NaN once a corner has
/// ended. `trajectory(id)` reads one grain; each corner grain is read once.
CellTable buildCells(const std::vector<std::array<int, 4>>& corners, double cadence_days,
                     double t_end_days, const UnitSystem& units,
                     const std::function<Trajectory(int)>& trajectory);

}  // namespace dustflow
