#pragma once
// A configured run: the environment built once, the grains prepared (start positions and
// velocities checked before any integration), and the ensemble integrated by worker threads.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/trajectory.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/grain_radiation_fields.h"
#include "dustflow/numerics/cvode_stepper.h"
#include "dustflow/physics/disc_environment.h"
#include "dustflow/physics/grain_forces.h"
#include "dustflow/physics/radiation_field.h"

namespace dustflow {

struct PreparedGrain;
class MhdWindEnvironment;

/// What the grains move through: the disc (gas, τ, T) and, for radiation.mode = "field" or
/// "ttau_field", the radiation-pressure field.
struct Environment {
  std::unique_ptr<DiscEnvironment> disc;
  /// The disc whose τ places the [[grains]] tau = ... starts when it is not `disc`
  /// (disc.start_tau = "analytic" with disc.tau_source = "field"); null: `disc`.
  std::unique_ptr<DiscEnvironment> start_disc;
  const DiscEnvironment& startDisc() const { return start_disc ? *start_disc : *disc; }
  std::unique_ptr<GrainRadiationFields> fields;  // radiation.mode = "field": per-grain fields
  std::unique_ptr<RadiationField> ttau_field;    // radiation.mode = "ttau_field"
  /// The field of a grain without band efficiencies (the grey-grain f); null without a field.
  const RadiationField* field = nullptr;
  /// The grain temperature's source when the run uses a field file holding a temperature and
  /// the disc does not already take it (radiation.field_temperature = false); else null.
  const TabulatedRadiationField* temperature_field = nullptr;
  /// The forces on a grain with drag coefficient K and strength B that feels `grain_field`
  /// (null: `field`).
  GrainForces forcesFor(const Config& config, double drag_coefficient, double beta0,
                        const RadiationField* grain_field = nullptr) const;
  /// The forces on a prepared grain, with its own radiation field.
  GrainForces forcesFor(const Config& config, const PreparedGrain& grain) const;
};

/// Builds the environment of config.disc on a grid covering the [events] domain, and loads
/// the radiation field when configured. `threads` workers build the Herbig Ae τ grid (the run's
/// --threads; 1, the default of --threads, on the calling thread; the grid is the same for any).
Environment buildEnvironment(const Config& config, int threads = 1);

/// Reads config.field_file (netCDF or ASCII table) and places it so that the field's R_in lands
/// on config.field_r_in_rstar (or disc_r_in_rstar when that is 0). With `disc`, the stellar part
/// e^-τ r̂ is the disc's own and the region outside the table falls back to it (radial-only
/// limit). Throws InputError.
std::unique_ptr<RadiationField> loadRadiationField(const RadiationConfig& config,
                                                   double disc_r_in_rstar,
                                                   const DiscEnvironment* disc);

/// As above without a disc: the stellar part comes from the file's `tau` variable (required),
/// held at its table-edge value outside the table. Prefer the overload with the disc.
std::unique_ptr<RadiationField> loadRadiationField(const RadiationConfig& config,
                                                   double disc_r_in_rstar);

/// Opens the MHD series of mhd.directory (mhd.format) and builds the T Tau wind environment
/// from it (MhdWindEnvironment, up to the first dump at or after t_end [t0]). Throws InputError.
std::unique_ptr<MhdWindEnvironment> loadMhdWindEnvironment(const MhdConfig& mhd,
                                                           const DiscConfig& disc,
                                                           const StarConfig& star, double t_end);

class GrainOpticsResolver;

/// The radiation field a grain of configuration `grain` feels, and how it was chosen
/// (grain.q_bands; docs/radiation_field.md "Non-grey field"). Throws InputError.
struct GrainFieldChoice {
  FieldWeighting weighting = FieldWeighting::None;
  const RadiationField* field = nullptr;
};
GrainFieldChoice grainFieldChoice(const Config& config, const Environment& env,
                                  const GrainConfig& grain, GrainOpticsResolver& optics);

/// A grain ready to integrate.
struct PreparedGrain {
  GrainProperties properties;
  double drag_coefficient = 0.0;  // K of P3 eq. 9
  double beta0 = 0.0;             // B of P3 eq. 4
  const RadiationField* field = nullptr;  // the field this grain feels (owned by Environment)
  // radiation.field_temperature = true with a multi-species field file: the species whose dust
  // temperature is the grain's (index into greyField().speciesRadii_um()); -1: none.
  long temperature_species = -1;
  Trajectory trajectory;          // id, label, grain data and y0 filled in
};

/// Resolves start heights (τ surfaces), initial velocities and domain checks. Throws
/// InputError naming the config file and the [[grains]] line.
std::vector<PreparedGrain> prepareGrains(const Config& config, const UnitSystem& units,
                                         const Environment& env);

/// A note for the user when some grains feel a multi-band field as grey grains (they have no
/// band efficiencies: field_weighting = grey_ratio), else "".
std::string fieldWeightingNote(const std::vector<PreparedGrain>& grains);

/// Receives each finished trajectory (serialised: one call at a time, in completion order).
using TrajectorySink = std::function<void(Trajectory&&)>;

/// Integrates every grain with `threads` workers (each owning one Adams and one BDF solver,
/// reused per grain) and hands each finished trajectory to `sink`. One grain's failure is its
/// status and never stops the others. When `cancel` is raised the workers stop; grains in flight
/// are dropped (not passed to the sink). Returns the number of grains completed. `cvode`: CVODE's
/// own options for the per-grain solvers (measured in bench/; not used by "klu-batch").
size_t integrateGrains(const Config& config, const UnitSystem& units, const Environment& env,
                       std::vector<PreparedGrain> grains, int threads, const TrajectorySink& sink,
                       const std::atomic<bool>* cancel = nullptr, const CvodeOptions& cvode = {});

}  // namespace dustflow
