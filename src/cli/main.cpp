// dustflow command-line interface. Exit codes: 0 success, 2 bad input, 1 runtime failure.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>

#include "dustflow/cli/bash_completion.h"
#include "dustflow/cli/commands.h"
#include "dustflow/cli/mhd_info_command.h"
#include "dustflow/cli/radfield_command.h"
#include "dustflow/cli/run_driver.h"
#include "dustflow/cli/standard_output.h"
#include "dustflow/core/input_error.h"
#include "dustflow/core/interrupt.h"
#include "dustflow/core/process_group.h"
#include "dustflow/version.h"

namespace {

using namespace dustflow;

const char* kSetHelp = "override a configuration value: section.key=value";
const char* kConfigHelp = "configuration file (TOML)";

// The views of dustflow-plot (python/dustflow_plot/cli.py), offered by the bash completion.
const std::vector<std::string> kPlotViews = {"paths",     "paths3d", "timeline", "cells",
                                             "snapshots", "animate", "fates",    "info"};

/// A whole number from `lo` to `hi`, with a range message a reader can use (CLI11's own
/// PositiveNumber names the double range, a 309-digit number).
CLI::Validator wholeNumber(long lo, long hi) {
  const std::string range =
      "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        std::size_t used = 0;
        long v = 0;
        try {
          v = std::stol(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || v < lo || v > hi)
          return "'" + text + "': expected " + range;
        return "";
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

constexpr long kMaxThreads = 4096;  // worker threads of one process

/// The subcommands, as CLI11 parsed them.
struct Commands {
  CLI::App *run, *check, *fields, *radfield, *optics, *mhd_info, *make_wind, *plot, *completion;
};

CLI::App* addRun(CLI::App& app, CommandOptions& opt) {
  auto* c =
      app.add_subcommand("run", "integrate the configured grains and write the trajectory file");
  c->add_option("config", opt.config_path, kConfigHelp)->required();
  c->add_option("-o,--output", opt.output_path, "output netCDF file (default: [output].path)");
  c->add_option("--set", opt.overrides, kSetHelp);
  c->add_option("--threads", opt.threads, "worker threads (default 1)")
      ->check(wholeNumber(1, kMaxThreads));
  c->add_flag("-q,--quiet", opt.quiet, "no progress display");
  c->add_flag("--resume", opt.resume,
              "complete an interrupted run from its journal (<output>.journal*)");
  c->add_flag("--force", opt.force, "overwrite an existing output file");
  return c;
}

CLI::App* addCheck(CLI::App& app, CommandOptions& opt) {
  auto* c = app.add_subcommand("check",
                               "validate the configuration and print the effective configuration");
  c->add_option("config", opt.config_path, kConfigHelp);  // required unless --keys
  c->add_option("--set", opt.overrides, kSetHelp);
  auto* keys = c->add_flag("--keys", opt.keys,
                           "print every configuration key of every section with its default, "
                           "unit, accepted values and meaning (no CONFIG needed)");
  c->add_option("--format", opt.keys_format, "--keys output: markdown or json (default markdown)")
      ->check(CLI::IsMember({"markdown", "json"}))
      ->needs(keys);
  return c;
}

CLI::App* addFields(CLI::App& app, CommandOptions& opt) {
  auto* c =
      app.add_subcommand("fields", "write the environment fields on the [fields] (rho, z) grid");
  c->add_option("config", opt.config_path, kConfigHelp)->required();
  c->add_option("-o,--output", opt.output_path, "output netCDF file")->required();
  c->add_option("--set", opt.overrides, kSetHelp);
  c->add_flag("--force", opt.force, "overwrite an existing output file");
  return c;
}

CLI::App* addRadfield(CLI::App& app, CommandOptions& opt) {
  auto* c = app.add_subcommand(
      "radfield",
      "compute the radiation pressure field f(r, theta) of the configured disc by grey "
      "or multi-band (radfield.spectral) radiative equilibrium");
  c->add_option("config", opt.config_path, kConfigHelp)->required();
  c->add_option("-o,--output", opt.output_path,
                "output field file (.nc: netCDF, otherwise ASCII table)")
      ->required();
  c->add_option("--set", opt.overrides, kSetHelp);
  c->add_option("--threads", opt.threads, "worker threads (default 1)")
      ->check(wholeNumber(1, kMaxThreads));
  c->add_flag("-q,--quiet", opt.quiet, "no progress display");
  c->add_flag("--force", opt.force, "overwrite an existing output file");
  return c;
}

CLI::App* addOptics(CLI::App& app, CommandOptions& opt) {
  auto* c =
      app.add_subcommand("optics", "Mie efficiencies and the Planck-averaged <Q>* of a grain");
  c->add_option("--lnk", opt.lnk_path, "optical constants (.lnk: lambda[um] n k)")->required();
  c->add_option("--radius-um", opt.radius_um, "grain radius [um] (default 2)");
  c->add_option("--tstar", opt.t_star_k, "stellar temperature [K] (default 10000)");
  c->add_flag("--sweep", opt.sweep,
              "markdown table of <Q>* and beta over grain size for the paper's two stars");
  c->add_option("--density", opt.density_kg_m3,
                "grain density for --sweep [kg m-3] (default 3000)");
  return c;
}

CLI::App* addMhdInfo(CLI::App& app, CommandOptions& opt) {
  auto* c = app.add_subcommand("mhd-info",
                               "summarise a PLUTO output folder or netCDF series: grid, variables, "
                               "dump times and ranges; --to-netcdf converts");
  c->add_option("directory", opt.mhd_directory,
                "folder with grid.out and dbl.out/flt.out, or a netCDF series file")
      ->required();
  c->add_option("--format", opt.mhd_format, "dbl, flt, netcdf or auto (default auto)")
      ->check(CLI::IsMember({"auto", "dbl", "flt", "netcdf"}));
  c->add_option(
      "--to-netcdf", opt.mhd_to_netcdf,
      "also write the series as one netCDF file with a time dimension (docs/ttau_wind.md)");
  c->add_flag("--force", opt.force, "overwrite an existing --to-netcdf file");
  c->add_option("--density-unit", opt.mhd_density_unit_kg_m3,
                "code density unit rho0 [kg m^-3] recorded in the netCDF file (default: "
                "DIR/dustflow_wind.toml)");
  return c;
}

CLI::App* addMakeWind(CLI::App& app, CommandOptions& opt) {
  auto* c = app.add_subcommand("make-wind",
                               "write the synthetic T Tau disc wind of [wind] as a PLUTO series");
  c->add_option("config", opt.config_path, kConfigHelp)->required();
  c->add_option("-o,--output", opt.mhd_directory, "output folder")->required();
  c->add_option("--set", opt.overrides, kSetHelp);
  c->add_flag("-q,--quiet", opt.quiet, "no progress display");
  return c;
}

CLI::App* addPlot(CLI::App& app) {
  auto* c = app.add_subcommand(
      "plot",
      "figures and animations from dustflow outputs: VIEW paths, paths3d, timeline, cells, "
      "snapshots, animate, fates or info (runs dustflow-plot; `dustflow plot --help`, "
      "docs/plotting.md)");
  c->prefix_command();  // everything after "plot" goes to dustflow-plot,
  c->set_help_flag();   // --help too: dustflow-plot's help lists the views
  return c;
}

Commands defineCommands(CLI::App& app, CommandOptions& opt) {
  Commands c{addRun(app, opt),      addCheck(app, opt),  addFields(app, opt),
             addRadfield(app, opt), addOptics(app, opt), addMhdInfo(app, opt),
             addMakeWind(app, opt), addPlot(app),        nullptr};
  // Hidden (no group): prints the bash completion script (installed to
  // share/bash-completion/completions/dustflow; docs/contributing.md "Development").
  c.completion = app.add_subcommand("completion", "print the bash completion script");
  c.completion->group("");
  return c;
}

/// A first word that names no command: the message lists the known (visible) ones.
bool reportUnknownCommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  bool known = false;
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    known = known || sub->get_name() == argv[1];
    if (sub->get_group().empty()) continue;  // hidden: `completion`
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  if (known) return false;
  std::cerr << "dustflow: error: unknown command '" << argv[1] << "'; expected one of " << names
            << " (dustflow --help)\n";
  return true;
}

int dispatch(const Commands& c, const CommandOptions& opt, const ProcessGroup& group,
             const CLI::App& app) {
  if (*c.run) return runDriver(opt, group);
  if (*c.check) return opt.keys ? keysCommand(opt) : checkCommand(opt);
  if (*c.fields) return fieldsCommand(opt);
  if (*c.radfield) return radfieldCommand(opt);
  if (*c.optics) return opticsCommand(opt);
  if (*c.plot) return plotCommand(c.plot->remaining());
  if (*c.completion) {
    std::cout << bashCompletionScript(app, {{"plot", kPlotViews}});
    return 0;
  }
  if (*c.mhd_info) return mhdInfoCommand(opt);
  if (*c.make_wind) return makeWindCommand(opt);
  return 2;
}

/// A runtime failure: exit 1 without the libraries' exit handlers. After a failed write (disk
/// full, file-size limit) HDF5's handler crashes closing the aborted file; our files are closed
/// or removed by now (stack unwinding), so nothing is lost.
[[noreturn]] void exitAfterRuntimeFailure(const std::exception& e, const ProcessGroup& group) {
  std::cerr << "dustflow: runtime failure: " << e.what() << "\n";
  group.abort(1);
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(1);
}

/// Standard output is an output: a write to it that failed (a full disk, a closed pipe) turns
/// the command's `status` into exit 1 with a message.
int finishStandardOutput(StandardOutputBuffer& out, int status) {
  std::cout.flush();
  const std::string failure = out.failure();
  if (failure.empty()) return status;
  std::cerr << "dustflow: error: " << failure << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  StandardOutputBuffer standard_output;  // std::cout, with the cause of a failed write
  installInterruptHandlers();  // SIGINT, SIGTERM, SIGHUP, SIGQUIT: a message and 128 + N
  ProcessGroup group(&argc, &argv);  // MPI when started by mpirun
  // A file-size limit (ulimit -f) gives a write error (EFBIG) and a clear message instead of
  // killing the process with SIGXFSZ (docs/reliability.md).
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"dustflow: dust-grain trajectories in the inner regions of protoplanetary discs"};
  app.set_version_flag("--version", versionString() + "\n" + kSundials);
  app.require_subcommand(1);
  CommandOptions opt;
  opt.command_line = commandLine(argc, argv);
  const Commands commands = defineCommands(app, opt);
  if (reportUnknownCommand(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return finishStandardOutput(standard_output, app.exit(e) == 0 ? 0 : 2);  // --help and --version print
  }
  try {
    return finishStandardOutput(standard_output, dispatch(commands, opt, group, app));
  } catch (const InputError& e) {
    std::cerr << "dustflow: error: " << e.what() << "\n";
    group.abort(2);
    return 2;
  } catch (const std::exception& e) {
    exitAfterRuntimeFailure(e, group);
  }
}
