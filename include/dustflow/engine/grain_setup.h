#pragma once
// From a configured grain start to the initial state: the start position (possibly on a τ
// surface) and the initial velocity modes of VČ21 §5.5 [R] (docs/model.md §4).
#include "dustflow/config/config.h"
#include "dustflow/core/trajectory.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {

/// z [R*] of the τ = tau0 surface at cylindrical radius rho (upper half), by bisection.
/// Throws InputError if the surface does not exist at that ϱ.
double heightOfTauSurface(const DiscEnvironment& disc, double rho, double tau0, double s_max);

/// Initial velocity at (ϱ, z) for the given mode, returned as the full state.
///  gas:       co-moving with the gas;
///  steady:    local steady drift (all accelerations zero at fixed position), docs/model.md §4;
///  keplerian: φ̇ = ϱ^-3/2, ϱ̇ = ż = 0.
State6 initialState(double rho, double phi, double z, InitialVelocity mode,
                    const GrainForces& forces);

}  // namespace dustflow
