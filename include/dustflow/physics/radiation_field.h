#pragma once
// The scaled radiation-pressure vector f = f_r r̂ + f_θ θ̂ (P3 eq. 3) as a field over the
// meridional plane. θ is the colatitude and θ̂ points toward the midplane for z > 0
// (docs/model.md §1). Implementations: imported tables and the computed grey field.

namespace dustflow {

struct RadiationFieldValue {
  double f_r = 0.0, f_theta = 0.0;
  double d_f_r[2] = {0.0, 0.0};      // ∂f_r/∂(ϱ, z) [1/R*]
  double d_f_theta[2] = {0.0, 0.0};  // ∂f_θ/∂(ϱ, z) [1/R*]
};

class RadiationField {
 public:
  virtual ~RadiationField() = default;
  /// f at (ϱ, z) [R*], time t [t0]. Must honour the mirror symmetry of docs/model.md §3
  /// (f_ϱ even and f_z odd in z, i.e. f_r even and f_θ odd).
  virtual RadiationFieldValue evaluate(double rho, double z, double t) const = 0;
  /// The same where the caller already holds the disc's τ and ∇τ [1/R*] at (ϱ, z, t), as the
  /// right-hand side does (GrainForces): a field whose stellar part is the disc's own e^-τ uses
  /// them instead of sampling the disc a second time. By default they are not needed.
  virtual RadiationFieldValue evaluateWithTau(double rho, double z, double t, double /*tau*/,
                                              const double* /*d_tau*/) const {
    return evaluate(rho, z, t);
  }
};

}  // namespace dustflow
