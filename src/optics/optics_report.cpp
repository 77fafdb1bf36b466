#include "dustflow/optics/optics_report.h"

#include <string>

#include "dustflow/core/text_format.h"
#include "dustflow/optics/planck_average.h"

namespace dustflow {
namespace {

using text_format::format;

std::string describeConstants(const OpticalConstants& constants) {
  std::string text = "Optical constants: " + constants.source + "\n";
  text += format("  %zu wavelengths, %g-%g um", constants.wavelength_um.size(),
                 constants.wavelength_um.front(), constants.wavelength_um.back());
  if (constants.bulk_density_kg_m3) {
    text += format("; header bulk density %g kg/m^3", *constants.bulk_density_kg_m3);
  }
  return text + "\n";
}

bool outsideTable(const OpticalConstants& constants, double wavelength_um) {
  return wavelength_um < constants.wavelength_um.front() ||
         wavelength_um > constants.wavelength_um.back();
}

std::string spectralTable(const OpticalConstants& constants, double radius_um) {
  std::string text = format("%11s %8s %9s %9s %8s %8s %8s %7s %8s\n", "lambda[um]", "n", "k", "x",
                            "Q_ext", "Q_sca", "Q_abs", "g", "Q_pr");
  bool any_extrapolated = false;
  for (const auto& row : spectralEfficiencies(constants, radius_um, opticsReportWavelengths_um())) {
    const bool extrapolated = outsideTable(constants, row.wavelength_um);
    any_extrapolated = any_extrapolated || extrapolated;
    text += format("%10.3f%s %8.4f %9.3e %9.3f %8.4f %8.4f %8.4f %7.4f %8.4f\n", row.wavelength_um,
                   extrapolated ? "*" : " ", row.m.real(), row.m.imag(), row.size_parameter,
                   row.q.q_ext, row.q.q_sca, row.q.q_abs, row.q.g, row.q.q_pr);
  }
  if (any_extrapolated) text += "  * outside the table: n, k held at the nearest tabulated value\n";
  return text;
}

std::string averageSummary(const OpticalConstants& constants, double radius_um, double t_star_k) {
  const PlanckAverage avg = planckAverage(constants, radius_um, t_star_k);
  std::string text = format(
      "Planck average over %g-%g um (log grid, %d points per decade); captured flux fraction "
      "1 - %.2e\n",
      kPlanckGridMin_um, kPlanckGridMax_um, kPlanckGridPointsPerDecade,
      1.0 - avg.captured_fraction);
  text += format("  n, k extrapolated (held constant) for %.3g%% of the stellar flux\n",
                 100.0 * avg.extrapolated_fraction);
  text += format("<Q_ext>* = %.5f   (extinction, P3 eq. 5: the paper's choice)\n", avg.q_ext);
  text += format("<Q_pr>*  = %.5f   (radiation pressure, Q_pr = Q_ext - g Q_sca)\n", avg.q_pr);
  return text;
}

}  // namespace

std::string opticsReport(const OpticalConstants& constants, double radius_um, double t_star_k) {
  std::string text = describeConstants(constants);
  text += format("Grain radius a = %g um, stellar temperature T* = %g K\n\n", radius_um, t_star_k);
  text += spectralTable(constants, radius_um);
  text += "\n" + averageSummary(constants, radius_um, t_star_k);
  return text;
}

}  // namespace dustflow
