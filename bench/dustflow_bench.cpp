// dustflow_bench: the contenders of bench/run.sh on one problem (docs/performance.md).
//   dustflow_bench run CONFIG --contender C [--rtol R] [--atol A] [--repeats N] [--threads T]
//                      [--first K | --only I] [--max-steps M] [--set k=v ...]
//                      [--cvode-option KEY=VALUE ...] --out OUT.json
//     C = cvode-auto | cvode-bdf | cvode-adams | cvode-stablimdet (cvode-auto with
//         integrator.stability_limit_detection) | klu-batch | ark-imex | dirk (ARKODE ARKStep;
//         --set integrator.ark_order=N picks the order) | odeint-rosenbrock4 | odeint-dopri5
//         | gsl-msbdf | gsl-bsimp (GSL gsl_odeiv2 with the analytic Jacobian; when built with GSL)
//   dustflow_bench dump CONFIG PREFIX [--set ...]   problem for bench/scipy_reference.py:
//     PREFIX.json (grains, parameters, τ-grid geometry) + PREFIX.tau.bin (τ nodes, float64)
//   dustflow_bench place CONFIG --rho R --zrho Z --stokes S1,S2,...   [[grains]] for problem C
// Every contender integrates the same right-hand side (GrainProblem: P3 eqs. 6-8 with the
// same environment, forces and τ grid) from the same start to the same end time. Timings
// exclude building the environment (the τ grid) and writing output.
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
#ifdef DUSTFLOW_BENCH_WITH_GSL
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#endif

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // instruction counts of the integrations only (see cmdRun)
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "dustflow/config/config.h"
#include "dustflow/core/units.h"
#include "dustflow/engine/grain_problem.h"
#include "dustflow/engine/simulation.h"
#include "dustflow/physics/equations_of_motion.h"
#include "dustflow/physics/herbig_ae_disc.h"
#include "dustflow/physics/mhd_wind_environment.h"

using namespace dustflow;
namespace odeint = boost::numeric::odeint;
namespace ublas = boost::numeric::ublas;

namespace {

struct Args {
  std::string command, config, prefix, contender = "cvode-auto", out;
  double rtol = 1e-8, atol = 1e-10, rho = 50.0, zrho = 0.02;
  int repeats = 5, threads = 1, batch_size = 64;
  long first = -1, only = -1, max_steps = 2000000;
  std::vector<double> stokes;
  std::vector<std::string> sets;
  CvodeOptions cvode;  // --cvode-option KEY=VALUE (repeatable)
};

// --cvode-option KEY=VALUE: one of CVODE's own options (numerics/cvode_stepper.h).
void setCvodeOption(CvodeOptions& o, const std::string& kv) {
  const size_t eq = kv.find('=');
  if (eq == std::string::npos) throw std::runtime_error("--cvode-option expects KEY=VALUE");
  const std::string k = kv.substr(0, eq);
  const double v = std::stod(kv.substr(eq + 1));
  if (k == "max_order_bdf") o.max_order_bdf = static_cast<int>(v);
  else if (k == "max_order_adams") o.max_order_adams = static_cast<int>(v);
  else if (k == "nonlin_conv_coef") o.nonlin_conv_coef = v;
  else if (k == "max_nonlin_iters") o.max_nonlin_iters = static_cast<int>(v);
  else if (k == "lsetup_frequency") o.lsetup_frequency = static_cast<long>(v);
  else if (k == "jac_eval_frequency") o.jac_eval_frequency = static_cast<long>(v);
  else if (k == "delta_gamma_max_lsetup") o.delta_gamma_max_lsetup = v;
  else if (k == "eta_max_fixed_step") o.eta_max_fixed_step = v;
  else throw std::runtime_error("unknown --cvode-option " + k);
}

Args parseArgs(int argc, char** argv) {
  Args a;
  if (argc < 3) throw std::runtime_error("usage: dustflow_bench run|dump|place CONFIG ...");
  a.command = argv[1];
  a.config = argv[2];
  for (int i = 3; i < argc; ++i) {
    const std::string k = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error("missing value after " + k);
      return argv[++i];
    };
    if (k == "--contender") a.contender = val();
    else if (k == "--rtol") a.rtol = std::stod(val());
    else if (k == "--atol") a.atol = std::stod(val());
    else if (k == "--repeats") a.repeats = std::stoi(val());
    else if (k == "--threads") a.threads = std::stoi(val());
    else if (k == "--batch-size") a.batch_size = std::stoi(val());
    else if (k == "--first") a.first = std::stol(val());
    else if (k == "--only") a.only = std::stol(val());
    else if (k == "--max-steps") a.max_steps = std::stol(val());
    else if (k == "--set") a.sets.push_back(val());
    else if (k == "--cvode-option") setCvodeOption(a.cvode, val());
    else if (k == "--out") a.out = val();
    else if (k == "--rho") a.rho = std::stod(val());
    else if (k == "--zrho") a.zrho = std::stod(val());
    else if (k == "--stokes") {
      std::stringstream ss(val());
      std::string item;
      while (std::getline(ss, item, ',')) a.stokes.push_back(std::stod(item));
    } else if (a.command == "dump" && a.prefix.empty()) a.prefix = k;
    else throw std::runtime_error("unknown argument " + k);
  }
  return a;
}

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

std::array<double, 6> scales(const State6& y0) {  // the per-component atol scales
  const double rho = std::max(y0[kRho], 1e-6), v = 1.0 / std::sqrt(rho), om = v / rho;
  return {rho, 1.0, rho, v, om, v};
}

struct GrainResult {
  State6 y{};
  double t_end = 0.0;
  std::string status;
  long steps = 0, rhs = 0, jac = 0;
};

struct MaxStepsReached {};

// ---- odeint contenders: the GrainProblem RHS/Jacobian in per-component scaled variables
// u_i = y_i / s_i (s = the atol scales), so odeint's scalar atol means what dustflow's does.
struct ScaledRhs {
  GrainProblem* p;
  std::array<double, 6> s;
  long* nrhs;
  template <class V>
  void operator()(const V& u, V& dudt, double t) const {
    double y[6], d[6];
    for (int i = 0; i < 6; ++i) y[i] = u[i] * s[i];
    p->rhs(t, y, d);
    ++*nrhs;
    for (int i = 0; i < 6; ++i) dudt[i] = d[i] / s[i];
  }
};
struct ScaledJac {
  GrainProblem* p;
  std::array<double, 6> s;
  long* njac;
  void operator()(const ublas::vector<double>& u, ublas::matrix<double>& J, double t,
                  ublas::vector<double>& dfdt) const {
    double y[6], j[36];
    for (int i = 0; i < 6; ++i) y[i] = u[i] * s[i];
    p->jacobian(t, y, j);
    ++*njac;
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < 6; ++b) J(a, b) = j[a * 6 + b] * s[b] / s[a];
      dfdt[a] = 0.0;  // autonomous environments (Herbig Ae); time-dependent ones are not run
    }
  }
};

GrainResult runOdeint(const std::string& which, GrainProblem& problem, const State6& y0,
                      double t_end, double rtol, double atol, long max_steps) {
  GrainResult r;
  const auto s = scales(y0);
  long steps = 0;
  double t_last = 0.0;
  auto observer = [&](const auto&, double t) {
    t_last = t;
    if (++steps > max_steps + 1) throw MaxStepsReached{};
  };
  const double dt0 = 1e-3 * std::pow(y0[kRho], 1.5);
  try {
    if (which == "odeint-rosenbrock4") {
      ublas::vector<double> u(6);
      for (int i = 0; i < 6; ++i) u[i] = y0[i] / s[i];
      odeint::integrate_adaptive(
          odeint::make_controlled<odeint::rosenbrock4<double>>(atol, rtol),
          std::make_pair(ScaledRhs{&problem, s, &r.rhs}, ScaledJac{&problem, s, &r.jac}), u, 0.0,
          t_end, dt0, observer);
      for (int i = 0; i < 6; ++i) r.y[i] = u[i] * s[i];
    } else {
      std::array<double, 6> u;
      for (int i = 0; i < 6; ++i) u[i] = y0[i] / s[i];
      odeint::integrate_adaptive(
          odeint::make_controlled<odeint::runge_kutta_dopri5<std::array<double, 6>>>(atol, rtol),
          ScaledRhs{&problem, s, &r.rhs}, u, 0.0, t_end, dt0, observer);
      for (int i = 0; i < 6; ++i) r.y[i] = u[i] * s[i];
    }
    r.status = "reached_t_end";
    r.t_end = t_end;
  } catch (const MaxStepsReached&) {
    r.status = "max_steps";
    r.t_end = t_last;
  } catch (const std::exception& e) {
    r.status = "solver_failure";
    r.t_end = t_last;
  }
  r.steps = std::max(0L, steps - 1);  // the observer also sees the start
  return r;
}

#ifdef DUSTFLOW_BENCH_WITH_GSL
// ---- GSL contenders (gsl_odeiv2): msbdf (variable-order BDF, Nordsieck, like CVODE's) and
// bsimp (Bader-Deuflhard semi-implicit extrapolation), both with the analytic Jacobian, on the
// same scaled variables as odeint (GSL's epsabs is a scalar too).
struct GslParams {
  GrainProblem* p;
  std::array<double, 6> s;
  long rhs = 0, jac = 0;
};

int gslRhs(double t, const double u[], double dudt[], void* params) {
  auto& g = *static_cast<GslParams*>(params);
  double y[6], d[6];
  for (int i = 0; i < 6; ++i) y[i] = u[i] * g.s[i];
  try {
    g.p->rhs(t, y, d);
  } catch (const std::exception&) {
    return GSL_EBADFUNC;
  }
  ++g.rhs;
  for (int i = 0; i < 6; ++i) dudt[i] = d[i] / g.s[i];
  return GSL_SUCCESS;
}

int gslJac(double t, const double u[], double* dfdu, double dfdt[], void* params) {
  auto& g = *static_cast<GslParams*>(params);
  double y[6], j[36];
  for (int i = 0; i < 6; ++i) y[i] = u[i] * g.s[i];
  try {
    g.p->jacobian(t, y, j);
  } catch (const std::exception&) {
    return GSL_EBADFUNC;
  }
  ++g.jac;
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) dfdu[a * 6 + b] = j[a * 6 + b] * g.s[b] / g.s[a];  // row-major
    dfdt[a] = 0.0;  // autonomous environments (Herbig Ae)
  }
  return GSL_SUCCESS;
}

GrainResult runGsl(const std::string& which, GrainProblem& problem, const State6& y0,
                   double t_end, double rtol, double atol, long max_steps) {
  GrainResult r;
  GslParams params{&problem, scales(y0)};
  gsl_odeiv2_system sys{gslRhs, gslJac, 6, &params};
  const gsl_odeiv2_step_type* type =
      which == "gsl-msbdf" ? gsl_odeiv2_step_msbdf : gsl_odeiv2_step_bsimp;
  const double h0 = 1e-3 * std::pow(y0[kRho], 1.5);
  // y-error scale: epsabs + epsrel |u| per component (a_y = 1, a_dydt = 0), as odeint's.
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_standard_new(&sys, type, h0, atol, rtol, 1.0, 0.0);
  gsl_set_error_handler_off();
  double u[6];
  for (int i = 0; i < 6; ++i) u[i] = y0[i] / params.s[i];
  double t = 0.0, h = h0;
  r.status = "reached_t_end";
  while (t < t_end) {
    const int status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &sys, &t, t_end, &h, u);
    if (status != GSL_SUCCESS) {
      r.status = "solver_failure";
      break;
    }
    if (++r.steps > max_steps) {
      r.status = "max_steps";
      break;
    }
  }
  gsl_odeiv2_driver_free(d);
  for (int i = 0; i < 6; ++i) r.y[i] = u[i] * params.s[i];
  r.t_end = t;
  r.rhs = params.rhs;
  r.jac = params.jac;
  return r;
}
#endif

std::string json(double v) {
  if (!std::isfinite(v)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

int cmdRun(const Args& a) {
  Config config = loadConfig(a.config, a.sets);
  const UnitSystem units(config.star.mass_msun, config.star.radius_rsun);
  const auto t_build = std::chrono::steady_clock::now();
  Environment env = buildEnvironment(config);
  const double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();
  std::vector<PreparedGrain> grains = prepareGrains(config, units, env);
  if (a.first > 0 && static_cast<size_t>(a.first) < grains.size()) grains.resize(a.first);
  if (a.only >= 0) {
    if (static_cast<size_t>(a.only) >= grains.size()) throw std::runtime_error("--only: no such grain");
    PreparedGrain g = std::move(grains[a.only]);
    grains.clear();
    grains.push_back(std::move(g));
    grains.front().trajectory.id = 0;
  }
  const double t_end = units.daysToScaled(config.integrator.t_end_days);
  IntegratorConfig& ic = config.integrator;
  ic.rtol = a.rtol;
  ic.atol = a.atol;
  ic.max_steps = a.max_steps;
  const std::string& c = a.contender;
  const bool is_gsl = c.rfind("gsl-", 0) == 0;
  const bool is_odeint = c.rfind("odeint-", 0) == 0 || is_gsl;  // integrated here, not by dustflow
#ifndef DUSTFLOW_BENCH_WITH_GSL
  if (is_gsl) throw std::runtime_error(c + ": dustflow_bench was built without GSL (libgsl-dev)");
#endif
  if (c == "cvode-auto") ic.method = MethodChoice::Auto;
  else if (c == "cvode-bdf") ic.method = MethodChoice::Bdf;
  else if (c == "cvode-adams") ic.method = MethodChoice::Adams;
  else if (c == "cvode-stablimdet") {
    ic.method = MethodChoice::Auto;
    ic.stability_limit_detection = true;
  } else if (c == "ark-imex") ic.method = MethodChoice::ArkImex;
  else if (c == "dirk") ic.method = MethodChoice::Dirk;
  else if (c == "klu-batch") {
    ic.method = MethodChoice::Bdf;
    ic.linear_solver = LinearSolverChoice::KluBatch;
    ic.batch_size = a.batch_size;
  } else if (!is_odeint) throw std::runtime_error("unknown contender " + c);
  if (!is_odeint) ic.linear_solver = c == "klu-batch" ? LinearSolverChoice::KluBatch
                                                      : LinearSolverChoice::Dense;
  std::vector<double> times, cpu_times;
  std::vector<GrainResult> results(grains.size());
  for (int rep = 0; rep < a.repeats; ++rep) {
    std::vector<PreparedGrain> copy = grains;
    // Under `valgrind --tool=callgrind --instr-atstart=no` only the timed integrations are
    // instrumented and counted (no-ops otherwise).
    CALLGRIND_START_INSTRUMENTATION;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    if (is_odeint) {
      for (size_t i = 0; i < copy.size(); ++i) {
        const GrainForces forces = env.forcesFor(config, copy[i].drag_coefficient, copy[i].beta0);
        GrainProblem problem(forces, config.events);
#ifdef DUSTFLOW_BENCH_WITH_GSL
        if (is_gsl) {
          results[i] = runGsl(c, problem, copy[i].trajectory.y0, t_end, a.rtol, a.atol,
                              a.max_steps);
          continue;
        }
#endif
        results[i] = runOdeint(c, problem, copy[i].trajectory.y0, t_end, a.rtol, a.atol,
                               a.max_steps);
      }
    } else {
      std::vector<size_t> slot(copy.size());
      integrateGrains(config, units, env, std::move(copy), a.threads, [&](Trajectory&& tr) {
        GrainResult& g = results[tr.id < static_cast<int>(results.size()) ? tr.id : 0];
        g.y = tr.samples.empty() ? tr.y0 : tr.samples.back().y;
        g.t_end = tr.t_end;
        g.status = statusName(tr.status);
        g.steps = tr.counters.steps;
        g.rhs = tr.counters.rhs_evals;
        g.jac = tr.counters.jac_evals;
      }, nullptr, a.cvode);
    }
    CALLGRIND_STOP_INSTRUMENTATION;
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpu_times.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  std::ostringstream os;
  os << "{\"contender\": \"" << c << "\", \"rtol\": " << json(a.rtol) << ", \"atol\": "
     << json(a.atol) << ", \"threads\": " << a.threads << ", \"batch_size\": " << a.batch_size
     << ", \"n_grains\": " << grains.size() << ", \"t_end\": " << json(t_end)
     << ", \"env_build_s\": " << json(build_s) << ", \"peak_rss_kb\": " << peakRssKb()
     << ",\n \"times_s\": [";
  for (size_t i = 0; i < times.size(); ++i) os << (i ? ", " : "") << json(times[i]);
  long steps = 0, rhs = 0, jac = 0;
  for (const auto& g : results) {
    steps += g.steps;
    rhs += g.rhs;
    jac += g.jac;
  }
  os << "], \"cpu_s\": [";
  for (size_t i = 0; i < cpu_times.size(); ++i) os << (i ? ", " : "") << json(cpu_times[i]);
  os << "], \"steps\": " << steps << ", \"rhs\": " << rhs << ", \"jac\": " << jac
     << ",\n \"grains\": [";
  for (size_t i = 0; i < results.size(); ++i) {
    const auto& g = results[i];
    os << (i ? ",\n  " : "\n  ") << "{\"status\": \"" << g.status << "\", \"t_end\": "
       << json(g.t_end) << ", \"steps\": " << g.steps << ", \"rhs\": " << g.rhs
       << ", \"jac\": " << g.jac << ", \"y\": [";
    for (int k = 0; k < 6; ++k) os << (k ? ", " : "") << json(g.y[k]);
    os << "], \"y0\": [";
    for (int k = 0; k < 6; ++k) os << (k ? ", " : "") << json(grains[i].trajectory.y0[k]);
    os << "]}";
  }
  os << "]}\n";
  if (a.out.empty()) {
    std::cout << os.str();
  } else {
    std::ofstream(a.out) << os.str();
  }
  return 0;
}

void writeGrains(std::ostream& os, const std::vector<PreparedGrain>& grains) {
  os << ",\n \"grains\": [";
  for (size_t i = 0; i < grains.size(); ++i) {
    os << (i ? ",\n  " : "\n  ") << "{\"K\": " << json(grains[i].drag_coefficient)
       << ", \"B\": " << json(grains[i].beta0) << ", \"y0\": [";
    for (int k = 0; k < 6; ++k) os << (k ? ", " : "") << json(grains[i].trajectory.y0[k]);
    os << "]}";
  }
  os << "]}\n";
}

// Problem D (T Tau wind): the node fields of every snapshot as float64 in PREFIX.mhd.bin,
// [snapshot][field rho, v_rho, v_phi, v_z, tau][j_θ][i_r], and the geometry in PREFIX.json.
int dumpWind(const Args& a, const Config& config, const UnitSystem& units,
             const MhdWindEnvironment& wind, const std::vector<PreparedGrain>& grains) {
  if (config.mhd.temperature != "law")
    throw std::runtime_error("dump: the Python wind reference implements temperature = \"law\" only");
  {
    std::ofstream bin(a.prefix + ".mhd.bin", std::ios::binary);
    for (std::size_t n = 0; n < wind.snapshots(); ++n)
      for (const char* f : {"rho", "v_rho", "v_phi", "v_z", "tau"})
        for (float v : wind.nodeField(n, f)) {
          const double d = v;
          bin.write(reinterpret_cast<const char*>(&d), sizeof d);
        }
  }
  std::ofstream os(a.prefix + ".json");
  auto list = [&](const std::vector<double>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json(v[i]);
    return s + "]";
  };
  os << "{\"model\": \"mhd_wind\", \"t_end\": " << json(units.daysToScaled(config.integrator.t_end_days))
     << ", \"psi_thin\": " << json(config.disc.psi_thin) << ", \"psi_thick\": "
     << json(config.disc.psi_thick) << ", \"temperature_cap_k\": " << json(config.disc.temperature_cap_k)
     << ", \"t_star_k\": " << json(config.star.temperature_k) << ", \"radiation\": \""
     << toString(config.radiation.mode) << "\", \"r\": " << list(wind.rCentres())
     << ", \"theta\": " << list(wind.thetaCentres()) << ", \"times\": " << list(wind.times());
  writeGrains(os, grains);
  return 0;
}

int cmdDump(const Args& a) {
  Config config = loadConfig(a.config, a.sets);
  const UnitSystem units(config.star.mass_msun, config.star.radius_rsun);
  Environment env = buildEnvironment(config);
  std::vector<PreparedGrain> grains = prepareGrains(config, units, env);
  if (const auto* wind = dynamic_cast<const MhdWindEnvironment*>(env.disc.get()))
    return dumpWind(a, config, units, *wind, grains);
  const auto* disc = dynamic_cast<const HerbigAeDisc*>(env.disc.get());
  if (!disc) throw std::runtime_error("dump: disc.model must be \"herbig_ae\" or \"mhd_wind\"");
  const UniformCubicGrid2D& g = disc->tauGrid();
  {
    std::ofstream bin(a.prefix + ".tau.bin", std::ios::binary);
    for (int i = 0; i < g.nx(); ++i)
      for (int j = 0; j < g.ny(); ++j) {
        const double v = g.node(i, j);
        bin.write(reinterpret_cast<const char*>(&v), sizeof v);
      }
  }
  const DiscConfig& d = config.disc;
  std::ofstream os(a.prefix + ".json");
  os << "{\"t_end\": " << json(units.daysToScaled(config.integrator.t_end_days))
     << ", \"r_in\": " << json(d.r_in_rstar) << ", \"p\": " << json(d.p) << ", \"m\": "
     << json(d.m) << ", \"h0\": " << json(d.h0) << ", \"psi_thin\": " << json(d.psi_thin)
     << ", \"psi_thick\": " << json(d.psi_thick) << ", \"temperature_cap_k\": "
     << json(d.temperature_cap_k) << ", \"t_star_k\": " << json(config.star.temperature_k)
     << ", \"radiation\": \"" << toString(config.radiation.mode) << "\""
     << ", \"grid\": {\"x0\": " << json(g.x0()) << ", \"x1\": " << json(g.x1()) << ", \"nx\": "
     << g.nx() << ", \"y0\": " << json(g.y0()) << ", \"y1\": " << json(g.y1()) << ", \"ny\": "
     << g.ny() << "}";
  writeGrains(os, grains);
  return 0;
}

// [[grains]] for the stiffness sweep (problem C): St = Ω_K/μ at the start = each target. A
// 2 μm grain is placed at the height where St equals the target (deeper = smaller St) down to
// z/ϱ = zrho; smaller St use that depth and a proportionally smaller grain (St ∝ a).
int cmdPlace(const Args& a) {
  std::ifstream in(a.config);
  std::stringstream text;
  text << in.rdbuf() << "\n[[grains]]\nrho_rstar = " << a.rho << "\nz_rstar = 0.0\n";  // placeholder
  Config config = parseConfig(text.str(), a.config, a.sets);
  const UnitSystem units(config.star.mass_msun, config.star.radius_rsun);
  Environment env = buildEnvironment(config);
  auto stokes = [&](double radius_um, double z) {
    GrainProperties p{radius_um, config.grain.density_kg_m3, config.grain.q_star};
    const GrainForces f = env.forcesFor(config, dragCoefficientFor(config, units, p), 0.0);
    return 1.0 / inverseStokes(a.rho, f.evaluate(a.rho, z, 0.0).mu);
  };
  const double z_floor = a.zrho * a.rho;
  const double st_floor = stokes(2.0, z_floor);
  for (double target : a.stokes) {
    double radius = 2.0, z = z_floor;
    if (target >= st_floor) {
      double lo = z_floor, hi = 0.45 * a.rho;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (stokes(2.0, mid) < target ? lo : hi) = mid;
      }
      z = 0.5 * (lo + hi);
    } else {
      radius = 2.0 * target / st_floor;
    }
    std::printf("[[grains]]\nlabel = \"St_%.0e\"\nrho_rstar = %.10g\nz_rstar = %.10g\n"
                "radius_um = %.10g\nvelocity = \"steady\"\n# St at start = %.4g\n\n",
                target, a.rho, z, radius, stokes(radius, z));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parseArgs(argc, argv);
    if (a.command == "run") return cmdRun(a);
    if (a.command == "dump") return cmdDump(a);
    if (a.command == "place") return cmdPlace(a);
    throw std::runtime_error("unknown command " + a.command);
  } catch (const std::exception& e) {
    std::cerr << "dustflow_bench: " << e.what() << "\n";
    return 2;
  }
}
