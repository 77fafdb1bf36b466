// dustflow command-line interface. Exit codes: 0 success, 2 bad input, 1 runtime failure.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>

#include "dustflow/cli/bash_completion.h"
#include "dustflow/cli/commands.h"
#include "dustflow/cli/mhd_info_command.h"
#include "dustflow/cli/radfield_command.h"
#include "dustflow/cli/run_driver.h"
#include "dustflow/core/input_error.h"
#include "dustflow/core/interrupt.h"
#include "dustflow/core/process_group.h"
#include "dustflow/version.h"

int main(int argc, char** argv) {
  using namespace dustflow;
  installInterruptHandlers();  // SIGINT / SIGTERM: a message and exit 130 / 143 in every phase
  ProcessGroup group(&argc, &argv);  // MPI when started by mpirun
  // A file-size limit (ulimit -f) gives a write error (EFBIG) and a clear message instead of
  // killing the process with SIGXFSZ (README "Robustness").
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"dustflow: dust-grain trajectories in the inner regions of protoplanetary discs"};
  app.set_version_flag("--version", versionString() + "\n" + kSundials);
  app.require_subcommand(1);

  CommandOptions opt;
  opt.command_line = commandLine(argc, argv);

  auto* run = app.add_subcommand("run", "integrate the configured grains and write the trajectory file");
  run->add_option("config", opt.config_path, "configuration file (TOML)")->required();
  run->add_option("-o,--output", opt.output_path, "output netCDF file (default: [output].path)");
  run->add_option("--set", opt.overrides, "override a configuration value: section.key=value");
  run->add_option("--threads", opt.threads, "worker threads (default 1)")->check(CLI::PositiveNumber);
  run->add_flag("-q,--quiet", opt.quiet, "no progress display");
  run->add_flag("--resume", opt.resume, "complete an interrupted run from its journal (<output>.journal*)");
  run->add_flag("--force", opt.force, "overwrite an existing output file");

  auto* check = app.add_subcommand("check", "validate the configuration and print the effective configuration");
  check->add_option("config", opt.config_path, "configuration file (TOML)")->required();
  check->add_option("--set", opt.overrides, "override a configuration value: section.key=value");

  auto* fields = app.add_subcommand("fields", "write the environment fields on the [fields] (rho, z) grid");
  fields->add_option("config", opt.config_path, "configuration file (TOML)")->required();
  fields->add_option("-o,--output", opt.output_path, "output netCDF file")->required();
  fields->add_option("--set", opt.overrides, "override a configuration value: section.key=value");
  fields->add_flag("--force", opt.force, "overwrite an existing output file");

  auto* radfield = app.add_subcommand("radfield", "compute the grey radiative-equilibrium radiation pressure field f(r, theta) of the configured disc");
  radfield->add_option("config", opt.config_path, "configuration file (TOML)")->required();
  radfield->add_option("-o,--output", opt.output_path, "output field file (.nc: netCDF, otherwise ASCII table)")->required();
  radfield->add_option("--set", opt.overrides, "override a configuration value: section.key=value");
  radfield->add_option("--threads", opt.threads, "worker threads (default 1)")->check(CLI::PositiveNumber);
  radfield->add_flag("-q,--quiet", opt.quiet, "no progress display");
  radfield->add_flag("--force", opt.force, "overwrite an existing output file");

  auto* optics = app.add_subcommand("optics", "Mie efficiencies and the Planck-averaged <Q>* of a grain");
  optics->add_option("--lnk", opt.lnk_path, "optical constants (.lnk: lambda[um] n k)")->required();
  optics->add_option("--radius-um", opt.radius_um, "grain radius [um] (default 2)");
  optics->add_option("--tstar", opt.t_star_k, "stellar temperature [K] (default 10000)");
  optics->add_flag("--sweep", opt.sweep, "markdown table of <Q>* and beta over grain size for the paper's two stars");
  optics->add_option("--density", opt.density_kg_m3, "grain density for --sweep [kg m-3] (default 3000)");

  auto* mhd_info = app.add_subcommand("mhd-info", "summarise a PLUTO output folder or netCDF series: grid, variables, dump times and ranges; --to-netcdf converts");
  mhd_info->add_option("directory", opt.mhd_directory, "folder with grid.out and dbl.out/flt.out, or a netCDF series file")->required();
  mhd_info->add_option("--format", opt.mhd_format, "dbl, flt, netcdf or auto (default auto)")
      ->check(CLI::IsMember({"auto", "dbl", "flt", "netcdf"}));
  mhd_info->add_option("--to-netcdf", opt.mhd_to_netcdf, "also write the series as one netCDF file with a time dimension (docs/ttau_wind.md)");
  mhd_info->add_flag("--force", opt.force, "overwrite an existing --to-netcdf file");
  mhd_info->add_option("--density-unit", opt.mhd_density_unit_kg_m3, "code density unit rho0 [kg m^-3] recorded in the netCDF file (default: DIR/dustflow_wind.toml)");

  auto* make_wind = app.add_subcommand("make-wind", "write the synthetic T Tau disc wind of [wind] as a PLUTO series");
  make_wind->add_option("config", opt.config_path, "configuration file (TOML)")->required();
  make_wind->add_option("-o,--output", opt.mhd_directory, "output folder")->required();
  make_wind->add_option("--set", opt.overrides, "override a configuration value: section.key=value");
  make_wind->add_flag("-q,--quiet", opt.quiet, "no progress display");

  // The views of dustflow-plot (python/dustflow_plot/cli.py), offered by the bash completion.
  const std::vector<std::string> plot_views = {"paths",     "paths3d", "timeline", "cells",
                                               "snapshots", "animate", "fates",    "info"};
  auto* plot = app.add_subcommand("plot", "figures and animations from dustflow outputs: VIEW paths, paths3d, timeline, cells, snapshots, animate, fates or info (runs dustflow-plot; `dustflow plot --help`, docs/plotting.md)");
  plot->prefix_command();  // everything after "plot" goes to dustflow-plot,
  plot->set_help_flag();   // --help too: dustflow-plot's help lists the views

  // Hidden (no group): prints the bash completion script (installed to
  // share/bash-completion/completions/dustflow; README "Development").
  auto* completion = app.add_subcommand("completion", "print the bash completion script");
  completion->group("");

  if (argc > 1 && argv[1][0] != '-') {  // a word that names no command
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      if (sub->get_group().empty()) continue;  // hidden: `completion`
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "dustflow: error: unknown command '" << argv[1] << "'; expected one of " << names
                << " (dustflow --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*run) return runDriver(opt, group);
    if (*check) return checkCommand(opt);
    if (*fields) return fieldsCommand(opt);
    if (*radfield) return radfieldCommand(opt);
    if (*optics) return opticsCommand(opt);
    if (*plot) return plotCommand(plot->remaining());
    if (*completion) {
      std::cout << bashCompletionScript(app, {{"plot", plot_views}});
      return 0;
    }
    if (*mhd_info) return mhdInfoCommand(opt);
    if (*make_wind) return makeWindCommand(opt);
  } catch (const InputError& e) {
    std::cerr << "dustflow: error: " << e.what() << "\n";
    group.abort(2);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dustflow: runtime failure: " << e.what() << "\n";
    group.abort(1);
    // Exit without the libraries' exit handlers: after a failed write (disk full, file-size
    // limit) HDF5's handler crashes closing the aborted file. Our files are closed or removed
    // by now (stack unwinding), so nothing is lost.
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(1);
  }
  return 2;
}
