// libFuzzer harness: the TOML layer under hostile structure. The input bytes are a program that
// builds a configuration from a valid base: deep dotted keys, table headers, nested inline
// tables and arrays (to thousands of levels), huge arrays of numbers and strings, long keys,
// and --set overrides of the same. Properties: the loader rejects with InputError only (no
// stack exhaustion, no other exception); a construct nested deeper than the limit is always
// rejected; an accepted configuration round-trips through its effective TOML.
#include <cstdint>
#include <string>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/config/toml_limits.h"
#include "fuzz_util.h"

namespace dustflow::fuzz {
namespace {

const char* kBase =
    "[limits]\nmax_grains = 10000\n[integrator]\nt_end_days = 2.0\n[[grains]]\nrho_rstar = "
    "46.0\ntau = 0.1\n";

/// Depth either well inside the limit or well beyond it, so the expectation is unambiguous.
int depthOf(std::uint8_t b) {
  return (b & 1) ? kMaxTomlNesting + 8 + (b >> 1) * 40 : 1 + (b >> 1) % (kMaxTomlNesting - 12);
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

struct Built {
  std::string text;
  std::vector<std::string> overrides;
  bool too_deep = false;
};

/// One construct per pair of input bytes (kind, parameter).
void construct(std::uint8_t kind, std::uint8_t p, Built& b) {
  const int d = depthOf(p);
  const bool deep = d > kMaxTomlNesting;
  switch (kind % 8) {
    case 0:
      b.text += "[" + repeat("a.", d - 1) + "a]\n";
      b.too_deep |= deep;
      break;
    case 1:
      b.text += repeat("k.", d - 1) + "k = 1\n";
      b.too_deep |= deep;
      break;
    case 2:
      b.text += "x = " + repeat("{y = ", d - 1) + "1" + repeat("}", d - 1) + "\n";
      b.too_deep |= d > kMaxTomlNesting - 1;
      break;
    case 3:
      b.text += "x = " + repeat("[", d - 1) + "1" + repeat("]", d - 1) + "\n";
      b.too_deep |= d > kMaxTomlNesting - 1;
      break;
    case 4:
      b.text += "[events]\ntau_levels = [" + repeat("0.5, ", 100 * (p + 1)) + "1.0]\n";
      break;
    case 5:
      b.text += "[[seeds]]\nrho_rstar = [46.0, 47.0]\ntau = [0.1, 1.0]\nn_rho = " +
                std::to_string(1u << (p % 31)) + "\nn_tau = " + std::to_string(1u << (p % 29)) +
                "\n";
      break;
    case 6:
      b.text += "[output]\ntitle = \"" + repeat("t", 1000 * (p + 1)) + "\"\n";
      break;
    case 7:
      b.overrides.push_back(repeat("s.", d - 1) + "s=1");
      b.too_deep |= deep;
      break;
  }
}

}  // namespace

int tomlStructure(const std::uint8_t* data, std::size_t size) {
  if (size > 64) return 0;
  Built b;
  b.text = kBase;
  for (std::size_t i = 0; i + 1 < size; i += 2) construct(data[i], data[i + 1], b);
  Config c;
  try {
    c = parseConfig(b.text, "/fuzz/structure.toml", b.overrides);
  } catch (const InputError&) {
    return 0;
  }
  if (b.too_deep) propertyFailed("a construct nested beyond the limit was accepted");
  try {
    const Config again = parseConfig(effectiveToml(c), "/fuzz/structure.toml", {});
    if (again.grains.size() != c.grains.size()) propertyFailed("round trip changed the grains");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    propertyFailed("the effective TOML of an accepted configuration is rejected");
  }
  return 0;
}

}  // namespace dustflow::fuzz

#ifndef DUSTFLOW_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dustflow::fuzz::tomlStructure(data, size);
}
#endif
