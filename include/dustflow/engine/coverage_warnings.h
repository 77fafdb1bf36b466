#pragma once
// Warnings about tables that do not cover what a run asks of them (docs/reliability.md): the
// field table and the grains' start points and paths, and the optical-constant tables and the
// stellar spectrum. They do not stop a run; `run` and `check` print them to stderr and `run`
// writes them into the output's global attribute `warnings`.
#include <string>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/trajectory.h"
#include "dustflow/optics/optical_constants.h"

namespace dustflow {

struct Environment;
struct PreparedGrain;

/// Fraction of a T* = t_star_k [K] blackbody's flux inside the table's wavelength range, and a
/// warning when it is below 99 % or the wavelengths look like nanometres. Empty: no warning.
std::string opticsCoverageWarning(const OpticalConstants& constants, double t_star_k);

/// The extent of the placed field table: r in [r_min, r_max] R*, colatitude in
/// [theta_min, theta_max] rad of the upper hemisphere (mirrored about the midplane).
struct FieldExtent {
  double r_min_rstar = 0.0, r_max_rstar = 0.0, theta_min_rad = 0.0;
  double theta_max_rad = 1.5707963267948966;
  bool contains(double rho_rstar, double z_rstar) const;
  std::string text() const;  // "r = 18-120 R*, elevation 0-35 deg"
};
class TabulatedRadiationField;
FieldExtent fieldExtent(const TabulatedRadiationField& field);

/// Every warning known before integration: the field file's own (units), the grains that start
/// outside the field table, and each grain optics table's coverage of the stellar spectrum.
std::vector<std::string> setupWarnings(const Config& config, const Environment& env,
                                       const std::vector<PreparedGrain>& grains);

/// Counts trajectories that moved outside the field table before they ended.
class FieldExitCounter {
 public:
  explicit FieldExitCounter(const FieldExtent& extent) : extent_(extent) {}
  void add(const Trajectory& t);
  /// Empty when no trajectory left the table.
  std::string warning() const;

 private:
  FieldExtent extent_;
  long left_ = 0, total_ = 0;
};

}  // namespace dustflow
