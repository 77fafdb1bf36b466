// `dustflow run` with disc.tau_source = "field": a field file whose `tau` is the analytic disc's
// reproduces the analytic τ-surface starts and τ-event times to the table's interpolation error;
// the shipped field's τ gives the shipped run's starts; "analytic" is the default, unchanged;
// the rule that "field" needs a field file with `tau`; and a multi-species field gives each
// grain the temperature of its own species.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "../support/analytic_tau_table.h"
#include "../support/cli_test_util.h"
#include "dustflow/config/config.h"
#include "dustflow/io/netcdf_integrity.h"
#include "dustflow/io/radiation_field_reader.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow {
namespace {

using test::dustflowIn;
using test::NcReader;
using test::ScratchDir;

constexpr const char* kRun = R"([radiation]
mode = "field"
field_file = "tau_field.nc"
[events]
r_min_rstar = 20.0
r_max_rstar = 120.0
max_z_over_rho = 0.5
tau_levels = [0.1, 1.0]
[integrator]
t_end_days = 20.0
[output]
cadence_days = 0.02
[[grains]]
rho_rstar = 45.0
tau = 0.1
[[grains]]
rho_rstar = 46.5
tau = 1.0
[[grains]]
rho_rstar = 50.0
tau = 0.1
[[grains]]
rho_rstar = 46.0
z_rstar = 1.8
)";

struct RunOutput {
  std::vector<double> rho0, z0, event_time, event_level, obs_time, obs_tau;
  std::vector<int> event_grain, row_size;
};

RunOutput readRun(const std::string& path) {
  NcReader nc(path);
  RunOutput o;
  o.rho0 = nc.doubles("rho0");
  o.z0 = nc.doubles("z0");
  o.event_time = nc.doubles("event_time");
  o.event_level = nc.doubles("event_tau_level");
  o.event_grain = nc.ints("event_trajectory");
  o.row_size = nc.ints("rowSize");
  o.obs_time = nc.doubles("time");
  o.obs_tau = nc.doubles("tau");
  return o;
}

/// |dτ/dt| [1/d] of grain g at time t [d], from its two output samples around t.
double tauRate(const RunOutput& o, int g, double t) {
  std::size_t first = 0;
  for (int k = 0; k < g; ++k) first += o.row_size[k];
  for (std::size_t i = first; i + 1 < first + o.row_size[g]; ++i)
    if (o.obs_time[i] <= t && t <= o.obs_time[i + 1])
      return std::abs((o.obs_tau[i + 1] - o.obs_tau[i]) / (o.obs_time[i + 1] - o.obs_time[i]));
  return 0.0;
}

struct AnalyticCase {
  Config config;
  HerbigAeDisc disc{config.disc, config.star, TauGridExtent{20.0, 120.0, 0.5}};
  RadiationFieldTable table = test::analyticTauTable(disc);
  double bound = test::tauInterpolationBound(table, 0.05, 1.5);
};

// Tolerances: with δτ = 2 × the grid's a-priori bound h²|∂²τ|/8 where 0.05 <= τ <= 1.5
// (tests/support/analytic_tau_table.h), a start moves by δτ / |∂τ/∂z| and a crossing by
// δτ / |dτ/dt| (from the output samples), plus 1e-6 d for the integrator's tolerances.
TEST(FieldTauRun, TabulatedAnalyticTauReproducesStartsAndEventTimes) {
  const AnalyticCase c;
  ScratchDir dir;
  writeRadiationFieldNetcdf(dir.file("tau_field.nc"), c.table);
  test::writeText(dir.file("run.toml"), kRun);
  const std::string d = dir.path().string();
  const auto a = dustflowIn(d, "run run.toml -q -o analytic.nc");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto f = dustflowIn(d, "run run.toml -q -o field.nc --set 'disc.tau_source=\"field\"'");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  const RunOutput ra = readRun(dir.file("analytic.nc")), rf = readRun(dir.file("field.nc"));
  const double dtau = 2.0 * c.bound;
  double worst_z = 0.0, worst_t = 0.0;
  for (std::size_t g = 0; g < ra.z0.size(); ++g) {
    EXPECT_EQ(ra.rho0[g], rf.rho0[g]);
    const DiscSample s = c.disc.sample(ra.rho0[g], ra.z0[g], 0.0);
    const double tol = dtau / std::abs(s.d_tau[1]) + 1e-9;
    EXPECT_NEAR(rf.z0[g], ra.z0[g], tol) << "grain " << g;
    worst_z = std::max(worst_z, std::abs(rf.z0[g] - ra.z0[g]));
  }
  ASSERT_EQ(ra.event_time.size(), rf.event_time.size());
  std::size_t tau_events = 0;
  for (std::size_t e = 0; e < ra.event_time.size(); ++e) {
    EXPECT_EQ(ra.event_grain[e], rf.event_grain[e]);
    if (std::isnan(ra.event_level[e])) continue;
    ++tau_events;
    EXPECT_EQ(ra.event_level[e], rf.event_level[e]);
    const double rate = tauRate(ra, ra.event_grain[e], ra.event_time[e]);
    const double tol = rate > 0.0 ? dtau / rate + 1e-6 : 1e-3;
    EXPECT_NEAR(rf.event_time[e], ra.event_time[e], tol) << "event " << e;
    worst_t = std::max(worst_t, std::abs(rf.event_time[e] - ra.event_time[e]));
  }
  EXPECT_GT(tau_events, 0u);
  std::cout << "tau bound " << c.bound << "; max |dz0| = " << worst_z << " R*; " << tau_events
            << " tau events, max |dt| = " << worst_t << " d\n";
}

// The shipped multi-band field's `tau` was computed by `dustflow radfield` from the same disc
// (its own radial quadrature, then the 93 x 62 output grid): the four τ-surface starts of the
// shipped non-radial run agree with the analytic ones to 0.002 R* in z (0.1 % of the heights;
// measured: at most 6e-4 R*, the coarser grid's interpolation of τ).
TEST(FieldTauRun, ShippedFieldTauGivesTheAnalyticStarts) {
  ScratchDir dir;
  const std::string cfg = test::sourceDir() + "/inputs/herbig_ae_rim_nonradial.toml";
  const std::string common = "run " + test::shellQuote(cfg) +
                             " -q --force --set integrator.t_end_days=0.5 "
                             "--set 'radiation.field_file=\"herbig_ae_rim_field_bands.nc\"'";
  const auto a = dustflowIn(dir.path().string(), common + " -o analytic.nc");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const auto f = dustflowIn(dir.path().string(),
                            common + " -o field.nc --set 'disc.tau_source=\"field\"'");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  const RunOutput ra = readRun(dir.file("analytic.nc")), rf = readRun(dir.file("field.nc"));
  ASSERT_EQ(ra.z0.size(), 4u);
  for (std::size_t g = 0; g < 4; ++g) {
    EXPECT_NEAR(rf.z0[g], ra.z0[g], 0.002) << "grain " << g;
    std::cout << "grain " << g << ": z0 analytic " << ra.z0[g] << " R*, field " << rf.z0[g]
              << " R*\n";
  }
}

// "analytic" is the default: a run that names it gives the file of a run that does not, bitwise
// (every variable compared exactly; the configuration text differs by nothing either, since the
// effective configuration always lists the key).
TEST(FieldTauRun, AnalyticIsTheDefaultAndChangesNothing) {
  ScratchDir dir;
  test::writeText(dir.file("run.toml"), test::kGrain);
  const std::string d = dir.path().string();
  ASSERT_EQ(dustflowIn(d, "run run.toml -q -o plain.nc").exit_code, 0);
  ASSERT_EQ(dustflowIn(d, "run run.toml -q -o named.nc --set 'disc.tau_source=\"analytic\"'")
                .exit_code,
            0);
  NcReader p(dir.file("plain.nc")), n(dir.file("named.nc"));
  for (const std::string& v : p.varNames()) {
    if (p.varType(v) != NC_DOUBLE) continue;
    const std::vector<double> a = p.doubles(v), b = n.doubles(v);
    ASSERT_EQ(a.size(), b.size()) << v;
    if (a.empty()) continue;  // memcmp takes no null pointer, even for 0 bytes
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << v;  // NaN too
  }
  EXPECT_NE(p.text("", "dustflow_config").find("tau_source = \"analytic\""), std::string::npos);
}

TEST(FieldTauRun, FieldNeedsTheFieldModeAndATauVariable) {
  ScratchDir dir;
  test::writeText(dir.file("run.toml"), test::kGrain);
  const std::string d = dir.path().string();
  const auto r = dustflowIn(d, "check run.toml --set 'disc.tau_source=\"field\"'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("disc.tau_source"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("radiation.mode = \"field\""), std::string::npos) << r.output;
  // A field file without `tau`.
  const AnalyticCase c;
  RadiationFieldTable no_tau = c.table;
  no_tau.tau.clear();
  writeRadiationFieldNetcdf(dir.file("tau_field.nc"), no_tau);
  test::writeText(dir.file("field.toml"), kRun);
  const auto f = dustflowIn(d, "run field.toml -q -o out.nc --set 'disc.tau_source=\"field\"'");
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.output.find("disc.tau_source"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("'tau'"), std::string::npos) << f.output;
  // A domain beyond the table's outer edge.
  writeRadiationFieldNetcdf(dir.file("tau_field.nc"), c.table);
  const auto o = dustflowIn(d, "run field.toml -q -o out.nc --set 'disc.tau_source=\"field\"' "
                               "--set events.r_max_rstar=200");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("outer edge"), std::string::npos) << o.output;
}

// Adds the multi-species variables to a field file written by writeRadiationFieldNetcdf:
// species_radius_um(species) and species_temperature(species, theta, r), species s at a
// constant T_s [K].
void addSpecies(const std::string& path, const std::vector<double>& radii_um,
                const std::vector<double>& t_k, std::size_t nr, std::size_t nt) {
  int id = -1, ds = -1, dr = -1, dt = -1, vr = -1, vt = -1;
  test::ncOk(nc_open(path.c_str(), NC_WRITE, &id), "open");
  test::ncOk(nc_redef(id), "redef");
  test::ncOk(nc_def_dim(id, "species", radii_um.size(), &ds), "dim");
  test::ncOk(nc_inq_dimid(id, "r", &dr), "r");
  test::ncOk(nc_inq_dimid(id, "theta", &dt), "theta");
  test::ncOk(nc_def_var(id, "species_radius_um", NC_DOUBLE, 1, &ds, &vr), "radius");
  const int dims[3] = {ds, dt, dr};
  test::ncOk(nc_def_var(id, "species_temperature", NC_DOUBLE, 3, dims, &vt), "temperature");
  test::ncOk(nc_enddef(id), "enddef");
  test::ncOk(nc_put_var_double(id, vr, radii_um.data()), "put radius");
  std::vector<double> all;
  for (double t : t_k) all.insert(all.end(), nr * nt, t);
  test::ncOk(nc_put_var_double(id, vt, all.data()), "put temperature");
  // Edited as another program would write it: without dustflow's content digest.
  test::ncOk(nc_del_att(id, NC_GLOBAL, kContentDigestAttribute), "del digest");
  test::ncOk(nc_close(id), "close");
}

// radiation.field_temperature = true with species 0.5, 2 and 8 um at 400, 700 and 1000 K: the
// 2 um grain takes its own species (700 K); the 4.5 um grain the 8 um one, nearer in ln radius
// (ln(8/4.5) = 0.58 < ln(4.5/2) = 0.81) though farther in radius; the 0.1 um grain the 0.5 um
// one. Well inside the table the temperature is the species' to 1e-6 K (a constant is
// interpolated exactly).
TEST(FieldTauRun, EachGrainTakesItsSpeciesTemperature) {
  const AnalyticCase c;
  ScratchDir dir;
  writeRadiationFieldNetcdf(dir.file("tau_field.nc"), [&] {
    RadiationFieldTable t = c.table;
    t.temperature_k.assign(t.tau.size(), 550.0);
    return t;
  }());
  addSpecies(dir.file("tau_field.nc"), {0.5, 2.0, 8.0}, {400.0, 700.0, 1000.0}, c.table.nR(),
             c.table.nTheta());
  test::writeText(dir.file("run.toml"), R"([radiation]
mode = "field"
field_file = "tau_field.nc"
field_temperature = true
[integrator]
t_end_days = 0.2
[[grains]]
rho_rstar = 60.0
z_rstar = 2.0
radius_um = 2.0
[[grains]]
rho_rstar = 60.0
z_rstar = 2.0
radius_um = 4.5
[[grains]]
rho_rstar = 60.0
z_rstar = 2.0
radius_um = 0.1
)");
  const auto r = dustflowIn(dir.path().string(), "run run.toml -q -o out.nc");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  NcReader nc(dir.file("out.nc"));
  EXPECT_EQ(nc.doubles("grain_temperature_species_radius"), (std::vector<double>{2.0, 8.0, 0.5}));
  const std::vector<double> temp = nc.doubles("grain_temperature");
  const std::vector<int> rows = nc.ints("rowSize");
  const double expected[3] = {700.0, 1000.0, 400.0};
  std::size_t first = 0;
  for (int g = 0; g < 3; ++g) {
    EXPECT_NEAR(temp[first], expected[g], 1e-6) << "grain " << g;
    first += rows[g];
  }
}

}  // namespace
}  // namespace dustflow
