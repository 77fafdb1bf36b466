#include "dustflow/radiative_transfer/grey_radiative_transfer.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <stdexcept>

#include "dustflow/core/units.h"
#include "dustflow/radiative_transfer/grey_rt_lambda.h"
#include "dustflow/physics/herbig_ae_disc.h"

namespace dustflow::rt {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ProgressFn stage(const StageProgress& p, const char* name) {
  if (!p) return {};
  return [p, name](std::size_t done, std::size_t total) { p(name, done, total); };
}

SourceFunction sourceFunction(const MeridionalGrid& grid, const StellarIntensity& star,
                              const std::vector<double>& j_diff) {
  return [&grid, &star, &j_diff](double rho, double z) {
    return star.meanIntensity(rho, z) + grid.interpolate(j_diff, rho, std::abs(z) / rho);
  };
}

}  // namespace

double GreyRTResult::sourceTemperatureRatio(std::size_t node) const {
  return std::pow(std::max(0.0, src_j_star[node] + src_j_diff[node]), 0.25);
}

namespace {

// The energy check's inputs: the medium, its grid and ray control (τ_max <= 15), the solution,
// and the escape probabilities on the nodes (to infinity, onto the star).
struct EnergyContext {
  const GreyMedium& medium;
  const MeridionalGrid& grid;
  const GreyRTSettings& st;
  const GreyRTResult& res;
  MarchControl ctl;
  std::vector<double> pe, ps;
  // Escape probabilities of light emitted at (ϱ, z) [R*], by stratified rays seeded by seed.
  EscapeProbability escape(unsigned long long seed, double rho, double z) const {
    return escapeProbabilityStratified(medium, &grid, ctl, st.energy_n_mu, st.energy_n_phi, seed,
                                       rho, z);
  }
};

// The row's G (L/L* = (1/π) ∮ G dΩ): the starlight absorbed, the re-emission that escapes
// and that which ends on the star.
struct RowLuminosity {
  double absorbed = 0.0, escaped = 0.0, into_star = 0.0;
};

// One end of a sub-step along a row: τ_r, ϱ [R*], the escape probabilities P (to infinity,
// onto the star) and J_diff [σT*⁴/π].
struct RowPoint {
  double tau, rho, p_esc, p_star, j_diff;
};

// Whether the row segment between the nodes a and b carries emission (above the disc the rows
// are empty).
bool carriesEmission(const GreyRTResult& res, int a, int b) {
  const double dt = res.src_tau[b] - res.src_tau[a];
  const double r2 = res.src_rho[a] * res.src_rho[a] * (1.0 + res.src_s[a] * res.src_s[a]);
  return dt > 0.0 && dt * (0.25 * std::exp(-res.src_tau[a]) + r2 * res.src_j_diff[a]) > 1e-10;
}

// The nodes at either end of a row segment that carries emission.
std::vector<char> emittingNodes(const MeridionalGrid& grid, const GreyRTResult& res) {
  const int nr = grid.nRho(), ns = grid.nS();
  std::vector<char> needed(grid.size(), 0);
  for (int j = 0; j < ns; ++j)
    for (int i = 0; i + 1 < nr; ++i)
      if (carriesEmission(res, grid.index(i, j), grid.index(i + 1, j)))
        needed[grid.index(i, j)] = needed[grid.index(i + 1, j)] = 1;
  return needed;
}

// Escape probabilities on the needed nodes (the top row's slope just inside the wedge).
void nodeEscapeProbabilities(EnergyContext& ec, const std::vector<char>& needed, int threads,
                             const ProgressFn& progress) {
  const GreyRTResult& res = ec.res;
  const int ns = ec.grid.nS();
  ec.pe.assign(ec.grid.size(), 0.0);
  ec.ps.assign(ec.grid.size(), 0.0);
  parallelFor(static_cast<std::size_t>(ec.grid.size()), threads,
              [&](std::size_t k, int) {
                if (!needed[k]) return;
                const int j = static_cast<int>(k) % ns;
                const double rho = res.src_rho[k],
                             s = j == ns - 1 ? res.src_s[k] * (1.0 - 1e-12) : res.src_s[k];
                const EscapeProbability p =
                    ec.escape(ec.st.energy_seed + 7919ull * k, rho, s * rho);
                ec.pe[k] = p.escape;
                ec.ps[k] = p.star;
              },
              progress);
}

// Adds the sub-step p0 -> p1 of a row (sec2 = 1 + s²) to its G: r²J* = e^-τ/4 exactly with P
// linear in τ, r² J_d P by the trapezoidal rule.
void addSubStep(const RowPoint& p0, const RowPoint& p1, double sec2, RowLuminosity& g) {
  const double dt = p1.tau - p0.tau;
  if (!(dt > 0.0)) return;
  const double e = std::exp(-dt), one_m_e = -std::expm1(-dt);
  const double q = dt < 1e-4 ? dt * (0.5 - dt * (1.0 / 3.0 - dt / 8.0)) : (one_m_e - dt * e) / dt;
  const double att = 0.25 * std::exp(-p0.tau);
  g.absorbed += att * one_m_e;
  g.escaped +=
      att * (p0.p_esc * (one_m_e - q) + p1.p_esc * q) +
      0.5 * dt * sec2 *
          (p0.rho * p0.rho * p0.j_diff * p0.p_esc + p1.rho * p1.rho * p1.j_diff * p1.p_esc);
  g.into_star +=
      att * (p0.p_star * (one_m_e - q) + p1.p_star * q) +
      0.5 * dt * sec2 *
          (p0.rho * p0.rho * p0.j_diff * p0.p_star + p1.rho * p1.rho * p1.j_diff * p1.p_star);
}

// Adds the cell between the nodes a and b of a row (slope s_eval of the sub-step rays,
// sec2 = 1 + s²) to its G. Cells with τ_r < 5 are cut into sub-steps of Δτ_r <= 0.1 whose P
// come from their own rays (P drops steeply across the first few τ_r of the rim face).
void addRowCell(const EnergyContext& ec, int a, int b, double s_eval, double sec2,
                RowLuminosity& g) {
  const GreyRTResult& res = ec.res;
  const double ta = res.src_tau[a], tb = res.src_tau[b];
  const int n_sub = ta < 5.0 ? std::clamp(static_cast<int>(std::ceil((tb - ta) / 0.1)), 1, 64) : 1;
  const double ra = res.src_rho[a], rb = res.src_rho[b];
  RowPoint p0{ta, ra, ec.pe[a], ec.ps[a], res.src_j_diff[a]};
  for (int k = 1; k <= n_sub; ++k) {
    const double u = static_cast<double>(k) / n_sub, rho1 = ra + u * (rb - ra);
    RowPoint p1{tb, rho1, ec.pe[b], ec.ps[b], 0.0};
    if (k < n_sub) {
      p1.tau = res.tau_table.tau(rho1, s_eval * rho1);
      const EscapeProbability e =
          ec.escape(ec.st.energy_seed + 104729ull * (static_cast<unsigned long long>(a) * 64 + k),
                    rho1, s_eval * rho1);
      p1.p_esc = e.escape;
      p1.p_star = e.star;
    }
    p1.j_diff = res.src_j_diff[a] + u * (res.src_j_diff[b] - res.src_j_diff[a]);
    addSubStep(p0, p1, sec2, g);
    p0 = p1;
  }
}

// G of the radial row j (slope s_j), integrated in τ_r; mu receives μ_j = s_j/√(1 + s_j²).
void integrateRow(const EnergyContext& ec, int j, RowLuminosity& g, double& mu) {
  const MeridionalGrid& grid = ec.grid;
  const int nr = grid.nRho(), ns = grid.nS();
  const double s = grid.sNodes()[j], sec2 = 1.0 + s * s;
  mu = s / std::sqrt(sec2);
  const double s_eval = (j == ns - 1) ? s * (1.0 - 1e-12) : s;
  for (int i = 0; i + 1 < nr; ++i) {
    const int a = grid.index(i, j), b = grid.index(i + 1, j);
    if (!carriesEmission(ec.res, a, b)) continue;
    addRowCell(ec, a, b, s_eval, sec2, g);
  }
}

// L/L* = (1/π) ∫ dΩ G = 4 ∫_0^1 G dμ (both hemispheres), trapezoidal in μ over the rows.
EnergyBalance sumOverRows(const std::vector<double>& mu, const std::vector<RowLuminosity>& g) {
  EnergyBalance eb;
  for (int j = 0; j + 1 < static_cast<int>(mu.size()); ++j) {
    const double w = 0.5 * (mu[j + 1] - mu[j]) * 4.0;
    eb.absorbed += w * (g[j].absorbed + g[j + 1].absorbed);
    eb.escaped += w * (g[j].escaped + g[j + 1].escaped);
    eb.into_star += w * (g[j].into_star + g[j + 1].into_star);
  }
  return eb;
}

}  // namespace

EnergyBalance energyBalance(const GreyMedium& medium, const GreyRTSettings& st,
                            const GreyRTResult& res, const ProgressFn& progress) {
  const MeridionalGrid grid(st.rho_nodes, st.s_nodes);
  const int threads = std::max(1, st.threads);
  EnergyContext ec{medium, grid, st, res, st.march, {}, {}};
  ec.ctl.tau_max = std::min(ec.ctl.tau_max, 15.0);  // e^-15: no longer an escape
  const int ns = grid.nS();
  const std::size_t n = static_cast<std::size_t>(grid.size()), total = n + ns;
  // Progress over the nodes' escape probabilities, then the rows.
  auto part = [&progress, total](std::size_t offset) -> ProgressFn {
    if (!progress) return {};
    return [&progress, offset, total](std::size_t d, std::size_t) { progress(offset + d, total); };
  };
  nodeEscapeProbabilities(ec, emittingNodes(grid, res), threads, part(0));
  std::vector<RowLuminosity> g(ns);
  std::vector<double> mu(ns);
  parallelFor(static_cast<std::size_t>(ns), threads,
              [&](std::size_t j, int) { integrateRow(ec, static_cast<int>(j), g[j], mu[j]); },
              part(n));
  return sumOverRows(mu, g);
}

Acceleration parseAcceleration(const std::string& name) {
  if (name == "none") return Acceleration::None;
  if (name == "ali") return Acceleration::Ali;
  if (name == "ali_ng") return Acceleration::AliNg;
  throw std::invalid_argument("unknown acceleration '" + name + "' (none, ali, ali_ng)");
}

namespace {

// The source nodes' ϱ [R*], s, stellar τ_r and J* = e^-τ_r/(4r²) [σT*⁴/π] (docs/model.md §7).
void sourceNodes(const MeridionalGrid& grid, const StellarIntensity& star, GreyRTResult& res) {
  const int n = grid.size();
  res.src_rho.resize(n);
  res.src_s.resize(n);
  res.src_tau.resize(n);
  res.src_j_star.resize(n);
  for (int i = 0; i < grid.nRho(); ++i) {
    for (int j = 0; j < grid.nS(); ++j) {
      const int k = grid.index(i, j);
      const double rho = grid.rhoNodes()[i], z = grid.sNodes()[j] * rho;
      res.src_rho[k] = rho;
      res.src_s[k] = grid.sNodes()[j];
      res.src_tau[k] = res.tau_table.tau(rho, z);
      res.src_j_star[k] = star.meanIntensity(rho, z);
    }
  }
}


// Λ from backward rays, then the accelerated Λ-iteration for J_diff [σT*⁴/π] on the nodes,
// (T/T*)⁴ = J* + J_diff (docs/model.md §7).
void solveSourceGrid(const GreyMedium& medium, const MeridionalGrid& grid,
                     const StellarIntensity& star, const std::vector<Direction>& dirs,
                     const GreyRTSettings& st, const StageProgress& progress, GreyRTResult& res) {
  auto t0 = std::chrono::steady_clock::now();
  IterationOptions opts = st.iteration;
  const LambdaOperator op = buildLambdaOperator(medium, grid, star, dirs, st.march,
                                                std::max(1, st.threads), stage(progress, "lambda"));
  res.lambda_nonzeros = op.nonZeros();
  res.lambda_rays = op.rays;
  res.lambda_steps = op.steps;
  res.seconds_lambda = secondsSince(t0);

  t0 = std::chrono::steady_clock::now();
  opts.mask = convergenceMask(res.src_tau, st.tau_converge, res.converge_nodes);
  opts.progress = stage(progress, "iterate");
  res.iteration = solveLambdaIteration(op, res.src_j_star, opts);
  res.src_j_diff = res.iteration.j_diff;
  res.seconds_iteration = secondsSince(t0);
  if (progress)
    progress("iterate", static_cast<std::size_t>(res.iteration.iterations),
             static_cast<std::size_t>(res.iteration.iterations));
}

// f, τ_r, J_diff and T/T* at the output point k of (r [R*], θ [rad]) from the diffuse moments.
void outputPoint(const GreyMedium& medium, const MeridionalGrid& grid, const StellarIntensity& star,
                 const std::vector<Direction>& dirs, const GreyRTSettings& st,
                 const SourceFunction& source, std::size_t k, std::vector<RaySample>& scratch,
                 GreyRTResult& res) {
  const std::size_t nt = res.theta.size();
  const double r = res.r[k / nt], th = res.theta[k % nt];
  const double sn = std::sin(th), cs = std::cos(th), rho = r * sn, z = r * cs;
  const RadiationMoments m = diffuseMoments(medium, &grid, dirs, st.march, source, rho, z, scratch);
  const double scale = r * r / constants::kPi;
  const double fr_d = (m.f_rho * sn + m.f_z * cs) * scale;
  const double ft_d = (m.f_rho * cs - m.f_z * sn) * scale;  // θ̂ = (cos θ, -sin θ) in (ϱ, z)
  const double tau = res.tau_table.tau(rho, z);
  res.tau[k] = tau;
  res.f_r_diff[k] = fr_d;
  res.f_r[k] = (st.star ? std::exp(-tau) : 0.0) + fr_d;
  res.f_theta[k] = ft_d;
  res.j_diff[k] = m.j;
  res.temperature_ratio[k] = std::pow(std::max(0.0, star.meanIntensity(rho, z) + m.j), 0.25);
}

// The diffuse moments and f on the (r, θ) output grid: f = e^-τ_r r̂ + F_diff r²/π (P3 eq. 3).
void outputField(const GreyMedium& medium, const MeridionalGrid& grid, const StellarIntensity& star,
                 const std::vector<Direction>& dirs, const GreyRTSettings& st,
                 const StageProgress& progress, GreyRTResult& res) {
  const int threads = std::max(1, st.threads);
  const SourceFunction source = sourceFunction(grid, star, res.src_j_diff);
  res.r = st.out_r;
  res.theta = st.out_theta;
  const std::size_t nr = res.r.size(), nt = res.theta.size(), nout = nr * nt;
  for (auto* v :
       {&res.f_r, &res.f_theta, &res.tau, &res.temperature_ratio, &res.j_diff, &res.f_r_diff})
    v->assign(nout, 0.0);
  std::vector<std::vector<RaySample>> scratch(threads);
  parallelFor(
      nout, threads,
      [&](std::size_t k, int tid) {
        outputPoint(medium, grid, star, dirs, st, source, k, scratch[tid], res);
      },
      stage(progress, "output"));
}

}  // namespace

GreyRTResult solveGreyRadiativeTransfer(const GreyMedium& medium, const GreyRTSettings& st,
                                        const StageProgress& progress) {
  GreyRTResult res;
  const MeridionalGrid grid(st.rho_nodes, st.s_nodes);

  auto t0 = std::chrono::steady_clock::now();
  if (st.star)
    res.tau_table =
        RadialOpticalDepth(medium, st.tau_table_drho, st.tau_table_ns, st.tau_table_substeps);
  const StellarIntensity star(&res.tau_table, st.star);
  sourceNodes(grid, star, res);
  res.seconds_tau = secondsSince(t0);

  const std::vector<Direction> dirs = meridionalDirections(st.n_mu, st.n_phi, st.mu_breaks);
  solveSourceGrid(medium, grid, star, dirs, st, progress, res);

  t0 = std::chrono::steady_clock::now();
  outputField(medium, grid, star, dirs, st, progress, res);
  res.seconds_output = secondsSince(t0);

  if (st.star && st.energy_n_mu > 0) {
    t0 = std::chrono::steady_clock::now();
    res.energy = energyBalance(medium, st, res, stage(progress, "energy"));
    res.seconds_energy = secondsSince(t0);
  }
  return res;
}

RadiationMoments momentsAt(const GreyMedium& medium, const GreyRTSettings& settings,
                           const GreyRTResult& result, double rho, double z, int n_mu, int n_phi) {
  const MeridionalGrid grid(settings.rho_nodes, settings.s_nodes);
  const StellarIntensity star(&result.tau_table, settings.star);
  const SourceFunction source = sourceFunction(grid, star, result.src_j_diff);
  std::vector<RaySample> scratch;
  return diffuseMoments(medium, &grid, meridionalDirections(n_mu, n_phi, settings.mu_breaks),
                        settings.march, source, rho, z, scratch);
}

GreyMedium herbigAeMedium(const HerbigAeDisc& disc, const RadfieldConfig& rf, bool rim_step) {
  const DiscConfig& dc = disc.config();
  const double rin = disc.rIn(), coef = dc.tau_coefficient / rin;
  DustBounds b;
  b.rho_lo = rf.rho_min_rin * rin;
  b.rho_hi = rf.rho_max_rin * rin;
  b.s_hi = rf.s_max;
  // P3 eq. 1 with the rim step, along s = |z|/ϱ at fixed ϱ:
  //   ln(κρ) = a(ϱ) + c(ϱ) s²,  a = ln C/R_in - p ln x + ln S(ϱ),  c = -h0 x^(2-2m),  x = ϱ/R_in,
  // exactly Gaussian in s. a and c are tabulated finely in ϱ (interpolated linearly), so one
  // exponential per opacity evaluation remains; tests compare with HerbigAeDisc::dustDensity.
  struct Table {
    double rho0, h;
    std::vector<double> a, c;
  };
  auto t = std::make_shared<Table>();
  t->h = 0.1 * dc.rim_width_rin * rin;  // a tenth of the rim step width
  t->rho0 = b.rho_lo;
  const int n = static_cast<int>(std::ceil((b.rho_hi - b.rho_lo) / t->h)) + 2;
  t->a.resize(n);
  t->c.resize(n);
  for (int i = 0; i < n; ++i) {
    const double rho = t->rho0 + i * t->h, x = rho / rin;
    t->a[i] = std::log(coef) - dc.p * std::log(x);
    if (rim_step) t->a[i] += std::log(disc.rimStep(rho));
    t->c[i] = -dc.h0 * std::pow(x, 2.0 - 2.0 * dc.m);
  }
  return GreyMedium(
      [t](double rho, double abs_z) {
        const double f = (rho - t->rho0) / t->h;
        const int i = std::clamp(static_cast<int>(f), 0, static_cast<int>(t->a.size()) - 2);
        const double u = f - i, s = abs_z / rho;
        const double a = t->a[i] + u * (t->a[i + 1] - t->a[i]);
        const double c = t->c[i] + u * (t->c[i + 1] - t->c[i]);
        return std::exp(a + c * s * s);
      },
      b);
}

GreyRTSettings radfieldSettings(const RadfieldConfig& rf, double rin, int threads) {
  GreyRTSettings st;
  st.rho_nodes = stretchedAxis(rf.rho_min_rin * rin, rf.rho_max_rin * rin, rf.rho_focus_rin * rin,
                               rf.drho_min_rin * rin, rf.rho_growth);
  st.s_nodes = fineThenGrowingAxis(0.0, rf.s_fine_max, rf.s_max, rf.ds, rf.s_growth);
  st.out_r = stretchedAxis(rf.r_min_rin * rin, rf.r_max_rin * rin, rin, rf.dr_min_rin * rin, rf.r_growth);
  const double deg = constants::kPi / 180.0;
  const std::vector<double> elev = fineThenGrowingAxis(0.0, rf.elevation_fine_max_deg * deg,
                                                       rf.elevation_max_deg * deg,
                                                       rf.delevation_deg * deg, rf.elevation_growth);
  for (auto it = elev.rbegin(); it != elev.rend(); ++it) st.out_theta.push_back(0.5 * constants::kPi - *it);
  st.out_theta.back() = 0.5 * constants::kPi;
  st.n_mu = rf.n_mu;
  st.n_phi = rf.n_phi;
  st.march.dtau_max = rf.dtau_max;
  st.march.cell_fraction = rf.cell_fraction;
  st.march.tau_max = rf.tau_max;
  st.tau_table_drho = rf.tau_table_drho_rstar;
  st.tau_table_ns = rf.tau_table_ns;
  st.iteration.acceleration = parseAcceleration(rf.acceleration);
  st.iteration.tolerance = rf.tolerance;
  st.iteration.max_iterations = rf.max_iterations;
  st.iteration.ng_order = rf.ng_order;
  st.iteration.ng_delay = rf.ng_delay;
  st.tau_converge = rf.tau_converge;
  st.threads = threads;
  st.energy_n_mu = rf.energy_n_mu;
  st.energy_n_phi = rf.energy_n_phi;
  st.energy_seed = rf.energy_seed;
  st.mu_breaks = rf.mu_breaks;
  return st;
}

}  // namespace dustflow::rt
