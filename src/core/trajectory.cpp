#include "dustflow/core/trajectory.h"

namespace dustflow {

const char* statusName(GrainStatus s) {
  switch (s) {
    case GrainStatus::ReachedEnd:
      return "reached_t_end";
    case GrainStatus::EscapedOutward:
      return "escaped_outward";
    case GrainStatus::AccretedInward:
      return "accreted_inward";
    case GrainStatus::LeftVertically:
      return "left_domain_vertically";
    case GrainStatus::MaxSteps:
      return "max_steps";
    case GrainStatus::SolverFailure:
      return "solver_failure";
    case GrainStatus::StoppedAtTau:
      return "stopped_at_tau";
    case GrainStatus::Sublimated:
      return "sublimated";
  }
  return "unknown";
}

const char* fieldWeightingName(FieldWeighting w) {
  switch (w) {
    case FieldWeighting::None:
      return "no_field";
    case FieldWeighting::GreyField:
      return "grey_field";
    case FieldWeighting::GreyRatio:
      return "grey_ratio";
    case FieldWeighting::GrainOptics:
      return "grain_optics";
    case FieldWeighting::FieldMedium:
      return "field_medium";
  }
  return "unknown";
}

}  // namespace dustflow
