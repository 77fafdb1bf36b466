// The synthetic T Tau wind as a PLUTO series (docs/model.md §5; docs/ttau_wind.md "Synthetic wind").
#include "dustflow/engine/synthetic_wind_series.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dustflow/core/units.h"
#include "dustflow/io/pluto_writer.h"
#include "dustflow/physics/synthetic_wind.h"

namespace dustflow {

int syntheticWindDumps(const WindConfig& w) {
  return static_cast<int>(std::ceil(w.duration_days / w.interval_days - 1e-9)) + 1;
}

int writeSyntheticWind(const Config& config, const std::string& directory,
                       const std::function<void(int, int)>& progress) {
  const WindConfig& w = config.wind;
  const SyntheticWind wind(w, config.star);
  const UnitSystem units(config.star.mass_msun, config.star.radius_rsun);
  const PlutoGrid grid = wind.grid();
  const int n_dumps = syntheticWindDumps(w);
  PlutoSeriesWriter writer(directory, grid,
                           w.precision == "dbl" ? PlutoPrecision::Double : PlutoPrecision::Single,
                           {"rho", "vx1", "vx2", "vx3", "prs"});
  const std::size_t nr = grid.x[0].size(), nt = grid.x[1].size();
  std::vector<std::vector<double>> f(5, std::vector<double>(nr * nt));
  for (int k = 0; k < n_dumps; ++k) {
    const double t_days = k * w.interval_days;
    for (std::size_t j = 0; j < nt; ++j) {
      for (std::size_t i = 0; i < nr; ++i) {
        const WindState s = wind.at(grid.x[0].centre(i), grid.x[1].centre(j), t_days);
        const std::size_t c = j * nr + i;  // x1 fastest
        f[0][c] = s.rho;
        f[1][c] = s.v_r;
        f[2][c] = s.v_theta;
        f[3][c] = s.v_phi;
        f[4][c] = s.p;
      }
    }
    // PLUTO code time unit R*/v0 = t0.
    writer.writeDump(units.daysToScaled(t_days), f);
    if (progress) progress(k + 1, n_dumps);
  }
  const std::string info = directory + "/dustflow_wind.toml";
  std::FILE* out = std::fopen(info.c_str(), "w");
  if (!out) throw std::runtime_error(info + ": cannot write");
  std::fprintf(out,
               "# Synthetic T Tau disc wind written by dustflow make-wind (docs/ttau_wind.md).\n"
               "# Code units: length R* = %.6g m, velocity v0 = sqrt(GM*/R*) = %.6g m/s,\n"
               "# time R*/v0 = t0 = %.6g s, density rho0 (below), pressure rho0 v0^2.\n"
               "# rho0 from Mdot = %.6g Msun/yr = 2 pi rho |int rho v_r dz| at rho = %.6g R*;\n"
               "# KK midplane density there: %.6g kg m^-3.\n"
               "density_unit_kg_m3 = %.10g\n"
               "# The code time unit t0 = R*/v0 [s] (the list file's times are t / t0).\n"
               "time_unit_s = %.17g\n",
               units.length_m(), units.velocity_m_s(), units.time_s(), w.mdot_msun_yr,
               w.mdot_radius_rstar, wind.midplaneDensity_kg_m3(w.mdot_radius_rstar),
               wind.densityUnit_kg_m3(), units.time_s());
  if (std::fclose(out) != 0) throw std::runtime_error(info + ": cannot write");
  writer.finish();
  return n_dumps;
}

}  // namespace dustflow
