// dustflow._native: the C++ engine in-process for the Python package (python/dustflow/).
// Each function runs the same code as the dustflow subcommand of that name, with the GIL
// released, and raises dustflow._native.InputError (message "FILE: KEY (line N): what was
// expected", as the CLI prints after "dustflow: error: ") for bad input.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "dustflow/cli/commands.h"
#include "dustflow/cli/radfield_command.h"
#include "dustflow/cli/run_driver.h"
#include "dustflow/config/config.h"
#include "dustflow/core/process_group.h"
#include "dustflow/version.h"

namespace py = pybind11;

namespace dustflow {
namespace {

CommandOptions commandOptions(const std::string& config_path, const std::vector<std::string>& overrides,
                              const std::string& output_path, int threads, bool force,
                              const std::string& command) {
  CommandOptions opt;
  opt.config_path = config_path;
  opt.output_path = output_path;
  opt.overrides = overrides;
  opt.threads = threads;
  opt.quiet = true;
  opt.force = force;
  opt.command_line = "dustflow (Python) " + command + " " + config_path;
  return opt;
}

// `dustflow run CONFIG -o OUTPUT [--set ...] --threads N -q`: the exit status (0, or 128 + a
// signal when interrupted).
int runCommand(const std::string& config_path, const std::vector<std::string>& overrides,
               const std::string& output_path, int threads, bool force) {
  const CommandOptions opt = commandOptions(config_path, overrides, output_path, threads, force, "run");
  py::gil_scoped_release release;
  int argc = 0;
  char** argv = nullptr;
  const ProcessGroup group(&argc, &argv);  // a single process outside mpirun
  return runDriver(opt, group);
}

int fieldsCommandPy(const std::string& config_path, const std::vector<std::string>& overrides,
                    const std::string& output_path, bool force) {
  const CommandOptions opt = commandOptions(config_path, overrides, output_path, 1, force, "fields");
  py::gil_scoped_release release;
  return fieldsCommand(opt);
}

int radfieldCommandPy(const std::string& config_path, const std::vector<std::string>& overrides,
                      const std::string& output_path, int threads, bool force) {
  const CommandOptions opt = commandOptions(config_path, overrides, output_path, threads, force, "radfield");
  py::gil_scoped_release release;
  return radfieldCommand(opt);
}

// The effective configuration as TOML text (defaults included), after the overrides.
std::string effectiveConfig(const std::string& config_path, const std::vector<std::string>& overrides) {
  return effectiveToml(loadConfig(config_path, overrides));
}

}  // namespace
}  // namespace dustflow

PYBIND11_MODULE(_native, m) {
  m.doc() = "dustflow's C++ engine (use the dustflow package, not this module)";
  py::register_exception<dustflow::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("version") = std::string(dustflow::kVersion) + " (git " + dustflow::kGitSha + ")";
  m.def("run", &dustflow::runCommand, py::arg("config_path"), py::arg("overrides"),
        py::arg("output_path"), py::arg("threads") = 1, py::arg("force") = false,
        "dustflow run: integrates the configured grains and writes the CF trajectory file");
  m.def("fields", &dustflow::fieldsCommandPy, py::arg("config_path"), py::arg("overrides"),
        py::arg("output_path"), py::arg("force") = false,
        "dustflow fields: writes the environment on the [fields] grid");
  m.def("radfield", &dustflow::radfieldCommandPy, py::arg("config_path"), py::arg("overrides"),
        py::arg("output_path"), py::arg("threads") = 1, py::arg("force") = false,
        "dustflow radfield: solves the radiation-pressure field; 1 if not converged");
  m.def("effective_config", &dustflow::effectiveConfig, py::arg("config_path"),
        py::arg("overrides"), "the effective configuration (defaults included) as TOML text");
}
