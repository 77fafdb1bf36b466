// netCDF inputs are validated whole (include/dustflow/io/netcdf_integrity.h): a field file cut
// short, in netCDF-3 (classic, 64-bit offset) or netCDF-4, is refused as "truncated", naming the
// file, or reads to exactly the numbers of the whole file; never to another answer.
#include "dustflow/io/netcdf_integrity.h"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../support/netcdf_test_util.h"
#include "dustflow/core/input_error.h"
#include "dustflow/io/radiation_field_reader.h"

namespace dustflow {
namespace {

namespace fs = std::filesystem;

/// A field table of 12 r x 9 theta nodes (r in R_in, colatitude in degrees) with tau and a
/// temperature [K], in the netCDF kind `cmode` (0 = classic, NC_64BIT_OFFSET, NC_NETCDF4).
void writeField(const std::string& path, int cmode) {
  std::vector<double> r, th, fr, ft, tau, temp;
  for (int i = 0; i < 12; ++i) r.push_back(1.0 + 0.25 * i);
  for (int j = 0; j < 9; ++j) th.push_back(50.0 + 5.0 * j);
  for (double rr : r)
    for (double t : th) {
      fr.push_back(0.5 / (rr * rr) + 1e-3 * t);
      ft.push_back(0.01 * (90.0 - t));
      tau.push_back(0.2 * rr + 0.01 * t);
      temp.push_back(1500.0 / rr + t);
    }
  int nc = -1, dr = -1, dt = -1, vr = -1, vt = -1;
  test::ncOk(nc_create(path.c_str(), cmode | NC_CLOBBER, &nc), "create");
  test::ncOk(nc_def_dim(nc, "r", r.size(), &dr), "dim");
  test::ncOk(nc_def_dim(nc, "theta", th.size(), &dt), "dim");
  test::ncOk(nc_def_var(nc, "r", NC_DOUBLE, 1, &dr, &vr), "var");
  test::ncOk(nc_def_var(nc, "theta", NC_DOUBLE, 1, &dt, &vt), "var");
  test::ncOk(nc_put_att_text(nc, vr, "units", 4, "R_in"), "att");
  test::ncOk(nc_put_att_text(nc, vt, "units", 6, "degree"), "att");
  test::ncOk(nc_put_att_text(nc, NC_GLOBAL, "theta_convention", 10, "colatitude"), "att");
  const int dims[2] = {dr, dt};
  std::vector<int> ids(4);
  const char* names[4] = {"f_r", "f_theta", "tau", "temperature"};
  for (int k = 0; k < 4; ++k) test::ncOk(nc_def_var(nc, names[k], NC_DOUBLE, 2, dims, &ids[k]), "var");
  test::ncOk(nc_enddef(nc), "enddef");
  test::ncOk(nc_put_var_double(nc, vr, r.data()), "put");
  test::ncOk(nc_put_var_double(nc, vt, th.data()), "put");
  const std::vector<double>* values[4] = {&fr, &ft, &tau, &temp};
  for (int k = 0; k < 4; ++k) test::ncOk(nc_put_var_double(nc, ids[k], values[k]->data()), "put");
  test::ncOk(nc_close(nc), "close");
}

bool sameNumbers(const RadiationFieldTable& a, const RadiationFieldTable& b) {
  return a.r == b.r && a.theta == b.theta && a.f_r == b.f_r && a.f_theta == b.f_theta &&
         a.tau == b.tau && a.temperature_k == b.temperature_k;
}

/// The file cut to `fraction` of its bytes: "truncated" (naming the file) or the whole numbers.
void expectTruncatedOrWhole(const std::string& whole, const std::string& cut, double fraction,
                            const RadiationFieldTable& reference, int& refused) {
  fs::copy_file(whole, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, static_cast<std::uintmax_t>(fraction * fs::file_size(whole)));
  try {
    const RadiationFieldTable t = readRadiationFieldTable(cut);
    EXPECT_TRUE(sameNumbers(t, reference)) << cut << " cut to " << fraction << " read differently";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("truncated"), std::string::npos) << fraction << ": " << msg;
    EXPECT_NE(msg.find(cut), std::string::npos) << msg;
    ++refused;
  }
}

struct Kind {
  const char* name;
  int cmode;
};

TEST(NetcdfIntegrity, ACutFieldFileIsRefusedAsTruncatedOrReadWhole) {
  test::ScratchDir dir;
  for (const Kind k : {Kind{"classic", 0}, Kind{"64-bit offset", NC_64BIT_OFFSET},
                       Kind{"netCDF-4", NC_NETCDF4}}) {
    SCOPED_TRACE(k.name);
    const std::string whole = dir.file("field.nc"), cut = dir.file("cut.nc");
    writeField(whole, k.cmode);
    EXPECT_EQ(netcdfTruncation(whole), "");
    const RadiationFieldTable reference = readRadiationFieldTable(whole);
    int refused = 0;
    for (double f : {0.999, 0.99, 0.95, 0.9, 0.8, 0.7, 0.5, 0.3, 0.1, 0.02})
      expectTruncatedOrWhole(whole, cut, f, reference, refused);
    EXPECT_GE(refused, 9);  // every cut but perhaps the last bytes of padding
  }
}

TEST(NetcdfIntegrity, NamesTheVariableCutShortInANetcdf3File) {
  test::ScratchDir dir;
  const std::string path = dir.file("field.nc");
  writeField(path, 0);
  fs::resize_file(path, fs::file_size(path) - 8);  // the last value of 'temperature'
  const std::string cut = netcdfTruncation(path);
  EXPECT_NE(cut.find("truncated: variable 'temperature' ends at byte"), std::string::npos) << cut;
}

// A netCDF-3 file with an unlimited (record) dimension: the last record must be present.
TEST(NetcdfIntegrity, RecordVariablesOfANetcdf3File) {
  test::ScratchDir dir;
  const std::string path = dir.file("series.nc");
  int nc = -1, dt = -1, dx = -1, va = -1, vb = -1;
  test::ncOk(nc_create(path.c_str(), NC_CLOBBER, &nc), "create");
  test::ncOk(nc_def_dim(nc, "time", NC_UNLIMITED, &dt), "dim");
  test::ncOk(nc_def_dim(nc, "x", 5, &dx), "dim");
  const int dims[2] = {dt, dx};
  test::ncOk(nc_def_var(nc, "a", NC_DOUBLE, 2, dims, &va), "var");
  test::ncOk(nc_def_var(nc, "b", NC_FLOAT, 2, dims, &vb), "var");
  test::ncOk(nc_enddef(nc), "enddef");
  const std::vector<double> a(5, 1.5);
  const std::vector<float> b(5, 2.5f);
  for (std::size_t t = 0; t < 3; ++t) {
    const std::size_t start[2] = {t, 0}, count[2] = {1, 5};
    test::ncOk(nc_put_vara_double(nc, va, start, count, a.data()), "put");
    test::ncOk(nc_put_vara_float(nc, vb, start, count, b.data()), "put");
  }
  test::ncOk(nc_close(nc), "close");
  EXPECT_EQ(netcdfTruncation(path), "");
  fs::resize_file(path, fs::file_size(path) - 4);
  EXPECT_NE(netcdfTruncation(path).find("variable 'b'"), std::string::npos);
  fs::resize_file(path, fs::file_size(path) - 20);
  EXPECT_NE(netcdfTruncation(path).find("variable 'a'"), std::string::npos);
  fs::resize_file(path, 10);
  EXPECT_NE(netcdfTruncation(path).find("the header is cut short"), std::string::npos);
}

}  // namespace
}  // namespace dustflow
