#include "dustflow/engine/field_maps.h"

#include <cmath>
#include <limits>

#include "dustflow/engine/grain_optics.h"
#include "dustflow/physics/equations_of_motion.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {

FieldMaps computeFieldMaps(const Config& config, const UnitSystem& units,
                           const Environment& env) {
  const FieldsConfig& fc = config.fields;
  FieldMaps out;
  for (int i = 0; i < fc.n_rho; ++i)
    out.rho_rstar.push_back(fc.rho_min_rstar +
                            (fc.rho_max_rstar - fc.rho_min_rstar) * i / (fc.n_rho - 1));
  for (int j = 0; j < fc.n_z; ++j)
    out.z_rstar.push_back(fc.z_min_rstar + (fc.z_max_rstar - fc.z_min_rstar) * j / (fc.n_z - 1));

  GrainOpticsResolver resolver;
  const ResolvedOptics optics = resolver.resolve(config.grain, config.star.temperature_k);
  const GrainProperties grain{config.grain.radius_um, optics.density_kg_m3, optics.q_star};
  const double beta0 =
      config.radiation.mode == RadiationMode::Off ? 0.0 : radiationStrengthFor(config, grain);
  // f for the [grain]: with a multi-band field, weighted by its own efficiencies (P3 eq. 3).
  const RadiationField* field = grainFieldChoice(config, env, config.grain, resolver).field;
  const GrainForces forces =
      env.forcesFor(config, dragCoefficientFor(config, units, grain), beta0, field);
  const size_t n = static_cast<size_t>(fc.n_rho) * fc.n_z;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.maps = {
      {"D", "gas density relative to the rim midplane (P3 eq. 1)", "1", {}},
      {"dust_density", "dust density relative to the rim midplane, with the rim step", "1", {}},
      {"tau", "radial visual optical depth from the star (P3 eq. 2)", "1", {}},
      {"temperature", "gas temperature (VCh21 sec. 5.2 [R])", "K", {}},
      {"mu", "drag coefficient t0/t_stop for the [grain] (P3 eq. 9)", "1", {}},
      {"stokes", "local Stokes number Omega_K/mu for the [grain]", "1", {}},
      {"beta_rho", "cylindrical radial radiation pressure strength (P3 eq. 4)", "1", {}},
      {"beta_z", "vertical radiation pressure strength (P3 eq. 4)", "1", {}},
      {"f_r", "scaled radiation pressure vector, r component (P3 eq. 3)", "1", {}},
      {"f_theta", "scaled radiation pressure vector, theta component (P3 eq. 3)", "1", {}},
  };
  for (auto& m : out.maps) m.data.assign(n, nan);
  for (int j = 0; j < fc.n_z; ++j) {
    for (int i = 0; i < fc.n_rho; ++i) {
      const double rho = out.rho_rstar[i], z = out.z_rstar[j], r = std::hypot(rho, z);
      if (r < config.events.r_min_rstar || r > config.events.r_max_rstar ||
          std::abs(z) > config.events.max_z_over_rho * rho)
        continue;
      const size_t k = static_cast<size_t>(j) * fc.n_rho + i;
      const DiscSample s = env.disc->sample(rho, z, 0.0);
      const LocalForces f = forces.evaluate(rho, z, 0.0);
      RadiationFieldValue fv;
      if (config.radiation.mode == RadiationMode::Radial) fv.f_r = std::exp(-s.tau);
      if (field) fv = field->evaluate(rho, z, 0.0);
      const double values[] = {s.gas_density, env.disc->dustDensity(rho, z), s.tau, s.temperature_k,
                               f.mu, f.mu > 0 ? 1.0 / inverseStokes(rho, f.mu) : nan,
                               f.beta[0], f.beta[1], fv.f_r, fv.f_theta};
      for (size_t v = 0; v < out.maps.size(); ++v) out.maps[v].data[k] = values[v];
    }
  }
  return out;
}

}  // namespace dustflow
