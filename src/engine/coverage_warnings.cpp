#include "dustflow/engine/coverage_warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "dustflow/core/units.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/optics/planck_average.h"

namespace dustflow {
namespace {

constexpr double kMinStellarCoverage = 0.99;  // of the stellar Planck flux
// A .lnk table of dust always reaches into the optical; one that starts beyond this is most
// likely written in nm instead of μm.
constexpr double kNanometreHint_um = 10.0;
const char* const kOutsideMeaning =
    "beyond the table's edges f is the stellar part alone, between its lowest row and the "
    "midplane it is interpolated through the midplane";

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

std::string opticsCoverageWarning(const OpticalConstants& constants, double t_star_k) {
  const double lo = constants.wavelength_um.front(), hi = constants.wavelength_um.back();
  const double covered = planckBandFraction(t_star_k, lo, hi);
  std::string w;
  if (covered < kMinStellarCoverage) {
    w = constants.source + ": its wavelengths " + format("%.3g-%.3g um", lo, hi) + " cover " +
        format("%.3g %% of the stellar Planck flux at T* = %.0f K", 100.0 * covered, t_star_k) +
        " (n, k are held at the nearest tabulated value outside)";
  }
  if (lo > kNanometreHint_um) {
    w += std::string(w.empty() ? constants.source + ":" : ";") +
         " the table starts at lambda = " + format("%.4g", lo) +
         ": the wavelengths look like nm, but a .lnk file gives them in um";
  }
  return w;
}

bool FieldExtent::contains(double rho_rstar, double z_rstar) const {
  const double r = std::hypot(rho_rstar, z_rstar);
  const double colatitude = std::atan2(rho_rstar, std::abs(z_rstar));  // upper hemisphere
  return r >= r_min_rstar && r <= r_max_rstar && colatitude >= theta_min_rad &&
         colatitude <= theta_max_rad + 1e-12;
}

std::string FieldExtent::text() const {
  const double deg = 180.0 / constants::kPi;
  return format("r = %.4g-%.4g R*, ", r_min_rstar, r_max_rstar) +
         format("elevation %.3g-%.3g deg", std::max(0.0, 90.0 - theta_max_rad * deg),
                90.0 - theta_min_rad * deg);
}

FieldExtent fieldExtent(const TabulatedRadiationField& f) {
  return FieldExtent{f.rMin(), f.rMax(), f.thetaMin(), f.thetaDataMax()};
}

std::vector<std::string> setupWarnings(const Config& config, const Environment& env,
                                       const std::vector<PreparedGrain>& grains) {
  std::vector<std::string> out;
  if (env.fields) {
    for (const std::string& w : env.fields->table().warnings) out.push_back(w);
    const FieldExtent extent = fieldExtent(env.fields->greyField());
    size_t outside = 0;
    for (const PreparedGrain& g : grains)
      outside += !extent.contains(g.trajectory.y0[kRho], g.trajectory.y0[kZ]);
    if (outside > 0)
      out.push_back(std::to_string(outside) + " of " + std::to_string(grains.size()) +
                    " grains start outside the field table (" + extent.text() +
                    "): " + kOutsideMeaning);
  }
  std::set<std::string> seen;
  for (const GrainStart& g : config.grains) {
    const std::string& path = g.grain.optical_constants;
    if (path.empty() || !seen.insert(path).second) continue;
    const std::string w = opticsCoverageWarning(readLnk(path), config.star.temperature_k);
    if (!w.empty()) out.push_back(w);
  }
  return out;
}

void FieldExitCounter::add(const Trajectory& t) {
  ++total_;
  for (const Sample& s : t.samples) {
    if (!extent_.contains(s.y[kRho], s.y[kZ])) {
      ++left_;
      return;
    }
  }
}

std::string FieldExitCounter::warning() const {
  if (left_ == 0) return "";
  return std::to_string(left_) + " of " + std::to_string(total_) +
         " grains moved outside the field table (" + extent_.text() +
         ") before they ended: " + kOutsideMeaning;
}

}  // namespace dustflow
