// ArkodeIntegrator (ARKODE ARKStep): the additive IMEX method with its direct stage solve and the
// DIRK method on analytic cases, with the error stated against the tolerance:
//   * an eccentric Keplerian orbit (e = 0.3) in cylindrical coordinates with a stiff drag
//     (μ = 10³ n) toward a gas that moves on the orbit's own velocity field, so that the orbit
//     is the solution (Kepler's equation); from near pericentre to near apocentre;
//   * a damped oscillator x'' = −ω² x − μ (x' − w) with a constant w: the drag is implicit
//     (IMEX), the spring explicit; closed-form solution;
//   * root events, stop times, failures raised in callbacks and moves.
#include "dustflow/numerics/arkode_integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace dustflow {
namespace {

/// The Kepler orbit of a = 1, e = 0.3 around a unit point mass (mean motion n = 1) at time t
/// [t0] after pericentre, in (ϱ, φ, z, ϱ̇, φ̇, ż); E − e sin E = t by Newton's method.
constexpr double kEcc = 0.3;
std::vector<double> keplerState(double t) {
  double E = t;
  for (int k = 0; k < 50; ++k) E -= (E - kEcc * std::sin(E) - t) / (1.0 - kEcc * std::cos(E));
  const double rho = 1.0 - kEcc * std::cos(E);
  const double nu = 2.0 * std::atan2(std::sqrt(1.0 + kEcc) * std::sin(0.5 * E),
                                     std::sqrt(1.0 - kEcc) * std::cos(0.5 * E));
  const double L = std::sqrt(1.0 - kEcc * kEcc);
  const double rho_dot = kEcc * std::sin(nu) / L;  // e sin ν / sqrt(a (1 − e²))
  return {rho, nu, 0.0, rho_dot, L / (rho * rho), 0.0};
}

/// (ϱ, φ, z, ϱ̇, φ̇, ż) around a unit point mass with a drag μ toward a gas moving with the
/// orbit's velocity field w(ϱ) = (sqrt(2 ε + 2/ϱ − L²/ϱ²), L/ϱ², 0) of the outgoing half
/// (ε = −1/2, L² = 1 − e²): the Kepler orbit feels no drag. One root function φ − π/2.
class DraggedOrbit final : public OdeSystem {
 public:
  explicit DraggedOrbit(double mu) : mu_(mu) {}
  double fail_after = -1.0;  // > 0: the RHS throws a fatal error from that time on [t0]
  int size() const override { return 6; }
  void rhs(double t, const double* y, double* d) override {
    explicitRhs(t, y, d);
    double w[3], mu = 0.0;
    relaxation(t, y, mu, w);
    for (int i = 0; i < 3; ++i) d[3 + i] -= mu * (y[3 + i] - w[i]);
  }
  void explicitRhs(double t, const double* y, double* d) override {
    if (fail_after > 0.0 && t > fail_after) throw std::runtime_error("environment gone");
    const double rho = y[0], z = y[2], r3 = std::pow(rho * rho + z * z, 1.5);
    d[0] = y[3];
    d[1] = y[4];
    d[2] = y[5];
    d[3] = rho * y[4] * y[4] - rho / r3;
    d[4] = -2.0 * y[3] * y[4] / rho;
    d[5] = -z / r3;
  }
  bool relaxation(double, const double* y, double& mu, double* w) override {
    const double rho = y[0], L2 = 1.0 - kEcc * kEcc;
    mu = mu_;
    w[0] = std::sqrt(std::max(0.0, -1.0 + 2.0 / rho - L2 / (rho * rho)));
    w[1] = std::sqrt(L2) / (rho * rho);
    w[2] = 0.0;
    return true;
  }
  void jacobian(double t, const double* y, double* j) override {  // central differences
    const double h = 1e-7;
    double yp[6], ym[6], fp[6], fm[6];
    for (int c = 0; c < 6; ++c) {
      for (int k = 0; k < 6; ++k) yp[k] = ym[k] = y[k];
      yp[c] += h;
      ym[c] -= h;
      rhs(t, yp, fp);
      rhs(t, ym, fm);
      for (int r = 0; r < 6; ++r) j[r * 6 + c] = (fp[r] - fm[r]) / (2.0 * h);
    }
  }
  int rootCount() const override { return 1; }
  void roots(double, const double* y, double* g) override { g[0] = y[1] - 0.5 * M_PI; }

 private:
  double mu_;
};

/// Three uncoupled damped oscillators x_i'' = −ω² x_i − μ (x_i' − w): the IMEX split puts the
/// drag in the implicit part and the spring in the explicit one.
class DampedOscillators final : public OdeSystem {
 public:
  static constexpr double kOmega = 1.0, kMu = 0.5, kW = 0.2;
  int size() const override { return 6; }
  void rhs(double, const double* y, double* d) override {
    for (int i = 0; i < 3; ++i) {
      d[i] = y[3 + i];
      d[3 + i] = -kOmega * kOmega * y[i] - kMu * (y[3 + i] - kW);
    }
  }
  void explicitRhs(double, const double* y, double* d) override {
    for (int i = 0; i < 3; ++i) {
      d[i] = y[3 + i];
      d[3 + i] = -kOmega * kOmega * y[i];
    }
  }
  bool relaxation(double, const double*, double& mu, double* w) override {
    mu = kMu;
    w[0] = w[1] = w[2] = kW;
    return true;
  }
  void jacobian(double, const double*, double* j) override {
    for (int k = 0; k < 36; ++k) j[k] = 0.0;
    for (int i = 0; i < 3; ++i) {
      j[i * 6 + 3 + i] = 1.0;
      j[(3 + i) * 6 + i] = -kOmega * kOmega;
      j[(3 + i) * 6 + 3 + i] = -kMu;
    }
  }
  int rootCount() const override { return 0; }
  void roots(double, const double*, double*) override {}

  /// x(t) from x(0) = x0, x'(0) = 0: the particular solution x_p = μ w / ω², plus the
  /// underdamped homogeneous part.
  static double exact(double x0, double t) {
    const double xp = kMu * kW / (kOmega * kOmega);
    const double a = 0.5 * kMu, wd = std::sqrt(kOmega * kOmega - a * a);
    const double c = x0 - xp;
    return xp + std::exp(-a * t) * (c * std::cos(wd * t) + c * a / wd * std::sin(wd * t));
  }
};

/// Steps to t_end (a stop time) and returns the final state.
std::vector<double> integrateTo(ArkodeIntegrator& s, double t_end) {
  s.setStopTime(t_end);
  for (int k = 0; k < 1000000; ++k) {
    const StepResult r = s.step(t_end);
    if (r.status == StepStatus::StopTime) break;
    if (r.status != StepStatus::Step && r.status != StepStatus::Root)
      throw std::runtime_error("integration failed: " + s.lastError());
  }
  return std::vector<double>(s.state(), s.state() + 6);
}

/// The largest state error on the Kepler arc from t = 0.3 to 2.8 (pericentre at 0, apocentre
/// at π), against Kepler's equation.
constexpr double kArcStart = 0.3, kArcEnd = 2.8;
double orbitError(RungeKuttaMethod m, double rtol) {
  DraggedOrbit orbit(1e3);  // μ = 10³ n: stiff drag
  ArkodeIntegrator s(m, 6, 1);
  const std::vector<double> y0 = keplerState(kArcStart);
  s.start(orbit, kArcStart, y0.data(), rtol, std::vector<double>(6, rtol * 1e-2), 1000000);
  const std::vector<double> y = integrateTo(s, kArcEnd), exact = keplerState(kArcEnd);
  double e = 0.0;
  for (int i = 0; i < 6; ++i) e = std::max(e, std::abs(y[i] - exact[i]));
  return e;
}

double oscillatorError(RungeKuttaMethod m, double rtol) {
  DampedOscillators osc;
  ArkodeIntegrator s(m, 6, 0);
  const double y0[6] = {1.0, -0.5, 2.0, 0.0, 0.0, 0.0};
  s.start(osc, 0.0, y0, rtol, std::vector<double>(6, rtol * 1e-2), 1000000);
  const double t_end = 20.0;
  const std::vector<double> y = integrateTo(s, t_end);
  double e = 0.0;
  for (int i = 0; i < 3; ++i) e = std::max(e, std::abs(y[i] - DampedOscillators::exact(y0[i], t_end)));
  return e;
}

const RungeKuttaMethod kMethods[] = {RungeKuttaMethod::ImexAdditive, RungeKuttaMethod::Dirk};
const char* nameOf(RungeKuttaMethod m) {
  return m == RungeKuttaMethod::ImexAdditive ? "ark-imex" : "dirk";
}

// rtol 1e-6 and 1e-9 (atol = rtol/100): the error on the Kepler arc stays within 100 rtol and
// drops by at least 30x when the tolerance drops by 1000x.
TEST(ArkodeIntegrator, KeplerArcWithStiffDragErrorScalesWithTolerance) {
  for (RungeKuttaMethod m : kMethods) {
    const double loose = orbitError(m, 1e-6), tight = orbitError(m, 1e-9);
    EXPECT_LT(loose, 1e-4) << nameOf(m);
    EXPECT_LT(tight, 1e-7) << nameOf(m);
    EXPECT_LT(tight, loose / 30.0) << nameOf(m) << ": " << loose << " -> " << tight;
  }
}

// rtol 1e-6 and 1e-9: the oscillators' error at t = 20 against the closed form, within 100 rtol
// and at least 30x smaller at the tighter tolerance.
TEST(ArkodeIntegrator, DampedOscillatorMatchesTheClosedFormAtTheStatedTolerance) {
  for (RungeKuttaMethod m : kMethods) {
    const double loose = oscillatorError(m, 1e-6), tight = oscillatorError(m, 1e-9);
    EXPECT_LT(loose, 1e-4) << nameOf(m);
    EXPECT_LT(tight, 1e-7) << nameOf(m);
    EXPECT_LT(tight, loose / 30.0) << nameOf(m) << ": " << loose << " -> " << tight;
  }
}

/// The time after pericentre at which the true anomaly is π/2 (cos ν = 0: cos E = e).
double quarterAnomalyTime() {
  const double E = std::acos(kEcc);
  return E - kEcc * std::sin(E);
}

TEST(ArkodeIntegrator, RootOfThePhaseIsFoundWhereKeplersEquationPutsIt) {
  for (RungeKuttaMethod m : kMethods) {
    DraggedOrbit orbit(1e3);
    ArkodeIntegrator s(m, 6, 1);
    const std::vector<double> y0 = keplerState(kArcStart);
    s.start(orbit, kArcStart, y0.data(), 1e-9, std::vector<double>(6, 1e-11), 100000);
    StepResult r;
    for (int k = 0; k < 100000 && r.status != StepStatus::Root; ++k) {
      r = s.step(kArcEnd);
      ASSERT_TRUE(r.status == StepStatus::Step || r.status == StepStatus::Root) << s.lastError();
    }
    ASSERT_EQ(r.roots_found.size(), 1u);
    EXPECT_EQ(r.roots_found[0], 1) << nameOf(m);
    EXPECT_NEAR(r.t, quarterAnomalyTime(), 1e-7) << nameOf(m);
    double y[6];
    s.interpolate(r.t, y);
    EXPECT_NEAR(y[1], 0.5 * M_PI, 1e-7) << nameOf(m);
    EXPECT_GT(s.counters().steps, 0);
    EXPECT_GT(s.counters().rhs_evals, 0);
  }
}

TEST(ArkodeIntegrator, FatalCallbackErrorEndsTheIntegrationWithItsCause) {
  for (RungeKuttaMethod m : kMethods) {
    DraggedOrbit orbit(1e3);
    orbit.fail_after = 1.5;
    ArkodeIntegrator s(m, 6, 1);
    const std::vector<double> y0 = keplerState(kArcStart);
    s.start(orbit, kArcStart, y0.data(), 1e-8, std::vector<double>(6, 1e-10), 100000);
    StepResult r;
    for (int k = 0; k < 100000 && (r.status == StepStatus::Step || r.status == StepStatus::Root);
         ++k)
      r = s.step(kArcEnd);
    EXPECT_EQ(r.status, StepStatus::Failure) << nameOf(m);
    EXPECT_NE(s.lastError().find("environment gone"), std::string::npos) << s.lastError();
    EXPECT_EQ(s.lastCallbackError(), "environment gone");
  }
}

TEST(ArkodeIntegrator, RestartsAndMovesKeepTheSolver) {
  DampedOscillators osc;
  ArkodeIntegrator a(RungeKuttaMethod::ImexAdditive, 6, 0);
  const double y0[6] = {1.0, -0.5, 2.0, 0.0, 0.0, 0.0};
  const std::vector<double> atol(6, 1e-11);
  a.start(osc, 0.0, y0, 1e-9, atol, 100000);
  integrateTo(a, 5.0);
  ArkodeIntegrator b(std::move(a));
  const std::vector<double> y5(b.state(), b.state() + 6);
  b.start(osc, 5.0, y5.data(), 1e-9, atol, 100000);  // restart (ARKStepReInit) at t = 5
  const std::vector<double> y = integrateTo(b, 20.0);
  EXPECT_NEAR(y[0], DampedOscillators::exact(1.0, 20.0), 1e-7);
  EXPECT_NEAR(y[2], DampedOscillators::exact(2.0, 20.0), 1e-7);
}

/// A system without the relaxation split.
class NoSplit final : public OdeSystem {
 public:
  int size() const override { return 6; }
  void rhs(double, const double*, double* d) override {
    for (int i = 0; i < 6; ++i) d[i] = 0.0;
  }
  void jacobian(double, const double*, double* j) override {
    for (int i = 0; i < 36; ++i) j[i] = 0.0;
  }
  int rootCount() const override { return 0; }
  void roots(double, const double*, double*) override {}
};

TEST(ArkodeIntegrator, ImexNeedsARelaxationSplit) {
  NoSplit sys;
  ArkodeIntegrator s(RungeKuttaMethod::ImexAdditive, 6, 0);
  const double y0[6] = {1, 0, 0, 0, 0, 0};
  EXPECT_THROW(s.start(sys, 0.0, y0, 1e-8, std::vector<double>(6, 1e-10), 100),
               std::invalid_argument);
  ArkodeIntegrator d(RungeKuttaMethod::Dirk, 6, 0);  // DIRK integrates any system
  EXPECT_NO_THROW(d.start(sys, 0.0, y0, 1e-8, std::vector<double>(6, 1e-10), 100));
}

}  // namespace
}  // namespace dustflow
