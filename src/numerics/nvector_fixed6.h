#pragma once
// A 6-element N_Vector (SUNDIALS 6.4 generic N_Vector interface) for the per-grain dense
// integrator: every operation is a fixed-length loop the compiler unrolls, where NVECTOR_SERIAL
// loops over a run-time length. The content has NVECTOR_SERIAL's layout (length, own_data,
// data), so NV_DATA_S, N_VGetArrayPointer and the dense SUNDIALS solvers, which check for the
// serial vector ID, work on it, and serial vectors wrapping caller arrays (CVodeGetDky's output)
// can be mixed with it. CVODE clones it for all its internal vectors, so all of them get these
// operations (fused and vector-array operations included). Internal to src/numerics/.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

namespace dustflow::cvode_detail {

inline constexpr int kFixedLength = 6;

/// A new 6-element vector (uninitialised data) owned by the caller (N_VDestroy).
N_Vector newFixed6Vector(SUNContext ctx);

/// True for a vector made by newFixed6Vector (or a clone of one).
bool isFixed6Vector(N_Vector v);

}  // namespace dustflow::cvode_detail
