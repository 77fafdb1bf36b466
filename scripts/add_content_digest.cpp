// Records the content digest (dustflow_content_digest, netcdfContentDigest of
// include/dustflow/io/netcdf_integrity.h) in netCDF-4 field files that dustflow wrote before it
// recorded one, e.g. the shipped inputs/herbig_ae_rim_field*.nc, without rewriting any value:
// the attribute is added in place and the file must read to bitwise the same table after.
//   cmake --build build --target add_content_digest && build/add_content_digest FILE.nc ...
// Exit 0 when every file was stamped (or already carries a digest that holds), 2 otherwise.
#include <netcdf.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "dustflow/core/input_error.h"
#include "dustflow/io/netcdf_integrity.h"
#include "dustflow/io/radiation_field_reader.h"

namespace {

using dustflow::RadiationFieldTable;

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool sameTable(const RadiationFieldTable& a, const RadiationFieldTable& b) {
  const std::vector<double> RadiationFieldTable::*arrays[] = {
      &RadiationFieldTable::r,
      &RadiationFieldTable::theta,
      &RadiationFieldTable::f_r,
      &RadiationFieldTable::f_theta,
      &RadiationFieldTable::tau,
      &RadiationFieldTable::temperature_k,
      &RadiationFieldTable::band_edges_um,
      &RadiationFieldTable::f_r_diff_band,
      &RadiationFieldTable::f_theta_diff_band,
      &RadiationFieldTable::medium_q_ext_band,
      &RadiationFieldTable::species_radius_um,
      &RadiationFieldTable::species_tau_share,
      &RadiationFieldTable::species_temperature_k,
      &RadiationFieldTable::species_dust,
      &RadiationFieldTable::species_presence};
  for (const auto member : arrays)
    if (!sameBits(a.*member, b.*member)) return false;
  return std::memcmp(&a.medium_q_ext_star, &b.medium_q_ext_star, sizeof(double)) == 0 &&
         std::memcmp(&a.star_temperature_k, &b.star_temperature_k, sizeof(double)) == 0 &&
         a.species_label == b.species_label && a.attributes == b.attributes;
}

/// Adds the attribute to `path`; what was done, or throws.
std::string stamp(const std::string& path) {
  const RadiationFieldTable before = dustflow::readRadiationFieldTable(path);  // digest checked
  int id = -1;
  if (nc_open(path.c_str(), NC_WRITE, &id) != NC_NOERR) return "cannot be opened for writing";
  int format = 0;
  nc_inq_format(id, &format);
  nc_type type = NC_NAT;
  if (nc_inq_att(id, NC_GLOBAL, dustflow::kContentDigestAttribute, &type, nullptr) == NC_NOERR) {
    nc_close(id);
    return "already records its digest";
  }
  if (format != NC_FORMAT_NETCDF4) {
    nc_close(id);
    return "not netCDF-4: left as it is";
  }
  const std::string digest = dustflow::netcdfContentDigest(id);
  const int st = nc_put_att_text(id, NC_GLOBAL, dustflow::kContentDigestAttribute, digest.size(),
                                 digest.c_str());
  const int closed = nc_close(id);
  if (st != NC_NOERR || closed != NC_NOERR) return "the attribute could not be written";
  if (!sameTable(dustflow::readRadiationFieldTable(path), before))
    return "FAILED: it reads to other numbers after";
  return "recorded " + digest;
}

}  // namespace

int main(int argc, char** argv) {
  int status = 0;
  for (int k = 1; k < argc; ++k) {
    try {
      const std::string done = stamp(argv[k]);
      std::printf("%s: %s\n", argv[k], done.c_str());
      if (done.rfind("recorded", 0) != 0 && done != "already records its digest") status = 2;
    } catch (const dustflow::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      status = 2;
    }
  }
  return status;
}
