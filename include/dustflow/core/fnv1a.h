#pragma once
// The 64-bit FNV-1a hash (Fowler, Noll, Vo), fed in pieces: what the run journal, the input
// file stamps and the netCDF content digest use. Not cryptographic: it detects damage (a flipped
// byte, a changed value), not a deliberate forgery.
#include <cstddef>
#include <cstdint>

namespace dustflow {

/// The FNV-1a 64 offset basis: the hash of no bytes.
inline constexpr std::uint64_t kFnv1a64Basis = 1469598103934665603ull;

/// The hash `h` continued over the `n` bytes at `p`.
inline std::uint64_t fnv1a64Update(std::uint64_t h, const void* p, std::size_t n) {
  const unsigned char* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace dustflow
