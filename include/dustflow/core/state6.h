#pragma once
// The grain's phase-space state in the scaled units of docs/model.md §1 (lengths R*, times t0).
#include <array>

namespace dustflow {

/// State y = (ϱ [R*], φ [rad], z [R*], ϱ̇ [R*/t0], φ̇ [rad/t0], ż [R*/t0]) (docs/model.md §1).
using State6 = std::array<double, 6>;
enum StateIndex { kRho = 0, kPhi = 1, kZ = 2, kVRho = 3, kOmega = 4, kVZ = 5 };

}  // namespace dustflow
