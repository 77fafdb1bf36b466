#pragma once
// Right-hand-side interface handed to the integrator wrapper (cf. Cantera FuncEval).
// Implementations may throw; the wrapper catches inside the SUNDIALS callbacks.
#include <stdexcept>

namespace dustflow {

/// Thrown by an OdeSystem for a recoverable failure (e.g. NaN in the RHS at a trial state):
/// the integrator retries with a smaller step. Any other exception is fatal.
class RecoverableOdeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  /// ẏ = f(t, y).
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  /// Dense Jacobian, row-major: jac[i * size() + j] = ∂f_i/∂y_j.
  virtual void jacobian(double t, const double* y, double* jac) = 0;
  virtual int rootCount() const = 0;
  /// Root functions g_k(t, y), k < rootCount().
  virtual void roots(double t, const double* y, double* g) = 0;

  /// The stiff part of the velocity equations as a linear relaxation, when the system has one
  /// (the ARK-IMEX split): for the second half of the components, the velocities v,
  /// v̇ = g(t, y) − μ (v − w) with μ >= 0 [1/t0] and w (size()/2 values) functions of t and the
  /// first half, the positions, only. Fills mu and w and returns true; false: no such split.
  virtual bool relaxation(double /*t*/, const double* /*y*/, double& /*mu*/, double* /*w*/) {
    return false;
  }
  /// ẏ without the relaxation term, f − (0, −μ (v − w)); only where relaxation() is true. The
  /// default evaluates both; a system can do it with one evaluation of its forces.
  virtual void explicitRhs(double t, const double* y, double* ydot) {
    const int n = size(), half = n / 2;
    double mu = 0.0, w[16];
    if (half > 16 || !relaxation(t, y, mu, w))
      throw std::logic_error("explicitRhs: the system has no relaxation split");
    rhs(t, y, ydot);
    for (int i = 0; i < half; ++i) ydot[half + i] += mu * (y[half + i] - w[i]);
  }
};

}  // namespace dustflow
