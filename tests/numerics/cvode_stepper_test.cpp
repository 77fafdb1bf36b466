// The CVODE calls every solver wrapper shares (CvodeStepper): driven through the base class on
// the dense Adams and BDF wrappers and on the KLU batch, on y' = -λ y (y = e^-λt).
#include "dustflow/numerics/cvode_stepper.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>

#include "dustflow/numerics/cvode_integrator.h"
#include "dustflow/numerics/klu_batch_integrator.h"

namespace dustflow {
namespace {

constexpr double kLambda = 2.0;

/// Six independent decays y_i' = -λ y_i, one root function y_0 - 1/2 (at t = ln 2 / λ);
/// `fail_after` > 0 makes the RHS throw a fatal error from that time on.
class Decay final : public OdeSystem, public BlockOdeSystem {
 public:
  double fail_after = -1.0;
  int size() const override { return 6; }
  int blockCount() const override { return 1; }
  int blockSize() const override { return 6; }
  void rhs(double t, const double* y, double* d) override {
    if (fail_after > 0 && t > fail_after) throw std::runtime_error("environment gone");
    for (int i = 0; i < 6; ++i) d[i] = -kLambda * y[i];
  }
  void jacobian(double, const double*, double* j) override {
    for (int i = 0; i < 36; ++i) j[i] = i % 7 == 0 ? -kLambda : 0.0;
  }
  void blockJacobian(double t, int, const double* y, double* j) override { jacobian(t, y, j); }
  std::vector<char> blockPattern() const override { return std::vector<char>(36, 0); }
  int rootCount() const override { return 1; }
  void roots(double, const double* y, double* g) override { g[0] = y[0] - 0.5; }
};

struct Case {
  const char* name;
  std::function<std::unique_ptr<CvodeStepper>(Decay&, double rtol)> make;
};

std::vector<Case> cases() {
  const std::vector<double> atol(6, 1e-12);
  auto dense = [atol](MultistepMethod m) {
    return [atol, m](Decay& sys, double rtol) {
      auto s = std::make_unique<CvodeIntegrator>(m, 6, 1);
      s->start(sys, 0.0, std::vector<double>(6, 1.0).data(), rtol, atol, 100000);
      return std::unique_ptr<CvodeStepper>(std::move(s));
    };
  };
  return {{"adams", dense(MultistepMethod::Adams)},
          {"bdf", dense(MultistepMethod::Bdf)},
          {"klu-batch", [atol](Decay& sys, double rtol) {
             auto s = std::make_unique<KluBatchIntegrator>(1, 6, 1);
             s->start(sys, 0.0, std::vector<double>(6, 1.0).data(), rtol, atol, 100000);
             return std::unique_ptr<CvodeStepper>(std::move(s));
           }}};
}

TEST(CvodeStepper, StepsRootsStopTimeDenseOutputAndCounters) {
  const double rtol = 1e-9;
  for (const Case& c : cases()) {
    Decay sys;
    std::unique_ptr<CvodeStepper> s = c.make(sys, rtol);
    s->setStopTime(1.0);
    s->setMaxStep(0.05);
    bool root_seen = false;
    StepResult r;
    double t_prev = 0.0;
    int guard = 0;
    do {
      r = s->step(1.0);
      ASSERT_LT(++guard, 10000) << c.name << " stuck at t = " << r.t << " status "
                                << static_cast<int>(r.status);
      ASSERT_NE(r.status, StepStatus::Failure) << c.name << ": " << s->lastError();
      EXPECT_LE(std::abs(s->lastStepSize()), 0.05 * (1 + 1e-12)) << c.name;
      EXPECT_GT(s->nextStepSize(), 0.0) << c.name;
      if (r.status == StepStatus::Root) {
        root_seen = true;
        ASSERT_EQ(r.roots_found.size(), 1u);
        EXPECT_EQ(r.roots_found[0], -1) << c.name;  // y_0 - 1/2 decreasing
        EXPECT_NEAR(r.t, std::log(2.0) / kLambda, 1e-7) << c.name;
      }
      // Dense output inside the last step, at the step's accuracy.
      const double tm = 0.5 * (t_prev + r.t);
      double ym[6];
      s->interpolate(tm, ym);
      EXPECT_NEAR(ym[3], std::exp(-kLambda * tm), 1e3 * rtol) << c.name << " t = " << tm;
      t_prev = r.t;
    } while (r.status != StepStatus::StopTime);
    EXPECT_TRUE(root_seen) << c.name;
    EXPECT_DOUBLE_EQ(r.t, 1.0) << c.name;  // stopped exactly at the stop time
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(s->state()[i], std::exp(-kLambda), 1e3 * rtol) << c.name;
    const IntegratorCounters n = s->counters();
    EXPECT_GE(n.steps, 20) << c.name;  // h_max = 0.05 over t = 1
    EXPECT_GT(n.rhs_evals, n.steps) << c.name;
    EXPECT_EQ(n.jac_evals > 0, std::string(c.name) != "adams") << c.name;
    EXPECT_TRUE(s->lastError().empty()) << c.name;
  }
}

TEST(CvodeStepper, ACallbackExceptionIsAFailureNamingTheSolverAndTheCause) {
  for (const Case& c : cases()) {
    Decay sys;
    sys.fail_after = 0.3;
    std::unique_ptr<CvodeStepper> s = c.make(sys, 1e-8);
    StepResult r;
    int guard = 0;
    do r = s->step(1.0);
    while (r.status != StepStatus::Failure && r.t < 1.0 && ++guard < 10000);
    ASSERT_EQ(r.status, StepStatus::Failure) << c.name << " t = " << r.t << ": " << s->lastError();
    EXPECT_NE(s->lastError().find("CVode"), std::string::npos) << s->lastError();
    EXPECT_NE(s->lastError().find("[cause: environment gone]"), std::string::npos)
        << s->lastError();
    EXPECT_EQ(s->lastCallbackError(), "environment gone") << c.name;
  }
}

/// Integrates the decay to t = 3 with `options` (set before start) and returns the counters;
/// `y0` receives y_0(3).
IntegratorCounters decayWith(MultistepMethod m, const CvodeOptions* options, double& y0) {
  Decay sys;
  CvodeIntegrator s(m, 6, 1);
  if (options) s.setOptions(*options);
  s.start(sys, 0.0, std::vector<double>(6, 1.0).data(), 1e-8, std::vector<double>(6, 1e-12),
          100000);
  s.setStopTime(3.0);
  StepResult r;
  do r = s.step(3.0);
  while (r.status == StepStatus::Step || r.status == StepStatus::Root);
  EXPECT_EQ(r.status, StepStatus::StopTime) << s.lastError();
  y0 = s.state()[0];
  return s.counters();
}

TEST(CvodeStepper, CvodeOptionsReachTheSolverAndDefaultsChangeNothing) {
  const double exact = std::exp(-3.0 * kLambda);
  for (MultistepMethod m : {MultistepMethod::Adams, MultistepMethod::Bdf}) {
    double y_none = 0, y_default = 0, y_order1 = 0;
    const IntegratorCounters none = decayWith(m, nullptr, y_none);
    const CvodeOptions defaults;
    const IntegratorCounters same = decayWith(m, &defaults, y_default);
    EXPECT_EQ(same.steps, none.steps);
    EXPECT_EQ(y_default, y_none);  // bitwise: all-zero options are CVODE's defaults
    CvodeOptions order1;
    order1.max_order_bdf = 1;
    order1.max_order_adams = 1;
    const IntegratorCounters first = decayWith(m, &order1, y_order1);
    // A first-order method needs far more steps than the variable-order default; its global
    // error sums the local errors of all of them (~2e4 rtol here: bound 1e5 rtol).
    EXPECT_GT(first.steps, 5 * none.steps) << first.steps << " vs " << none.steps;
    EXPECT_NEAR(y_order1, exact, 1e5 * 1e-8 * exact);
    EXPECT_NEAR(y_none, exact, 1e2 * 1e-8 * exact);
  }
}

TEST(CvodeStepper, ARejectedCvodeOptionNamesTheCall) {
  CvodeOptions o;
  o.max_order_bdf = 9;  // BDF has at most order 5: CVODE refuses to raise it
  double y = 0;
  EXPECT_THROW(
      {
        try {
          decayWith(MultistepMethod::Bdf, &o, y);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("CVodeSetMaxOrd"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace dustflow
