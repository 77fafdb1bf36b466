#include "dustflow/engine/residence_clock.h"

#include <cmath>
#include <utility>

namespace dustflow {

ResidenceClock::ResidenceClock(std::vector<double> temperature_levels_k)
    : levels_(std::move(temperature_levels_k)) {
  residence_.above_temperature.assign(levels_.size(), 0.0);
}

void ResidenceClock::start(double t, const GrainConditions& c) {
  t_ = t;
  last_ = c;
  residence_.above_temperature.assign(levels_.size(), 0.0);
  residence_.exposed = 0.0;
}

// g > 0 while the grain is above level i (T > T_i), or exposed (τ < 1) for the last indicator.
double ResidenceClock::indicator(int i, const GrainConditions& c) const {
  return i < static_cast<int>(levels_.size()) ? c.temperature_k - levels_[i] : 1.0 - c.tau;
}

double& ResidenceClock::accumulator(int i) {
  return i < static_cast<int>(levels_.size()) ? residence_.above_temperature[i]
                                              : residence_.exposed;
}

// The root of indicator i in (ta, tb), where ga and gb differ in sign: Illinois false position
// on the interpolant, stopped when the bracket is below kRootTolerance (tb - ta).
double ResidenceClock::crossing(int i, double ta, double ga, double tb, double gb,
                                const ConditionsAt& at) const {
  const double tol = kRootTolerance * (tb - ta);
  int side = 0;
  for (int iter = 0; iter < 100 && tb - ta > tol; ++iter) {
    double tc = (ta * gb - tb * ga) / (gb - ga);
    if (!(tc > ta && tc < tb)) tc = 0.5 * (ta + tb);
    const double gc = indicator(i, at(tc));
    if (gc == 0.0) return tc;
    if ((gc > 0.0) == (ga > 0.0)) {
      ta = tc;
      ga = gc;
      if (side == -1) gb *= 0.5;
      side = -1;
    } else {
      tb = tc;
      gb = gc;
      if (side == 1) ga *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (ta + tb);
}

void ResidenceClock::addInterval(double ta, const GrainConditions& ca, double tb,
                                 const GrainConditions& cb, const ConditionsAt& at) {
  if (!(tb > ta)) return;
  for (int i = 0; i < indicatorCount(); ++i) {
    const double ga = indicator(i, ca), gb = indicator(i, cb);
    const bool above_a = ga > 0.0, above_b = gb > 0.0;
    if (above_a && above_b) {
      accumulator(i) += tb - ta;
    } else if (above_a != above_b) {
      const double tc = crossing(i, ta, ga, tb, gb, at);
      accumulator(i) += above_b ? tb - tc : tc - ta;
    }
  }
}

void ResidenceClock::advance(double t_mid, const GrainConditions& mid, double t_end,
                             const GrainConditions& end, const ConditionsAt& at) {
  if (!(t_end > t_)) return;
  if (t_mid > t_ && t_mid < t_end) {
    addInterval(t_, last_, t_mid, mid, at);
    addInterval(t_mid, mid, t_end, end, at);
  } else {
    addInterval(t_, last_, t_end, end, at);
  }
  t_ = t_end;
  last_ = end;
}

}  // namespace dustflow
