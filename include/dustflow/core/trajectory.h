#pragma once
// What one grain's integration produces. All values in the scaled units of docs/model.md §1
// (lengths R*, times t0, velocities R*/t0); the writer converts them for output.
#include <cstddef>
#include <string>
#include <vector>

#include "dustflow/core/state6.h"

namespace dustflow {

/// How a grain's integration ended (cf. REBOUND's REB_STATUS). Written to the output.
enum class GrainStatus : int {
  ReachedEnd = 0,       // reached t_end
  EscapedOutward = 1,   // r > r_max
  AccretedInward = 2,   // r < r_min (accreted or sublimated)
  LeftVertically = 3,   // |z|/ϱ > limit
  MaxSteps = 4,         // integrator.max_steps exhausted
  SolverFailure = 5,    // CVODE error (message recorded)
  StoppedAtTau = 6,     // a τ crossing with events.tau_terminal = true
  Sublimated = 7,       // grain temperature reached events.sublimation_temperature_k
};
// (An impossible start is an input error, exit 2, before any integration: no status for it.)
inline constexpr int kGrainStatusCount = 8;
const char* statusName(GrainStatus s);

/// Integration method in use (output variable `method`).
/// ArkImex and Dirk: ARKODE's additive IMEX and DIRK (integrator.method = "ark-imex", "dirk").
enum class Method : int { Adams = 0, Bdf = 1, ArkImex = 2, Dirk = 3 };

/// Root events (docs/model.md §8). Kinds kEventTauBase .. kEventTauBase + n_τ - 1 are τ-level
/// crossings; kind kEventTauBase + n_τ (sublimationEventKind) is the sublimation temperature.
enum EventKind : int { kEventRMin = 0, kEventRMax = 1, kEventZLimit = 2, kEventTauBase = 3 };
/// The event kind of the sublimation event for `n_tau_levels` configured τ levels.
inline int sublimationEventKind(size_t n_tau_levels) {
  return kEventTauBase + static_cast<int>(n_tau_levels);
}

/// Which radiation-pressure vector f a grain felt (output variable `field_weighting`;
/// docs/radiation_field.md "Non-grey field").
enum class FieldWeighting : int {
  None = 0,          // no field file (radiation mode off, radial or the T Tau form)
  GreyField = 1,     // a grey field file: one f for every grain
  GreyRatio = 2,     // a multi-band file, felt as the grey-grain f (no band efficiencies)
  GrainOptics = 3,   // a multi-band file weighted by the grain's own Mie Q_λ (optical_constants)
  FieldMedium = 4,   // a multi-band file weighted by the field medium's band Q_ext (same grain)
};
inline constexpr int kFieldWeightingCount = 5;
const char* fieldWeightingName(FieldWeighting w);

struct Sample {
  double t = 0.0;       // [t0]
  State6 y{};
  double tau = 0.0;     // radial optical depth at the grain
  double stokes = 0.0;  // St = Ω_K / μ
  double temperature_k = 0.0;  // grain temperature [K] (docs/outputs.md)
  Method method = Method::Adams;
};

struct Event {
  double t = 0.0;       // [t0]
  State6 y{};
  int kind = 0;         // EventKind; τ level index = kind - kEventTauBase
  int direction = 0;    // +1 increasing root function (τ increasing / leaving), -1 decreasing
  double tau_level = 0.0;  // the crossed τ level (kind >= kEventTauBase), else NaN
};

struct SolverCounters {
  long steps = 0;
  long rhs_evals = 0;
  long jac_evals = 0;
  long switches = 0;    // Adams <-> BDF hand-overs
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long bdf_steps = 0;  // the steps taken with BDF (of `steps`)
};

/// Residence times of one grain over [0, t_end], integrated on the solver's dense output
/// (engine/residence_clock.h). Times in [t0].
struct Residence {
  std::vector<double> above_temperature;  // time with T > analysis.temperature_levels_k[i]
  double exposed = 0.0;                   // time at τ < 1
};

/// The complete record of one grain.
struct Trajectory {
  int id = 0;
  int variant = 0;              // index into the run's [[variants]] (0 when there are none)
  std::string label;
  double radius_um = 0.0;       // grain radius [μm]
  double density_kg_m3 = 0.0;   // bulk density [kg m^-3]
  double q_star = 0.0;          // ⟨Q⟩* used
  double beta0 = 0.0;           // B of docs/model.md §3 (unattenuated |β|)
  FieldWeighting field_weighting = FieldWeighting::None;
  // Radius [μm] of the field file's species whose dust temperature is the grain's
  // (radiation.field_temperature with a multi-species file); 0: no species temperature.
  double temperature_species_radius_um = 0.0;
  State6 y0{};                  // initial state [scaled]
  std::vector<Sample> samples;
  std::vector<Event> events;
  GrainStatus status = GrainStatus::ReachedEnd;
  std::string message;          // solver message or reason, empty when none
  double t_end = 0.0;           // time the integration stopped [t0]
  SolverCounters counters;
  Residence residence;
};

}  // namespace dustflow
