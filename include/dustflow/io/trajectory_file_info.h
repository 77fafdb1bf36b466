#pragma once
// What a trajectory file holds besides the trajectories: its description (title, history,
// configuration, levels, variant names) and the optional Lagrangian cells. See docs/outputs.md.
#include <array>
#include <string>
#include <vector>

namespace dustflow {

/// Lagrangian cells (P3 §2.3, Fig. 4): quadrilaterals of four trajectories in the (ϱ, z) plane.
struct CellTable {
  std::vector<std::array<int, 4>> corners;  // trajectory indices, counter-clockwise
  std::vector<double> time_days;            // common time axis [d]
  std::vector<double> volume0_rstar3;       // V0 = 2π ϱ_c A at t = 0 [R*^3]
  std::vector<double> volume_ratio;         // V/V0, row-major [cell][time]; NaN once a corner
                                            // has ended (left the domain or stopped)
};

struct TrajectoryFileInfo {
  std::string title;
  std::string history;             // e.g. "2026-12-12T19:00:00Z dustflow run inputs/x.toml"
  std::string version;             // dustflow version string with git SHA
  std::string config_toml;         // effective configuration (global attribute dustflow_config)
  std::vector<double> tau_levels;  // configured τ levels (event_kind meanings)
  // analysis.temperature_levels_k [K]: one time_above_<level>K variable each; every
  // trajectory's residence.above_temperature holds one time per level.
  std::vector<double> temperature_levels_k;
  std::vector<std::string> variant_names;  // [[variants]]; empty: no `variant` variable
  // The `method` flags include ARKODE's (integrator.method = "ark-imex" or "dirk" in a run);
  // false: CVODE's two only, as files of CVODE runs always had.
  bool arkode_methods = false;
  // Some grain takes its temperature from a species of a multi-species field file: the
  // per-trajectory variable grain_temperature_species_radius [um] names it.
  bool species_temperatures = false;
  const CellTable* cells = nullptr;        // optional Lagrangian cells
};

}  // namespace dustflow
