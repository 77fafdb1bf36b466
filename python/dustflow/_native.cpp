// dustflow._native: the C++ engine in-process for the Python package (python/dustflow/).
// Each function runs the same code as the dustflow subcommand of that name (EnvironmentModel:
// the environment a run builds, evaluated on arrays), with the GIL released, and raises
// dustflow._native.InputError (message "FILE: KEY (line N): what was expected", as the CLI
// prints after "dustflow: error: ") for bad input. The package calls each command from a
// worker thread and asks it to wind down with request_interrupt() on Ctrl-C
// (core/interrupt.h).
#include <hdf5.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <csignal>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dustflow/cli/commands.h"
#include "dustflow/cli/radfield_command.h"
#include "dustflow/cli/run_driver.h"
#include "dustflow/config/config.h"
#include "dustflow/core/interrupt.h"
#include "dustflow/core/process_group.h"
#include "dustflow/engine/environment_probe.h"
#include "dustflow/io/netcdf_lock.h"
#include "dustflow/optics/optics_report.h"
#include "dustflow/optics/planck_average.h"
#include "dustflow/physics/grain_forces.h"
#include "dustflow/version.h"

namespace py = pybind11;

namespace dustflow {
namespace {

// HDF5 (a thread-safe build) prints its error stack on stderr per thread unless told not to on
// that thread; the engine reports every failed netCDF call itself. Called on each thread that
// runs a command.
void quietHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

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

// `dustflow run CONFIG -o OUTPUT [--set ...] --threads N -q [--resume]`: the exit status (0, or
// 128 + a signal when interrupted: the completed grains stay in OUTPUT.journal).
int runCommand(const std::string& config_path, const std::vector<std::string>& overrides,
               const std::string& output_path, int threads, bool force, bool resume) {
  CommandOptions opt = commandOptions(config_path, overrides, output_path, threads, force, "run");
  opt.resume = resume;
  py::gil_scoped_release release;
  quietHdf5();
  int argc = 0;
  char** argv = nullptr;
  const ProcessGroup group(&argc, &argv);  // a single process outside mpirun
  return runDriver(opt, group);
}

int fieldsCommandPy(const std::string& config_path, const std::vector<std::string>& overrides,
                    const std::string& output_path, bool force) {
  const CommandOptions opt = commandOptions(config_path, overrides, output_path, 1, force, "fields");
  py::gil_scoped_release release;
  quietHdf5();
  return fieldsCommand(opt);
}

int radfieldCommandPy(const std::string& config_path, const std::vector<std::string>& overrides,
                      const std::string& output_path, int threads, bool force) {
  const CommandOptions opt = commandOptions(config_path, overrides, output_path, threads, force, "radfield");
  py::gil_scoped_release release;
  quietHdf5();
  return radfieldCommand(opt);
}

// The effective configuration as TOML text (defaults included), after the overrides.
std::string effectiveConfig(const std::string& config_path, const std::vector<std::string>& overrides) {
  return effectiveToml(loadConfig(config_path, overrides));
}

// --- dustflow optics ---------------------------------------------------------------------

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The checks of `dustflow optics` (src/cli/commands.cpp), naming the Python arguments.
void checkOpticsArguments(const std::vector<double>& radii_um, double t_star_k,
                          double density_kg_m3, double luminosity_lsun, double mass_msun) {
  for (const double a : radii_um)
    if (!(a > 0.0)) throw InputError("radius_um: expected radii > 0 um");
  // The Planck quadrature holds >= 99.9 % of the flux in this range (optics/planck_average.h).
  if (!(t_star_k >= 52.0 && t_star_k <= 22000.0))
    throw InputError("tstar_k: expected a stellar temperature of 52-22000 K");
  if (!(density_kg_m3 > 0.0)) throw InputError("density: expected a grain density > 0 kg m^-3");
  if (!(luminosity_lsun >= 0.0)) throw InputError("luminosity_lsun: expected L >= 0 L_sun");
  if (!(mass_msun > 0.0)) throw InputError("mass_msun: expected M > 0 M_sun");
}

// `dustflow optics --lnk FILE --radius-um A --tstar T` for each radius, with B of P3 eq. 4 for
// both averages: arrays over the radii [um] (and over opticsReportWavelengths_um() [um]).
py::dict opticsSweep(const std::string& lnk_path, const std::vector<double>& radii_um,
                     double t_star_k, double density_kg_m3, double luminosity_lsun,
                     double mass_msun) {
  const auto& wavelengths = opticsReportWavelengths_um();
  const size_t n = radii_um.size(), nw = wavelengths.size();
  std::vector<double> q_ext(n), q_pr(n), beta_ext(n), beta_pr(n), captured(n), extrapolated(n);
  std::vector<double> spectral[5];  // Q_ext, Q_sca, Q_abs, g, Q_pr on (radius, wavelength)
  for (auto& v : spectral) v.resize(n * nw);
  std::string source;
  {
    py::gil_scoped_release release;
    checkOpticsArguments(radii_um, t_star_k, density_kg_m3, luminosity_lsun, mass_msun);
    const OpticalConstants constants = readLnk(lnk_path);
    source = constants.source;
    StarConfig star;
    star.luminosity_lsun = luminosity_lsun;
    star.mass_msun = mass_msun;
    for (size_t i = 0; i < n; ++i) {
      const PlanckAverage avg = planckAverage(constants, radii_um[i], t_star_k);  // P3 eq. 5
      q_ext[i] = avg.q_ext;
      q_pr[i] = avg.q_pr;
      captured[i] = avg.captured_fraction;
      extrapolated[i] = avg.extrapolated_fraction;
      beta_ext[i] = radiationStrength(star, {radii_um[i], density_kg_m3, avg.q_ext});  // P3 eq. 4
      beta_pr[i] = radiationStrength(star, {radii_um[i], density_kg_m3, avg.q_pr});
      const auto rows = spectralEfficiencies(constants, radii_um[i], wavelengths);
      for (size_t w = 0; w < nw; ++w) {
        const MieResult& q = rows[w].q;
        const double values[] = {q.q_ext, q.q_sca, q.q_abs, q.g, q.q_pr};
        for (int v = 0; v < 5; ++v) spectral[v][i * nw + w] = values[v];
      }
    }
  }
  py::dict out;
  out["q_ext"] = q_ext;
  out["q_pr"] = q_pr;
  out["beta_ext"] = beta_ext;
  out["beta_pr"] = beta_pr;
  out["captured_fraction"] = captured;
  out["extrapolated_fraction"] = extrapolated;
  out["wavelength_um"] = wavelengths;
  const char* names[] = {"spectral_q_ext", "spectral_q_sca", "spectral_q_abs", "spectral_g",
                         "spectral_q_pr"};
  for (int v = 0; v < 5; ++v) out[names[v]] = spectral[v];
  out["source"] = source;
  return out;
}

// --- the environment on arrays -------------------------------------------------------------

// EnvironmentProbe::at on flat arrays rho, z [R*] and t [d] of one length; NaN outside the
// [events] domain. Returns a dict of flat arrays (units in dustflow.Environment).
py::dict evaluateEnvironment(const EnvironmentModel& model, const Array& rho_rstar,
                             const Array& z_rstar, const Array& t_days) {
  const size_t n = static_cast<size_t>(rho_rstar.size());
  if (static_cast<size_t>(z_rstar.size()) != n || static_cast<size_t>(t_days.size()) != n)
    throw std::invalid_argument("evaluate: rho, z and t must have the same length");
  const char* names[] = {"gas_density",
                         "dust_density",
                         "tau",
                         "temperature_k",
                         "grain_temperature_k",
                         "mu",
                         "stokes",
                         "beta_rho",
                         "beta_z",
                         "f_r",
                         "f_theta",
                         "v_rho",
                         "v_phi",
                         "v_z"};
  constexpr int kVars = 14;
  std::vector<Array> arrays;
  double* data[kVars];
  for (int v = 0; v < kVars; ++v) {
    arrays.emplace_back(static_cast<py::ssize_t>(n));
    data[v] = arrays.back().mutable_data();
  }
  const double *rho = rho_rstar.data(), *z = z_rstar.data(), *t = t_days.data();
  {
    py::gil_scoped_release release;
    const EnvironmentProbe& probe = model.probe();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (size_t k = 0; k < n; ++k) {
      if (!(std::isfinite(rho[k]) && std::isfinite(z[k]) && std::isfinite(t[k])) ||
          !probe.inDomain(rho[k], z[k])) {
        for (int v = 0; v < kVars; ++v) data[v][k] = nan;
        continue;
      }
      const EnvironmentPoint p = probe.at(rho[k], z[k], model.units().daysToScaled(t[k]));
      const double values[kVars] = {p.gas_density,
                                    p.dust_density,
                                    p.tau,
                                    p.temperature_k,
                                    p.grain_temperature_k,
                                    p.mu,
                                    p.stokes,
                                    p.beta[0],
                                    p.beta[1],
                                    p.f[0],
                                    p.f[1],
                                    p.gas_velocity[0],
                                    p.gas_velocity[1],
                                    p.gas_velocity[2]};
      for (int v = 0; v < kVars; ++v) data[v][k] = values[v];
    }
  }
  py::dict out;
  for (int v = 0; v < kVars; ++v) out[names[v]] = arrays[v];
  return out;
}

std::unique_ptr<EnvironmentModel> buildEnvironmentModel(const std::string& config_path,
                                                        const std::vector<std::string>& overrides,
                                                        const std::string& variant) {
  py::gil_scoped_release release;
  quietHdf5();
  return std::make_unique<EnvironmentModel>(config_path, overrides, variant);
}

}  // namespace
}  // namespace dustflow

PYBIND11_MODULE(_native, m) {
  m.doc() = "dustflow's C++ engine (use the dustflow package, not this module)";
  py::register_exception<dustflow::InputError>(m, "InputError", PyExc_ValueError);
  dustflow::quietHdf5();
  m.attr("version") = std::string(dustflow::kVersion) + " (git " + dustflow::kGitSha + ")";
  m.def("run", &dustflow::runCommand, py::arg("config_path"), py::arg("overrides"),
        py::arg("output_path"), py::arg("threads") = 1, py::arg("force") = false,
        py::arg("resume") = false,
        "dustflow run: integrates the configured grains and writes the CF trajectory file");
  m.def("request_interrupt", [] { dustflow::requestInterrupt(SIGINT); },
        "asks the commands running in this process to wind down, as SIGINT does in the CLI");
  // The process's lock around the netCDF library (io/netcdf_lock.h), for the package's own
  // reads and writes with xarray: the engine threads of other calls hold it around theirs.
  m.def("netcdf_acquire", [] {
        py::gil_scoped_release release;
        dustflow::netcdfMutex().lock();
      },
        "takes the lock around the netCDF library (waits for the engine's calls)");
  m.def("netcdf_release", [] { dustflow::netcdfMutex().unlock(); },
        "releases the lock taken by netcdf_acquire");
  m.def("quiet_hdf5", &dustflow::quietHdf5,
        "turns off HDF5's error printing on the calling thread (before reading a netCDF file)");
  m.def("clear_interrupt", &dustflow::clearInterruptRequest,
        "clears a request_interrupt() once no command is running");
  m.def("fields", &dustflow::fieldsCommandPy, py::arg("config_path"), py::arg("overrides"),
        py::arg("output_path"), py::arg("force") = false,
        "dustflow fields: writes the environment on the [fields] grid");
  m.def("radfield", &dustflow::radfieldCommandPy, py::arg("config_path"), py::arg("overrides"),
        py::arg("output_path"), py::arg("threads") = 1, py::arg("force") = false,
        "dustflow radfield: solves the radiation-pressure field; 1 if not converged");
  m.def("effective_config", &dustflow::effectiveConfig, py::arg("config_path"),
        py::arg("overrides"), "the effective configuration (defaults included) as TOML text");
  m.def("optics", &dustflow::opticsSweep, py::arg("lnk_path"), py::arg("radii_um"),
        py::arg("t_star_k"), py::arg("density_kg_m3"), py::arg("luminosity_lsun"),
        py::arg("mass_msun"),
        "dustflow optics: <Q_ext>*, <Q_pr>* (P3 eq. 5) and B (P3 eq. 4) for each radius [um]");
  using dustflow::EnvironmentModel;
  py::class_<EnvironmentModel>(m, "EnvironmentModel")
      .def(py::init(&dustflow::buildEnvironmentModel), py::arg("config_path"), py::arg("overrides"),
           py::arg("variant") = "")
      .def("evaluate", &dustflow::evaluateEnvironment, py::arg("rho_rstar"), py::arg("z_rstar"),
           py::arg("t_days"))
      .def_property_readonly(
          "effective_config",
          [](const EnvironmentModel& e) { return dustflow::effectiveToml(e.config()); })
      .def_property_readonly("drag_coefficient",
                             [](const EnvironmentModel& e) { return e.probe().dragCoefficient(); })
      .def_property_readonly("beta0", [](const EnvironmentModel& e) { return e.probe().beta0(); })
      .def_property_readonly("time_unit_s",
                             [](const EnvironmentModel& e) { return e.units().time_s(); })
      .def_property_readonly("velocity_unit_m_s",
                             [](const EnvironmentModel& e) { return e.units().velocity_m_s(); });
}
