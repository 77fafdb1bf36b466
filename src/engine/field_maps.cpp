#include "dustflow/engine/field_maps.h"

#include <cmath>
#include <limits>

#include "dustflow/engine/environment_probe.h"

namespace dustflow {

FieldMaps computeFieldMaps(const Config& config, const UnitSystem& units, const Environment& env) {
  const FieldsConfig& fc = config.fields;
  FieldMaps out;
  for (int i = 0; i < fc.n_rho; ++i)
    out.rho_rstar.push_back(fc.rho_min_rstar +
                            (fc.rho_max_rstar - fc.rho_min_rstar) * i / (fc.n_rho - 1));
  for (int j = 0; j < fc.n_z; ++j)
    out.z_rstar.push_back(fc.z_min_rstar + (fc.z_max_rstar - fc.z_min_rstar) * j / (fc.n_z - 1));

  const EnvironmentProbe probe(config, units, env);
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
      const double rho = out.rho_rstar[i], z = out.z_rstar[j];
      if (!probe.inDomain(rho, z)) continue;
      const size_t k = static_cast<size_t>(j) * fc.n_rho + i;
      const EnvironmentPoint p = probe.at(rho, z, 0.0);
      const double values[] = {p.gas_density, p.dust_density, p.tau,     p.temperature_k, p.mu,
                               p.stokes,      p.beta[0],      p.beta[1], p.f[0],          p.f[1]};
      for (size_t v = 0; v < out.maps.size(); ++v) out.maps[v].data[k] = values[v];
    }
  }
  return out;
}

}  // namespace dustflow
