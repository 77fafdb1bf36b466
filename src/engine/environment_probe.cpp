#include "dustflow/engine/environment_probe.h"

#include <cmath>
#include <limits>

#include "dustflow/engine/grain_optics.h"
#include "dustflow/physics/equations_of_motion.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {

EnvironmentProbe::EnvironmentProbe(const Config& config, const UnitSystem& units,
                                   const Environment& env)
    : config_(config), env_(env) {
  GrainOpticsResolver resolver;
  const ResolvedOptics optics = resolver.resolve(config.grain, config.star.temperature_k);
  const GrainProperties grain{config.grain.radius_um, optics.density_kg_m3, optics.q_star};
  beta0_ = config.radiation.mode == RadiationMode::Off ? 0.0 : radiationStrengthFor(config, grain);
  drag_coefficient_ = dragCoefficientFor(config, units, grain);
  // f for the [grain]: with a multi-band field, weighted by its own efficiencies (P3 eq. 3).
  field_ = grainFieldChoice(config, env, config.grain, resolver).field;
  forces_ = std::make_unique<GrainForces>(env.forcesFor(config, drag_coefficient_, beta0_, field_));
}

EnvironmentProbe::~EnvironmentProbe() = default;

bool EnvironmentProbe::inDomain(double rho_rstar, double z_rstar) const {
  const EventsConfig& ev = config_.events;
  const double r = std::hypot(rho_rstar, z_rstar);
  return r >= ev.r_min_rstar && r <= ev.r_max_rstar &&
         std::abs(z_rstar) <= ev.max_z_over_rho * rho_rstar;
}

EnvironmentPoint EnvironmentProbe::at(double rho_rstar, double z_rstar, double t_scaled) const {
  const DiscSample s = env_.disc->sample(rho_rstar, z_rstar, t_scaled);
  const LocalForces f = forces_->evaluate(rho_rstar, z_rstar, t_scaled);
  RadiationFieldValue fv;
  if (config_.radiation.mode == RadiationMode::Radial) fv.f_r = std::exp(-s.tau);  // P3 eq. 3
  if (field_) fv = field_->evaluate(rho_rstar, z_rstar, t_scaled);
  EnvironmentPoint p;
  p.gas_density = s.gas_density;
  p.dust_density = env_.disc->dustDensity(rho_rstar, z_rstar);
  p.tau = s.tau;
  p.temperature_k = s.temperature_k;
  p.grain_temperature_k = forces_->grainTemperature_k(rho_rstar, z_rstar, t_scaled);
  p.mu = f.mu;
  p.stokes =
      f.mu > 0 ? 1.0 / inverseStokes(rho_rstar, f.mu) : std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 2; ++i) p.beta[i] = f.beta[i];
  p.f[0] = fv.f_r;
  p.f[1] = fv.f_theta;
  for (int i = 0; i < 3; ++i) p.gas_velocity[i] = s.gas_velocity[i];
  return p;
}

namespace {

/// The configuration of one [[variants]] entry: the base overrides, then the variant's.
Config variantConfig(const std::string& path, const std::vector<std::string>& overrides,
                     const std::string& variant) {
  Config base = loadConfig(path, overrides);
  if (variant.empty()) return base;
  std::string names;
  for (const VariantConfig& v : base.variants) {
    if (v.name != variant) {
      names += (names.empty() ? "\"" : ", \"") + v.name + "\"";
      continue;
    }
    std::vector<std::string> all = overrides;
    all.insert(all.end(), v.overrides.begin(), v.overrides.end());
    return loadConfig(path, all);
  }
  throw InputError(base.source_path + ": [[variants]]: no variant named \"" + variant +
                   "\"; expected one of " + (names.empty() ? std::string("(none)") : names));
}

}  // namespace

EnvironmentModel::EnvironmentModel(const std::string& config_path,
                                   const std::vector<std::string>& overrides,
                                   const std::string& variant)
    : config_(variantConfig(config_path, overrides, variant)),
      units_(config_.star.mass_msun, config_.star.radius_rsun),
      env_(buildEnvironment(config_)),
      probe_(std::make_unique<EnvironmentProbe>(config_, units_, env_)) {}

}  // namespace dustflow
