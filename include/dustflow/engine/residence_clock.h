#pragma once
// Residence times along one trajectory (docs/outputs.md): the time a grain spends with
// its temperature above given levels and at τ < 1, integrated on the solver's dense output.
// Each accepted step [t_a, t_b] is split at its midpoint. In each half the indicators
// g_i = T - T_i and g_τ = 1 - τ are compared at both ends; where one changes sign, the crossing
// is located on the step's interpolant (Illinois false position, to kRootTolerance of the half
// step) and the time with g > 0 is added. The crossing times are thus as accurate as the
// interpolant, i.e. the integrator tolerance; an excursion that begins and ends inside one half
// step (shorter than h/2, h <= integrator.max_step_orbits orbits) is missed.
#include <functional>
#include <vector>

#include "dustflow/core/trajectory.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {

class ResidenceClock {
 public:
  /// The grain's conditions at t [t0] on the current step's interpolant.
  using ConditionsAt = std::function<GrainConditions(double)>;

  explicit ResidenceClock(std::vector<double> temperature_levels_k = {});

  /// Starts at t [t0] with conditions `c` there; clears the accumulated times.
  void start(double t, const GrainConditions& c);
  /// Advances from the clock's time over one step to t_end [t0], with the conditions at the
  /// step's midpoint t_mid and at t_end given; `at` is used only to locate crossings.
  void advance(double t_mid, const GrainConditions& mid, double t_end, const GrainConditions& end,
               const ConditionsAt& at);
  /// The clock's time [t0] (the end of the last step).
  double time() const { return t_; }
  /// Accumulated times [t0].
  const Residence& residence() const { return residence_; }

  /// Crossing-time tolerance, relative to the length of the half step searched.
  static constexpr double kRootTolerance = 1e-10;

 private:
  int indicatorCount() const { return static_cast<int>(levels_.size()) + 1; }
  double indicator(int i, const GrainConditions& c) const;
  double& accumulator(int i);
  void addInterval(double ta, const GrainConditions& ca, double tb, const GrainConditions& cb,
                   const ConditionsAt& at);
  double crossing(int i, double ta, double ga, double tb, double gb, const ConditionsAt& at) const;

  std::vector<double> levels_;
  double t_ = 0.0;
  GrainConditions last_;
  Residence residence_;
};

}  // namespace dustflow
