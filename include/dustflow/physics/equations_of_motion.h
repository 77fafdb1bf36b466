#pragma once
// Equations of motion of one grain in cylindrical coordinates, P3 eqs. 6-8 (and 13-15 with a
// moving gas), in scaled units (docs/model.md §2), with their analytic Jacobian.
#include <cmath>

#include "dustflow/core/state6.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {

/// ẏ = F(y) for y = (ϱ, φ, z, ϱ̇, φ̇, ż) given the local forces at (ϱ, z):
///   ϱ̈ = ϱ φ̇² − ϱ/r³ − μ (ϱ̇ − v_gas,ϱ) + β_ϱ/r²        (P3 eq. 6)
///   φ̈ = −2 ϱ̇ φ̇/ϱ − μ (φ̇ − v_gas,φ/ϱ)                  (P3 eq. 7)
///   z̈ = −z/r³ − μ (ż − v_gas,z) + β_z/r²                (P3 eq. 8)
/// where the gravity terms (−ϱ/r³, −z/r³) come from f.gravity (point mass for the discs;
/// analytic test environments may set others).
State6 equationsOfMotion(const State6& y, const LocalForces& f);

/// J = ∂F/∂y, row-major J[i][j] = ∂F_i/∂y_j. Exact given the gradients in `f`.
void equationsOfMotionJacobian(const State6& y, const LocalForces& f, double jac[6][6]);

/// Stiffness 1/St = μ/Ω_K with Ω_K = ϱ^-3/2 (docs/model.md §2).
inline double inverseStokes(double rho, double mu) { return mu * rho * std::sqrt(rho); }

}  // namespace dustflow
