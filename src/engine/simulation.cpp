#include "dustflow/engine/simulation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>

#include "dustflow/core/thread_pool.h"
#include "dustflow/engine/grain_batch_integrator.h"
#include "dustflow/engine/grain_integrator.h"
#include "dustflow/engine/grain_optics.h"
#include "dustflow/engine/grain_problem.h"
#include "dustflow/engine/grain_radiation_fields.h"
#include "dustflow/engine/grain_setup.h"
#include "dustflow/io/mhd_series.h"
#include "dustflow/io/radiation_field_reader.h"
#include "dustflow/physics/analytic_environment.h"
#include "dustflow/physics/field_tau_disc.h"
#include "dustflow/physics/field_temperature_disc.h"
#include "dustflow/physics/herbig_ae_disc.h"
#include "dustflow/physics/mhd_wind_environment.h"
#include "dustflow/physics/tabulated_radiation_field.h"

namespace dustflow {

namespace {
std::unique_ptr<DiscEnvironment> buildDisc(const Config& config, int threads) {
  switch (config.disc.model) {
    case DiscModel::HerbigAe: {
      TauGridExtent extent{config.events.r_min_rstar, config.events.r_max_rstar,
                           config.events.max_z_over_rho};
      return std::make_unique<HerbigAeDisc>(config.disc, config.star, extent, threads);
    }
    case DiscModel::Uniform:
    case DiscModel::VerticalOscillator:
    case DiscModel::StratifiedEpstein:
    case DiscModel::SubKeplerian:  // analytic test environments (docs/validation.md)
      return std::make_unique<AnalyticEnvironment>(config.disc.model, config.analytic);
    case DiscModel::MhdWind: {  // T Tau MHD wind (P3 §3, docs/ttau_wind.md)
      const UnitSystem units(config.star.mass_msun, config.star.radius_rsun);
      return loadMhdWindEnvironment(config.mhd, config.disc, config.star,
                                    units.daysToScaled(config.integrator.t_end_days));
    }
  }
  throw std::logic_error("buildEnvironment: unknown disc model");
}

/// disc.tau_source = "field": `disc` with τ from the field file's `tau`, placed as the field is,
/// after checking that the table covers the [events] domain. Throws InputError naming the keys.
std::unique_ptr<DiscEnvironment> withFieldTau(const Config& config, const RadiationFieldTable& table,
                                              std::unique_ptr<DiscEnvironment> disc) {
  const std::string where = config.source_path + ": disc.tau_source = \"field\": radiation.field_file = \"" +
                            config.radiation.field_file + "\": ";
  std::unique_ptr<FieldTauDisc> out;
  try {
    out = std::make_unique<FieldTauDisc>(std::move(disc), table,
                                         fieldPlacement(config.radiation, config.disc.r_in_rstar));
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  }
  const std::string gap = out->coverageProblem(config.events.r_min_rstar, config.events.r_max_rstar,
                                               config.events.max_z_over_rho);
  if (!gap.empty()) throw InputError(where + gap + " (narrow [events] or extend the field)");
  return out;
}
}  // namespace

std::unique_ptr<MhdWindEnvironment> loadMhdWindEnvironment(const MhdConfig& mhd,
                                                           const DiscConfig& disc,
                                                           const StarConfig& star, double t_end) {
  // A PLUTO folder or the same series as one netCDF file (docs/ttau_wind.md "netCDF series").
  const std::unique_ptr<MhdSeries> series = openMhdSeries(mhd.directory, mhd.format);
  return std::make_unique<MhdWindEnvironment>(*series, mhd, disc, star, t_end);
}

std::unique_ptr<RadiationField> loadRadiationField(const RadiationConfig& config,
                                                   double disc_r_in_rstar,
                                                   const DiscEnvironment* disc) {
  const RadiationFieldTable table = readRadiationFieldTable(config.field_file);
  const FieldPlacement pl = fieldPlacement(config, disc_r_in_rstar);
  try {
    return std::make_unique<TabulatedRadiationField>(table, pl, disc);
  } catch (const InputError& e) {
    throw InputError("radiation.field_file = \"" + config.field_file + "\": " + e.what());
  }
}

std::unique_ptr<RadiationField> loadRadiationField(const RadiationConfig& config,
                                                   double disc_r_in_rstar) {
  return loadRadiationField(config, disc_r_in_rstar, nullptr);
}

Environment buildEnvironment(const Config& config, int threads) {
  Environment env;
  env.disc = buildDisc(config, threads);
  if (config.radiation.mode == RadiationMode::Field) {
    RadiationFieldTable table = readRadiationFieldTable(config.radiation.field_file);
    // disc.tau_source = "field": the disc that pushes the grains is the disc that shades them.
    if (config.disc.tau_source == TauSource::Field) {
      if (config.disc.start_tau == "analytic") env.start_disc = buildDisc(config, threads);
      env.disc = withFieldTau(config, table, std::move(env.disc));
    }
    // The stellar part uses the disc's own τ (P3 eq. 3), so field_scale = 0 is radial-only.
    env.fields = std::make_unique<GrainRadiationFields>(config.radiation, std::move(table),
                                                        config.disc.r_in_rstar, env.disc.get());
    env.field = &env.fields->greyField();
    // The grain temperature (docs/outputs.md) is the field's converged one.
    if (env.fields->greyField().hasTemperature() && !config.radiation.field_temperature)
      env.temperature_field = &env.fields->greyField();
    if (config.radiation.field_temperature) {
      // Opt-in: the drag's T (P3 eq. 9) from the field's converged temperature.
      try {
        env.disc = std::make_unique<FieldTemperatureDisc>(std::move(env.disc), env.fields->greyField());
      } catch (const InputError& e) {
        throw InputError(config.source_path + ": radiation.field_file = \"" +
                         config.radiation.field_file + "\": " + e.what());
      }
    }
  }
  if (config.radiation.mode == RadiationMode::TTauField) {
    // P3 eq. 10: only f_θ is used; its R_in defaults to the T Tau R_in^thick (docs/model.md §3).
    const double r_in = config.disc.model == DiscModel::MhdWind ? config.mhd.r_in_thick_rstar
                                                                : config.disc.r_in_rstar;
    env.ttau_field = loadRadiationField(config.radiation, r_in, env.disc.get());
    env.field = env.ttau_field.get();
  }
  return env;
}

GrainForces Environment::forcesFor(const Config& config, double drag_coefficient, double beta0,
                                   const RadiationField* grain_field) const {
  GrainForces forces(*disc, drag_coefficient, beta0, config.radiation.mode,
                     grain_field ? grain_field : field);
  forces.setTemperatureField(temperature_field);
  return forces;
}

GrainForces Environment::forcesFor(const Config& config, const PreparedGrain& grain) const {
  GrainForces forces = forcesFor(config, grain.drag_coefficient, grain.beta0, grain.field);
  if (grain.temperature_species >= 0)
    forces.setSpeciesTemperature(&fields->greyField(),
                                 static_cast<std::size_t>(grain.temperature_species));
  return forces;
}

namespace {

[[noreturn]] void grainError(const Config& c, const GrainStart& g, size_t index,
                             const std::string& what) {
  std::ostringstream os;
  os << c.source_path << ": grains[" << index << "]";
  if (g.source_line > 0) os << " (line " << g.source_line << ")";
  os << ": " << what;
  throw InputError(os.str());
}

/// Which field a grain feels (P3 eq. 3 with the grain's σ_λ; docs/radiation_field.md).
FieldWeighting fieldWeightingFor(const Config& c, const Environment& env, const GrainConfig& g) {
  if (c.radiation.mode != RadiationMode::Field) return FieldWeighting::None;
  if (!env.fields->hasBands()) return FieldWeighting::GreyField;
  switch (g.q_bands) {
    case BandWeighting::Grey:
      return FieldWeighting::GreyRatio;
    case BandWeighting::Medium:
      return FieldWeighting::FieldMedium;
    case BandWeighting::Auto:
      break;
  }
  return g.optical_constants.empty() ? FieldWeighting::GreyRatio : FieldWeighting::GrainOptics;
}

/// The field medium's band Q_ext for a grain that is that medium grain (q_bands = "medium").
std::vector<double> mediumBandEfficiency(const RadiationFieldTable& t, const GrainConfig& g) {
  if (g.q_choice != QStarChoice::Extinction)
    throw InputError("q_bands = \"medium\" holds Q_ext only: expected q_choice = \"extinction\"");
  const auto it = t.attributes.find("medium_grain_radius_um");
  if (it != t.attributes.end() && std::abs(std::stod(it->second) / g.radius_um - 1.0) > 1e-6) {
    throw InputError("q_bands = \"medium\": the field medium's grains have radius_um = " +
                     it->second + ", not " + std::to_string(g.radius_um));
  }
  return t.medium_q_ext_band;
}

}  // namespace

GrainFieldChoice grainFieldChoice(const Config& c, const Environment& env, const GrainConfig& g,
                                  GrainOpticsResolver& optics) {
  GrainFieldChoice out{fieldWeightingFor(c, env, g), env.field};
  if (out.weighting == FieldWeighting::GrainOptics)
    out.field = &env.fields->forBands(optics.bandEfficiency(g, env.fields->table().band_edges_um));
  if (out.weighting == FieldWeighting::FieldMedium)
    out.field = &env.fields->forBands(mediumBandEfficiency(env.fields->table(), g));
  return out;
}

namespace {

/// The field species whose dust temperature is a grain's of radius radius_um [μm]: the same
/// radius, else the nearest in ln(radius); -1 without radiation.field_temperature or species.
long temperatureSpecies(const Config& c, const Environment& env, double radius_um) {
  if (!c.radiation.field_temperature || !env.fields) return -1;
  const std::vector<double>& radii = env.fields->greyField().speciesRadii_um();
  if (radii.empty()) return -1;
  return static_cast<long>(nearestSpecies(radii, radius_um));
}

void checkInsideDomain(const Config& c, const GrainStart& g, size_t index, double z) {
  const double r = std::hypot(g.rho_rstar, z);
  std::ostringstream pos;
  pos << "start position (rho, z) = (" << g.rho_rstar << ", " << z << ") R*, r = " << r << " R*";
  if (r <= 1.0) grainError(c, g, index, pos.str() + " is inside the star");
  if (r < c.events.r_min_rstar || r > c.events.r_max_rstar ||
      std::abs(z) > c.events.max_z_over_rho * g.rho_rstar) {
    grainError(c, g, index, pos.str() + " is outside the domain of [events]");
  }
}

}  // namespace

std::vector<PreparedGrain> prepareGrains(const Config& config, const UnitSystem& units,
                                         const Environment& env) {
  std::vector<PreparedGrain> out;
  GrainOpticsResolver optics;
  for (size_t i = 0; i < config.grains.size(); ++i) {
    const GrainStart& g = config.grains[i];
    PreparedGrain p;
    ResolvedOptics resolved;
    try {
      resolved = optics.resolve(g.grain, config.star.temperature_k);
    } catch (const InputError& e) {
      grainError(config, g, i, e.what());
    }
    p.properties = {g.grain.radius_um, resolved.density_kg_m3, resolved.q_star};
    GrainFieldChoice field;
    try {
      field = grainFieldChoice(config, env, g.grain, optics);
    } catch (const InputError& e) {
      grainError(config, g, i, e.what());
    }
    p.field = field.field;
    p.temperature_species = temperatureSpecies(config, env, g.grain.radius_um);
    p.beta0 = config.radiation.mode == RadiationMode::Off ? 0.0
                                                          : radiationStrengthFor(config, p.properties);
    p.drag_coefficient = dragCoefficientFor(config, units, p.properties);
    double z = 0.0;
    try {
      z = g.z_rstar ? *g.z_rstar
                    : heightOfTauSurface(env.startDisc(), g.rho_rstar, *g.tau,
                                         config.events.max_z_over_rho);
    } catch (const InputError& e) {
      grainError(config, g, i, e.what());
    }
    if (g.below_midplane && !g.z_rstar) z = -z;
    checkInsideDomain(config, g, i, z);
    const GrainForces forces = env.forcesFor(config, p);
    Trajectory& t = p.trajectory;
    t.field_weighting = field.weighting;
    if (p.temperature_species >= 0)
      t.temperature_species_radius_um =
          env.fields->greyField().speciesRadii_um()[static_cast<std::size_t>(p.temperature_species)];
    t.id = static_cast<int>(i);
    t.label = g.label.empty() ? "grain" + std::to_string(i) : g.label;
    t.radius_um = g.grain.radius_um;
    t.density_kg_m3 = p.properties.density_kg_m3;
    t.q_star = p.properties.q_star;
    t.beta0 = radiationStrengthFor(config, p.properties);
    try {
      t.y0 = initialState(g.rho_rstar, g.phi_rad, z, g.velocity, forces);
    } catch (const InputError& e) {
      grainError(config, g, i, e.what());
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::string fieldWeightingNote(const std::vector<PreparedGrain>& grains) {
  size_t n = 0;
  for (const PreparedGrain& g : grains) n += g.trajectory.field_weighting == FieldWeighting::GreyRatio;
  if (n == 0) return "";
  return std::to_string(n) + " grain(s) have no band efficiencies (no grain.optical_constants, or "
         "q_bands = \"grey\"): they feel the multi-band field as grey grains, with the file's "
         "f_r, f_theta (field_weighting = grey_ratio in the output)";
}

size_t integrateGrains(const Config& config, const UnitSystem& units, const Environment& env,
                       std::vector<PreparedGrain> grains, int threads, const TrajectorySink& sink,
                       const std::atomic<bool>* cancel, const CvodeOptions& cvode) {
  IntegrationPlan plan{units.daysToScaled(config.integrator.t_end_days),
                       units.daysToScaled(config.output.cadence_days), env.disc->breakpoints(),
                       config.analysis.temperature_levels_k};
  while (!plan.breakpoints.empty() && plan.breakpoints.front() <= 0.0)
    plan.breakpoints.erase(plan.breakpoints.begin());
  // A breakpoint at (or a rounding error away from) t_end is the end itself, not a restart.
  while (!plan.breakpoints.empty() && plan.breakpoints.back() >= plan.t_end * (1.0 - 1e-12))
    plan.breakpoints.pop_back();
  if (config.integrator.linear_solver == LinearSolverChoice::KluBatch)  // docs/performance.md
    return integrateGrainBatches(config, env, plan, grains, threads, sink, cancel);
  size_t done = 0;
  std::mutex sink_mutex;
  runTasks(grains.size(), threads, [&](int) -> TaskFn {
    // Per worker: one Adams and one BDF solver, reused for every grain.
    auto integrator = std::make_shared<GrainIntegrator>(config.integrator, config.events);
    if (!cvode.isDefault()) integrator->setCvodeOptions(cvode);
    return [&, integrator](size_t i) {
      if (cancel && cancel->load()) return false;
      PreparedGrain& g = grains[i];
      const GrainForces forces = env.forcesFor(config, g);
      GrainProblem problem(forces, config.events);
      if (!integrator->integrate(problem, plan, g.trajectory, cancel)) return false;
      Trajectory finished = std::move(g.trajectory);  // freed after the sink: bounded memory
      std::lock_guard<std::mutex> lock(sink_mutex);
      ++done;
      sink(std::move(finished));
      return true;
    };
  });
  return done;
}

}  // namespace dustflow
