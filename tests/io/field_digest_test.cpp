// A field file that dustflow writes records the digest of its content (netcdfContentDigest,
// include/dustflow/io/netcdf_integrity.h), and a file read is validated whole: one changed byte
// inside the data of a variable, which the truncation and range checks cannot see, is refused
// as damaged (InputError, exit code 2), naming the file. A file without the digest (written
// elsewhere, or by an older dustflow) reads as before.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "../support/cli_test_util.h"
#include "dustflow/core/input_error.h"
#include "dustflow/io/netcdf_integrity.h"
#include "dustflow/io/radiation_field_reader.h"

namespace dustflow {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A grey field of 6 r x 7 θ nodes (r in R_in, colatitude [rad]) with τ and a temperature [K];
/// f_r holds values found nowhere else in the file (value 0.1 r + cos θ + 1e-7 k).
RadiationFieldTable table() {
  RadiationFieldTable t;
  t.r = {0.8, 0.9, 1.0, 1.1, 1.3, 1.6};
  for (int k = 0; k <= 6; ++k) t.theta.push_back((60.0 + 10.0 * k) * kPi / 180.0);
  int k = 0;
  for (double r : t.r)
    for (double th : t.theta) {
      t.f_r.push_back(0.1 * r + std::cos(th) + 1e-7 * ++k);
      t.f_theta.push_back(-0.01 * std::sin(2.0 * (0.5 * kPi - th)) / r);
      t.tau.push_back(2.0 * r * std::exp(-5.0 * std::abs(0.5 * kPi - th)));
      t.temperature_k.push_back(1400.0 / std::sqrt(r));
    }
  t.attributes["title"] = "digest test field";
  return t;
}

std::string recordedDigest(const std::string& path) {
  const test::NcReader nc(path);
  return nc.text("", kContentDigestAttribute);
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  return a.empty() ||  // memcmp takes no null pointer, even for 0 bytes
         std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expectSameBits(const RadiationFieldTable& a, const RadiationFieldTable& b) {
  EXPECT_TRUE(sameBits(a.r, b.r));
  EXPECT_TRUE(sameBits(a.theta, b.theta));
  EXPECT_TRUE(sameBits(a.f_r, b.f_r));
  EXPECT_TRUE(sameBits(a.f_theta, b.f_theta));
  EXPECT_TRUE(sameBits(a.tau, b.tau));
  EXPECT_TRUE(sameBits(a.temperature_k, b.temperature_k));
}

void removeDigest(const std::string& path) {
  int id = -1;
  test::ncOk(nc_open(path.c_str(), NC_WRITE, &id), "open");
  test::ncOk(nc_del_att(id, NC_GLOBAL, kContentDigestAttribute), "del digest");
  test::ncOk(nc_close(id), "close");
}

/// The file's bytes with one bit flipped in the stored value `value` (its 8 bytes found in the
/// file: the variable is stored uncompressed, little-endian).
void flipABitOf(const std::string& path, double value) {
  std::string bytes = test::fileText(path);
  char pattern[sizeof value];
  std::memcpy(pattern, &value, sizeof value);
  const std::size_t at = bytes.find(std::string(pattern, sizeof pattern));
  ASSERT_NE(at, std::string::npos) << "the value's bytes are not in " << path;
  ASSERT_EQ(bytes.find(std::string(pattern, sizeof pattern), at + 1), std::string::npos);
  bytes[at + 2] ^= 0x01;  // a low mantissa bit: the value stays finite and in range
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(FieldDigest, AWrittenFieldFileRecordsItsDigestAndReadsBackBitwise) {
  test::ScratchDir dir;
  const std::string path = dir.file("field.nc"), bare = dir.file("bare.nc");
  writeRadiationFieldNetcdf(path, table());
  const std::string digest = recordedDigest(path);
  ASSERT_EQ(digest.size(), 16u) << digest;
  EXPECT_EQ(digest.find_first_not_of("0123456789abcdef"), std::string::npos) << digest;
  {
    const test::NcReader nc(path);
    EXPECT_EQ(netcdfContentDigest(nc.id()), digest);
  }
  // The same numbers as the table written, and as the same file without its digest.
  const RadiationFieldTable with = readRadiationFieldTable(path);
  expectSameBits(with, table());
  std::filesystem::copy_file(path, bare);
  removeDigest(bare);
  expectSameBits(readRadiationFieldTable(bare), with);
}

// Every kind of field file: grey (above), bands, and a mixture of species (the fuzz seed, which
// `dustflow radfield` wrote), rewritten here: each records its digest and reads back bitwise.
TEST(FieldDigest, BandAndMixtureFieldFilesRecordTheirDigest) {
  test::ScratchDir dir;
  const RadiationFieldTable mixture = readRadiationFieldTable(
      test::sourceDir() + "/tests/fuzz/corpus/field_netcdf/two_species_bands.nc");
  ASSERT_EQ(mixture.nSpecies(), 2u);
  RadiationFieldTable bands = mixture;
  bands.species_label.clear();
  bands.species_radius_um.clear();
  bands.species_tau_share.clear();
  bands.species_temperature_k.clear();
  bands.species_dust.clear();
  bands.species_presence.clear();
  bands.attributes.erase("species_labels");
  for (const auto& [name, t] : {std::pair{"bands.nc", bands}, std::pair{"mixture.nc", mixture}}) {
    const std::string path = dir.file(name);
    writeRadiationFieldNetcdf(path, t);
    EXPECT_EQ(recordedDigest(path).size(), 16u) << name;
    const RadiationFieldTable back = readRadiationFieldTable(path);
    expectSameBits(back, t);
    EXPECT_TRUE(sameBits(back.f_r_diff_band, t.f_r_diff_band)) << name;
    EXPECT_TRUE(sameBits(back.species_dust, t.species_dust)) << name;
  }
}

TEST(FieldDigest, TheDigestChangesWithAnyValueAndNotWithTheWriting) {
  test::ScratchDir dir;
  writeRadiationFieldNetcdf(dir.file("a.nc"), table());
  writeRadiationFieldNetcdf(dir.file("b.nc"), table());
  RadiationFieldTable other = table();
  other.temperature_k.back() = std::nextafter(other.temperature_k.back(), 0.0);  // [K]
  writeRadiationFieldNetcdf(dir.file("c.nc"), other);
  EXPECT_EQ(recordedDigest(dir.file("a.nc")), recordedDigest(dir.file("b.nc")));
  EXPECT_NE(recordedDigest(dir.file("a.nc")), recordedDigest(dir.file("c.nc")));
}

TEST(FieldDigest, AFlippedByteInAVariableIsRefusedAsDamagedNamingTheFile) {
  test::ScratchDir dir;
  const std::string path = dir.file("field.nc");
  writeRadiationFieldNetcdf(path, table());
  const std::string digest = recordedDigest(path);
  flipABitOf(path, table().f_r[17]);
  try {
    readRadiationFieldTable(path);
    FAIL() << "a damaged file was read";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ": damaged: its content digest is "), std::string::npos) << msg;
    EXPECT_NE(msg.find("the file records '" + digest + "'"), std::string::npos) << msg;
  }
  // The same damage in a file without the digest is read (only ranges can be checked there).
  removeDigest(path);
  EXPECT_NE(readRadiationFieldTable(path).f_r[17], table().f_r[17]);
}

TEST(FieldDigest, AnAlteredDigestAttributeIsRefusedAsDamaged) {
  test::ScratchDir dir;
  const std::string path = dir.file("field.nc");
  writeRadiationFieldNetcdf(path, table());
  int id = -1;
  test::ncOk(nc_open(path.c_str(), NC_WRITE, &id), "open");
  test::ncOk(nc_put_att_text(id, NC_GLOBAL, kContentDigestAttribute, 16, "0123456789abcdef"),
             "put");
  test::ncOk(nc_close(id), "close");
  try {
    readRadiationFieldTable(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
  }
}

// A file without the attribute, written by another program (here the netCDF C library, in the
// classic netCDF-3 format), is read as before.
TEST(FieldDigest, AFileWithoutTheDigestIsAccepted) {
  test::ScratchDir dir;
  const std::string path = dir.file("other.nc");
  const RadiationFieldTable t = table();
  int nc = -1, dr = -1, dt = -1, ids[6];
  test::ncOk(nc_create(path.c_str(), NC_CLOBBER, &nc), "create");
  test::ncOk(nc_def_dim(nc, "r", t.nR(), &dr), "dim");
  test::ncOk(nc_def_dim(nc, "theta", t.nTheta(), &dt), "dim");
  test::ncOk(nc_def_var(nc, "r", NC_DOUBLE, 1, &dr, &ids[0]), "var");
  test::ncOk(nc_def_var(nc, "theta", NC_DOUBLE, 1, &dt, &ids[1]), "var");
  test::ncOk(nc_put_att_text(nc, ids[0], "units", 4, "R_in"), "att");
  test::ncOk(nc_put_att_text(nc, ids[1], "units", 6, "radian"), "att");
  test::ncOk(nc_put_att_text(nc, NC_GLOBAL, "theta_convention", 10, "colatitude"), "att");
  const int dims[2] = {dr, dt};
  const char* names[4] = {"f_r", "f_theta", "tau", "temperature"};
  for (int k = 0; k < 4; ++k)
    test::ncOk(nc_def_var(nc, names[k], NC_DOUBLE, 2, dims, &ids[2 + k]), "var");
  test::ncOk(nc_enddef(nc), "enddef");
  const std::vector<double>* values[6] = {&t.r,       &t.theta, &t.f_r,
                                          &t.f_theta, &t.tau,   &t.temperature_k};
  for (int k = 0; k < 6; ++k) test::ncOk(nc_put_var_double(nc, ids[k], values[k]->data()), "put");
  test::ncOk(nc_close(nc), "close");
  expectSameBits(readRadiationFieldTable(path), t);
}

// A variable of more values than the digest reads at once (2 x 1.2 million floats: blocks
// along both dimensions): a change in any block changes the digest, and a netCDF-3 copy of the
// same content has the same digest as the netCDF-4 file.
TEST(FieldDigest, EveryBlockOfALargeVariableCounts) {
  test::ScratchDir dir;
  const std::size_t n = 1200000;
  std::vector<float> v(2 * n);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<float>(k % 977) * 0.5f;
  std::vector<std::string> digests;
  for (const int cmode : {NC_NETCDF4, NC_64BIT_OFFSET}) {
    const std::string path = dir.file(cmode == NC_NETCDF4 ? "big4.nc" : "big3.nc");
    int nc = -1, d[2], var = -1;
    test::ncOk(nc_create(path.c_str(), cmode | NC_CLOBBER, &nc), "create");
    test::ncOk(nc_def_dim(nc, "row", 2, &d[0]), "dim");
    test::ncOk(nc_def_dim(nc, "column", n, &d[1]), "dim");
    test::ncOk(nc_def_var(nc, "values", NC_FLOAT, 2, d, &var), "var");
    test::ncOk(nc_enddef(nc), "enddef");
    test::ncOk(nc_put_var_float(nc, var, v.data()), "put");
    digests.push_back(netcdfContentDigest(nc));
    for (const std::size_t at : {std::size_t(0), std::size_t(1) << 20, n + 3, 2 * n - 1}) {
      const std::size_t index[2] = {at / n, at % n};
      const float changed = v[at] + 1.0f, same = v[at];
      test::ncOk(nc_put_var1_float(nc, var, index, &changed), "put1");
      EXPECT_NE(netcdfContentDigest(nc), digests.back()) << "value " << at;
      test::ncOk(nc_put_var1_float(nc, var, index, &same), "put1");
    }
    EXPECT_EQ(netcdfContentDigest(nc), digests.back());
    test::ncOk(nc_close(nc), "close");
  }
  EXPECT_EQ(digests[0], digests[1]);
}

// The shipped fields were written before the digest; scripts/add_content_digest.cpp recorded
// it in them without rewriting a value (ncdump -p 9,17 differs by that attribute alone).
TEST(FieldDigest, TheShippedFieldFilesRecordTheirDigest) {
  for (const char* name : {"herbig_ae_rim_field.nc", "herbig_ae_rim_field_bands.nc",
                           "herbig_ae_rim_field_two_species.nc"}) {
    const std::string path = test::sourceDir() + "/inputs/" + name;
    EXPECT_EQ(recordedDigest(path).size(), 16u) << name;
    EXPECT_NO_THROW(readRadiationFieldTable(path)) << name;
    const test::NcReader nc(path);
    EXPECT_EQ(netcdfContentDigest(nc.id()), recordedDigest(path)) << name;
  }
}

// The command line: a damaged field file is an input error (exit code 2) naming the file.
TEST(FieldDigest, ARunOnADamagedFieldFileExitsWithTwo) {
  test::ScratchDir dir;
  writeRadiationFieldNetcdf(dir.file("field.nc"), table());
  test::writeText(dir.file("run.toml"),
                  std::string(test::kGrain) +
                      "[radiation]\nmode = \"field\"\nfield_file = \"field.nc\"\n"
                      "field_r_in_rstar = 44.28\n");
  const test::CommandResult good = test::dustflowIn(dir.path().string(), "check run.toml");
  ASSERT_EQ(good.exit_code, 0) << good.output;
  flipABitOf(dir.file("field.nc"), table().f_r[30]);
  const test::CommandResult bad = test::dustflowIn(dir.path().string(), "check run.toml");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("field.nc: damaged"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace dustflow
