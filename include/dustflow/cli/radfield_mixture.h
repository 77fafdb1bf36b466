#pragma once
// `dustflow radfield` with [[radfield.species]] or radfield.rim = "sublimation": the band field
// of a grain mixture, with the rim fixed or shaped by sublimation (docs/radiation_field.md
// "Grain mixtures and the sublimation rim").
#include <string>
#include <vector>

#include "dustflow/cli/commands.h"
#include "dustflow/config/config.h"
#include "dustflow/io/radiation_field_table.h"
#include "dustflow/physics/herbig_ae_disc.h"
#include "dustflow/radiative_transfer/grey_radiative_transfer.h"

namespace dustflow {

/// The band edges [μm] of [radfield]: band_edges_um, or n_bands log-spaced ones.
std::vector<double> radfieldBandEdges(const RadfieldConfig& rf);

/// True when the configuration asks for the mixture solver.
bool wantsMixtureField(const RadfieldConfig& rf);

/// The species of the mixture: [[radfield.species]], or the medium grain of [radfield] alone.
std::vector<RadfieldSpecies> mixtureSpecies(const RadfieldConfig& rf);

struct MixtureField {
  RadiationFieldTable table;  // without the common provenance attributes
  std::string summary;        // the solve's report (one paragraph per line)
  bool converged = false;     // the field's iteration and, for a sublimation rim, its front
};

/// Solves the configured mixture on `disc` (progress: the solver stages and "sublimation").
MixtureField solveMixtureField(const CommandOptions& opt, const Config& config,
                               const HerbigAeDisc& disc, const rt::StageProgress& progress);

}  // namespace dustflow
