// Tests of the grey radiative-transfer solver (docs/model.md §7): quadratures, the formal
// solution along rays, the analytic slab and enclosure limits, optically thin dust, and the
// Herbig Ae disc on a small grid (convergence, acceleration, energy, limits, symmetry, rim T).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/radiative_transfer/grey_radiative_transfer.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow::rt {
namespace {

constexpr double kPi = constants::kPi;

// E_n(τ) = ∫_0^1 μ^(n-2) e^(-τ/μ) dμ, by a fine composite Simpson rule (independent of the code).
double expIntegral(int n, double tau) {
  const int m = 200000;
  double sum = 0.0;
  for (int k = 0; k <= m; ++k) {
    const double mu = static_cast<double>(k) / m;
    const double f = mu > 0 ? std::pow(mu, n - 2) * std::exp(-tau / mu) : 0.0;
    sum += f * (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  return sum / (3.0 * m);
}

TEST(GreyRtDirections, QuadratureIntegratesLowMomentsExactly) {
  const auto dirs = meridionalDirections(6, 8);
  ASSERT_EQ(dirs.size(), 96u);
  double w = 0, mx = 0, mz = 0, mxx = 0, myy = 0, mzz = 0;
  for (const auto& d : dirs) {
    EXPECT_NEAR(d.m[0] * d.m[0] + d.m[1] * d.m[1] + d.m[2] * d.m[2], 1.0, 1e-14);
    w += d.weight;
    mx += d.weight * d.m[0];
    mz += d.weight * d.m[2];
    mxx += d.weight * d.m[0] * d.m[0];
    myy += d.weight * d.m[1] * d.m[1];
    mzz += d.weight * d.m[2] * d.m[2];
  }
  EXPECT_NEAR(w, 4 * kPi, 1e-12);
  EXPECT_NEAR(mx, 0.0, 1e-12);
  EXPECT_NEAR(mz, 0.0, 1e-12);
  EXPECT_NEAR(mxx, 4 * kPi / 3, 1e-12);
  EXPECT_NEAR(myy, 4 * kPi / 3, 1e-12);
  EXPECT_NEAR(mzz, 4 * kPi / 3, 1e-12);
}

TEST(GreyRtAxes, StretchedAxisHasTheFinestSpacingAtTheFocus) {
  const auto x = stretchedAxis(40.0, 150.0, 44.0, 0.05, 1.1);
  EXPECT_DOUBLE_EQ(x.front(), 40.0);
  EXPECT_DOUBLE_EQ(x.back(), 150.0);
  double h_min = 1e9, at = 0;
  for (size_t i = 1; i < x.size(); ++i) {
    ASSERT_GT(x[i], x[i - 1]);
    if (x[i] - x[i - 1] < h_min) {
      h_min = x[i] - x[i - 1];
      at = x[i];
    }
  }
  EXPECT_NEAR(h_min, 0.05, 1e-9);
  EXPECT_NEAR(at, 44.0, 0.06);
  // Neighbouring spacings never grow faster than the factor (except the clipped end cells).
  for (size_t i = 2; i + 1 < x.size(); ++i) {
    const double a = x[i] - x[i - 1], b = x[i - 1] - x[i - 2];
    EXPECT_LT(std::max(a, b) / std::min(a, b), 1.1 * 1.6) << i;
  }
}

// radfield.rho_focus_rin moves the source grid's finest ϱ spacing; the default (1) is the axis
// focused at R_in exactly.
TEST(GreyRtAxes, RhoFocusKeyPutsTheFinestSourceCellsThere) {
  const double rin = 44.28;
  RadfieldConfig rf;
  const GreyRTSettings at_rin = radfieldSettings(rf, rin, 1);
  EXPECT_EQ(at_rin.rho_nodes, stretchedAxis(rf.rho_min_rin * rin, rf.rho_max_rin * rin, rin,
                                            rf.drho_min_rin * rin, rf.rho_growth));
  rf.rho_min_rin = 0.5;
  rf.rho_focus_rin = 0.68;
  const std::vector<double> x = radfieldSettings(rf, rin, 1).rho_nodes;
  double h_min = 1e9, at = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i] - x[i - 1] < h_min) {
      h_min = x[i] - x[i - 1];
      at = 0.5 * (x[i] + x[i - 1]);
    }
  }
  EXPECT_NEAR(h_min / rin, rf.drho_min_rin, 1e-9);
  EXPECT_NEAR(at / rin, 0.68, 2.0 * rf.drho_min_rin);
  // Cells at R_in are now coarse: the spacing has grown over the nodes between 0.68 and 1 R_in.
  std::size_t i = 1;
  while (x[i] < rin) ++i;
  EXPECT_GT((x[i] - x[i - 1]) / rin, 10.0 * rf.drho_min_rin);
}

// A horizontal slab |z| <= H of opacity k0, wide enough to be infinite for the test points.
GreyMedium slab(double h, double k0) {
  DustBounds b{1000.0, 3000.0, h / 1000.0};
  return GreyMedium([h, k0](double, double az) { return az <= h ? k0 : 0.0; }, b, 0.0);
}

// The linear-in-τ source scheme is exact for a source function linear in τ, at any step size.
TEST(GreyRtRays, FormalSolutionIsExactForLinearSource) {
  const double h = 5.0, k0 = 4.0, a = 0.7, bb = 0.3;
  const GreyMedium med = slab(h, k0);
  const double down[3] = {0.0, 0.0, -1.0};
  for (double dtau : {0.05, 0.2, 1.0}) {
    MarchControl ctl;
    ctl.dtau_max = dtau;
    ctl.tau_max = 30.0;
    ctl.max_step = 0.5;
    std::vector<RaySample> samples;
    marchRay(med, nullptr, ctl, 2000.0, h, down, samples);
    double intensity = 0.0;
    for (const auto& s : samples) intensity += s.weight * (a + bb * k0 * (h - s.z));
    // ∫_0^∞ (a + bb t) e^-t dt = a + bb (the slab is τ = 40 thick; the rest is e^-30).
    EXPECT_NEAR(intensity, a + bb, 1e-9) << "dtau_max " << dtau;
  }
}

// Isothermal slabs: emergent flux along the normal F = π S0 (1 - 2 E3(τ_slab)), i.e. σT⁴ for
// an optically thick slab; J = S0/2 (1 - E2) at the surface; no flux along the surface.
TEST(GreyRtSlab, SurfaceFluxOfIsothermalSlab) {
  const double s0 = 0.37;
  MarchControl ctl;
  ctl.max_step = 0.05;
  ctl.tau_max = 40.0;
  const auto dirs = meridionalDirections(16, 8);
  std::vector<RaySample> scratch;
  const SourceFunction src = [s0](double, double) { return s0; };
  for (const double tau_slab : {40.0, 1.0}) {
    const double h = 1.0, k0 = tau_slab / (2 * h);
    const GreyMedium med = slab(h, k0);
    // Just outside the surfaces: the opacity jumps there, and the rays start in vacuum.
    const double zs = h * (1.0 + 1e-12);
    const RadiationMoments top = diffuseMoments(med, nullptr, dirs, ctl, src, 2000.0, zs, scratch);
    const RadiationMoments bottom = diffuseMoments(med, nullptr, dirs, ctl, src, 2000.0, -zs, scratch);
    const double f_exact = kPi * s0 * (1.0 - 2.0 * expIntegral(3, tau_slab));
    EXPECT_NEAR(top.f_z / f_exact, 1.0, 2e-3) << "tau " << tau_slab;
    EXPECT_NEAR(bottom.f_z / f_exact, -1.0, 2e-3) << "tau " << tau_slab;
    EXPECT_NEAR(top.f_rho / f_exact, 0.0, 1e-3);
    EXPECT_NEAR(top.j / (0.5 * s0 * (1.0 - expIntegral(2, tau_slab))), 1.0, 5e-3) << "tau " << tau_slab;
    if (tau_slab > 10) EXPECT_NEAR(top.f_z / (kPi * s0), 1.0, 2e-3);  // σT⁴ along the normal
    const RadiationMoments mid = diffuseMoments(med, nullptr, dirs, ctl, src, 2000.0, 0.0, scratch);
    EXPECT_NEAR(mid.f_z / f_exact, 0.0, 1e-9);
  }
}

// Inside a closed isothermal enclosure (a thick spherical shell about the origin, walls thin in
// space so that coarse steps would miss them) the radiation is isotropic: J = S0 and F = 0.
TEST(GreyRtEnclosure, ZeroNetFluxInsideUniformIsothermalEnclosure) {
  const double r1 = 10.0, r2 = 10.5, k0 = 60.0, s0 = 1.3;  // τ_wall = 30 radially
  DustBounds b{0.0, r2, 1e7};
  const GreyMedium med([=](double rho, double az) {
                         const double r = std::hypot(rho, az);
                         return (r >= r1 && r <= r2) ? k0 : 0.0;
                       },
                       b, 0.0);
  MarchControl ctl;
  ctl.max_step = 0.1;
  ctl.tau_max = 30.0;
  const auto dirs = meridionalDirections(8, 16);
  std::vector<RaySample> scratch;
  const SourceFunction src = [s0](double, double) { return s0; };
  for (const auto& p : {std::pair{4.0, 3.0}, std::pair{0.5, -8.0}, std::pair{9.0, 0.0},
                        std::pair{7.0, 7.2}}) {
    const RadiationMoments m = diffuseMoments(med, nullptr, dirs, ctl, src, p.first, p.second, scratch);
    EXPECT_NEAR(m.j / s0, 1.0, 1e-6) << p.first << ", " << p.second;
    EXPECT_NEAR(std::hypot(m.f_rho, m.f_z) / (kPi * s0), 0.0, 1e-6) << p.first << ", " << p.second;
  }
}

// Optically thin grey dust is heated by the star alone: T = T* (R*/2r)^1/2.
TEST(GreyRtEquilibrium, OpticallyThinDustTemperature) {
  const DustBounds b{20.0, 60.0, 0.2};
  const GreyMedium med([](double, double) { return 1e-4; }, b);  // τ_r <= 0.004
  GreyRTSettings st;
  st.rho_nodes = stretchedAxis(20.0, 60.0, 20.0, 4.0, 1.0);
  st.s_nodes = fineThenGrowingAxis(0.0, 0.2, 0.2, 0.05, 1.0);
  st.out_r = {25.0, 40.0, 55.0};
  st.out_theta = {1.4, 1.5, 0.5 * kPi};
  st.n_mu = 3;
  st.n_phi = 4;
  st.threads = 2;
  const GreyRTResult res = solveGreyRadiativeTransfer(med, st);
  ASSERT_TRUE(res.iteration.converged);
  for (size_t k = 0; k < res.src_rho.size(); ++k) {
    const double r = res.src_rho[k] * std::sqrt(1 + res.src_s[k] * res.src_s[k]);
    EXPECT_NEAR(res.sourceTemperatureRatio(k) / std::sqrt(0.5 / r), 1.0, 2e-3) << k;
  }
  for (size_t i = 0; i < st.out_r.size(); ++i) {
    for (size_t j = 0; j < st.out_theta.size(); ++j) {
      const double t = res.temperature_ratio[i * st.out_theta.size() + j];
      EXPECT_NEAR(t / std::sqrt(0.5 / st.out_r[i]), 1.0, 2e-3);
      EXPECT_NEAR(res.f_r[i * st.out_theta.size() + j], 1.0, 0.01);  // f -> (1, 0)
      EXPECT_NEAR(res.f_theta[i * st.out_theta.size() + j], 0.0, 0.01);
    }
  }
  EXPECT_NEAR(res.energy.relativeError(), 0.0, 0.01);
}

// --- The Herbig Ae disc on a small grid ------------------------------------------------------

struct DiscCase {
  Config config;
  std::unique_ptr<HerbigAeDisc> disc;
  std::unique_ptr<GreyMedium> medium;
  GreyRTSettings settings;
  GreyRTResult result;
};

RadfieldConfig smallRadfield() {
  RadfieldConfig rf;
  rf.rho_max_rin = 1.6;
  rf.drho_min_rin = 0.002;
  rf.rho_growth = 1.12;
  rf.s_max = 0.2;
  rf.ds = 0.006;
  rf.s_fine_max = 0.1;
  rf.s_growth = 1.3;
  rf.r_min_rin = 0.9;
  rf.r_max_rin = 1.5;
  rf.dr_min_rin = 0.01;
  rf.r_growth = 1.3;
  rf.elevation_max_deg = 20.0;
  rf.delevation_deg = 1.0;
  rf.elevation_fine_max_deg = 6.0;
  rf.elevation_growth = 1.5;
  rf.n_mu = 4;
  rf.n_phi = 8;
  return rf;
}

const DiscCase& discCase() {
  static const std::unique_ptr<DiscCase> c = [] {
    auto d = std::make_unique<DiscCase>();
    d->config.radfield = smallRadfield();
    const double rin = d->config.disc.r_in_rstar;
    d->disc = std::make_unique<HerbigAeDisc>(d->config.disc, d->config.star,
                                             TauGridExtent{20.0, 1.7 * rin, 0.25});
    d->medium = std::make_unique<GreyMedium>(herbigAeMedium(*d->disc, d->config.radfield));
    d->settings = radfieldSettings(d->config.radfield, rin, 2);
    d->result = solveGreyRadiativeTransfer(*d->medium, d->settings);
    return d;
  }();
  return *c;
}

TEST(GreyRtDisc, MediumMatchesTheDiscDustDensity) {
  const DiscCase& c = discCase();
  const double rin = c.config.disc.r_in_rstar, coef = c.config.disc.tau_coefficient / rin;
  for (double x : {0.97, 0.995, 1.0, 1.003, 1.02, 1.3, 1.55}) {
    for (double s : {0.0, 0.02, 0.05, 0.1}) {
      const double rho = x * rin, z = s * rho;
      const double want = coef * c.disc->dustDensity(rho, z);
      EXPECT_NEAR(c.medium->opacity(rho, z) / want, 1.0, 1e-4) << x << " " << s;
      EXPECT_DOUBLE_EQ(c.medium->opacity(rho, z), c.medium->opacity(rho, -z));
    }
  }
}

TEST(GreyRtDisc, ConvergesWhereTauBelowTenAndConservesEnergy) {
  const DiscCase& c = discCase();
  const GreyRTResult& r = c.result;
  EXPECT_TRUE(r.iteration.converged);
  EXPECT_LT(r.iteration.last_change, 1e-5);
  EXPECT_LT(r.iteration.residual, 1e-5);
  EXPECT_GT(r.converge_nodes, 100);
  EXPECT_NEAR(r.energy.relativeError(), 0.0, 0.01)
      << "absorbed " << r.energy.absorbed << " escaped " << r.energy.escaped;
  // The disc intercepts the grazing fraction of the starlight: a few per cent.
  EXPECT_GT(r.energy.absorbed, 0.02);
  EXPECT_LT(r.energy.absorbed, 0.15);
}

// The accelerated scheme reaches the 1 % temperature accuracy that plain Λ-iteration misses in
// the same number of iterations; errors are measured against a tightly converged solution.
TEST(GreyRtDisc, AcceleratedIterationBeatsPlainLambdaIteration) {
  const DiscCase& c = discCase();
  const MeridionalGrid grid(c.settings.rho_nodes, c.settings.s_nodes);
  const StellarIntensity star(&c.result.tau_table, true);
  const LambdaOperator op = buildLambdaOperator(*c.medium, grid, star,
                                                meridionalDirections(c.settings.n_mu, c.settings.n_phi),
                                                c.settings.march, 2, {});
  std::vector<char> mask(op.size());
  for (size_t k = 0; k < op.size(); ++k) mask[k] = c.result.src_tau[k] <= 10.0;
  IterationOptions tight;
  tight.tolerance = 1e-9;
  tight.max_iterations = 20000;
  tight.mask = mask;
  const IterationResult ref = solveLambdaIteration(op, c.result.src_j_star, tight);
  ASSERT_TRUE(ref.converged);
  auto maxTError = [&](const std::vector<double>& jd) {
    double worst = 0.0;
    for (size_t k = 0; k < op.size(); ++k) {
      if (!mask[k]) continue;
      const double t = std::pow(c.result.src_j_star[k] + jd[k], 0.25);
      const double tr = std::pow(c.result.src_j_star[k] + ref.j_diff[k], 0.25);
      worst = std::max(worst, std::abs(t / tr - 1.0));
    }
    return worst;
  };
  // The production solution (ALI + Ng, tolerance 1e-5) is within 1 % everywhere τ_r <= 10.
  EXPECT_LT(maxTError(c.result.src_j_diff), 1e-3);
  IterationOptions opt;
  opt.mask = mask;
  opt.acceleration = Acceleration::AliNg;
  const IterationResult ng = solveLambdaIteration(op, c.result.src_j_star, opt);
  opt.acceleration = Acceleration::None;
  opt.max_iterations = ng.iterations;
  const IterationResult plain = solveLambdaIteration(op, c.result.src_j_star, opt);
  EXPECT_TRUE(ng.converged);
  EXPECT_LT(maxTError(ng.j_diff), 0.01);
  EXPECT_FALSE(plain.converged);
  EXPECT_GT(maxTError(plain.j_diff), 0.01) << "plain Lambda-iteration after " << ng.iterations;
  opt.acceleration = Acceleration::Ali;
  opt.max_iterations = 20000;
  const IterationResult ali = solveLambdaIteration(op, c.result.src_j_star, opt);
  EXPECT_TRUE(ali.converged);
  EXPECT_LT(ng.iterations, ali.iterations);
}

TEST(GreyRtDisc, FaceOnRimReachesAbout1500KNearTauOne) {
  const DiscCase& c = discCase();
  const GreyRTResult& r = c.result;
  const int ns = static_cast<int>(c.settings.s_nodes.size());
  const double t_star = c.config.star.temperature_k;
  double t_rim = 0.0;
  for (size_t k = ns; k < r.src_tau.size(); k += ns) {  // the midplane row s = 0
    if (r.src_tau[k - ns] <= 1.0 && r.src_tau[k] > 1.0) {
      const double u = (1.0 - r.src_tau[k - ns]) / (r.src_tau[k] - r.src_tau[k - ns]);
      t_rim = t_star * ((1 - u) * r.sourceTemperatureRatio(k - ns) + u * r.sourceTemperatureRatio(k));
      break;
    }
  }
  const double expected = t_star / std::sqrt(c.config.disc.r_in_rstar);  // 1503 K
  EXPECT_NEAR(t_rim / expected, 1.0, 0.1) << "T_rim = " << t_rim << " K";
}

TEST(GreyRtDisc, LimitsFarAboveAndDeepInside) {
  const DiscCase& c = discCase();
  const double rin = c.config.disc.r_in_rstar;
  // Far above the disc the star dominates: the re-emitted light adds a flux of the order of
  // the fraction A of L* that the disc reprocesses (A ≈ 6 %), not more.
  const double a = c.result.energy.absorbed;
  for (double elev_deg : {60.0, 80.0}) {
    const double r = 1.3 * rin, th = (90.0 - elev_deg) * kPi / 180.0;
    const RadiationMoments m = momentsAt(*c.medium, c.settings, c.result, r * std::sin(th),
                                         r * std::cos(th), c.settings.n_mu, c.settings.n_phi);
    const double fr = 1.0 + (m.f_rho * std::sin(th) + m.f_z * std::cos(th)) * r * r / kPi;
    const double ft = (m.f_rho * std::cos(th) - m.f_z * std::sin(th)) * r * r / kPi;
    EXPECT_NEAR(fr, 1.0, 2.0 * a) << elev_deg;
    EXPECT_NEAR(ft, 0.0, 2.0 * a) << elev_deg;
  }
  // Deep inside (midplane, τ_r > 100): no starlight and an almost isotropic diffuse field.
  const auto& t = c.result;
  int deep = 0;
  for (size_t i = 0; i < t.r.size(); ++i) {
    const size_t k = i * t.theta.size() + t.theta.size() - 1;  // θ = 90°
    if (t.tau[k] < 100.0) continue;
    ++deep;
    EXPECT_LT(std::hypot(t.f_r[k], t.f_theta[k]), 0.01) << "r = " << t.r[i];
  }
  EXPECT_GT(deep, 3);
}

TEST(GreyRtDisc, VerticalFluxIsAntisymmetricAboutTheMidplane) {
  const DiscCase& c = discCase();
  const double rin = c.config.disc.r_in_rstar;
  for (const auto& p : {std::pair{1.0, 0.03}, std::pair{1.05, 0.06}, std::pair{0.97, 0.02}}) {
    const double rho = p.first * rin, z = p.second * rho;
    const auto up = momentsAt(*c.medium, c.settings, c.result, rho, z, 4, 8);
    const auto down = momentsAt(*c.medium, c.settings, c.result, rho, -z, 4, 8);
    const double scale = std::hypot(up.f_rho, up.f_z);
    ASSERT_GT(scale, 0.0);
    EXPECT_NEAR(down.f_z / scale, -up.f_z / scale, 1e-9);
    EXPECT_NEAR(down.f_rho / scale, up.f_rho / scale, 1e-9);
    const auto mid = momentsAt(*c.medium, c.settings, c.result, rho, 0.0, 4, 8);
    EXPECT_NEAR(mid.f_z / std::hypot(mid.f_rho, mid.f_z), 0.0, 1e-9);
  }
}

// f_θ points up along the rim surface: negative (against θ̂) in the upper half.
TEST(GreyRtDisc, NonRadialComponentLiftsAtTheRimSurface) {
  const DiscCase& c = discCase();
  const auto& t = c.result;
  const double rin = c.config.disc.r_in_rstar;
  double most_negative = 0.0, at_r = 0.0;
  for (size_t i = 0; i < t.r.size(); ++i) {
    for (size_t j = 0; j + 1 < t.theta.size(); ++j) {
      const size_t k = i * t.theta.size() + j;
      if (t.f_theta[k] < most_negative) {
        most_negative = t.f_theta[k];
        at_r = t.r[i];
      }
    }
  }
  EXPECT_LT(most_negative, -0.1);
  EXPECT_NEAR(at_r / rin, 1.0, 0.05);
}

// Refining directions and ray steps converges the diffuse flux at the rim surface (the source
// function is held fixed).
TEST(GreyRtDisc, FluxConvergesWithDirectionsAndSteps) {
  const DiscCase& c = discCase();
  const double rin = c.config.disc.r_in_rstar;
  const double rho = 1.02 * rin, z = 0.05 * rho;
  auto fvec = [&](int n_mu, int n_phi, double dtau, double cell) {
    GreyRTSettings st = c.settings;
    st.march.dtau_max = dtau;
    st.march.cell_fraction = cell;
    const auto m = momentsAt(*c.medium, st, c.result, rho, z, n_mu, n_phi);
    return std::pair{m.f_rho, m.f_z};
  };
  auto dist = [](std::pair<double, double> a, std::pair<double, double> b) {
    return std::hypot(a.first - b.first, a.second - b.second);
  };
  const auto d1 = fvec(4, 8, 0.2, 0.5), d2 = fvec(8, 16, 0.2, 0.5), d3 = fvec(16, 32, 0.2, 0.5);
  EXPECT_LT(dist(d2, d3), dist(d1, d2));
  EXPECT_LT(dist(d2, d3) / std::hypot(d3.first, d3.second), 0.1);
  const auto s1 = fvec(8, 16, 0.8, 1.0), s2 = fvec(8, 16, 0.2, 0.5), s3 = fvec(8, 16, 0.05, 0.25);
  EXPECT_LT(dist(s2, s3), dist(s1, s2) + 1e-12);
  EXPECT_LT(dist(s2, s3) / std::hypot(s3.first, s3.second), 0.02);
}

}  // namespace
}  // namespace dustflow::rt
