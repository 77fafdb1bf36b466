// The answer of `dustflow radfield` is that of the ray-per-band algorithm it replaced
// (docs/radiation.md "Cost"): on a small grid of the Herbig Ae rim, f_r, f_θ, T and τ_r at every
// output node — and the band diffuse fluxes — agree within 1e-4 relative with reference fields
// written by the code of commit c1ecdb7, before the rays and the band operators were reorganised.
// The references were made in tests/radiative_transfer/data/ with that commit's binary:
//   dustflow radfield tiny_rim.toml -o tiny_rim_grey.nc -q --threads 1
//   dustflow radfield tiny_rim.toml --set radfield.spectral='"bands"' --set radfield.n_bands=6 \
//       --set radfield.scattering='"henyey_greenstein"' -o tiny_rim_bands.nc -q --threads 1
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../support/cli_test_util.h"

namespace dustflow::test {
namespace {

std::string referenceFile(const std::string& name) {
  return sourceDir() + "/tests/radiative_transfer/data/" + name;
}

// Every node of `var` in `made` within 1e-4 relative of the reference (1e-12 absolute near 0).
void expectSameField(const NcReader& made, const NcReader& ref, const std::string& var) {
  const std::vector<double> a = made.doubles(var), b = ref.doubles(var);
  ASSERT_EQ(a.size(), b.size()) << var;
  ASSERT_FALSE(b.empty()) << var;
  double worst = 0.0;
  std::size_t at = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double rel = std::abs(a[k] - b[k]) / std::max(std::abs(b[k]), 1e-12);
    if (rel > worst) {
      worst = rel;
      at = k;
    }
  }
  EXPECT_LE(worst, 1e-4) << var << " at node " << at << ": " << a[at] << " vs " << b[at];
}

// Runs radfield on the small grid with `sets` and compares the field with `reference`.
void expectReferenceField(const std::string& sets, const std::string& reference,
                          const std::vector<std::string>& vars) {
  ScratchDir dir;
  const CommandResult r = dustflowIn(
      dir.path().string(), "radfield " + shellQuote(referenceFile("tiny_rim.toml")) + sets +
                               " -o field.nc -q --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const NcReader made(dir.file("field.nc")), ref(referenceFile(reference));
  EXPECT_EQ(made.doubles("r"), ref.doubles("r"));
  EXPECT_EQ(made.doubles("theta"), ref.doubles("theta"));
  for (const std::string& v : vars) expectSameField(made, ref, v);
}

TEST(RadfieldReference, GreyFieldIsThatOfThePreviousAlgorithm) {
  expectReferenceField("", "tiny_rim_grey.nc", {"f_r", "f_theta", "temperature", "tau"});
}

TEST(RadfieldReference, HenyeyGreensteinBandFieldIsThatOfThePreviousAlgorithm) {
  expectReferenceField(
      " --set radfield.spectral='\"bands\"' --set radfield.n_bands=6"
      " --set radfield.scattering='\"henyey_greenstein\"'",
      "tiny_rim_bands.nc",
      {"f_r", "f_theta", "temperature", "tau", "f_r_diff_band", "f_theta_diff_band"});
}

}  // namespace
}  // namespace dustflow::test
