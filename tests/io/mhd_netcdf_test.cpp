// The netCDF alternative to a PLUTO folder (docs/ttau_wind.md "netCDF series"): the
// same series in one file with a time dimension must give identical grids, times and values to
// the PLUTO path, on the real PLUTO 4.3 fixture and on a synthetic wind, and identical
// environment samples (P3 eqs. 11-12 interpolation on the same snapshots); bad files are
// rejected with messages naming the file and the problem.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <netcdf.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>

#include "../support/shared_data.h"
#include "../support/test_paths.h"
#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/engine/synthetic_wind_series.h"
#include "dustflow/io/mhd_series.h"
#include "dustflow/io/pluto_writer.h"
#include "dustflow/physics/mhd_wind_environment.h"
#include "dustflow/physics/synthetic_wind.h"

namespace dustflow {
namespace {

namespace fs = std::filesystem;

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class MhdNetcdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() /
            ("dustflow_mhdnc_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Every grid edge, time, dump index and value of every variable equal (bit for bit).
  static void expectIdentical(const MhdSeries& a, const MhdSeries& b) {
    EXPECT_EQ(a.grid().geometry, b.grid().geometry);
    EXPECT_EQ(a.grid().dimensions, b.grid().dimensions);
    EXPECT_EQ(a.grid().version, b.grid().version);
    for (int x = 0; x < 3; ++x) {
      EXPECT_EQ(a.grid().x[x].left, b.grid().x[x].left) << "x" << x + 1;
      EXPECT_EQ(a.grid().x[x].right, b.grid().x[x].right) << "x" << x + 1;
    }
    EXPECT_EQ(a.singlePrecision(), b.singlePrecision());
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a.time(k), b.time(k)) << k;
      EXPECT_EQ(a.dumpIndex(k), b.dumpIndex(k)) << k;
      const auto names = a.variables(k);
      ASSERT_EQ(names, b.variables(k)) << k;
      const auto fa = a.read(k, names), fb = b.read(k, names);
      for (std::size_t v = 0; v < names.size(); ++v) {
        ASSERT_EQ(fa[v].size(), a.grid().cells());
        EXPECT_TRUE(fa[v] == fb[v]) << "dump " << k << " variable " << names[v];
      }
    }
  }
  /// A small synthetic wind (24 x 16 cells, 1.2 d) as PLUTO flt folder and netCDF file.
  std::string syntheticWind() {
    Config c = loadConfig(test::sourceDir() + "/inputs/ttau_inner_edge_norad.toml");
    c.wind.n_r = 24;
    c.wind.n_theta = 16;
    c.wind.duration_days = 1.2;
    writeSyntheticWind(c, dir_ + "/wind");
    return dir_ + "/wind";
  }
  std::string dir_;
};

TEST_F(MhdNetcdf, RealPlutoFixtureConvertsToIdenticalFields) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/cylindrical-2d-dbl");
  const std::string fixture = test::sharedDir() + "/fixtures/pluto/cylindrical-2d-dbl";
  ASSERT_TRUE(fs::is_directory(fixture)) << "missing PLUTO fixture " << fixture;
  const auto pluto = openPlutoMhdSeries(fixture, "auto");
  EXPECT_EQ(writeMhdNetcdf(dir_ + "/cyl.nc", *pluto, 2.5e-7), 4u);
  const auto nc = openMhdSeries(dir_ + "/cyl.nc", "auto");  // a file: netCDF
  EXPECT_EQ(nc->grid().version, "PLUTO 4.3");
  EXPECT_EQ(nc->grid().geometry, PlutoGeometry::Cylindrical);
  EXPECT_EQ(nc->grid().x[0].size(), 50u);
  EXPECT_EQ(nc->grid().x[1].size(), 90u);
  EXPECT_FALSE(nc->singlePrecision());  // dbl stays float64
  EXPECT_EQ(nc->recordedDensityUnit_kg_m3(), 2.5e-7);
  expectIdentical(*pluto, *nc);
}

TEST_F(MhdNetcdf, SyntheticWindGivesIdenticalEnvironment) {
  const std::string wind = syntheticWind();
  const auto pluto = openMhdSeries(wind, "auto");
  ASSERT_TRUE(pluto->singlePrecision());
  EXPECT_EQ(writeMhdNetcdf(dir_ + "/wind.nc", *pluto), 7u);  // 0, 0.232, ... 1.392 d
  const auto nc = openMhdSeries(dir_ + "/wind.nc", "netcdf");
  EXPECT_TRUE(nc->singlePrecision());               // flt stays float32: no rounding
  EXPECT_GT(nc->recordedDensityUnit_kg_m3(), 0.0);  // ρ0 from dustflow_wind.toml
  EXPECT_EQ(nc->recordedDensityUnit_kg_m3(), pluto->recordedDensityUnit_kg_m3());
  expectIdentical(*pluto, *nc);

  // The environment built from either is the same: same snapshot times, same samples.
  MhdConfig m;
  m.directory = wind;
  const StarConfig star{0.67, 3700.0, 2.0, 0.5};  // P3 Table 1
  const double t_end = 10.0;                      // [t0] ≈ 0.74 d (t0 = 6371 s)
  const auto a_wind = loadMhdWindEnvironment(m, DiscConfig{}, star, t_end);
  const MhdWindEnvironment& a = *a_wind;
  m.directory = dir_ + "/wind.nc";
  m.format = "auto";
  const auto b_wind = loadMhdWindEnvironment(m, DiscConfig{}, star, t_end);
  const MhdWindEnvironment& b = *b_wind;
  EXPECT_EQ(a.times(), b.times());
  EXPECT_EQ(a.densityUnit_kg_m3(), b.densityUnit_kg_m3());
  for (double rho : {3.0, 5.5, 6.38, 7.1, 12.0})
    for (double s : {0.0, 0.05, 0.12, 0.3})
      for (double t : {0.0, 1.73, 6.0, 9.9}) {
        const DiscSample x = a.sample(rho, s * rho, t), y = b.sample(rho, s * rho, t);
        EXPECT_EQ(x.gas_density, y.gas_density);
        EXPECT_EQ(x.tau, y.tau);
        EXPECT_EQ(x.temperature_k, y.temperature_k);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(x.gas_velocity[k], y.gas_velocity[k]);
      }
  EXPECT_GT(a.sample(7.1, 0.0, 1.73).tau, 1.0);  // a non-trivial field was compared

  // [mhd] format = "netcdf" with directory = the file, through the configuration.
  std::ofstream(dir_ + "/cfg.toml") << "[disc]\nmodel = \"mhd_wind\"\n[mhd]\ndirectory = "
                                       "\"wind.nc\"\nformat = \"netcdf\"\n"
                                       "[integrator]\nt_end_days = 0.5\n"
                                       "[[grains]]\nrho_rstar = 30\nz_rstar = 0\n";
  const Config c = loadConfig(dir_ + "/cfg.toml");
  EXPECT_EQ(c.mhd.format, "netcdf");
  EXPECT_EQ(fs::path(c.mhd.directory), fs::path(dir_ + "/wind.nc"));
  // A folder where netCDF is asked for, and a file where PLUTO is.
  m.format = "netcdf";
  m.directory = wind;
  EXPECT_NE(errorOf([&] {
              loadMhdWindEnvironment(m, DiscConfig{}, star, t_end);
            }).find("is a folder; expected a netCDF MHD series file"),
            std::string::npos);
}

// netCDF edits of a written series file (renaming attributes and variables, adding one).
void editNetcdf(const std::string& path, const std::function<void(int)>& edit) {
  int id = -1;
  ASSERT_EQ(nc_open(path.c_str(), NC_WRITE, &id), NC_NOERR) << path;
  ASSERT_EQ(nc_redef(id), NC_NOERR);
  edit(id);
  ASSERT_EQ(nc_close(id), NC_NOERR);
}

// make-wind records the code time unit t0 = R*/v0 in dustflow_wind.toml; the netCDF series then
// stores time in days (CF-1.8 section 4.4) and the code time beside it, and reads back the same
// code times. A folder whose dustflow_wind.toml has no t0 (make-wind before time_unit_s) and a
// file in the former layout (global geometry, code time with axis T) read as before.
TEST_F(MhdNetcdf, CodeTimeUnitAndFormerLayout) {
  const std::string wind = syntheticWind();
  const auto pluto = openMhdSeries(wind, "auto");
  const double t0_s = UnitSystem(0.5, 2.0).time_s();  // P3 Table 1 T Tau star
  EXPECT_EQ(pluto->recordedTimeUnit_s(), t0_s);
  writeMhdNetcdf(dir_ + "/days.nc", *pluto);
  const auto days = openMhdSeries(dir_ + "/days.nc", "netcdf");
  EXPECT_EQ(days->recordedTimeUnit_s(), t0_s);
  expectIdentical(*pluto, *days);

  // The former dustflow_wind.toml (density only) and the former netCDF layout.
  fs::copy(wind, dir_ + "/former", fs::copy_options::recursive);
  const double rho0 = pluto->recordedDensityUnit_kg_m3();
  std::ofstream(dir_ + "/former/dustflow_wind.toml", std::ios::trunc)
      << "density_unit_kg_m3 = " << std::setprecision(17) << rho0 << "\n";
  const auto former_folder = openMhdSeries(dir_ + "/former", "auto");
  EXPECT_EQ(former_folder->recordedTimeUnit_s(), 0.0);
  fs::copy(wind, dir_ + "/bad_t0", fs::copy_options::recursive);
  std::ofstream(dir_ + "/bad_t0/dustflow_wind.toml", std::ios::trunc)
      << "density_unit_kg_m3 = 1e-9\ntime_unit_s = -1.0\n";
  EXPECT_NE(errorOf([&] { openMhdSeries(dir_ + "/bad_t0", "auto")->recordedTimeUnit_s(); })
                .find("bad_t0/dustflow_wind.toml: expected time_unit_s = a number > 0"),
            std::string::npos);
  writeMhdNetcdf(dir_ + "/former.nc", *former_folder);
  editNetcdf(dir_ + "/former.nc", [](int id) {
    ASSERT_EQ(nc_rename_att(id, NC_GLOBAL, "pluto_geometry", "geometry"), NC_NOERR);
    int var = -1;
    ASSERT_EQ(nc_inq_varid(id, "time", &var), NC_NOERR);
    ASSERT_EQ(nc_put_att_text(id, var, "axis", 1, "T"), NC_NOERR);
  });
  const auto former = openMhdSeries(dir_ + "/former.nc", "netcdf");
  EXPECT_EQ(former->recordedTimeUnit_s(), 0.0);
  expectIdentical(*pluto, *former);

  // Days alone (another tool's file): code time = days 86400 / t0, to rounding.
  writeMhdNetcdf(dir_ + "/days_only.nc", *pluto);
  editNetcdf(dir_ + "/days_only.nc", [](int id) {
    int var = -1;
    ASSERT_EQ(nc_inq_varid(id, "code_time", &var), NC_NOERR);
    ASSERT_EQ(nc_rename_var(id, var, "elapsed_code_time"), NC_NOERR);
  });
  {
    const auto days_only = openMhdSeries(dir_ + "/days_only.nc", "netcdf");
    ASSERT_EQ(days_only->size(), pluto->size());
    for (std::size_t k = 0; k < pluto->size(); ++k)
      EXPECT_NEAR(days_only->time(k), pluto->time(k), 1e-15 * pluto->time(k)) << k;
  }
  editNetcdf(dir_ + "/days_only.nc",
             [](int id) { ASSERT_EQ(nc_del_att(id, NC_GLOBAL, "time_unit_s"), NC_NOERR); });
  EXPECT_NE(errorOf([&] { openMhdSeries(dir_ + "/days_only.nc", "netcdf"); })
                .find("days_only.nc: time:units = 'days since 2000-01-01 00:00:00'; expected"),
            std::string::npos);
}

TEST_F(MhdNetcdf, CommandLineConversion) {
  const std::string wind = syntheticWind();
  const std::string cmd = test::binary() + " mhd-info " + wind + " --to-netcdf " + dir_ +
                          "/cli.nc > " + dir_ + "/out.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(dir_ + "/out.txt");
  const std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(out.find("wrote 7 snapshots"), std::string::npos) << out;
  expectIdentical(*openMhdSeries(wind, "auto"), *openMhdSeries(dir_ + "/cli.nc", "auto"));
  // mhd-info on the netCDF file summarises it.
  const std::string info = test::binary() + " mhd-info " + dir_ + "/cli.nc > /dev/null 2>&1";
  EXPECT_EQ(std::system(info.c_str()), 0);
}

// A series file cut short is refused as "truncated", naming it, or reads to the whole file's
// numbers; an unfinished PLUTO folder (its writer stopped) is refused as incomplete.
TEST_F(MhdNetcdf, ACutSeriesFileIsRefusedAsTruncatedOrReadWhole) {
  const std::string wind = syntheticWind();
  const std::string whole = dir_ + "/whole.nc", cut = dir_ + "/cut.nc";
  writeMhdNetcdf(whole, *openMhdSeries(wind, "auto"));
  const auto reference = openMhdSeries(whole, "netcdf");
  int refused = 0;
  for (double f : {0.999, 0.95, 0.8, 0.5, 0.2, 0.01}) {
    SCOPED_TRACE(f);
    fs::copy_file(whole, cut, fs::copy_options::overwrite_existing);
    fs::resize_file(cut, static_cast<std::uintmax_t>(f * fs::file_size(whole)));
    const std::string msg = errorOf([&] { expectIdentical(*reference, *openMhdSeries(cut, "netcdf")); });
    if (msg.empty()) continue;
    ++refused;
    EXPECT_NE(msg.find(cut + ": truncated"), std::string::npos) << msg;
  }
  EXPECT_GE(refused, 5);
  const std::string info = test::binary() + " mhd-info " + cut + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(info.c_str())), 2);
}

TEST_F(MhdNetcdf, AnUnfinishedPlutoSeriesIsRefusedAsIncomplete) {
  const std::string wind = syntheticWind();
  EXPECT_FALSE(fs::exists(wind + "/" + kIncompleteSeriesMarker));
  {
    PlutoSeriesWriter w(dir_ + "/part", openMhdSeries(wind, "auto")->grid(), PlutoPrecision::Single,
                        {"rho"});
    w.writeDump(0.0, {std::vector<double>(24 * 16, 1.0)});
  }  // stopped before finish()
  const std::string msg = errorOf([&] { openMhdSeries(dir_ + "/part", "auto"); });
  EXPECT_NE(msg.find(dir_ + "/part: an incomplete series"), std::string::npos) << msg;
  EXPECT_NE(msg.find(kIncompleteSeriesMarker), std::string::npos) << msg;
}

TEST_F(MhdNetcdf, ClearErrors) {
  const std::string wind = syntheticWind();
  const std::string good = dir_ + "/good.nc";
  writeMhdNetcdf(good, *openMhdSeries(wind, "auto"));
  const StarConfig star{0.67, 3700.0, 2.0, 0.5};
  MhdConfig m;
  m.directory = good;
  // Missing variable (the [mhd] variable map names one the file does not hold).
  m.v_phi_name = "vphi";
  const std::string missing = errorOf([&] { loadMhdWindEnvironment(m, DiscConfig{}, star, 10.0); });
  EXPECT_NE(missing.find(good + ": variable 'vphi' not found; fields in the file: rho vx1 vx2 "
                                "vx3 prs"),
            std::string::npos)
      << missing;
  // Non-increasing times.
  const std::string bad_time = dir_ + "/bad_time.nc";
  fs::copy_file(good, bad_time);
  {
    int id = -1, var = -1;
    ASSERT_EQ(nc_open(bad_time.c_str(), NC_WRITE, &id), NC_NOERR);
    ASSERT_EQ(nc_inq_varid(id, "code_time", &var), NC_NOERR);  // the code times read
    const std::size_t i = 3;
    const double t = 0.0;
    ASSERT_EQ(nc_put_var1_double(id, var, &i, &t), NC_NOERR);
    nc_close(id);
  }
  const std::string order = errorOf([&] { openNetcdfMhdSeries(bad_time); });
  EXPECT_NE(order.find(bad_time + ": code_time[3] = 0 does not increase"), std::string::npos)
      << order;
  // Size mismatch: a field that is not over (time, x3, x2, x1).
  const std::string bad_shape = dir_ + "/bad_shape.nc";
  fs::copy_file(good, bad_shape);
  {
    int id = -1, d[3], var = -1;
    ASSERT_EQ(nc_open(bad_shape.c_str(), NC_WRITE, &id), NC_NOERR);
    ASSERT_EQ(nc_redef(id), NC_NOERR);
    nc_inq_dimid(id, "time", &d[0]);
    nc_inq_dimid(id, "x2", &d[1]);
    nc_inq_dimid(id, "x1", &d[2]);
    ASSERT_EQ(nc_def_var(id, "bx1", NC_FLOAT, 3, d, &var), NC_NOERR);
    nc_close(id);
  }
  const std::string shape = errorOf([&] { openNetcdfMhdSeries(bad_shape); });
  EXPECT_NE(shape.find(bad_shape + ": variable 'bx1' has 3 dimension(s) (time = 7, x2 = 16, x1 "
                                   "= 24); expected (time = 7, x3 = 1, x2 = 16, x1 = 24)"),
            std::string::npos)
      << shape;
  // Not a netCDF file; not a series file (no dustflow_format).
  std::ofstream(dir_ + "/text.nc") << "not netCDF\n";
  EXPECT_NE(
      errorOf([&] { openMhdSeries(dir_ + "/text.nc", "auto"); }).find("cannot open as netCDF"),
      std::string::npos);
  const std::string rad = dir_ + "/other.nc";
  {
    int id = -1;
    ASSERT_EQ(nc_create(rad.c_str(), NC_NETCDF4, &id), NC_NOERR);
    nc_close(id);
  }
  EXPECT_NE(errorOf([&] {
              openNetcdfMhdSeries(rad);
            }).find("global text attribute 'dustflow_format' missing"),
            std::string::npos);
  // No recorded ρ0 and none configured.
  const std::string no_unit = dir_ + "/no_unit.nc";
  fs::copy_file(good, no_unit);
  {
    int id = -1;
    ASSERT_EQ(nc_open(no_unit.c_str(), NC_WRITE, &id), NC_NOERR);
    ASSERT_EQ(nc_redef(id), NC_NOERR);
    ASSERT_EQ(nc_del_att(id, NC_GLOBAL, "density_unit_kg_m3"), NC_NOERR);
    nc_close(id);
  }
  m = MhdConfig{};
  m.directory = no_unit;
  EXPECT_NE(errorOf([&] {
              loadMhdWindEnvironment(m, DiscConfig{}, star, 10.0);
            }).find("the netCDF file has no density_unit_kg_m3 attribute"),
            std::string::npos);
  m.density_unit_kg_m3 = 1e-7;  // configured instead: accepted
  EXPECT_NO_THROW(loadMhdWindEnvironment(m, DiscConfig{}, star, 10.0));
}

}  // namespace
}  // namespace dustflow
