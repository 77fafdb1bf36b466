// libFuzzer harness: netCDF radiation-field files (readRadiationFieldTable's netCDF branch, for
// netCDF-3 and netCDF-4/HDF5 alike: the truncation check, the content digest, the layout and
// range checks). Inputs without a netCDF signature are the ASCII reader's (fuzz_field_ascii).
// Seeds (tests/fuzz/corpus/field_netcdf/): a two-species band field that `dustflow radfield`
// wrote on a tiny grid, recording its content digest, and the same file as netCDF-3 (nccopy -k
// classic keeps the attribute and every value, so the digest still holds).
// Properties:
//  * bad input is rejected only with InputError;
//  * an accepted table is consistent: axes strictly increasing, finite values, array sizes
//    matching the axes, the bands and the species;
//  * an accepted input that records the seed's content digest reads to numbers (and text)
//    bitwise identical to the seed's: whatever was changed in a mutated seed, the reader must
//    refuse it as damaged rather than read other numbers.
// An input that records no digest (a file from elsewhere, a netCDF-3 file a user wrote, a
// mutation that damaged the attribute's name) or another digest (one that matches the input's
// own altered content: FNV-1a is not a defence against a deliberate rewrite) is held to the
// first two properties only: for those files truncation, NaN and ranges are all that is checked.
#include <netcdf.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "dustflow/core/input_error.h"
#include "dustflow/io/netcdf_integrity.h"
#include "dustflow/io/netcdf_lock.h"
#include "dustflow/io/radiation_field_reader.h"
#include "fuzz_util.h"

namespace dustflow::fuzz {

namespace {

/// The digest that the netCDF file `path` records ("" when none, or not text).
std::string recordedContentDigest(const std::string& path) {
  const NetcdfLock lock;
  int id = -1;
  if (nc_open(path.c_str(), NC_NOWRITE, &id) != NC_NOERR) return "";
  nc_type type = NC_NAT;
  std::size_t n = 0;
  std::string text;
  if (nc_inq_att(id, NC_GLOBAL, kContentDigestAttribute, &type, &n) == NC_NOERR &&
      type == NC_CHAR && n <= 64) {
    text.assign(n, '\0');
    if (n > 0 && nc_get_att_text(id, NC_GLOBAL, kContentDigestAttribute, text.data()) != NC_NOERR)
      text.clear();
  }
  nc_close(id);
  return text;
}

struct Seed {
  RadiationFieldTable table;
  std::string digest;
};

/// The committed seed, read once (it must be accepted and record its digest).
const Seed& seed() {
  static const Seed s = [] {
    const std::string path =
        std::string(DUSTFLOW_SOURCE_DIR) + "/tests/fuzz/corpus/field_netcdf/two_species_bands.nc";
    Seed out{readRadiationFieldTable(path), recordedContentDigest(path)};
    if (out.digest.size() != 16) propertyFailed("the seed records no content digest");
    return out;
  }();
  return s;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameAsSeed(const RadiationFieldTable& t, const RadiationFieldTable& s) {
  return sameBits(t.r, s.r) && sameBits(t.theta, s.theta) && sameBits(t.f_r, s.f_r) &&
         sameBits(t.f_theta, s.f_theta) && sameBits(t.tau, s.tau) &&
         sameBits(t.temperature_k, s.temperature_k) && sameBits(t.band_edges_um, s.band_edges_um) &&
         sameBits(t.f_r_diff_band, s.f_r_diff_band) &&
         sameBits(t.f_theta_diff_band, s.f_theta_diff_band) &&
         sameBits(t.medium_q_ext_band, s.medium_q_ext_band) &&
         sameBits(t.medium_q_ext_star, s.medium_q_ext_star) &&
         sameBits(t.star_temperature_k, s.star_temperature_k) &&
         t.species_label == s.species_label && sameBits(t.species_radius_um, s.species_radius_um) &&
         sameBits(t.species_tau_share, s.species_tau_share) &&
         sameBits(t.species_temperature_k, s.species_temperature_k) &&
         sameBits(t.species_dust, s.species_dust) &&
         sameBits(t.species_presence, s.species_presence) && sameBits(t.r_in_m, s.r_in_m) &&
         t.attributes == s.attributes && t.warnings == s.warnings;
}

void requireFinite(const std::vector<double>& v, const char* what) {
  for (double x : v)
    if (!std::isfinite(x)) propertyFailed(what);
}

/// The consistency every accepted table must have.
void checkConsistent(const RadiationFieldTable& t) {
  const std::size_t n = t.nR() * t.nTheta();
  if (t.nR() < 2 || t.nTheta() < 2 || t.f_r.size() != n || t.f_theta.size() != n ||
      (!t.tau.empty() && t.tau.size() != n) ||
      (!t.temperature_k.empty() && t.temperature_k.size() != n))
    propertyFailed("inconsistent table accepted");
  for (std::size_t i = 1; i < t.nR(); ++i)
    if (!(t.r[i] > t.r[i - 1]) || !(t.r[i - 1] > 0.0)) propertyFailed("r not increasing");
  for (std::size_t j = 1; j < t.nTheta(); ++j)
    if (!(t.theta[j] > t.theta[j - 1])) propertyFailed("theta not increasing");
  for (const auto* v : {&t.f_r, &t.f_theta, &t.tau, &t.temperature_k, &t.f_r_diff_band,
                        &t.f_theta_diff_band, &t.species_temperature_k, &t.species_dust})
    requireFinite(*v, "non-finite value accepted");
  const std::size_t nb = t.nBands(), ns = t.nSpecies();
  if (nb > 0 && (t.f_r_diff_band.size() != nb * n || t.f_theta_diff_band.size() != nb * n ||
                 t.medium_q_ext_band.size() != nb))
    propertyFailed("band arrays of the wrong size accepted");
  for (const auto* v : {&t.species_temperature_k, &t.species_dust, &t.species_presence})
    if (!v->empty() && v->size() != ns * n) propertyFailed("species arrays of the wrong size");
}

}  // namespace

int fieldNetcdf(const std::uint8_t* data, std::size_t size) {
  if (size < 4 || size > 1024 * 1024) return 0;
  if (std::memcmp(data, "CDF", 3) != 0 && std::memcmp(data, "\x89HDF", 4) != 0)
    return 0;  // no netCDF signature: the ASCII reader's (fuzz_field_ascii)
  const Seed& s = seed();
  const std::string path = scratchDir() + "/field.nc";
  writeBytes(path, data, size);
  RadiationFieldTable t;
  try {
    t = readRadiationFieldTable(path);
  } catch (const InputError&) {
    return 0;
  }
  checkConsistent(t);
  if (recordedContentDigest(path) == s.digest && !sameAsSeed(t, s.table))
    propertyFailed("a file recording the seed's digest read to other numbers than the seed");
  return 0;
}

}  // namespace dustflow::fuzz

#ifndef DUSTFLOW_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dustflow::fuzz::fieldNetcdf(data, size);
}
#endif
