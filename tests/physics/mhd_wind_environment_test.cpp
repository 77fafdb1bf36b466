// MHD wind environment (P3 eqs. 10-12; docs/model.md §3, §5, §6) on small hand-made PLUTO series,
// the dust-to-gas ratio, Epstein drag and the eq. 10 radiation form.
#include "dustflow/physics/mhd_wind_environment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "../support/shared_data.h"
#include "../support/test_paths.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/io/mhd_series.h"
#include "dustflow/io/pluto_writer.h"
#include "dustflow/physics/grain_forces.h"

namespace dustflow {
namespace {

namespace fs = std::filesystem;

StarConfig ttauStar() { return StarConfig{0.67, 3700.0, 2.0, 0.5}; }  // P3 Table 1

/// Spherical grid r in [2, 12] (uniform cells), θ within ±30° of the midplane.
PlutoGrid testGrid(int nr, int nt) {
  PlutoGrid g;
  g.dimensions = 2;
  g.geometry = PlutoGeometry::Spherical;
  for (int i = 0; i < nr; ++i)
    g.x[0].left.push_back(2.0 + 10.0 * i / nr), g.x[0].right.push_back(2.0 + 10.0 * (i + 1) / nr);
  const double th0 = M_PI / 3, th1 = 2 * M_PI / 3;
  for (int j = 0; j < nt; ++j)
    g.x[1].left.push_back(th0 + (th1 - th0) * j / nt),
        g.x[1].right.push_back(th0 + (th1 - th0) * (j + 1) / nt);
  g.x[2].left = {0.0};
  g.x[2].right = {2 * M_PI};
  return g;
}

class MhdWindTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() /
            ("dustflow_mhdenv_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())))
               .string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Two dumps at t = 0 and 2 t0 of fields linear in (r, θ) and in time.
  void writeLinearSeries(int nr, int nt) {
    const PlutoGrid g = testGrid(nr, nt);
    PlutoSeriesWriter w(dir_, g, PlutoPrecision::Double, {"rho", "vx1", "vx2", "vx3", "prs"});
    for (int k = 0; k < 2; ++k) {
      std::vector<std::vector<double>> f(5, std::vector<double>(g.cells()));
      for (std::size_t j = 0; j < g.x[1].size(); ++j)
        for (std::size_t i = 0; i < g.x[0].size(); ++i) {
          const double r = g.x[0].centre(i), th = g.x[1].centre(j), c = j * g.x[0].size() + i;
          f[0][c] = 1.0 + 0.1 * r + 0.5 * th + k;     // ρ [ρ0]
          f[1][c] = 0.01 * r - 0.02 * th + 0.01 * k;  // v_r
          f[2][c] = 0.003 * r;                        // v_θ
          f[3][c] = 0.3 + 0.01 * th;                  // v_φ
          f[4][c] = 0.01 * f[0][c];                   // p = 0.01 ρ: T uniform
        }
      w.writeDump(2.0 * k, f);
    }
    w.finish();
  }
  MhdConfig mhd() const {
    MhdConfig m;
    m.directory = dir_;
    m.density_unit_kg_m3 = 1e-8;
    return m;
  }
  std::string dir_;
};

TEST_F(MhdWindTest, BilinearInSpaceAndLinearInTime) {
  writeLinearSeries(20, 16);
  const auto env_wind = loadMhdWindEnvironment(mhd(), DiscConfig{}, ttauStar(), 2.0);
  const MhdWindEnvironment& env = *env_wind;
  ASSERT_EQ(env.snapshots(), 2u);
  EXPECT_EQ(env.breakpoints(), (std::vector<double>{0.0, 2.0}));
  // Fields linear in (r, θ, t) are reproduced exactly by bilinear + linear-in-time (P3 eq. 11).
  const double rho = 6.3, z = 1.1, t = 0.5, r = std::hypot(rho, z), th = std::atan2(rho, z);
  const DiscSample s = env.sample(rho, z, t);
  // Snapshots are held as float32 (docs/ttau_wind.md "Memory"): 1e-6 relative.
  EXPECT_NEAR(s.gas_density, 1e-8 * (1.0 + 0.1 * r + 0.5 * th + t / 2.0), 1e-6 * s.gas_density);
  const double vr = 0.01 * r - 0.02 * th + 0.005 * t, vth = 0.003 * r;
  // The nodes carry v_ϱ = v_r sinθ + v_θ cosθ, v_z = v_r cosθ - v_θ sinθ (docs/model.md §5);
  // between nodes their bilinear interpolant differs from the point conversion by O(Δθ²).
  EXPECT_NEAR(s.gas_velocity[0], vr * std::sin(th) + vth * std::cos(th), 2e-4);
  EXPECT_NEAR(s.gas_velocity[2], vr * std::cos(th) - vth * std::sin(th), 2e-4);
  EXPECT_NEAR(s.gas_velocity[1], 0.3 + 0.01 * th, 1e-6);
  // Gradient of ρ w.r.t. (ϱ, z) against central differences (same cell).
  const double h = 1e-6;
  EXPECT_NEAR(
      s.d_gas_density[0],
      (env.sample(rho + h, z, t).gas_density - env.sample(rho - h, z, t).gas_density) / (2 * h),
      1e-14);
  EXPECT_NEAR(
      s.d_gas_density[1],
      (env.sample(rho, z + h, t).gas_density - env.sample(rho, z - h, t).gas_density) / (2 * h),
      1e-14);
  EXPECT_NEAR(s.d_tau[0], (env.tau(rho + h, z, t) - env.tau(rho - h, z, t)) / (2 * h),
              1e-6 * std::abs(s.d_tau[0]) + 1e-9);
  // Point-mass gravity (docs/model.md §1).
  EXPECT_NEAR(s.gravity[0], -rho / (r * r * r), 1e-15);
}

TEST_F(MhdWindTest, PressureTemperatureAndUnits) {
  writeLinearSeries(8, 6);
  MhdConfig m = mhd();
  m.temperature = "pressure";
  m.pressure_name = "prs";
  const auto env_wind = loadMhdWindEnvironment(m, DiscConfig{}, ttauStar(), 2.0);
  const MhdWindEnvironment& env = *env_wind;
  // T = (p/ρ) v0² μ m_H / k with p/ρ = 0.01 v0², v0 = √(GM*/R*) = 218.4 km/s (docs/model.md §5).
  const UnitSystem u(0.5, 2.0);
  const double expected = 0.01 * std::pow(u.velocity_m_s(), 2) * 2.3 * constants::kHydrogenMass_kg /
                          constants::kBoltzmann_J_K;
  EXPECT_NEAR(env.sample(5.0, 0.5, 1.0).temperature_k, expected, 1e-4 * expected);
  EXPECT_NEAR(expected, 1.33e5, 0.01e5);  // 0.01 v0² ≈ 1.3e5 K
}

TEST_F(MhdWindTest, OpticalDepthIsTheRadialIntegralOfKappaXiRho) {
  writeLinearSeries(40, 6);
  MhdConfig m = mhd();
  m.r_in_thick_rstar = 6.38;
  m.r_in_thin_rstar = 3.19;
  const auto env_wind = loadMhdWindEnvironment(m, DiscConfig{}, ttauStar(), 2.0);
  const MhdWindEnvironment& env = *env_wind;
  const UnitSystem u(0.5, 2.0);
  // Independent Simpson quadrature (split at R_thin, R_thick) of κ ξ(r) ρ(r) R* dr, with ρ the
  // piecewise-linear interpolant of the node densities of dump 1, ray j = 2.
  const auto& rc = env.rCentres();
  const std::size_t j = 2;
  auto rho_at = [&](double r) {
    if (r <= rc[0]) return env.nodeDensity_kg_m3(1, 0, j);
    std::size_t i = 0;
    while (rc[i + 1] < r) ++i;
    const double w = (r - rc[i]) / (rc[i + 1] - rc[i]);
    return (1 - w) * env.nodeDensity_kg_m3(1, i, j) + w * env.nodeDensity_kg_m3(1, i + 1, j);
  };
  auto integrand = [&](double r) {
    return 250.0 * dustToGasRatio(r, 0.01, 3.19, 6.38) * rho_at(r) * u.length_m();
  };
  auto simpson = [&](double a, double b) {
    const int n = 2000;
    // End points just inside the piece: ξ jumps at R_thin and R_thick (one-sided limits).
    double s = integrand(a * (1 + 1e-13)) + integrand(b * (1 - 1e-13));
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4 : 2) * integrand(a + (b - a) * k / n);
    return s * (b - a) / (3 * n);
  };
  for (std::size_t i : {5, 17, 18, 30, 39}) {
    const double r = rc[i];
    double tau = 0.0, a = 2.0;
    for (double cut : {3.19, 6.38, r}) {
      const double b = std::min(cut, r);
      if (b > a) tau += simpson(a, b), a = b;
    }
    EXPECT_NEAR(env.nodeTau(1, i, j), tau, 1e-5 * tau) << "r = " << r;
  }
  // ξ jumps by 100 at R_in^thick (P3 footnote): the node just outside gains far more τ per R*.
  EXPECT_GT(env.nodeTau(1, 18, j) - env.nodeTau(1, 17, j),
            20 * (env.nodeTau(1, 17, j) - env.nodeTau(1, 16, j)));
}

TEST_F(MhdWindTest, ClearErrors) {
  writeLinearSeries(8, 6);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Too short for t_end.
  EXPECT_NE(message([&] {
              loadMhdWindEnvironment(mhd(), DiscConfig{}, ttauStar(), 5.0);
            }).find("shorter than integrator.t_end_days"),
            std::string::npos);
  // A variable that is not there.
  MhdConfig m = mhd();
  m.v_phi_name = "vx3_missing";
  EXPECT_NE(message([&] {
              loadMhdWindEnvironment(m, DiscConfig{}, ttauStar(), 1.0);
            }).find("variable 'vx3_missing' is not in dump 0"),
            std::string::npos);
  // The real 2-D POLAR fixture is the (R, φ) disc plane, not a meridional (R, z) plane.
  m = mhd();
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/polar-2d-flt");  // the rest reads the real fixture
  m.directory = test::sharedDir() + "/fixtures/pluto/polar-2d-flt";
  ASSERT_TRUE(fs::is_directory(m.directory));
  const std::string polar =
      message([&] { loadMhdWindEnvironment(m, DiscConfig{}, ttauStar(), 0.5); });
  EXPECT_NE(polar.find("GEOMETRY POLAR with 256 x 768 x 1 cells is not a meridional plane"), std::string::npos)
      << polar;
  EXPECT_NE(polar.find("grid.out"), std::string::npos) << polar;
  // No density unit and no dustflow_wind.toml.
  m = mhd();
  m.density_unit_kg_m3 = 0.0;
  EXPECT_NE(message([&] {
              loadMhdWindEnvironment(m, DiscConfig{}, ttauStar(), 1.0);
            }).find("density_unit_kg_m3"),
            std::string::npos);
}

TEST(DustToGas, P3FootnoteProfile) {
  const double thin = 3.19, thick = 6.38;
  EXPECT_EQ(dustToGasRatio(3.0, 0.01, thin, thick), 0.0);
  EXPECT_NEAR(dustToGasRatio(thin, 0.01, thin, thick), 0.01 * 1e-7,
              1e-20);  // log ξ = log ξ_thick - 7
  EXPECT_NEAR(dustToGasRatio(thick * (1 - 1e-12), 0.01, thin, thick), 0.01 * 1e-2,
              1e-12);  // -2 at R_thick
  EXPECT_EQ(dustToGasRatio(thick, 0.01, thin, thick), 0.01);
  // log-linear in log r: the midpoint in log r has log ξ = log ξ_thick - 4.5.
  EXPECT_NEAR(std::log10(dustToGasRatio(std::sqrt(thin * thick), 0.01, thin, thick)), -2 - 4.5,
              1e-12);
  MhdConfig m;
  EXPECT_NEAR(innerThinRadius(m, DiscConfig{}), 3.19, 1e-12);  // √(1/4) × 6.38 [R]
}

TEST(EpsteinDrag, MatchesTheStoppingTime) {
  const UnitSystem u(0.5, 2.0);
  const GrainProperties g{2.0, 1000.0, 2.0};
  const double k = epsteinDragCoefficient(u, g, 2.3);
  // docs/model.md §6 directly: t_stop = ρ_grain a / (ρ_gas v_th).
  const double rho_gas = 1.5e-8, t = 1400.0;
  const double vth =
      std::sqrt(8 * constants::kBoltzmann_J_K * t / (M_PI * 2.3 * constants::kHydrogenMass_kg));
  const double t_stop = 1000.0 * 2e-6 / (rho_gas * vth);
  EXPECT_NEAR(k * std::sqrt(t) * rho_gas, u.time_s() / t_stop, 1e-9 * u.time_s() / t_stop);
  EXPECT_NEAR(u.time_s() / t_stop, 169.0, 2.0);  // μ ≈ 170 at the T Tau rim midplane
}

TEST(RadiationStrength, AccretionLuminositySwitch) {
  Config c;
  c.star = ttauStar();
  c.disc.model = DiscModel::MhdWind;
  const GrainProperties g{2.0, 1000.0, 2.0};
  EXPECT_NEAR(radiationStrengthFor(c, g), 0.19 * 0.743 / 0.5 * 3.0 / 2.0 * 2.0,
              1e-12);  // P3 eq. 10
  c.mhd.include_accretion_luminosity = false;
  EXPECT_NEAR(radiationStrengthFor(c, g), 0.19 * 0.67 / 0.5 * 3.0 / 2.0 * 2.0, 1e-12);
}

/// f_θ = c θ-independent test field (f_r deliberately wrong: eq. 10 must not use it).
class ConstantThetaField : public RadiationField {
 public:
  RadiationFieldValue evaluate(double, double z, double) const override {
    RadiationFieldValue v;
    v.f_r = 7.0;
    v.f_theta = z >= 0 ? -0.3 : 0.3;  // upward (away from the midplane) in both halves
    return v;
  }
};

TEST_F(MhdWindTest, Eq10RadiationForm) {
  writeLinearSeries(20, 16);
  const auto env_wind = loadMhdWindEnvironment(mhd(), DiscConfig{}, ttauStar(), 2.0);
  const MhdWindEnvironment& env = *env_wind;
  const ConstantThetaField field;
  const double b = 0.85;
  const GrainForces forces(env, 0.0, b, RadiationMode::TTauField, &field);
  const double rho = 6.0, z = 0.8, r = std::hypot(rho, z);
  const LocalForces f = forces.evaluate(rho, z, 0.3);
  const double att = std::exp(-env.tau(rho, z, 0.3));
  // β = B e^-τ (r̂ + f_θ θ̂), r̂ = (ϱ, z)/r, θ̂ = (z, -ϱ)/r (docs/model.md §1, §3).
  EXPECT_NEAR(f.beta[0], b * att * (rho - 0.3 * z) / r, 1e-12);
  EXPECT_NEAR(f.beta[1], b * att * (z + 0.3 * rho) / r, 1e-12);
  EXPECT_NEAR(f.radiation[1], f.beta[1] / (r * r), 1e-14);
  // Jacobian entries against central differences.
  const double h = 1e-6;
  for (int j = 0; j < 2; ++j) {
    const double dr = j == 0 ? h : 0.0, dz = j == 1 ? h : 0.0;
    const LocalForces p = forces.evaluate(rho + dr, z + dz, 0.3),
                      m = forces.evaluate(rho - dr, z - dz, 0.3);
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(f.d_radiation[i][j], (p.radiation[i] - m.radiation[i]) / (2 * h),
                  1e-6 * std::abs(f.radiation[i]));
  }
  // Radial mode (stellar only) is eq. 10 with f_θ = 0.
  const GrainForces radial(env, 0.0, b, RadiationMode::Radial);
  EXPECT_NEAR(radial.evaluate(rho, z, 0.3).beta[0], b * att * rho / r, 1e-12);
}

// --- CYLINDRICAL (R, z) and axisymmetric POLAR series (docs/ttau_wind.md "Geometries") ---------

/// Uniform cells: R in [2, 12] (nR cells), z in [z0, 4] (nz cells), one x3 cell.
PlutoGrid cylindricalGrid(int n_r, int n_z, double z0) {
  PlutoGrid g;
  g.dimensions = 2;
  g.geometry = PlutoGeometry::Cylindrical;
  for (int i = 0; i < n_r; ++i)
    g.x[0].left.push_back(2.0 + 10.0 * i / n_r), g.x[0].right.push_back(2.0 + 10.0 * (i + 1) / n_r);
  for (int j = 0; j < n_z; ++j)
    g.x[1].left.push_back(z0 + (4.0 - z0) * j / n_z), g.x[1].right.push_back(z0 + (4.0 - z0) * (j + 1) / n_z);
  g.x[2].left = {0.0};
  g.x[2].right = {2 * M_PI};
  return g;
}

// Fields linear in (R, |z|) (ρ, v_R, v_φ even and v_z odd about the midplane).
double cylRho(double big_r, double z) { return 1.0 + 0.1 * big_r + 0.05 * std::abs(z); }
double cylVR(double big_r, double) { return 0.01 * big_r; }
double cylVZ(double, double z) { return 0.02 * z; }
double cylVPhi(double big_r, double) { return 0.3 - 0.01 * big_r; }

/// Writes the fields above on `g` (x1 = R and x2 = z for CYLINDRICAL; x1 = R, x3 = z with one
/// x2 = φ cell for POLAR), two identical dumps at t = 0 and 2.
void writeCylindricalSeries(const std::string& dir, const PlutoGrid& g) {
  const bool polar = g.geometry == PlutoGeometry::Polar;
  const PlutoAxis& az = polar ? g.x[2] : g.x[1];
  PlutoSeriesWriter w(dir, g, PlutoPrecision::Double, {"rho", "vx1", "vx2", "vx3"});
  std::vector<std::vector<double>> f(4, std::vector<double>(g.cells()));
  for (std::size_t j = 0; j < az.size(); ++j)
    for (std::size_t i = 0; i < g.x[0].size(); ++i) {
      const double big_r = g.x[0].centre(i), z = az.centre(j);
      const std::size_t c = j * g.x[0].size() + i;
      f[0][c] = cylRho(big_r, z);
      f[1][c] = cylVR(big_r, z);
      f[polar ? 3 : 2][c] = cylVZ(big_r, z);
      f[polar ? 2 : 3][c] = cylVPhi(big_r, z);
    }
  w.writeDump(0.0, f);
  w.writeDump(2.0, f);
  w.finish();
}

TEST_F(MhdWindTest, CylindricalSeriesIsResampledOntoTheMeridionalGrid) {
  for (const double z0 : {0.0, -4.0}) {  // upper half only (mirrored), and both halves
    fs::remove_all(dir_);
    writeCylindricalSeries(dir_, cylindricalGrid(40, z0 < 0 ? 64 : 32, z0));
    const auto env_wind = loadMhdWindEnvironment(mhd(), DiscConfig{}, ttauStar(), 2.0);
    const MhdWindEnvironment& env = *env_wind;
    for (const auto& p : {std::pair{5.0, 0.7}, std::pair{8.3, 2.1}, std::pair{6.5, -1.2},
                          std::pair{10.0, -0.3}, std::pair{3.0, 0.05}}) {
      const double rho = p.first, z = p.second;
      const DiscSample s = env.sample(rho, z, 1.0);
      // Linear in (R, z) but resampled bilinearly in (r, θ): O(Δθ² R) interpolation error.
      EXPECT_NEAR(s.gas_density, 1e-8 * cylRho(rho, z), 1e-3 * s.gas_density) << rho << " " << z;
      EXPECT_NEAR(s.gas_velocity[0], cylVR(rho, z), 2e-4) << rho << " " << z;
      EXPECT_NEAR(s.gas_velocity[2], cylVZ(rho, z), 2e-4) << rho << " " << z;  // odd in z
      EXPECT_NEAR(s.gas_velocity[1], cylVPhi(rho, z), 2e-4) << rho << " " << z;
    }
    // τ: the radial integral of κ ξ ρ R* dr from where the ray enters the box (R = 2), by an
    // independent Simpson quadrature of the exact field (ξ jumps at R_thick: split there).
    const UnitSystem u(0.5, 2.0);
    for (const auto& p : {std::pair{9.0, 1.0}, std::pair{11.0, -2.5}, std::pair{7.0, 0.2}}) {
      const double r = std::hypot(p.first, p.second), sn = p.first / r, cs = p.second / r;
      auto integrand = [&](double x) {
        return 250.0 * dustToGasRatio(x, 0.01, 3.19, 6.38) * 1e-8 * cylRho(x * sn, x * cs) * u.length_m();
      };
      auto simpson = [&](double a, double b) {
        const int n = 2000;
        double sum = integrand(a * (1 + 1e-13)) + integrand(b * (1 - 1e-13));
        for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * integrand(a + (b - a) * k / n);
        return sum * (b - a) / (3 * n);
      };
      double tau = 0.0, a = std::max(2.0 / sn, 3.19);
      for (double cut : {6.38, r})
        if (std::min(cut, r) > a) tau += simpson(a, std::min(cut, r)), a = std::min(cut, r);
      // The box entry is resolved to one resampled node; ξ there is 10^-7 ξ_thick.
      EXPECT_NEAR(env.tau(p.first, p.second, 0.0), tau, 5e-3 * tau) << p.first << " " << p.second;
    }
  }
  // The same series as an axisymmetric POLAR grid (x1 = R, one φ cell, x3 = z).
  fs::remove_all(dir_);
  PlutoGrid polar = cylindricalGrid(40, 32, 0.0);
  polar.geometry = PlutoGeometry::Polar;
  polar.x[2] = polar.x[1];
  polar.x[1].left = {0.0};
  polar.x[1].right = {2 * M_PI};
  writeCylindricalSeries(dir_, polar);
  const auto env_wind = loadMhdWindEnvironment(mhd(), DiscConfig{}, ttauStar(), 2.0);
  const MhdWindEnvironment& env = *env_wind;
  const DiscSample s = env.sample(8.3, -2.1, 0.5);
  EXPECT_NEAR(s.gas_density, 1e-8 * cylRho(8.3, 2.1), 1e-3 * s.gas_density);
  EXPECT_NEAR(s.gas_velocity[2], cylVZ(8.3, -2.1), 2e-4);
  EXPECT_NEAR(s.gas_velocity[1], cylVPhi(8.3, 2.1), 2e-4);
}

// The real CYLINDRICAL PLUTO fixture (x1 = R, x2 = z, z >= 0; rho vx1 vx2 prs, no vx3): every
// resampled node carries the bilinear (R, z) interpolant of the raw dump, and v_φ = 0 with
// v_phi_name = "".
TEST_F(MhdWindTest, RealCylindricalFixtureNodesAreTheBilinearInterpolantOfTheDump) {
  DUSTFLOW_NEEDS_SHARED("fixtures/pluto/cylindrical-2d-dbl");
  MhdConfig m = mhd();
  m.directory = test::sharedDir() + "/fixtures/pluto/cylindrical-2d-dbl";
  ASSERT_TRUE(fs::is_directory(m.directory)) << "the fixtures are required";
  m.v_phi_name = "";
  const auto env_wind = loadMhdWindEnvironment(m, DiscConfig{}, ttauStar(), 1.0);
  const MhdWindEnvironment& env = *env_wind;
  const std::unique_ptr<MhdSeries> raw = openMhdSeries(m.directory, "auto");
  const PlutoGrid& g = raw->grid();
  ASSERT_EQ(g.geometry, PlutoGeometry::Cylindrical);
  const auto f = raw->read(0, {"rho", "vx1", "vx2"});
  const std::vector<double> rc = g.x[0].centres(), zc = g.x[1].centres();
  auto bilinear = [&](const std::vector<double>& v, double big_r, double z) {
    auto locate = [](const std::vector<double>& c, double x, std::size_t& i, double& w) {
      if (x <= c.front()) { i = 0, w = 0.0; return; }
      if (x >= c.back()) { i = c.size() - 2, w = 1.0; return; }
      i = static_cast<std::size_t>(std::upper_bound(c.begin(), c.end(), x) - c.begin()) - 1;
      w = (x - c[i]) / (c[i + 1] - c[i]);
    };
    std::size_t i, j;
    double wr, wz;
    locate(rc, big_r, i, wr);
    locate(zc, std::abs(z), j, wz);
    const std::size_t n = rc.size(), k = j * n + i;
    return (1 - wr) * (1 - wz) * v[k] + wr * (1 - wz) * v[k + 1] + (1 - wr) * wz * v[k + n] +
           wr * wz * v[k + n + 1];
  };
  const auto& r = env.rCentres();
  const auto& th = env.thetaCentres();
  EXPECT_EQ(r.size(), 2 * rc.size());
  EXPECT_EQ(th.size(), 2 * zc.size());
  int checked = 0;
  for (std::size_t j = 3; j < th.size(); j += 11)
    for (std::size_t i = 5; i < r.size(); i += 13) {
      const double big_r = r[i] * std::sin(th[j]), z = r[i] * std::cos(th[j]);
      if (big_r > g.x[0].upper() || std::abs(z) > g.x[1].upper()) continue;  // outside the box
      const DiscSample s = env.sample(big_r, z, 0.0);
      const double want = bilinear(f[0], big_r, z) * m.density_unit_kg_m3;
      EXPECT_NEAR(s.gas_density, want, 1e-6 * want + 1e-300) << big_r << " " << z;  // float32
      EXPECT_NEAR(s.gas_velocity[0], bilinear(f[1], big_r, z), 1e-6 * (1 + std::abs(bilinear(f[1], big_r, z))));
      // v_z is odd: mirrored below the midplane, linear through 0 inside the first z centre.
      const double odd = (z < 0 ? -1 : 1) * std::min(1.0, std::abs(z) / zc.front());
      EXPECT_NEAR(s.gas_velocity[2], odd * bilinear(f[2], big_r, z),
                  1e-6 * (1 + std::abs(bilinear(f[2], big_r, z))));
      EXPECT_EQ(s.gas_velocity[1], 0.0);
      ++checked;
    }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace dustflow
