#pragma once
// The subcommands behind the dustflow executable (src/cli/main.cpp parses the arguments).
#include <string>
#include <vector>

namespace dustflow {

struct Config;
struct TrajectoryFileInfo;

struct CommandOptions {
  std::string config_path;
  std::string output_path;
  std::vector<std::string> overrides;
  int threads = 1;
  bool quiet = false;
  bool resume = false;  // complete an interrupted run from its journal
  bool force = false;   // overwrite an existing output file
  std::string command_line;
  // dustflow optics
  std::string lnk_path;
  double radius_um = 2.0;
  double t_star_k = 10000.0;
  bool sweep = false;             // print the β grain-size sweep for the paper's two stars
  double density_kg_m3 = 3000.0;  // ρ_grain for the sweep
  // dustflow mhd-info / make-wind (docs/ttau_wind.md)
  std::string mhd_directory;            // PLUTO output folder (mhd-info: or a netCDF series file)
  std::string mhd_format = "auto";      // "dbl", "flt", "netcdf" or "auto"
  std::string mhd_to_netcdf;            // mhd-info --to-netcdf: write the series as one netCDF file
  double mhd_density_unit_kg_m3 = 0.0;  // --density-unit: ρ0 recorded in it (0: the folder's)
  // dustflow check --keys [--format markdown|json]: the configuration reference
  bool keys = false;
  std::string keys_format = "markdown";
};

std::string versionString();
/// The current UTC time as ISO 8601, e.g. "2026-12-21T17:57:16Z" (the files' history).
std::string utcNow();
/// The title, history, version, effective configuration and levels a command writes into its file.
TrajectoryFileInfo fileInfoFor(const Config& config, const CommandOptions& opt);
std::string commandLine(int argc, char** argv);

int checkCommand(const CommandOptions& opt);   // dustflow check
/// dustflow check --keys: every key of the key tables, as Markdown or JSON (a CONFIG is an
/// input error here: the reference is the same for every configuration).
int keysCommand(const CommandOptions& opt);
int fieldsCommand(const CommandOptions& opt);  // dustflow fields
int opticsCommand(const CommandOptions& opt);  // dustflow optics
/// dustflow plot ARGS...: runs python/dustflow-plot with Debian's /usr/bin/python3
/// ($DUSTFLOW_PLOT overrides the script's path); returns its exit status.
int plotCommand(const std::vector<std::string>& args);

}  // namespace dustflow
