#pragma once
// The byte order of the machine, for the PLUTO binary dumps read and written (io/pluto_*.cpp).
#include <cstdint>
#include <cstring>

namespace dustflow {

/// Whether this machine stores the most significant byte first.
inline bool hostIsBigEndian() {
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}

}  // namespace dustflow
