#include "dustflow/cli/radfield_command.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "dustflow/cli/output_policy.h"
#include "dustflow/cli/progress.h"
#include "dustflow/cli/radfield_mixture.h"
#include "dustflow/config/config.h"
#include "dustflow/core/relative_paths.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/coverage_warnings.h"
#include "dustflow/io/radiation_field_reader.h"
#include "dustflow/optics/optical_constants.h"
#include "dustflow/physics/herbig_ae_disc.h"
#include "dustflow/radiative_transfer/band_radiative_transfer.h"
#include "dustflow/radiative_transfer/grey_radiative_transfer.h"

namespace dustflow {

namespace {

/// Unit of what a solver stage counts.
const char* stageUnit(const std::string& stage) {
  if (stage == "lambda") return "rows";
  if (stage == "iterate") return "iterations";  // the total is estimated as it converges
  if (stage == "sublimation") return "iterations";  // of the rim, out of the limit
  return "points";
}

/// The cost of each solver stage: wall and CPU time (all threads) [s] and the peak memory of
/// the process by the stage's end [MB]. A stage runs from its first report to the next stage's
/// (the last to finish()); "tau" is the time before the first report (the τ_r table, the source
/// nodes and, for bands, the band optics).
class StageMeter {
 public:
  StageMeter() : start_(std::chrono::steady_clock::now()) { begin("tau"); }
  void begin(const std::string& stage) {
    end();
    rows_.push_back({stage, now(), Usage{}, false});
  }
  void end() {
    if (!rows_.empty() && !rows_.back().closed) {
      rows_.back().end = now();
      rows_.back().closed = true;
    }
  }
  /// "stage cost: tau 0.5 s wall, 0.5 s CPU, 120 MB peak; lambda ..." (one line).
  std::string text() const {
    std::ostringstream out;
    out << std::setprecision(4) << "stage cost:";
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const Row& r = rows_[k];
      if (!r.closed) continue;
      out << (k ? "; " : " ") << r.stage << " " << r.end.wall_s - r.begin.wall_s << " s wall, "
          << r.end.cpu_s - r.begin.cpu_s << " s CPU, " << r.end.peak_mb << " MB peak";
    }
    out << "\n";
    return out.str();
  }

 private:
  struct Usage {
    double wall_s = 0.0, cpu_s = 0.0, peak_mb = 0.0;  // since start_ [s], process CPU [s], [MB]
  };
  struct Row {
    std::string stage;
    Usage begin, end;
    bool closed = false;
  };
  Usage now() const {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    Usage u;
    u.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    u.cpu_s = ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
              1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    u.peak_mb = ru.ru_maxrss / 1024.0;  // ru_maxrss [KB] on Linux
    return u;
  }
  std::chrono::steady_clock::time_point start_;
  std::vector<Row> rows_;
};

/// Stage progress of the radfield solvers on stderr, as `dustflow run`'s: one ProgressDisplay
/// per stage ("radfield lambda", "radfield iterate", "radfield output", "radfield energy"), with
/// the rate and the time left; the stages' cost is metered also under -q. Called from the
/// solvers' threads: never throws.
class StageDisplay {
 public:
  explicit StageDisplay(bool enabled) : enabled_(enabled) {}
  void operator()(const std::string& stage, std::size_t done, std::size_t total) noexcept {
    try {
      if (stage != stage_) {
        stage_ = stage;
        meter_.begin(stage);
        if (display_) display_->finish();
        display_.reset();
        if (enabled_)
          display_ = std::make_unique<ProgressDisplay>(total, true, "radfield " + stage,
                                                       stageUnit(stage));
      }
      if (display_) display_->update(done, total);
    } catch (...) {
      enabled_ = false;  // no display rather than an exception in a solver thread
      display_.reset();
    }
  }
  void finish() {
    meter_.end();
    if (display_) display_->finish();
  }
  std::string costText() const { return meter_.text(); }

 private:
  bool enabled_;
  std::string stage_;
  std::unique_ptr<ProgressDisplay> display_;
  StageMeter meter_;
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Midplane temperature of the source grid where τ_r crosses 1 (the face-on rim).
double rimTemperatureAtTau1(const rt::GreyRTResult& res, int n_s, double t_star) {
  for (std::size_t k = n_s; k < res.src_tau.size(); k += n_s) {
    const double t0 = res.src_tau[k - n_s], t1 = res.src_tau[k];
    if (t0 <= 1.0 && t1 > 1.0) {
      const double u = (1.0 - t0) / (t1 - t0);
      const double a = res.sourceTemperatureRatio(k - n_s), b = res.sourceTemperatureRatio(k);
      return t_star * (a + u * (b - a));
    }
  }
  return std::nan("");
}

bool isNetcdfPath(const std::string& path) {
  return endsWith(path, ".nc") || endsWith(path, ".nc4");
}

// R_in [m] of the solution: disc.r_in_rstar stellar radii.
double rimRadius_m(const Config& config) {
  return config.disc.r_in_rstar *
         UnitSystem(config.star.mass_msun, config.star.radius_rsun).length_m();
}

/// Recorded text with the paths of the configuration and its inputs relative to the current
/// directory (the configuration resolves them to absolute paths): a field file carries no
/// folder of the machine that made it.
std::string recorded(const std::string& text) {
  return relativePathsInText(text, std::filesystem::current_path());
}

void fillCommonAttributes(const CommandOptions& opt, const Config& config,
                          const std::string& summary, RadiationFieldTable& table) {
  table.r_in_m = rimRadius_m(config);
  table.attributes["source"] = versionString();
  table.attributes["history"] =
      utcNow() + " " + recordedCommandLine(opt.command_line, std::filesystem::current_path());
  table.attributes["r_in_rstar"] = std::to_string(config.disc.r_in_rstar);
  table.attributes["radfield_summary"] = recorded(summary);
  table.attributes["dustflow_config"] = recorded(effectiveToml(config));
}

/// radfield.spectral = "bands": the multi-band solver (docs/radiation_field.md "Non-grey field").
/// The band solver's settings from [radfield]: the grey grids plus scattering and the energy
/// check's directions.
rt::BandRTSettings bandSettings(const CommandOptions& opt, const Config& config) {
  const RadfieldConfig& rf = config.radfield;
  rt::BandRTSettings bs;
  bs.grid = rt::radfieldSettings(rf, config.disc.r_in_rstar, opt.threads);
  bs.scattering = rt::parseScattering(rf.scattering);
  bs.energy_n_mu = rf.energy_n_mu;
  bs.energy_n_phi = rf.energy_n_phi;
  return bs;
}

/// The band solve's report: bands, grids, iteration, energy balance, rim temperature [K] and
/// timings [s].
std::string bandSummary(const rt::BandRTResult& res, const rt::BandOptics& optics,
                        const rt::BandRTSettings& bs, const Config& config, std::size_t n_dirs,
                        double seconds) {
  const RadfieldConfig& rf = config.radfield;
  const double t_star = config.star.temperature_k;
  const double t_rim =
      t_star * rt::rimTemperatureRatioAtTau1(res, static_cast<int>(bs.grid.s_nodes.size()));
  std::size_t nnz = 0;
  for (std::size_t v : res.lambda_nonzeros) nnz += v;
  std::ostringstream summary;
  summary << optics.nBands() << " bands (" << optics.edges_um.front() << "-"
          << optics.edges_um.back()
          << " um, band means uniform in ln lambda), medium: " << rf.grain_radius_um
          << " um grains of " << rf.optical_constants << ", <Q_ext>* = " << optics.q_ext_star
          << ", scattering " << rf.scattering << "\n"
          << "source grid " << bs.grid.rho_nodes.size() << " x " << bs.grid.s_nodes.size() << " ("
          << res.converge_nodes << " nodes with tau_r <= " << bs.grid.tau_converge
          << "); output grid " << bs.grid.out_r.size() << " x " << bs.grid.out_theta.size() << "; "
          << n_dirs << " directions; band operators " << nnz << " non-zeros from "
          << res.lambda_rays << " rays, " << res.lambda_steps << " steps\n"
          << "iteration (" << rf.acceleration << "): " << res.iteration.iterations
          << " iterations, " << res.iteration.ng_steps << " Ng steps, "
          << (res.iteration.converged ? "converged" : "NOT converged")
          << ", last max|dT/T| = " << res.iteration.last_change
          << ", residual max|dT/T| = " << res.iteration.residual
          << " (tau_r <= " << bs.grid.tau_converge << ")\n"
          << "energy: stellar luminosity extincted " << res.energy.extincted
          << " L*, diffuse luminosity through a sphere enclosing the dust " << res.energy.escaped
          << " L*, balance error " << 100.0 * res.energy.relativeError() << " %\n"
          << "face-on rim (midplane, tau_r = 1): T = " << t_rim
          << " K; T*(R*/R_in)^1/2 = " << t_star / std::sqrt(config.disc.r_in_rstar) << " K\n"
          << "time: tau " << res.seconds_tau << " s, operators " << res.seconds_lambda
          << " s, iteration " << res.seconds_iteration << " s, output " << res.seconds_output
          << " s, energy check " << res.seconds_energy << " s, total " << seconds << " s on "
          << bs.grid.threads << " thread(s)\n";
  return summary.str();
}

/// The band field in the import format, with the band diffuse fluxes and the medium's band
/// efficiencies.
RadiationFieldTable bandFieldTable(const rt::BandRTResult& res, const rt::BandOptics& optics,
                                   const Config& config) {
  const RadfieldConfig& rf = config.radfield;
  const double t_star = config.star.temperature_k;
  RadiationFieldTable table;
  for (double r : res.r) table.r.push_back(r / config.disc.r_in_rstar);
  table.theta = res.theta;
  table.f_r = res.f_r;
  table.f_theta = res.f_theta;
  table.tau = res.tau;
  for (double x : res.temperature_ratio) table.temperature_k.push_back(x * t_star);
  table.band_edges_um = optics.edges_um;
  table.f_r_diff_band = res.f_r_diff_band;
  table.f_theta_diff_band = res.f_theta_diff_band;
  for (std::size_t b = 0; b < optics.nBands(); ++b)
    table.medium_q_ext_band.push_back(optics.qExt(b));
  table.medium_q_ext_star = optics.q_ext_star;
  table.star_temperature_k = t_star;
  table.attributes["title"] =
      "dustflow radfield: multi-band radiative-equilibrium radiation pressure field";
  table.attributes["method"] =
      "multi-band radiative equilibrium, Planck point-source star, Mie opacities, scattering " +
      rf.scattering +
      " (docs/model.md sec. 7, 7.1): accelerated Lambda-iteration per band on backward rays; "
      "f = exp(-tau_r) r-hat + sum_b F_diff,b r^2/pi";
  table.attributes["medium_grain_radius_um"] = std::to_string(rf.grain_radius_um);
  table.attributes["medium_optical_constants"] =
      std::filesystem::path(rf.optical_constants).filename().string();
  table.attributes["scattering"] = rf.scattering;
  return table;
}

int radfieldBands(const CommandOptions& opt, const Config& config, const OpticalConstants& oc,
                  const rt::GreyMedium& medium, StageDisplay& display) {
  const auto t_start = std::chrono::steady_clock::now();
  const RadfieldConfig& rf = config.radfield;
  const rt::BandOptics optics =
      rt::mieBandOptics(oc, rf.grain_radius_um, config.star.temperature_k, radfieldBandEdges(rf));
  const rt::BandRTSettings bs = bandSettings(opt, config);
  const std::size_t n_dirs =
      rt::meridionalDirections(bs.grid.n_mu, bs.grid.n_phi, bs.grid.mu_breaks).size();
  if (!opt.quiet) {
    std::cerr << "radfield: " << optics.nBands() << " bands " << optics.edges_um.front() << "-"
              << optics.edges_um.back() << " um, scattering " << rf.scattering << ", source grid "
              << bs.grid.rho_nodes.size() << " x " << bs.grid.s_nodes.size() << ", output grid "
              << bs.grid.out_r.size() << " x " << bs.grid.out_theta.size() << ", " << n_dirs
              << " directions, " << bs.grid.threads << " thread(s)\n";
  }
  const rt::BandRTResult res = rt::solveBandRadiativeTransfer(
      medium, optics, bs,
      [&](const std::string& s, std::size_t d, std::size_t t) { display(s, d, t); });
  display.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const std::string summary =
      bandSummary(res, optics, bs, config, n_dirs, seconds) + display.costText();
  RadiationFieldTable table = bandFieldTable(res, optics, config);
  fillCommonAttributes(opt, config, summary, table);
  writeRadiationFieldNetcdf(opt.output_path, table);
  if (!opt.quiet) std::cerr << summary << "radfield: -> " << opt.output_path << "\n";
  return res.iteration.converged ? 0 : 1;
}

}  // namespace

namespace {

/// The output checks of radfield: -o given, no existing file without --force, none of its own
/// inputs (the configuration, the medium's optical constants), and netCDF for a band field.
void checkRadfieldOutput(const CommandOptions& opt, const Config& config) {
  if (opt.output_path.empty()) throw InputError("radfield: give the output file with -o FIELD.nc");
  // Not radiation.field_file: the field written here may replace it.
  std::vector<std::string> inputs = {config.source_path};
  if (!config.radfield.optical_constants.empty())
    inputs.push_back(config.radfield.optical_constants);
  for (const RadfieldSpecies& sp : config.radfield.species) inputs.push_back(sp.optical_constants);
  checkOutputPath(opt.output_path, opt.force, inputs);
  if (config.radfield.spectral == "bands" && !isNetcdfPath(opt.output_path)) {
    throw InputError("radfield: " + opt.output_path +
                     ": a band field (radfield.spectral = \"bands\") "
                     "is written as netCDF only; expected an output name ending in .nc");
  }
}

/// The grey solve's report: grids, iteration, energy balance, rim temperature [K] and timings [s].
std::string greySummary(const rt::GreyRTResult& res, const rt::GreyRTSettings& st,
                        const Config& config, std::size_t n_dirs, double seconds) {
  const double t_star = config.star.temperature_k, rin = config.disc.r_in_rstar;
  const double t_rim = rimTemperatureAtTau1(res, static_cast<int>(st.s_nodes.size()), t_star);
  std::ostringstream summary;
  summary << "source grid " << st.rho_nodes.size() << " x " << st.s_nodes.size() << " ("
          << res.converge_nodes << " nodes with tau_r <= " << st.tau_converge << "); output grid "
          << st.out_r.size() << " x " << st.out_theta.size() << "; " << n_dirs
          << " directions; Lambda operator " << res.lambda_nonzeros << " non-zeros from "
          << res.lambda_rays << " rays, " << res.lambda_steps << " steps\n"
          << "iteration (" << config.radfield.acceleration << "): " << res.iteration.iterations
          << " iterations, " << res.iteration.ng_steps << " Ng steps, "
          << (res.iteration.converged ? "converged" : "NOT converged")
          << ", last max|dT/T| = " << res.iteration.last_change
          << ", residual max|dT/T| = " << res.iteration.residual << " (tau_r <= " << st.tau_converge
          << ")\n"
          << "energy: stellar luminosity absorbed " << res.energy.absorbed
          << " L*, re-emitted luminosity leaving the dust " << res.energy.escaped << " L* (+ "
          << res.energy.into_star << " L* onto the star), balance error "
          << 100.0 * res.energy.relativeError() << " %\n"
          << "face-on rim (midplane, tau_r = 1): T = " << t_rim
          << " K; T*(R*/R_in)^1/2 = " << t_star / std::sqrt(rin) << " K\n"
          << "time: tau " << res.seconds_tau << " s, Lambda " << res.seconds_lambda
          << " s, iteration " << res.seconds_iteration << " s, output " << res.seconds_output
          << " s, energy check " << res.seconds_energy << " s, total " << seconds << " s on "
          << st.threads << " thread(s)\n";
  return summary.str();
}

/// The grey field in the import format: r in R_in, the converged temperature in K.
RadiationFieldTable greyFieldTable(const rt::GreyRTResult& res, const Config& config,
                                   const CommandOptions& opt, const std::string& summary) {
  const double rin = config.disc.r_in_rstar;
  RadiationFieldTable table;
  for (double r : res.r) table.r.push_back(r / rin);
  table.theta = res.theta;
  table.f_r = res.f_r;
  table.f_theta = res.f_theta;
  table.tau = res.tau;
  for (double x : res.temperature_ratio)
    table.temperature_k.push_back(x * config.star.temperature_k);
  table.attributes["title"] =
      "dustflow radfield: grey radiative-equilibrium radiation pressure field";
  table.attributes["method"] =
      "grey radiative equilibrium, point-source star, no scattering (docs/model.md sec. 7): "
      "accelerated Lambda-iteration on backward rays; f = exp(-tau_r) r-hat + F_diff r^2/pi";
  fillCommonAttributes(opt, config, summary, table);
  return table;
}

/// The grey field as netCDF (.nc, .nc4) or as an ASCII table (without the long attributes).
void writeGreyField(RadiationFieldTable table, const std::string& path) {
  if (endsWith(path, ".nc") || endsWith(path, ".nc4")) {
    writeRadiationFieldNetcdf(path, table);
    return;
  }
  table.attributes.erase("dustflow_config");
  table.attributes.erase("radfield_summary");
  writeRadiationFieldAscii(path, table);
}

/// The grey solve of the configured disc, its report and its file; 1 if it did not converge.
int radfieldGrey(const CommandOptions& opt, const Config& config, const rt::GreyMedium& medium,
                 std::chrono::steady_clock::time_point t_start) {
  const rt::GreyRTSettings st =
      rt::radfieldSettings(config.radfield, config.disc.r_in_rstar, opt.threads);
  const std::size_t n_dirs = rt::meridionalDirections(st.n_mu, st.n_phi, st.mu_breaks).size();
  if (!opt.quiet) {
    std::cerr << "radfield: source grid " << st.rho_nodes.size() << " x " << st.s_nodes.size()
              << " (rho, s), output grid " << st.out_r.size() << " x " << st.out_theta.size()
              << " (r, theta), " << n_dirs << " directions, " << st.threads << " thread(s)\n";
  }
  StageDisplay display(!opt.quiet);
  const rt::GreyRTResult res = rt::solveGreyRadiativeTransfer(
      medium, st, [&](const std::string& s, std::size_t d, std::size_t t) { display(s, d, t); });
  display.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const std::string summary = greySummary(res, st, config, n_dirs, seconds) + display.costText();
  writeGreyField(greyFieldTable(res, config, opt, summary), opt.output_path);
  if (!opt.quiet) std::cerr << summary << "radfield: -> " << opt.output_path << "\n";
  return res.iteration.converged ? 0 : 1;
}

/// The band field of a grain mixture (fixed or sublimation rim), its report and its file; 1 if
/// the field or the sublimation front did not converge.
int radfieldMixture(const CommandOptions& opt, const Config& config, const HerbigAeDisc& disc) {
  StageDisplay display(!opt.quiet);
  if (!opt.quiet) {
    const std::vector<RadfieldSpecies> list = mixtureSpecies(config.radfield);
    std::cerr << "radfield: " << list.size() << " grain species, rim " << config.radfield.rim
              << ", " << opt.threads << " thread(s)\n";
  }
  MixtureField field = solveMixtureField(
      opt, config, disc,
      [&](const std::string& s, std::size_t d, std::size_t t) { display(s, d, t); });
  display.finish();
  const std::string summary = field.summary + display.costText();
  fillCommonAttributes(opt, config, summary, field.table);
  writeRadiationFieldNetcdf(opt.output_path, field.table);
  if (!opt.quiet) std::cerr << summary << "radfield: -> " << opt.output_path << "\n";
  return field.converged ? 0 : 1;
}

}  // namespace

int radfieldCommand(const CommandOptions& opt) {
  const Config config = loadConfig(opt.config_path, opt.overrides);
  checkRadfieldOutput(opt, config);
  const auto t_start = std::chrono::steady_clock::now();
  const double rin = config.disc.r_in_rstar;
  const RadfieldConfig& rf = config.radfield;
  // The medium's optical constants are read first, so that a bad .lnk fails before the disc.
  const OpticalConstants oc =
      rf.spectral == "bands" ? readLnk(rf.optical_constants) : OpticalConstants{};
  if (rf.spectral == "bands") {
    const std::string w = opticsCoverageWarning(oc, config.star.temperature_k);
    if (!w.empty()) std::cerr << "dustflow: warning: the medium's " << w << "\n";
  }
  const TauGridExtent extent{std::min(config.events.r_min_rstar, rf.rho_min_rin * rin),
                             std::max(config.events.r_max_rstar, rf.rho_max_rin * rin * 1.05),
                             std::max(config.events.max_z_over_rho, rf.s_max)};
  const HerbigAeDisc disc(config.disc, config.star, extent, opt.threads);
  if (wantsMixtureField(rf)) return radfieldMixture(opt, config, disc);
  const rt::GreyMedium medium = rt::herbigAeMedium(disc, rf);
  if (rf.spectral == "bands") {
    StageDisplay display(!opt.quiet);
    return radfieldBands(opt, config, oc, medium, display);
  }
  return radfieldGrey(opt, config, medium, t_start);
}

}  // namespace dustflow
