// Short versions of the T Tau runs of P3 §3.3-3.4 (Figs. 7-13) on the synthetic wind, asserting
// what the model as specified gives (docs/model.md §5 "Reproduction targets"; docs/ttau_wind.md
// "Outcomes", where each difference from the paper is explained). One 30-day wind is written
// for the whole file; each input runs once (memoised) on a subset of its grains.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "../support/run_ensemble.h"
#include "../support/test_paths.h"
#include "dustflow/config/config.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/engine/synthetic_wind_series.h"
#include "dustflow/io/radiation_field_reader.h"
#include "dustflow/physics/synthetic_wind.h"

namespace dustflow {
namespace {

namespace fs = std::filesystem;

constexpr double kDays = 30.0;
constexpr double kRThick = 6.38;  // R_in^thick [R*] (P3 Table 1)

/// Scratch folder with the 30-day synthetic wind and the analytic f_θ table, written once.
class TTauScratch : public ::testing::Environment {
 public:
  static const std::string& dir() {
    static const std::string d = [] {
      const std::string p =
          (fs::temp_directory_path() / ("dustflow_ttau_outcome_" + std::to_string(::getpid())))
              .string();
      fs::remove_all(p);
      Config c = loadConfig(test::sourceDir() + "/inputs/ttau_inner_edge_norad.toml");
      c.wind.duration_days = kDays;
      writeSyntheticWind(c, p + "/wind");
      writeFieldTable(p + "/f_theta.nc");
      return p;
    }();
    return d;
  }
  void TearDown() override { fs::remove_all(dir()); }

  /// Analytic f_θ table in the `dustflow radfield` import format (r in R_in, colatitude;
  /// include/dustflow/io/radiation_field_reader.h): f_θ = -A tanh(elevation / 2°), pointing away
  /// from the midplane, A = 0.1. This stands in for the computed field (134 s for
  /// inputs/herbig_ae_rim.toml, too slow for a unit test): outputs/radfield_herbig_ae.nc has
  /// f_θ = -0.07 ... -0.15 at the elevations of the T Tau disc surface (7-9°, z/ϱ = 0.12-0.16) for
  /// r = 0.95-1.1 R_in, and f_θ < 0 everywhere off the midplane. In ttau_field mode only f_θ is
  /// used (P3 eq. 10); f_r = 1, τ = 0 are placeholders.
  static void writeFieldTable(const std::string& path) {
    RadiationFieldTable t;
    for (int i = 0; i < 40; ++i) t.r.push_back(0.45 * std::pow(3.0 / 0.45, i / 39.0));
    const double deg = M_PI / 180.0;
    for (int j = 0; j <= 70; ++j) t.theta.push_back((55.0 + 0.5 * j) * deg);  // elevation 35..0°
    for (std::size_t i = 0; i < t.nR(); ++i) {
      for (double th : t.theta) {
        t.f_r.push_back(1.0);
        t.tau.push_back(0.0);
        t.f_theta.push_back(-0.1 * std::tanh((90.0 * deg - th) / (2.0 * deg)));
      }
    }
    writeRadiationFieldNetcdf(path, t);
  }
};
const auto* const kScratch = ::testing::AddGlobalTestEnvironment(new TTauScratch);

struct Outcome {
  double rho0, z0;     // start [R*]
  double rho, z, tau;  // end [R*], optical depth at the end
  double rho_max, t_rho_max_d, z_max, t_z_max_d, rho_min, z_over_rho_max;  // along the path
  double v_gas_rho0, v_rad0;  // at the start: gas v_ϱ and β_ϱ/(r² μ) [R*/t0]
  GrainStatus status;
};
using Outcomes = std::map<std::string, Outcome>;

/// Runs `input` for kDays on the synthetic wind (labels: subset of its grains; empty = all).
/// Memoised: each input runs once for the file.
const Outcomes& run(const std::string& input, const std::set<std::string>& labels = {}) {
  static std::map<std::string, Outcomes> cache;
  const auto hit = cache.find(input);
  if (hit != cache.end()) return hit->second;
  Config c = loadConfig(test::sourceDir() + "/inputs/" + input,
                        {"mhd.directory=\"" + TTauScratch::dir() + "/wind\"",
                         "radiation.field_file=\"" + TTauScratch::dir() + "/f_theta.nc\"",
                         "integrator.t_end_days=" + std::to_string(kDays)});
  if (!labels.empty()) {
    std::vector<GrainStart> keep;
    for (const auto& g : c.grains)
      if (labels.count(g.label)) keep.push_back(g);
    c.grains = keep;
  }
  const UnitSystem units(c.star.mass_msun, c.star.radius_rsun);
  const Environment env = buildEnvironment(c);
  auto grains = prepareGrains(c, units, env);
  std::vector<double> v0(grains.size()), b0(grains.size());
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const auto& y = grains[i].trajectory.y0;
    const LocalForces f =
        env.forcesFor(c, grains[i].drag_coefficient, grains[i].beta0).evaluate(y[0], y[2], 0.0);
    v0[i] = f.gas_velocity[0];
    b0[i] = f.radiation[0] / f.mu;  // radiation-pressure terminal speed β_ϱ/(r² μ)
  }
  const auto trajs = test::runEnsemble(c, units, env, std::move(grains), 1);
  Outcomes out;
  for (std::size_t i = 0; i < trajs.size(); ++i) {
    const auto& s = trajs[i].samples;
    Outcome o{};
    o.rho0 = s.front().y[0], o.z0 = s.front().y[2];
    o.rho = s.back().y[0], o.z = s.back().y[2], o.tau = s.back().tau;
    o.rho_min = o.rho0;
    for (const auto& p : s) {
      if (p.y[0] > o.rho_max) o.rho_max = p.y[0], o.t_rho_max_d = units.scaledToDays(p.t);
      if (p.y[2] > o.z_max) o.z_max = p.y[2], o.t_z_max_d = units.scaledToDays(p.t);
      o.rho_min = std::min(o.rho_min, p.y[0]);
      o.z_over_rho_max = std::max(o.z_over_rho_max, p.y[2] / p.y[0]);
    }
    o.v_gas_rho0 = v0[i], o.v_rad0 = b0[i];
    o.status = trajs[i].status;
    out[trajs[i].label] = o;
  }
  return cache[input] = out;
}

const std::set<std::string> kInnerEdgeGrains = {"r7_z0.7",    "r6_z0.9", "r6.5_z0",
                                                "r6.5_z0.65", "r8_z0.8", "r6.5_z0.975"};

const Outcomes& innerEdge(const std::string& variant) {
  const Outcomes& o = run("ttau_inner_edge_" + variant + ".toml", kInnerEdgeGrains);
  for (const auto& [label, g] : o)
    EXPECT_EQ(g.status, GrainStatus::ReachedEnd) << variant << " " << label;
  return o;
}

TEST(TTauInnerEdge, NoRadiationPressureGrainsDriftInwardThroughTheRim) {
  const auto& f = innerEdge("norad");
  // In the inflow layer (z/ϱ = 0.1) the grains follow the KK inflow through R_in^thick.
  EXPECT_LT(f.at("r7_z0.7").rho, kRThick);
  EXPECT_LT(f.at("r6.5_z0.65").rho, 0.9 * kRThick);
  EXPECT_LT(f.at("r8_z0.8").rho, 7.5);
  // ... they sink (z/ϱ decreases), slowly: St ~ 1e-3, settling speed (z/r³)/μ ~ 5 m/s.
  EXPECT_LT(f.at("r7_z0.7").z / f.at("r7_z0.7").rho, 0.1);
  // The midplane backflow of the synthetic wind carries midplane grains outward.
  EXPECT_GT(f.at("r6.5_z0").rho, 6.6);
}

TEST(TTauInnerEdge, StellarRadiationPressureStopsNoInflowInTheModel) {
  const auto& norad = innerEdge("norad");
  const auto& rad = innerEdge("stellar");
  // P3 Fig. 8's criterion holds over this run: no grain from outside R_in^thick ends inside
  // 0.9 R_in^thick ...
  for (const char* l : {"r7_z0.7", "r8_z0.8"}) EXPECT_GT(rad.at(l).rho, 0.9 * kRThick) << l;
  // ... but not because radiation pressure stops the drift: the inflow-layer grain moves
  // inward as far as without radiation (within 0.05 R*), because the gas inflow speed exceeds
  // the radiation-pressure terminal speed β/(r² μ) there by more than 10x (docs/ttau_wind.md).
  EXPECT_LT(rad.at("r7_z0.7").rho, kRThick);
  EXPECT_NEAR(rad.at("r7_z0.7").rho, norad.at("r7_z0.7").rho, 0.05);
  EXPECT_GT(-rad.at("r7_z0.7").v_gas_rho0, 10.0 * rad.at("r7_z0.7").v_rad0);
  // In the tenuous upper surface (z/ϱ = 0.15, ε ~ 1) radiation pressure wins and pushes the
  // grain outward instead of inward.
  EXPECT_LT(norad.at("r6_z0.9").rho, 6.0);
  EXPECT_GT(rad.at("r6_z0.9").rho, 6.2);
}

TEST(TTauInnerEdge, FullFieldLiftsExposedGrainsThenPushesThemOutward) {
  const auto& stellar = innerEdge("stellar");
  const auto& full = innerEdge("full");
  // P3 §3.3 / Fig. 9: grains exposed to f_θ (the upper surface, z/ϱ = 0.15, τ < 0.1 at the start)
  // move up and then outward. With stellar radiation only they never rise above the start ...
  for (const char* l : {"r6_z0.9", "r6.5_z0.975"}) {
    const Outcome& s = stellar.at(l);
    const Outcome& f = full.at(l);
    EXPECT_LT(s.z_max, s.z0 + 0.005) << l;
    // ... with f_θ they rise (measured: z 0.900 -> 0.953 R* at r6_z0.9, 0.975 -> 0.992 R* at
    // r6.5_z0.975; with the computed field outputs/radfield_herbig_ae.nc: 0.981, 0.998) ...
    EXPECT_GT(f.z_max, f.z0 + 0.01) << l;
    // ... first up, then out: the height peaks before the outward excursion does ...
    EXPECT_LT(f.t_z_max_d, f.t_rho_max_d) << l;
    // ... and the grain ends further out than with the stellar push alone (> 0.3 R*; measured
    // 7.24 vs 6.48 R* and 7.47 vs 6.92 R*).
    EXPECT_GT(f.rho, s.rho + 0.3) << l;
    // After the excursion it is back inside the disc (τ > 1), the upper end of the loop.
    EXPECT_GT(f.tau, 1.0) << l;
  }
  EXPECT_GT(full.at("r6_z0.9").z_max, full.at("r6_z0.9").z0 + 0.04);
  // Grains inside the disc's inflow layer (z/ϱ = 0.1) are shielded (e^-τ) or carried by the
  // inflow (gas speed >> β/(r² μ)): f_θ changes their end radius by < 0.05 R*.
  for (const char* l : {"r7_z0.7", "r6.5_z0.65", "r8_z0.8"})
    EXPECT_NEAR(full.at(l).rho, stellar.at(l).rho, 0.05) << l;
}

// P3 §3.4 (Figs. 10-13), grains on the disc surface at 20-26 R* (z/ϱ = 0.18, 0.21), where the
// coronal column with fast gas stands. Paper: with radiation pressure the lifted grains are
// blown outward; without it they stay above the disc longer and some return inward.
void expectCurrentSheet(const std::string& size, double min_mean_push_rstar) {
  const auto& rad = run("ttau_current_sheet_" + size + "_rad.toml");
  const auto& norad = run("ttau_current_sheet_" + size + "_norad.toml");
  ASSERT_EQ(rad.size(), 10u);
  ASSERT_EQ(norad.size(), 10u);
  double mean_push = 0.0;
  for (const auto& [label, r] : rad) {
    const Outcome& n = norad.at(label);
    EXPECT_EQ(r.status, GrainStatus::ReachedEnd) << label;
    EXPECT_EQ(n.status, GrainStatus::ReachedEnd) << label;
    // The column flow lifts every grain, with or without radiation (z/ϱ 0.18-0.21 -> > 0.27).
    EXPECT_GT(r.z_over_rho_max, 0.27) << label;
    EXPECT_GT(n.z_over_rho_max, 0.27) << label;
    // With radiation pressure each lifted grain ends further out than without ...
    EXPECT_GT(r.rho, n.rho) << label;
    mean_push += (r.rho - n.rho) / rad.size();
    // ... but it is not blown out: < 0.5 R* in 30 d. The dusty corona above the disc
    // (ξ_thick x 0.01 ρ0 r^-3/2 and the column) keeps τ > 2 there, so e^-τ < 0.14 (model
    // difference from the paper; docs/ttau_wind.md).
    EXPECT_LT(r.rho - r.rho0, 0.5) << label;
    EXPECT_GT(r.tau, 2.0) << label;
    // Without radiation no grain returns inward within 30 d (the paper has some): the column
    // gas carries them up and slightly out (min ϱ = start ϱ within 0.01 R*).
    EXPECT_GT(n.rho_min, n.rho0 - 0.01) << label;
    EXPECT_GE(n.rho, n.rho0) << label;
  }
  std::printf("current sheet %s: mean extra push %.4f R*\n", size.c_str(), mean_push);
  EXPECT_GT(mean_push, min_mean_push_rstar);
}

// The mean extra push scales with B ∝ ⟨Q⟩*/(ρ_grain a): the inputs use the Mie ⟨Q_ext⟩* of
// Dorschner olivine at 3700 K (2.92 for 0.5 μm, 0.304 for 0.1 μm). Measured:
// 0.5 μm 0.107 R*, 0.1 μm 0.0115 R* (with the earlier placeholder ⟨Q⟩* = 2 both gave 0.074).
TEST(TTauCurrentSheet, HalfMicronGrainsLiftedPushedOutWeaklyByRadiation) {
  expectCurrentSheet("05um", 0.03);
}

TEST(TTauCurrentSheet, TenthMicronGrainsLiftedPushedOutWeaklyByRadiation) {
  expectCurrentSheet("01um", 0.005);
}

}  // namespace
}  // namespace dustflow
