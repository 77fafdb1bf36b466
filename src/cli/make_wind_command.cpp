// dustflow make-wind CONFIG.toml -o DIR: the synthetic T Tau wind as a PLUTO series
// (docs/model.md §5; docs/ttau_wind.md "Synthetic wind").
#include <cmath>
#include <filesystem>
#include <iostream>

#include "dustflow/cli/mhd_info_command.h"
#include "dustflow/cli/progress.h"
#include "dustflow/config/config.h"
#include "dustflow/engine/synthetic_wind_series.h"
#include "dustflow/physics/synthetic_wind.h"

namespace dustflow {

int makeWindCommand(const CommandOptions& opt) {
  const Config config = loadConfig(opt.config_path, opt.overrides);
  std::error_code ec;
  if (std::filesystem::exists(opt.mhd_directory, ec) &&
      !std::filesystem::is_directory(opt.mhd_directory, ec))
    throw InputError("-o " + opt.mhd_directory +
                     ": exists and is not a folder; expected the "
                     "folder the PLUTO series is written to");
  const SyntheticWind wind(config.wind, config.star);
  const WindConfig& w = config.wind;
  const int n = syntheticWindDumps(w);
  ProgressDisplay progress(static_cast<size_t>(n), !opt.quiet);
  const int written =
      writeSyntheticWind(config, opt.mhd_directory, [&](int done, int) { progress.update(done); });
  progress.finish();
  if (!opt.quiet) {
    std::cerr << "dustflow: " << written << " snapshots every " << w.interval_days << " d ("
              << w.n_r << " x " << w.n_theta << " r x theta cells) -> " << opt.mhd_directory
              << "\n  rho0 = " << wind.densityUnit_kg_m3()
              << " kg m^-3 (from Mdot = " << w.mdot_msun_yr << " Msun/yr); midplane density at "
              << w.mdot_radius_rstar << " R* = " << wind.midplaneDensity_kg_m3(w.mdot_radius_rstar)
              << " kg m^-3\n";
  }
  return 0;
}

}  // namespace dustflow
