#include "dustflow/radiative_transfer/grey_rt_flux.h"

#include "dustflow/core/units.h"

namespace dustflow::rt {

RadiationMoments diffuseMoments(const GreyMedium& medium, const MeridionalGrid* grid,
                                const std::vector<Direction>& directions,
                                const MarchControl& control, const SourceFunction& source,
                                double rho, double z, std::vector<RaySample>& scratch) {
  RadiationMoments out;
  for (const Direction& d : directions) {
    marchRay(medium, grid, control, rho, z, d.m, scratch);
    double intensity = 0.0;
    for (const RaySample& s : scratch) intensity += s.weight * source(s.rho, s.z);
    // The ray looks along m̂; the light it collects travels along -m̂.
    out.j += d.weight * intensity;
    out.f_rho -= d.weight * intensity * d.m[0];
    out.f_z -= d.weight * intensity * d.m[2];
  }
  out.j /= 4.0 * constants::kPi;
  return out;
}

}  // namespace dustflow::rt
