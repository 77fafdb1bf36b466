// Tests of the radiation-field file formats (docs/radiation_field.md): netCDF and
// ASCII round trips, unit and θ-convention conversions, and clear errors for bad files.
#include "dustflow/io/radiation_field_reader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <netcdf.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "../support/netcdf_test_util.h"
#include "dustflow/core/units.h"
#include "dustflow/io/netcdf_integrity.h"
#include "dustflow/engine/simulation.h"

namespace dustflow {
namespace {

using test::writeText;

constexpr double kPi = constants::kPi;

RadiationFieldTable sampleTable() {
  RadiationFieldTable t;
  t.r = {0.5, 0.8, 1.0, 1.2, 2.0, 3.0};
  for (int k = 0; k <= 6; ++k) t.theta.push_back((60.0 + 5.0 * k) * kPi / 180.0);
  for (double r : t.r) {
    for (double th : t.theta) {
      const double elev = 0.5 * kPi - th;
      t.f_r.push_back(0.1 * r + std::cos(th));
      t.f_theta.push_back(-0.3 * std::sin(2.0 * elev) / r);
      t.tau.push_back(5.0 * r * std::exp(-10.0 * elev));
      t.temperature_k.push_back(1500.0 / std::sqrt(r));
    }
  }
  t.attributes["title"] = "test field";
  return t;
}

void expectSameTable(const RadiationFieldTable& a, const RadiationFieldTable& b, double tol) {
  ASSERT_EQ(a.r.size(), b.r.size());
  ASSERT_EQ(a.theta.size(), b.theta.size());
  for (size_t i = 0; i < a.r.size(); ++i) EXPECT_NEAR(a.r[i], b.r[i], tol);
  for (size_t j = 0; j < a.theta.size(); ++j) EXPECT_NEAR(a.theta[j], b.theta[j], tol);
  ASSERT_EQ(a.f_r.size(), b.f_r.size());
  ASSERT_EQ(a.tau.size(), b.tau.size());
  ASSERT_EQ(a.temperature_k.size(), b.temperature_k.size());
  for (size_t k = 0; k < a.f_r.size(); ++k) {
    EXPECT_NEAR(a.f_r[k], b.f_r[k], tol);
    EXPECT_NEAR(a.f_theta[k], b.f_theta[k], tol);
    if (!a.tau.empty()) EXPECT_NEAR(a.tau[k], b.tau[k], tol * 10);
    if (!a.temperature_k.empty()) EXPECT_NEAR(a.temperature_k[k], b.temperature_k[k], tol * 1e4);
  }
}

/// Expects InputError whose message contains `needle`.
template <typename F>
void expectInputError(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(RadiationFieldFile, NetcdfRoundTrip) {
  test::ScratchDir dir;
  const RadiationFieldTable t = sampleTable();
  const std::string path = dir.file("field.nc");
  writeRadiationFieldNetcdf(path, t);
  test::NcReader nc(path);
  EXPECT_EQ(nc.varDims("f_theta"), (std::vector<std::string>{"theta", "r"}));  // CF §2.4 order
  EXPECT_EQ(nc.text("", "dustflow_format"), "radiation_field 2");
  EXPECT_EQ(nc.text("theta", "units"), "radian");
  EXPECT_EQ(nc.text("", "theta_convention"), "colatitude");
  EXPECT_EQ(nc.text("r", "units"), "1");  // R_in in metres unknown: the ratio r / R_in
  EXPECT_EQ(nc.text("r", "unit_name"), "R_in");
  EXPECT_EQ(nc.text("r", "axis"), "X");
  EXPECT_EQ(nc.text("theta", "axis"), "Y");
  expectSameTable(t, readRadiationFieldTable(path), 1e-15);
}

TEST(RadiationFieldFile, NetcdfRadiusUnitsAreRimRadiusInMetres) {
  test::ScratchDir dir;
  RadiationFieldTable t = sampleTable();
  t.r_in_m = 4.8e10;  // R_in [m]; the stored r stays r / R_in
  const std::string path = dir.file("field.nc");
  writeRadiationFieldNetcdf(path, t);
  test::NcReader nc(path);
  EXPECT_EQ(nc.text("r", "units"), "48000000000 m");
  EXPECT_EQ(nc.text("r", "unit_name"), "R_in");
  expectSameTable(t, readRadiationFieldTable(path), 1e-15);
}

TEST(RadiationFieldFile, AsciiRoundTrip) {
  test::ScratchDir dir;
  const RadiationFieldTable t = sampleTable();
  const std::string path = dir.file("field.txt");
  writeRadiationFieldAscii(path, t);
  expectSameTable(t, readRadiationFieldTable(path), 1e-10);
}

// Lengths in au with r_in, θ as elevation in degrees (decreasing rows, θ fastest): converted to
// r/R_in and colatitude, and the elevation component of f (along +elevation = -θ̂) flips sign.
TEST(RadiationFieldFile, AsciiElevationDegreesAndAuAreConverted) {
  test::ScratchDir dir;
  const std::string path = dir.file("elev.dat");
  std::string text =
      "# a field from elsewhere\n"
      "# length_unit = au\n# r_in = 0.4\n# theta_unit = degree\n"
      "# theta_convention = elevation\n# columns = r theta f_r f_theta\n";
  const double r_au[] = {0.4, 0.6, 0.8};
  const double elev[] = {0.0, 10.0, 20.0};
  for (double r : r_au)
    for (double e : elev)
      text += std::to_string(r) + " " + std::to_string(e) + " " + std::to_string(1.0 - e / 100.0) +
              " " + std::to_string(e / 100.0 + r) + "\n";
  writeText(path, text);
  const RadiationFieldTable t = readRadiationFieldTable(path);
  ASSERT_EQ(t.nR(), 3u);
  ASSERT_EQ(t.nTheta(), 3u);
  EXPECT_NEAR(t.r[0], 1.0, 1e-12);
  EXPECT_NEAR(t.r[2], 2.0, 1e-12);
  EXPECT_NEAR(t.theta[0], 70.0 * kPi / 180.0, 1e-12);  // elevation 20° first
  EXPECT_NEAR(t.theta[2], 0.5 * kPi, 1e-12);           // the midplane last
  // r = 0.6 au (index 1), elevation 20° (colatitude index 0): f_elev = 0.2 + 0.6 -> f_θ = -0.8.
  EXPECT_NEAR(t.at(t.f_theta, 1, 0), -0.8, 1e-9);
  EXPECT_NEAR(t.at(t.f_r, 1, 0), 0.8, 1e-9);
  EXPECT_TRUE(t.tau.empty());
}

// A netCDF file written by another tool: dims (theta, r), elevation in radians, lengths in R*.
TEST(RadiationFieldFile, NetcdfTransposedElevationFile) {
  test::ScratchDir dir;
  const std::string path = dir.file("other.nc");
  const std::vector<double> r = {40.0, 50.0, 60.0, 80.0};  // R*, R_in = 40
  const std::vector<double> el = {0.3, 0.2, 0.1, 0.0};     // decreasing elevation
  int nc = -1, dt = -1, dr = -1, vr = -1, vt = -1, vf = -1, vg = -1;
  test::ncOk(nc_create(path.c_str(), NC_NETCDF4, &nc), "create");
  test::ncOk(nc_def_dim(nc, "theta", el.size(), &dt), "dim");
  test::ncOk(nc_def_dim(nc, "r", r.size(), &dr), "dim");
  test::ncOk(nc_def_var(nc, "r", NC_DOUBLE, 1, &dr, &vr), "var");
  test::ncOk(nc_def_var(nc, "theta", NC_DOUBLE, 1, &dt, &vt), "var");
  const int dims[2] = {dt, dr};
  test::ncOk(nc_def_var(nc, "f_r", NC_DOUBLE, 2, dims, &vf), "var");
  test::ncOk(nc_def_var(nc, "f_theta", NC_DOUBLE, 2, dims, &vg), "var");
  test::ncOk(nc_put_att_text(nc, vr, "units", 6, "R_star"), "att");
  test::ncOk(nc_put_att_text(nc, vt, "units", 3, "rad"), "att");
  test::ncOk(nc_put_att_text(nc, NC_GLOBAL, "theta_convention", 9, "elevation"), "att");
  const double rin = 40.0;
  test::ncOk(nc_put_att_double(nc, NC_GLOBAL, "r_in", NC_DOUBLE, 1, &rin), "att");
  test::ncOk(nc_enddef(nc), "enddef");
  std::vector<double> fr, ft;  // [theta][r]
  for (double e : el)
    for (double rr : r) {
      fr.push_back(rr / 100.0);
      ft.push_back(e * 10.0);  // upward component
    }
  test::ncOk(nc_put_var_double(nc, vr, r.data()), "put");
  test::ncOk(nc_put_var_double(nc, vt, el.data()), "put");
  test::ncOk(nc_put_var_double(nc, vf, fr.data()), "put");
  test::ncOk(nc_put_var_double(nc, vg, ft.data()), "put");
  test::ncOk(nc_close(nc), "close");
  const RadiationFieldTable t = readRadiationFieldTable(path);
  ASSERT_EQ(t.nR(), 4u);
  ASSERT_EQ(t.nTheta(), 4u);
  EXPECT_NEAR(t.r[1], 1.25, 1e-12);
  EXPECT_NEAR(t.theta[0], 0.5 * kPi - 0.3, 1e-12);
  EXPECT_NEAR(t.theta[3], 0.5 * kPi, 1e-12);
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) {
      const double e = 0.5 * kPi - t.theta[j];
      EXPECT_NEAR(t.at(t.f_r, i, j), r[i] / 100.0, 1e-12);
      EXPECT_NEAR(t.at(t.f_theta, i, j), -10.0 * e, 1e-12);  // upward = -θ̂
    }
  }
}

TEST(RadiationFieldFile, BadFilesGiveClearErrors) {
  test::ScratchDir dir;
  RadiationFieldTable t = sampleTable();
  // netCDF without f_theta.
  {
    const std::string path = dir.file("no_ftheta.nc");
    RadiationFieldTable u = t;
    writeRadiationFieldNetcdf(path, u);
    int nc = -1;
    test::ncOk(nc_open(path.c_str(), NC_WRITE, &nc), "open");
    test::ncOk(nc_redef(nc), "redef");
    test::ncOk(nc_rename_var(nc, [&] { int v; nc_inq_varid(nc, "f_theta", &v); return v; }(), "f_th"), "rename");
    // Edited as another program would write it: without dustflow's content digest.
    test::ncOk(nc_del_att(nc, NC_GLOBAL, kContentDigestAttribute), "del digest");
    test::ncOk(nc_close(nc), "close");
    expectInputError([&] { readRadiationFieldTable(path); }, "missing variable 'f_theta'");
  }
  // NaN in f_r.
  {
    RadiationFieldTable u = t;
    u.f_r[7] = std::nan("");
    writeRadiationFieldNetcdf(dir.file("nan.nc"), u);
    expectInputError([&] { readRadiationFieldTable(dir.file("nan.nc")); }, "non-finite");
  }
  // Non-monotonic axis.
  {
    RadiationFieldTable u = t;
    std::swap(u.r[2], u.r[3]);
    writeRadiationFieldNetcdf(dir.file("nonmono.nc"), u);
    expectInputError([&] { readRadiationFieldTable(dir.file("nonmono.nc")); }, "not strictly monotonic");
  }
  const std::string head = "# length_unit = R_in\n# theta_unit = degree\n# theta_convention = colatitude\n";
  writeText(dir.file("noconv.txt"), "# length_unit = R_in\n# theta_unit = degree\n# columns = r theta f_r f_theta\n"
                                    "1 80 1 0\n1 90 1 0\n2 80 1 0\n2 90 1 0\n");
  expectInputError([&] { readRadiationFieldTable(dir.file("noconv.txt")); }, "theta_convention");
  writeText(dir.file("au.txt"), "# length_unit = au\n# theta_unit = degree\n# theta_convention = colatitude\n"
                                "# columns = r theta f_r f_theta\n1 80 1 0\n1 90 1 0\n2 80 1 0\n2 90 1 0\n");
  expectInputError([&] { readRadiationFieldTable(dir.file("au.txt")); }, "r_in");
  writeText(dir.file("hole.txt"), head + "# columns = r theta f_r f_theta\n1 80 1 0\n1 90 1 0\n2 80 1 0\n");
  expectInputError([&] { readRadiationFieldTable(dir.file("hole.txt")); }, "grid");
  writeText(dir.file("nan.txt"), head + "# columns = r theta f_r f_theta\n1 80 1 0\n1 90 nan 0\n2 80 1 0\n2 90 1 0\n");
  expectInputError([&] { readRadiationFieldTable(dir.file("nan.txt")); }, "line 6");
  writeText(dir.file("word.txt"), head + "# columns = r theta f_r f_theta\n1 80 1 0\n1 90 one 0\n2 80 1 0\n2 90 1 0\n");
  expectInputError([&] { readRadiationFieldTable(dir.file("word.txt")); }, "not a number");
  writeText(dir.file("nocol.txt"), head + "# columns = r theta f_r\n1 80 1\n1 90 1\n2 80 1\n2 90 1\n");
  expectInputError([&] { readRadiationFieldTable(dir.file("nocol.txt")); }, "missing column 'f_theta'");
  writeText(dir.file("mono.txt"), head + "# columns = r theta f_r f_theta\n1 80 1 0\n1 90 1 0\n1 85 1 0\n"
                                         "2 80 1 0\n2 90 1 0\n2 85 1 0\n");
  expectInputError([&] { readRadiationFieldTable(dir.file("mono.txt")); }, "monotonic");
  expectInputError([&] { readRadiationFieldTable(dir.file("missing.nc")); }, "no such file; expected a radiation-field file");
  ASSERT_EQ(::mkfifo(dir.file("fifo.txt").c_str(), 0600), 0);  // no writer: never opened
  expectInputError([&] { readRadiationFieldTable(dir.file("fifo.txt")); },
                   "is not a regular file (a device, FIFO or socket)");
  expectInputError([&] { readRadiationFieldTable(dir.path().string()); }, "is a directory");
  // Without a disc the stellar part must come from the file's tau.
  RadiationFieldTable u = t;
  u.tau.clear();
  writeRadiationFieldNetcdf(dir.file("notau.nc"), u);
  RadiationConfig rc;
  rc.mode = RadiationMode::Field;
  rc.field_file = dir.file("notau.nc");
  expectInputError([&] { loadRadiationField(rc, 44.28); }, "tau");
}

}  // namespace
}  // namespace dustflow

namespace dustflow {
namespace {

RadiationFieldTable bandTable() {
  RadiationFieldTable t = sampleTable();
  t.band_edges_um = {0.1, 1.0, 10.0, 1000.0};
  const std::size_t n = t.f_r.size();
  for (std::size_t b = 0; b < 3; ++b) {
    for (std::size_t k = 0; k < n; ++k) {
      t.f_r_diff_band.push_back(0.01 * (b + 1) + 1e-3 * k);
      t.f_theta_diff_band.push_back(-0.02 * (b + 1) + 1e-4 * k);
    }
    t.medium_q_ext_band.push_back(2.0 / (b + 1));
  }
  t.medium_q_ext_star = 2.2;
  t.star_temperature_k = 10000.0;
  t.attributes["medium_grain_radius_um"] = "2";
  return t;
}

// Band arrays, their dimensions and attributes survive a netCDF round trip exactly (1e-15).
TEST(RadiationFieldFile, BandArraysRoundTrip) {
  test::ScratchDir dir;
  const RadiationFieldTable t = bandTable();
  const std::string path = dir.file("bands.nc");
  writeRadiationFieldNetcdf(path, t);
  test::NcReader nc(path);
  EXPECT_EQ(nc.varDims("f_theta_diff_band"), (std::vector<std::string>{"band", "theta", "r"}));
  EXPECT_EQ(nc.varDims("band_edges"), (std::vector<std::string>{"band_edge"}));
  EXPECT_EQ(nc.text("band_edges", "units"), "um");
  EXPECT_EQ(nc.text("", "band_mean"), "uniform in ln(lambda)");
  const RadiationFieldTable u = readRadiationFieldTable(path);
  expectSameTable(t, u, 1e-15);
  ASSERT_EQ(u.nBands(), 3u);
  EXPECT_EQ(u.band_edges_um, t.band_edges_um);
  EXPECT_EQ(u.f_r_diff_band, t.f_r_diff_band);
  EXPECT_EQ(u.f_theta_diff_band, t.f_theta_diff_band);
  EXPECT_EQ(u.medium_q_ext_band, t.medium_q_ext_band);
  EXPECT_DOUBLE_EQ(u.medium_q_ext_star, 2.2);
  EXPECT_DOUBLE_EQ(u.star_temperature_k, 10000.0);
  EXPECT_EQ(u.attributes.at("medium_grain_radius_um"), "2");
}

// A grey file reads with empty band vectors; the ASCII format refuses band data.
TEST(RadiationFieldFile, GreyFilesHaveNoBandsAndAsciiRejectsBands) {
  test::ScratchDir dir;
  const std::string path = dir.file("grey.nc");
  writeRadiationFieldNetcdf(path, sampleTable());
  const RadiationFieldTable g = readRadiationFieldTable(path);
  EXPECT_EQ(g.nBands(), 0u);
  EXPECT_TRUE(g.f_r_diff_band.empty());
  EXPECT_TRUE(g.medium_q_ext_band.empty());
  expectInputError([&] { writeRadiationFieldAscii(dir.file("bands.txt"), bandTable()); }, "grey fields only");
}

// Inconsistent band data: InputError naming the file and the problem.
TEST(RadiationFieldFile, BadBandFilesGiveClearErrors) {
  test::ScratchDir dir;
  auto withEdit = [&](const std::string& name, auto edit) {
    RadiationFieldTable t = bandTable();
    edit(t);
    const std::string path = dir.file(name);
    writeRadiationFieldNetcdf(path, t);
    return path;
  };
  const std::string dec = withEdit("dec.nc", [](RadiationFieldTable& t) { t.band_edges_um[2] = 0.5; });
  expectInputError([&] { readRadiationFieldTable(dec); }, "strictly increasing");
  expectInputError([&] { readRadiationFieldTable(dec); }, "dec.nc");
  const std::string nan = withEdit("nan.nc", [](RadiationFieldTable& t) { t.f_theta_diff_band[5] = std::nan(""); });
  expectInputError([&] { readRadiationFieldTable(nan); }, "f_theta_diff_band");
  const std::string qs = withEdit("qs.nc", [](RadiationFieldTable& t) { t.medium_q_ext_star = -1.0; });
  expectInputError([&] { readRadiationFieldTable(qs); }, "medium_q_ext_star");
  // A file with a band variable missing.
  const std::string miss = dir.file("miss.nc");
  writeRadiationFieldNetcdf(miss, bandTable());
  int id = -1, var = -1;
  ASSERT_EQ(nc_open(miss.c_str(), NC_WRITE, &id), NC_NOERR);
  ASSERT_EQ(nc_redef(id), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(id, "medium_q_ext_band", &var), NC_NOERR);
  ASSERT_EQ(nc_rename_var(id, var, "other_q"), NC_NOERR);
  ASSERT_EQ(nc_del_att(id, NC_GLOBAL, kContentDigestAttribute), NC_NOERR);  // edited elsewhere
  nc_close(id);
  expectInputError([&] { readRadiationFieldTable(miss); }, "missing variable 'medium_q_ext_band'");
}

// A band field in the order of format "radiation_field 1" ((r, theta), (band, r, theta)), as the
// shipped inputs/herbig_ae_rim_field*.nc store it, written here with the netCDF C library.
void writeVersion1Field(const std::string& path, const RadiationFieldTable& t) {
  int nc = -1, dr, dt, db, de, v;
  test::ncOk(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc), "create");
  test::ncOk(nc_def_dim(nc, "r", t.nR(), &dr), "dim");
  test::ncOk(nc_def_dim(nc, "theta", t.nTheta(), &dt), "dim");
  test::ncOk(nc_def_dim(nc, "band", t.nBands(), &db), "dim");
  test::ncOk(nc_def_dim(nc, "band_edge", t.nBands() + 1, &de), "dim");
  auto text = [&](int var, const char* name, const std::string& value) {
    test::ncOk(nc_put_att_text(nc, var, name, value.size(), value.c_str()), name);
  };
  auto number = [&](const char* name, double value) {
    test::ncOk(nc_put_att_double(nc, NC_GLOBAL, name, NC_DOUBLE, 1, &value), name);
  };
  auto put = [&](const char* name, std::vector<int> dims, const std::vector<double>& values) {
    test::ncOk(nc_def_var(nc, name, NC_DOUBLE, static_cast<int>(dims.size()), dims.data(), &v),
               name);
    test::ncOk(nc_put_var_double(nc, v, values.data()), name);
    return v;
  };
  text(put("r", {dr}, t.r), "unit_name", "R_in");
  text(put("theta", {dt}, t.theta), "units", "radian");
  for (const auto& [name, values] : {std::pair{"f_r", &t.f_r}, std::pair{"f_theta", &t.f_theta},
                                     std::pair{"tau", &t.tau},
                                     std::pair{"temperature", &t.temperature_k}})
    put(name, {dr, dt}, *values);
  put("band_edges", {de}, t.band_edges_um);
  put("f_r_diff_band", {db, dr, dt}, t.f_r_diff_band);
  put("f_theta_diff_band", {db, dr, dt}, t.f_theta_diff_band);
  put("medium_q_ext_band", {db}, t.medium_q_ext_band);
  text(NC_GLOBAL, "dustflow_format", "radiation_field 1");
  text(NC_GLOBAL, "theta_convention", "colatitude");
  number("medium_q_ext_star", t.medium_q_ext_star);
  number("star_temperature_k", t.star_temperature_k);
  test::ncOk(nc_close(nc), "close");
}

// The same band field stored in the new (theta, r) order and in the version-1 (r, theta) order
// reads back to identical tables, equal to the table written.
TEST(RadiationFieldFile, BothStorageOrdersReadIdentically) {
  test::ScratchDir dir;
  const RadiationFieldTable t = bandTable();
  writeRadiationFieldNetcdf(dir.file("v2.nc"), t);
  writeVersion1Field(dir.file("v1.nc"), t);
  {
    const test::NcReader nc(dir.file("v2.nc"));
    EXPECT_EQ(nc.varDims("tau"), (std::vector<std::string>{"theta", "r"}));
    EXPECT_EQ(nc.varDims("f_r_diff_band"), (std::vector<std::string>{"band", "theta", "r"}));
    // Stored value (theta j = 2, r i = 4) is the table's [i_r = 4][j = 2].
    EXPECT_EQ(nc.doubles("f_r")[2 * t.nR() + 4], t.f_r[4 * t.nTheta() + 2]);
    EXPECT_EQ(nc.doubles("f_theta_diff_band")[(1 * t.nTheta() + 5) * t.nR() + 3],
              t.f_theta_diff_band[(1 * t.nR() + 3) * t.nTheta() + 5]);
  }
  const RadiationFieldTable a = readRadiationFieldTable(dir.file("v2.nc"));
  const RadiationFieldTable b = readRadiationFieldTable(dir.file("v1.nc"));
  for (const RadiationFieldTable* u : {&a, &b}) {
    EXPECT_EQ(u->r, t.r);
    EXPECT_EQ(u->theta, t.theta);
    EXPECT_EQ(u->f_r, t.f_r);
    EXPECT_EQ(u->f_theta, t.f_theta);
    EXPECT_EQ(u->tau, t.tau);
    EXPECT_EQ(u->temperature_k, t.temperature_k);
    EXPECT_EQ(u->f_r_diff_band, t.f_r_diff_band);
    EXPECT_EQ(u->f_theta_diff_band, t.f_theta_diff_band);
    EXPECT_EQ(u->medium_q_ext_band, t.medium_q_ext_band);
  }
}

// Band arrays in two different orders are refused, naming the file.
TEST(RadiationFieldFile, MixedBandOrdersAreRefused) {
  test::ScratchDir dir;
  RadiationFieldTable t = bandTable();
  writeVersion1Field(dir.file("mixed.nc"), t);
  int id = -1, var = -1, dims[3];
  ASSERT_EQ(nc_open(dir.file("mixed.nc").c_str(), NC_WRITE, &id), NC_NOERR);
  ASSERT_EQ(nc_redef(id), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(id, "f_theta_diff_band", &var), NC_NOERR);
  ASSERT_EQ(nc_rename_var(id, var, "f_theta_diff_band_r_theta"), NC_NOERR);
  ASSERT_EQ(nc_inq_dimid(id, "band", &dims[0]), NC_NOERR);
  ASSERT_EQ(nc_inq_dimid(id, "theta", &dims[1]), NC_NOERR);
  ASSERT_EQ(nc_inq_dimid(id, "r", &dims[2]), NC_NOERR);
  ASSERT_EQ(nc_def_var(id, "f_theta_diff_band", NC_DOUBLE, 3, dims, &var), NC_NOERR);
  ASSERT_EQ(nc_enddef(id), NC_NOERR);
  ASSERT_EQ(nc_put_var_double(id, var, t.f_theta_diff_band.data()), NC_NOERR);
  nc_close(id);
  expectInputError([&] { readRadiationFieldTable(dir.file("mixed.nc")); },
                   "mixed.nc': f_r_diff_band and f_theta_diff_band must have the same dimension "
                   "order");
}

// The shipped field files keep the version-1 order: the reader's [b][i_r][j_theta] arrays are
// the stored arrays value for value.
TEST(RadiationFieldFile, ShippedVersion1FilesReadAsStored) {
  for (const char* name : {"herbig_ae_rim_field.nc", "herbig_ae_rim_field_bands.nc"}) {
    SCOPED_TRACE(name);
    const std::string path = std::string(DUSTFLOW_SOURCE_DIR) + "/inputs/" + name;
    const test::NcReader nc(path);
    EXPECT_EQ(nc.text("", "dustflow_format"), "radiation_field 1");
    EXPECT_EQ(nc.varDims("f_r"), (std::vector<std::string>{"r", "theta"}));
    const RadiationFieldTable u = readRadiationFieldTable(path);
    EXPECT_EQ(u.f_r, nc.doubles("f_r"));
    EXPECT_EQ(u.f_theta, nc.doubles("f_theta"));
    EXPECT_EQ(u.temperature_k, nc.doubles("temperature"));
    if (!nc.hasDim("band")) continue;
    EXPECT_EQ(nc.varDims("f_r_diff_band"), (std::vector<std::string>{"band", "r", "theta"}));
    EXPECT_EQ(u.f_r_diff_band, nc.doubles("f_r_diff_band"));
    EXPECT_EQ(u.f_theta_diff_band, nc.doubles("f_theta_diff_band"));
    EXPECT_EQ(u.nBands(), 6u);
  }
}

// The temperature's long_name names the solver that made it.
TEST(RadiationFieldFile, TemperatureLongNameNamesTheSolver) {
  test::ScratchDir dir;
  writeRadiationFieldNetcdf(dir.file("grey.nc"), sampleTable());
  writeRadiationFieldNetcdf(dir.file("bands.nc"), bandTable());
  EXPECT_EQ(test::NcReader(dir.file("grey.nc")).text("temperature", "long_name"),
            "dust temperature in grey radiative equilibrium");
  EXPECT_EQ(test::NcReader(dir.file("bands.nc")).text("temperature", "long_name"),
            "dust temperature of the medium grain in multi-band radiative equilibrium");
  EXPECT_EQ(test::NcReader(std::string(DUSTFLOW_SOURCE_DIR) + "/inputs/herbig_ae_rim_field_bands.nc")
                .text("temperature", "long_name"),
            "dust temperature of the medium grain in multi-band radiative equilibrium");
}

}  // namespace
}  // namespace dustflow
