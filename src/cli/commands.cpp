#include "dustflow/cli/commands.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <map>
#include <sstream>

#include "dustflow/cli/output_policy.h"
#include "dustflow/cli/progress.h"
#include "dustflow/cli/run_driver.h"
#include "dustflow/config/config.h"
#include "dustflow/core/input_error.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/coverage_warnings.h"
#include "dustflow/engine/field_maps.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/io/grid_writer.h"
#include "dustflow/io/trajectory_writer.h"
#include "dustflow/optics/optical_constants.h"
#include "dustflow/optics/optics_report.h"
#include "dustflow/physics/beta_sweep.h"
#include "dustflow/version.h"

namespace dustflow {

std::string versionString() {
  return std::string("dustflow ") + kVersion + " (git " + kGitSha + ")";
}

std::string commandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

TrajectoryFileInfo fileInfoFor(const Config& config, const CommandOptions& opt) {
  TrajectoryFileInfo info;
  info.title = config.output.title;
  info.history = utcNow() + " " + opt.command_line;
  info.version = versionString();
  info.config_toml = effectiveToml(config);
  info.tau_levels = config.events.tau_levels;
  info.temperature_levels_k = config.analysis.temperature_levels_k;
  info.arkode_methods = config.integrator.method == MethodChoice::ArkImex ||
                        config.integrator.method == MethodChoice::Dirk;
  return info;
}

namespace {

/// Every [[variants]] entry prepared as `run` prepares it: one line each, with its warnings.
void printVariantChecks(const Config& config, const CommandOptions& opt) {
  for (const CheckedVariant& v : checkVariants(config, opt)) {
    std::cout << "# check: variant \"" << v.name << "\": OK, " << v.grains << " grain(s)\n";
    for (const std::string& w : v.warnings) {
      std::cout << "# warning: variant \"" << v.name << "\": " << w << "\n";
      std::cerr << "dustflow: warning: variant \"" << v.name << "\": " << w << "\n";
    }
  }
}

}  // namespace

int checkCommand(const CommandOptions& opt) {
  if (opt.config_path.empty())
    throw InputError(
        "check: expected a configuration file (dustflow check CONFIG.toml), or --keys for the "
        "key reference");
  const Config config = loadConfig(opt.config_path, opt.overrides);
  const UnitSystem units(config.star.mass_msun, config.star.radius_rsun);
  auto env = buildEnvironment(config);
  const auto grains = prepareGrains(config, units, env);
  std::cout << effectiveToml(config);
  std::cout << "\n# check: OK, " << grains.size() << " grain(s); t0 = " << units.time_s()
            << " s; Keplerian period at R_in = " << units.keplerPeriod_days(config.disc.r_in_rstar)
            << " d\n";
  for (const auto& g : grains) {
    const auto& y = g.trajectory.y0;
    std::cout << "#   " << g.trajectory.label << ": rho = " << y[kRho] << " R*, z = " << y[kZ]
              << " R*, B = " << g.trajectory.beta0
              << ", f: " << fieldWeightingName(g.trajectory.field_weighting);
    if (g.field) {  // the radiation-pressure vector this grain feels at its start (P3 eq. 3)
      const RadiationFieldValue f = g.field->evaluate(y[kRho], y[kZ], 0.0);
      std::cout << " (f_r, f_theta) = (" << f.f_r << ", " << f.f_theta << ")";
    }
    std::cout << "\n";
  }
  const std::string note = fieldWeightingNote(grains);
  if (!note.empty()) std::cout << "# note: " << note << "\n";
  for (const std::string& w : setupWarnings(config, env, grains)) {
    std::cout << "# warning: " << w << "\n";
    std::cerr << "dustflow: warning: " << w << "\n";
  }
  printVariantChecks(config, opt);
  return 0;
}

int fieldsCommand(const CommandOptions& opt) {
  const Config config = loadConfig(opt.config_path, opt.overrides);
  checkOutputPath(opt.output_path, opt.force, configInputs(config));
  const UnitSystem units(config.star.mass_msun, config.star.radius_rsun);
  auto env = buildEnvironment(config);
  const FieldMaps maps = computeFieldMaps(config, units, env);
  std::vector<GridVariable> vars;
  for (const auto& m : maps.maps) vars.push_back({m.name, m.long_name, m.units, m.data});
  writeGridFile(opt.output_path, maps.rho_rstar, maps.z_rstar, vars, units,
                fileInfoFor(config, opt));
  std::cerr << "dustflow: fields on " << maps.rho_rstar.size() << " x " << maps.z_rstar.size()
            << " (rho, z) grid -> " << opt.output_path << "\n";
  return 0;
}

int opticsCommand(const CommandOptions& opt) {
  if (!(opt.radius_um > 0.0)) throw InputError("--radius-um: expected a radius > 0 um");
  // The Planck quadrature holds >= 99.9 % of the flux in this range (optics/planck_average.h).
  if (!(opt.t_star_k >= 52.0 && opt.t_star_k <= 22000.0))
    throw InputError("--tstar: expected a stellar temperature of 52-22000 K");
  if (!(opt.density_kg_m3 > 0.0))
    throw InputError("--density: expected a grain density > 0 kg m^-3");
  const OpticalConstants constants = readLnk(opt.lnk_path);
  if (opt.sweep) {
    // The paper's stars: Herbig Ae (P3 §2.1) and T Tau with L* + L_acc (P3 Table 1).
    const std::vector<BetaSweepStar> stars = {
        {"Herbig Ae star", 35.0, 2.0, 10000.0},
        {"T Tau star (L* + L_acc = 0.67 + 0.073 L☉)", 0.743, 0.5, 3700.0}};
    std::cout << betaSweepMarkdown(constants, stars, {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50},
                                   opt.density_kg_m3);
    return 0;
  }
  std::cout << opticsReport(constants, opt.radius_um, opt.t_star_k);
  return 0;
}

namespace {

// This executable's path ("" when /proc is unavailable).
std::string selfPath() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  return n > 0 ? std::string(buf.data(), static_cast<std::size_t>(n)) : std::string();
}

// dustflow-plot: $DUSTFLOW_PLOT, else next to this executable (an installed prefix, P/bin),
// else the source tree's python/dustflow-plot.
std::string plotScript(const std::string& self) {
  if (const char* env = std::getenv("DUSTFLOW_PLOT")) return env;
  const std::size_t slash = self.rfind('/');
  if (slash != std::string::npos) {
    const std::string installed = self.substr(0, slash) + "/dustflow-plot";
    if (access(installed.c_str(), R_OK) == 0) return installed;
  }
  return std::string(DUSTFLOW_SOURCE_DIR) + "/python/dustflow-plot";
}

}  // namespace

int plotCommand(const std::vector<std::string>& args) {
  const std::string self = selfPath();
  const std::string script = plotScript(self);
  if (access(script.c_str(), R_OK) != 0) {
    throw InputError(script + ": dustflow-plot not found (set DUSTFLOW_PLOT to its path)");
  }
  // dustflow-plot runs this binary for the environment (`dustflow fields`), e.g. the tau
  // surfaces of the snapshots view.
  if (!self.empty()) setenv("DUSTFLOW_BINARY", self.c_str(), 0);
  std::vector<std::string> argv_s = {"/usr/bin/python3", script};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  execv(argv[0], argv.data());
  throw std::runtime_error(std::string("cannot run /usr/bin/python3: ") + std::strerror(errno));
}

}  // namespace dustflow
