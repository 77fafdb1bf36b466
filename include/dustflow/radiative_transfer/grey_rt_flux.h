#pragma once
// Grey radiative transfer (docs/model.md §7), part 4: the diffuse radiation moments at a point,
// J_diff = (1/4π) ∮ I dΩ and F_diff = ∮ I n̂ dΩ, from backward rays through a given source
// function S(ϱ, z) (units σT*⁴/π; F in the same units, so that a surface emitting σT⁴ has
// F = π (T/T*)⁴).
#include <functional>
#include <vector>

#include "dustflow/radiative_transfer/grey_rt_medium.h"
#include "dustflow/radiative_transfer/grey_rt_rays.h"

namespace dustflow::rt {

struct RadiationMoments {
  double j = 0.0;      // mean intensity of the diffuse field
  double f_rho = 0.0;  // flux, cylindrical radial component
  double f_z = 0.0;    // flux, vertical component (F_φ = 0 by symmetry)
};

using SourceFunction = std::function<double(double rho, double z)>;

/// Moments at (ϱ, z) of the meridional plane. `scratch` is reused between calls.
RadiationMoments diffuseMoments(const GreyMedium& medium, const MeridionalGrid* grid,
                                const std::vector<Direction>& directions,
                                const MarchControl& control, const SourceFunction& source,
                                double rho, double z, std::vector<RaySample>& scratch);

}  // namespace dustflow::rt
