#!/usr/bin/python3
"""Runs every benchmark of bench/run.sh and writes outputs/bench/BENCHMARKS.md (README
"Performance"). Environment: BENCH_REPEATS (default 5), BENCH_BUILD (build dir),
BENCH_SCALING_MAX (largest N of the per-grain cost series, default 100000), BENCH_ONLY
(cvode_options: the CVODE option study; integrators: the integrator study, into
outputs/bench/integrators.md), BENCH_QUICK=1 (a
short end-to-end check of the script: 1 run per timing, B and D on their first grains, C at
St = 1 and 1e-8 only, scaling up to 100 grains; its numbers are not results)."""
import datetime
import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("BENCH_BUILD", os.path.join(ROOT, "build-bench"))
QUICK = os.environ.get("BENCH_QUICK", "0") == "1"
REPEATS = int(os.environ.get("BENCH_REPEATS", "1" if QUICK else "5"))
SCALING_MAX = int(os.environ.get("BENCH_SCALING_MAX", "100" if QUICK else "100000"))
OUT = os.path.join(ROOT, "outputs", "bench")
WORK = os.path.join(OUT, "work")
BENCH = os.path.join(BUILD, "bench", "dustflow_bench")
MICRO = os.path.join(BUILD, "bench", "dustflow_micro_bench")
DUSTFLOW = os.path.join(BUILD, "dustflow")
PY = "/usr/bin/python3"
SCIPY = os.path.join(ROOT, "bench", "scipy_reference.py")
LADDER = [1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10, 3e-11, 1e-11]
REF_RTOL = 1e-13
ORBIT_DAYS = 67.5  # Keplerian period at R_in (README: 700 d > 10 orbits)
CPP = ["cvode-auto", "cvode-bdf", "cvode-adams", "klu-batch", "odeint-rosenbrock4", "odeint-dopri5",
       "gsl-msbdf", "gsl-bsimp"]
PYC = ["scipy-lsoda", "scipy-radau"]
# Slow contenders: tuned and timed once (no repeats) on every grain of B and D.
SLOW = {"cvode-adams", "odeint-dopri5", "scipy-lsoda", "scipy-radau"}
RHS_NS = {}  # CPU ns of one RHS / Jacobian evaluation (micro-benchmarks), for the overhead ratio
T_START = time.time()
log_lines = []


def log(msg):
    line = f"[{time.time() - T_START:6.0f} s] {msg}"
    print(line, flush=True)
    log_lines.append(line)


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr[-2000:]}")
    return r


class Problem:
    def __init__(self, name, config, sets, label, first=0):
        self.name, self.config, self.sets, self.label = name, config, sets, label
        self.prefix = os.path.join(WORK, name)
        self.setargs = sum((["--set", s] for s in sets), []) + (["--first", str(first)] if first else [])
        self.py_first = ["--first", str(first)] if first else []
        self.ref = None

    def cpp(self, contender, rtol, repeats=1, atol=None, extra=(), tag=""):
        out = os.path.join(WORK, f"{self.name}_{contender}_{rtol:g}{tag}.json")
        atol = rtol * 1e-2 if atol is None else atol
        run([BENCH, "run", self.config, "--contender", contender, "--rtol", repr(rtol), "--atol",
             repr(atol), "--repeats", str(repeats), "--out", out] + self.setargs + list(extra))
        return json.load(open(out))

    def py(self, contender, rtol, repeats=1, extra=()):
        if not os.path.exists(self.prefix + ".json"):
            run([BENCH, "dump", self.config, self.prefix] + self.setargs)
        out = os.path.join(WORK, f"{self.name}_{contender}_{rtol:g}.json")
        method = {"scipy-lsoda": "LSODA", "scipy-radau": "Radau"}[contender]
        run([PY, SCIPY, self.prefix, "--method", method, "--rtol", repr(rtol), "--atol",
             repr(rtol * 1e-2), "--repeats", str(repeats), "--out", out] + self.py_first + list(extra))
        return json.load(open(out))

    def any(self, contender, rtol, repeats=1, extra=(), py_extra=()):
        if contender.startswith("scipy"):
            return self.py(contender, rtol, repeats, py_extra)
        return self.cpp(contender, rtol, repeats, extra=extra)


def scale(y0):
    rho = max(y0[0], 1e-6)
    v = rho ** -0.5
    return np.array([rho, 1.0, rho, v, v / rho, v])


def error(res, ref, index=None):
    """Largest end-state error over grains and components, each in units of its atol scale
    (ϱ0 for ϱ and z, 1 rad for φ, v_K(ϱ0) for velocities, Ω_K(ϱ0) for φ̇); inf if unfinished."""
    e = 0.0
    refs = ref["grains"] if index is None else [ref["grains"][i] for i in index]
    for g, r in zip(res["grains"], refs):
        if g["status"] != "reached_t_end" or r["status"] != "reached_t_end":
            return float("inf")
        e = max(e, float(np.max(np.abs(np.array(g["y"]) - np.array(r["y"])) / scale(r["y0"]))))
    return e


def tune(prob, contender, target, start=1e-6, py_extra=()):
    """Loosest rtol of LADDER (from `start`) whose error over every grain is <= 2 x target;
    atol = rtol/100. Returns (rtol, error, that run's result)."""
    best = None
    for rtol in [x for x in LADDER if x <= start * 1.0001]:
        res = prob.any(contender, rtol, 1, (), py_extra)
        err = error(res, prob.ref)
        best = (rtol, err, res)
        if err <= 2.0 * target:
            break
        if err == float("inf"):  # did not finish (max steps): tighter does not help
            break
    return best


def stats(res):
    t = res["times_s"]
    return statistics.median(t), min(t), max(t)


def fmt_t(s):
    if s != s or s is None:
        return "—"
    if s >= 1:
        return f"{s:.2f} s"
    if s >= 1e-3:
        return f"{s * 1e3:.1f} ms"
    return f"{s * 1e6:.0f} µs"


def row(name, res, err, base_median, note="", scale_to=None):
    med, lo, hi = stats(res)
    factor = 1.0
    if scale_to:  # Python on a subset: per-grain time scaled to the whole problem
        factor = scale_to / res["n_grains"]
    med, lo, hi = med * factor, lo * factor, hi * factor
    st = {}
    for g in res["grains"]:
        st[g["status"]] = st.get(g["status"], 0) + 1
    status = ", ".join(f"{k} {v}" for k, v in st.items())
    ratio = med / base_median if base_median else float("nan")
    cpu = statistics.median(res.get("cpu_s", [float("nan")])) * factor
    if name.startswith("scipy"):
        name += " (Python-RHS baseline)"
    return (f"| {name} | {res['rtol']:.0e} | {fmt_t(med)} | {fmt_t(lo)} – {fmt_t(hi)} | {fmt_t(cpu)} | "
            f"{res['steps'] * factor:.0f} | {res['rhs'] * factor:.0f} | {res['jac'] * factor:.0f} | "
            f"{err:.1e} | {ratio:.2f} | {overhead(res, name)} | {status}{'; ' + note if note else ''} |")


def overhead(res, name):
    """Total CPU time / the CPU time of its RHS and Jacobian evaluations (micro-benchmark cost
    per evaluation at problem A's first grain); C++ contenders on dustflow's RHS only."""
    if name.startswith("scipy") or "BM_Rhs" not in RHS_NS or not res.get("rhs"):
        return "—"
    cpu = statistics.median(res.get("cpu_s", [float("nan")]))
    f = res["rhs"] * RHS_NS["BM_Rhs"] + res["jac"] * RHS_NS.get("BM_Jacobian", 0.0)
    return f"{cpu * 1e9 / f:.1f}"


HEADER = ("| contender | rtol | median wall | min – max | median CPU | steps | RHS evals | "
          "Jacobian evals | error | time / dustflow | overhead (total / RHS+Jac) | status |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")


def compare(prob, contenders, md=None):
    """Tunes and times every contender on `prob`, with the error over every grain of it;
    returns the markdown table lines. Slow contenders (SLOW) are timed once at their tuned rtol
    (the tuning run itself)."""
    log(f"{prob.name}: reference (cvode-bdf, rtol {REF_RTOL:g})")
    prob.ref = prob.cpp("cvode-bdf", REF_RTOL, 1, atol=REF_RTOL * 1e-2, tag="_ref")
    base = prob.cpp("cvode-auto", 1e-8, REPEATS, atol=1e-10)
    target = error(base, prob.ref)
    base_med = stats(base)[0]
    log(f"{prob.name}: dustflow as shipped: {fmt_t(base_med)}, error {target:.2e}")
    lines = [HEADER, row("**dustflow** (cvode-auto, as shipped)", base, target, base_med)]
    summary = {"target": target, "base": base_med, "rows": {}}
    for c in contenders:
        if c == "cvode-auto":
            continue
        rtol, err, res = tune(prob, c, target)
        note = ""
        if c in SLOW or err == float("inf"):
            note = "one run" if REPEATS > 1 else ""
        else:
            res = prob.any(c, rtol, REPEATS)
            err = error(res, prob.ref)
        lines.append(row(c, res, err, base_med, note))
        med = stats(res)[0]
        summary["rows"][c] = {"median": med, "error": err, "rtol": rtol, "steps": res["steps"],
                              "ratio": med / base_med}
        log(f"{prob.name}: {c}: rtol {rtol:g}, {fmt_t(med)}, error {err:.2e}")
    return lines, summary


# CVODE's own options (numerics/cvode_stepper.h CvodeOptions; 0 = CVODE's default), each
# measured alone against the shipped defaults at the shipped rtol.
CVODE_OPTIONS = [
    ("max_order_bdf=3", "BDF order ≤ 3 (default 5)"),
    ("max_order_bdf=4", "BDF order ≤ 4"),
    ("max_order_adams=6", "Adams order ≤ 6 (default 12)"),
    ("nonlin_conv_coef=0.05", "Newton convergence coefficient 0.05 (default 0.1)"),
    ("nonlin_conv_coef=0.3", "Newton convergence coefficient 0.3"),
    ("max_nonlin_iters=5", "up to 5 Newton / fixed-point iterations (default 3)"),
    ("lsetup_frequency=5", "Newton matrix set-up every ≤ 5 steps (default 20)"),
    ("lsetup_frequency=50", "Newton matrix set-up every ≤ 50 steps"),
    ("jac_eval_frequency=10", "Jacobian every ≤ 10 steps (default 51)"),
    ("jac_eval_frequency=200", "Jacobian every ≤ 200 steps"),
    ("delta_gamma_max_lsetup=0.1", "set-up when γ changes by > 10 % (default 30 %)"),
    ("eta_max_fixed_step=1.2", "keep h unless it would grow > 1.2× (default 1.5×)"),
    ("eta_max_fixed_step=2", "keep h unless it would grow > 2×"),
]


def cvode_option_study(prob, repeats):
    """Each CVODE option alone at the shipped rtol (1e-8) on `prob` (whose reference is set):
    counts and the error over every grain against the shipped defaults, and the time against
    a defaults run made just before it (drift on a shared host cancels in the pair). An option
    is worth keeping only if its error is not larger, it does less work (fewer RHS evaluations)
    and it is faster."""
    base = prob.cpp("cvode-auto", 1e-8, repeats, atol=1e-10, tag="_opt_default")
    e0 = error(base, prob.ref)
    lines = ["| CVODE option | steps | RHS | Jac | error | error / default | time / default | keep? |",
             "|---|---:|---:|---:|---:|---:|---:|---|",
             f"| defaults (as shipped) | {base['steps']} | {base['rhs']} | {base['jac']} | {e0:.2e} | "
             f"1.00 | 1.00 ({fmt_t(stats(base)[0])}) | — |"]
    for opt, label in CVODE_OPTIONS:
        t0 = stats(prob.cpp("cvode-auto", 1e-8, repeats, atol=1e-10, tag="_opt_default"))[0]
        r = prob.cpp("cvode-auto", 1e-8, repeats, atol=1e-10, extra=("--cvode-option", opt),
                     tag="_opt_" + opt.replace("=", "_"))
        e, t = error(r, prob.ref), stats(r)[0]
        keep = "yes" if (t < 0.97 * t0 and e <= e0 * 1.0001 and r["rhs"] < base["rhs"]) else "no"
        lines.append(f"| `{opt}`: {label} | {r['steps']} | {r['rhs']} | {r['jac']} | {e:.2e} | "
                     f"{e / e0:.2f} | {t / t0:.2f} | {keep} |")
        log(f"{prob.name}: option {opt}: {fmt_t(t)} ({t / t0:.2f}), error {e:.2e} ({e / e0:.2f})")
    return lines


def micro():
    out = os.path.join(WORK, "micro.json")
    run([MICRO, "--benchmark_format=json", f"--benchmark_out={out}", "--benchmark_repetitions=3",
         "--benchmark_report_aggregates_only=true"])
    d = json.load(open(out))
    res = {}
    for b in d["benchmarks"]:
        if b.get("aggregate_name") == "median":
            res[b["run_name"]] = b
    return res


def peak_rss_of(cmd):
    """Wall time and peak RSS [kB] of a child process."""
    wrapper = ("import resource,subprocess,sys,time;t=time.perf_counter();"
               "r=subprocess.run(sys.argv[1:],stdout=subprocess.DEVNULL,stderr=subprocess.PIPE);"
               "w=time.perf_counter()-t;"
               "print(r.returncode,w,resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    r = run([PY, "-c", wrapper] + cmd)
    rc, wall, rss = r.stdout.split()
    if rc != "0":
        raise RuntimeError(f"{' '.join(cmd)} failed")
    return float(wall), int(rss)


def seeds_config(n, path, t_end_days):
    base = open(os.path.join(ROOT, "bench", "problems", "B_rim_layer.toml")).read()
    text = base.replace("n = 1000", f"n = {n}")
    open(path, "w").write(text)
    return ["integrator.t_end_days=%g" % t_end_days, "output.cadence_days=%g" % t_end_days]


ORBITS_A = 20


def problem_a():
    return Problem("A", os.path.join(ROOT, "inputs", "herbig_ae_rim.toml"),
                   ["events.tau_levels=[]", f"integrator.t_end_days={ORBITS_A * ORBIT_DAYS:g}",
                    f"output.cadence_days={ORBITS_A * ORBIT_DAYS:g}"], "A")


def problem_b():
    return Problem("B", os.path.join(ROOT, "bench", "problems", "B_rim_layer.toml"), [], "B",
                   first=20 if QUICK else 0)


def options_section(A, B):
    """The CVODE option study on A (all repeats) and B (3 runs), as markdown lines."""
    md = ["## CVODE's own options", "",
          "Each option alone (`dustflow_bench run --cvode-option KEY=VALUE`), dustflow as shipped "
          "otherwise (cvode-auto, rtol 1e-8), error over every grain against the same reference; "
          "each option's time against a defaults run made just before it. An option is kept "
          "only if its error is not larger, it takes fewer RHS evaluations and it is faster "
          "(< 0.97×).", ""]
    for prob, reps in ((A, REPEATS), (B, min(REPEATS, 3))):
        md += [f"### Problem {prob.name}", ""] + cvode_option_study(prob, reps) + [""]
    return md


def options_only():
    """BENCH_ONLY=cvode_options: the option study alone, into outputs/bench/cvode_options.md."""
    os.makedirs(WORK, exist_ok=True)
    A, B = problem_a(), problem_b()
    for prob in (A, B):
        prob.ref = prob.cpp("cvode-bdf", REF_RTOL, 1, atol=REF_RTOL * 1e-2, tag="_ref")
    md = options_section(A, B)
    open(os.path.join(OUT, "cvode_options.md"), "w").write("\n".join(md) + "\n")
    print(f"wrote {os.path.join(OUT, 'cvode_options.md')} in {time.time() - T_START:.0f} s")


# ---- the integrator study (BENCH_ONLY=integrators; docs/performance.md "Integrator study")
STUDY_VARIANTS = ["cvode-auto", "cvode-stablimdet", "ark-imex", "dirk"]
STUDY_PEERS = ["odeint-rosenbrock4", "gsl-msbdf", "gsl-bsimp"]
# Orders tried for the ARKODE methods (integrator.ark_order; 0 = ARKODE's default, 4): the
# study reports the fastest at matched accuracy.
ARK_ORDERS = [3, 4, 5]


def cpu(res):
    """Median CPU time of a run [s]: on the shared cores less disturbed than the wall time."""
    return statistics.median(res["cpu_s"])


def study_tuned(prob, contender, target, repeats):
    """(label, rtol, error, result) of `contender` at matched accuracy (tune()), timed with
    `repeats` runs; the ARKODE methods at each order of ARK_ORDERS, the fastest kept."""
    orders = ARK_ORDERS if contender in ("ark-imex", "dirk") else [None]
    best = None
    for order in orders:
        extra = ("--set", f"integrator.ark_order={order}") if order else ()
        rtol, err, res = None, float("inf"), None
        for r in [x for x in LADDER if x <= 1.0001e-6]:
            res = prob.cpp(contender, r, 1, extra=extra, tag=f"_o{order}" if order else "")
            rtol, err = r, error(res, prob.ref)
            if err <= 2.0 * target or err == float("inf"):
                break
        if err != float("inf") and repeats > 1:
            res = prob.cpp(contender, rtol, repeats, extra=extra, tag=f"_o{order}" if order else "")
            err = error(res, prob.ref)
        label = contender + (f" (order {order})" if order else "")
        if best is None or (err <= 2.0 * target and cpu(res) < cpu(best[3])) or \
                best[2] > 2.0 * target >= err:
            best = (label, rtol, err, res)
    return best


def study_problem(prob, peers, repeats):
    """One problem of the study in one run: the reference, dustflow as shipped (its error is
    the target), then every variant and peer tuned to it; markdown rows and a summary."""
    prob.ref = prob.cpp("cvode-bdf", REF_RTOL, 1, atol=REF_RTOL * 1e-2, tag="_ref")
    base = prob.cpp("cvode-auto", 1e-8, repeats, atol=1e-10)
    target, base_med = error(base, prob.ref), cpu(base)
    rows, summary = [], {"target": target}
    for c in STUDY_VARIANTS[1:] + peers:
        label, rtol, err, res = study_tuned(prob, c, target, repeats)
        med = cpu(res)
        summary[c] = (med, err, label)
        rows.append((label, rtol, err, res, med))
        log(f"{prob.name}: {label}: rtol {rtol:g}, {fmt_t(med)}, error {err:.2e}")
    ros = summary.get("odeint-rosenbrock4", (float("nan"),))[0]
    lines = [f"| contender | rtol | median CPU | median wall | steps | RHS | Jac | error | "
             f"CPU / shipped | CPU / rosenbrock4 |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
             f"| **cvode-auto** (as shipped) | 1e-08 | {fmt_t(base_med)} | {fmt_t(stats(base)[0])} | "
             f"{base['steps']} | {base['rhs']} | {base['jac']} | {target:.1e} | 1.00 | "
             f"{base_med / ros:.2f} |"]
    for label, rtol, err, res, med in rows:
        ok = "" if err <= 2.0 * target else " (not matched)"
        lines.append(f"| {label} | {rtol:.0e} | {fmt_t(med)} | {fmt_t(stats(res)[0])} | "
                     f"{res['steps']} | {res['rhs']} | {res['jac']} | {err:.1e}{ok} | "
                     f"{med / base_med:.2f} | {med / ros:.2f} |")
    # Stability-limit detection at the shipped tolerance itself: its effect on the steps.
    sld = prob.cpp("cvode-stablimdet", 1e-8, repeats, atol=1e-10, tag="_shipped")
    lines.append(f"| cvode-stablimdet at the shipped rtol | 1e-08 | {fmt_t(cpu(sld))} | "
                 f"{fmt_t(stats(sld)[0])} | {sld['steps']} | {sld['rhs']} | {sld['jac']} | "
                 f"{error(sld, prob.ref):.1e} | {cpu(sld) / base_med:.2f} | {cpu(sld) / ros:.2f} |")
    summary["shipped"] = base_med
    return lines, summary


def integrators_only():
    """BENCH_ONLY=integrators: CVODE as shipped, CVODE with stability-limit detection,
    ARK-IMEX and DIRK against rosenbrock4, msbdf and bsimp on A, B, C and D at matched
    accuracy over every grain, into outputs/bench/integrators.md."""
    os.makedirs(WORK, exist_ok=True)
    repeats = int(os.environ.get("BENCH_REPEATS", "1" if QUICK else "3"))
    md = ["# Integrator study", "",
          f"* Date: {datetime.datetime.now().astimezone():%Y-%m-%d %H:%M %Z}; load average at "
          f"start {os.getloadavg()[0]:.2f}; median of {repeats} runs; reproduce: "
          "`bash bench/run.sh integrators`",
          "* Matched accuracy: each contender at the loosest rtol of 1e-6, 3e-7, … whose error "
          "over every grain is at most 2 × the shipped dustflow's (cvode-auto, rtol 1e-8); "
          f"ARKODE methods at orders {ARK_ORDERS}, the fastest shown. Times are CPU times of "
          "the integrations (ratios on them); wall times beside them." +
          (" **BENCH_QUICK: B on 20 grains, D on 4, C at St = 1 and 1e-8 only, one run each; the "
           "numbers are not results.**" if QUICK else ""), ""]
    A, B = problem_a(), problem_b()
    wind = os.path.join(ROOT, "outputs", "ttau_wind")
    if not os.path.exists(os.path.join(wind, "grid.out")):
        run([DUSTFLOW, "make-wind", os.path.join(ROOT, "inputs", "ttau_inner_edge_norad.toml"),
             "-o", wind])
    D = Problem("D", os.path.join(ROOT, "inputs", "ttau_inner_edge_stellar.toml"),
                ["events.tau_levels=[]", "integrator.t_end_days=30", "output.cadence_days=30"],
                "D", first=4 if QUICK else 0)
    summaries = {}
    for prob, peers, title in ((A, STUDY_PEERS, "A. Four-grain Herbig Ae rim, 20 orbits"),
                               (B, STUDY_PEERS, "B. 1000 grains over the rim surface layer"),
                               (D, STUDY_PEERS[:1], "D. T Tau inner edge on the MHD wind, 30 d "
                                                    "(GSL peers: not run, time-dependent)")):
        log(f"study {prob.name}")
        lines, summaries[prob.name] = study_problem(prob, peers, repeats)
        md += [f"## {title}", ""] + lines + [""]
    cbase = os.path.join(ROOT, "bench", "problems", "C_stiffness_base.toml")
    cfile = os.path.join(WORK, "C_stiffness.toml")
    targets = [1, 1e-8] if QUICK else [1, 1e-2, 1e-4, 1e-6, 1e-8]
    grains = run([BENCH, "place", cbase, "--rho", "50", "--zrho", "0.02", "--stokes",
                  ",".join(repr(x) for x in targets)]).stdout
    open(cfile, "w").write(open(cbase).read() + "\n" + grains)
    orbit50 = ORBIT_DAYS * (50 / 44.28) ** 1.5
    md += ["## C. Single grains deep in the disc, 5 orbits (one problem per St)", ""]
    for i, st in enumerate(targets):
        P = Problem(f"C{i}", cfile, [f"integrator.t_end_days={5 * orbit50:g}",
                                     f"output.cadence_days={5 * orbit50:g}"], f"C{i}")
        P.setargs += ["--only", str(i)]
        log(f"study C St={st:g}")
        lines, summaries[f"C St={st:g}"] = study_problem(P, STUDY_PEERS, repeats)
        md += [f"### St = {st:.0e}", ""] + lines + [""]
    md += study_verdict(summaries)
    open(os.path.join(OUT, "integrators.md"), "w").write("\n".join(md) + "\n")
    print(f"wrote {os.path.join(OUT, 'integrators.md')} in {time.time() - T_START:.0f} s")


def study_verdict(summaries):
    """The targets: A and B >= 1.5x faster than rosenbrock4, C at least as fast; per variant."""
    md = ["## Targets (CPU time of rosenbrock4 / CPU time of the variant at matched accuracy)", "",
          "| problem | target | " + " | ".join(STUDY_VARIANTS) + " |",
          "|---|---|" + "---:|" * len(STUDY_VARIANTS)]
    for name, s in summaries.items():
        if "odeint-rosenbrock4" not in s:
            continue
        ros = s["odeint-rosenbrock4"][0]
        need = 1.5 if name in ("A", "B") else 1.0 if name.startswith("C") else None
        cells = []
        for v in STUDY_VARIANTS:
            t = s["shipped"] if v == "cvode-auto" else s[v][0]
            matched = v == "cvode-auto" or s[v][1] <= 2.0 * s["target"]
            met = need is not None and matched and ros / t >= need
            cells.append(f"{ros / t:.2f}" + ("" if matched else " (not matched)") +
                         (" ✓" if met else ""))
        md.append(f"| {name} | {'—' if need is None else f'≥ {need:g}'} | " + " | ".join(cells) + " |")
    return md + [""]


def main():
    if os.environ.get("BENCH_ONLY") == "cvode_options":
        return options_only()
    if os.environ.get("BENCH_ONLY") == "integrators":
        return integrators_only()
    os.makedirs(WORK, exist_ok=True)
    md = []
    started = datetime.datetime.now().astimezone()
    cpu = "unknown"
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    sha = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain"], capture_output=True,
                           text=True).stdout.strip()
    load = os.getloadavg()
    md += ["# dustflow benchmarks", "",
           f"* Date: {started:%Y-%m-%d %H:%M %Z}",
           f"* Machine: {cpu}, {os.cpu_count()} logical CPUs, "
           f"{os.sysconf('SC_PAGE_SIZE') * os.sysconf('SC_PHYS_PAGES') / 2**30:.0f} GiB RAM, "
           f"{platform.system()} {platform.release()}; load average at start "
           f"{load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f}",
           f"* Code: git {sha}{' (with uncommitted changes)' if dirty else ''}; compiler: Release "
           f"build in `{os.path.relpath(BUILD, ROOT)}`; Python {platform.python_version()}, "
           f"numpy {np.__version__}, scipy {__import__('scipy').__version__}",
           f"* Reproduce: `bash bench/run.sh` (builds, runs everything, writes "
           f"`outputs/bench/BENCHMARKS.md`; BENCH_REPEATS={REPEATS})",
           "* Against RADMC-3D 2.0 (`bench/radmc3d_side_by_side.py`, not run by `bench/run.sh`; "
           "needs your own `radmc3d`): docs/performance.md \"Against RADMC-3D\" — by hand, "
           "5 × 10⁶ photons on 2 threads: 221 s wall, 246 s CPU, 9.5 MB; T within about 3 % of "
           "the band field",
           "* **Noise:** the machine's 2 cores are shared with other jobs; absolute times vary by "
           "tens of percent between runs. Ratios within one run are more reliable than absolute "
           "numbers, and the min – max columns show the spread.", ""]
    md += ["## Method", "",
           "* Every contender integrates the same right-hand side (dustflow's `GrainProblem`, P3 "
           "eqs. 6–8; the Python contenders a numpy/`math` re-implementation of it with dustflow's "
           "own τ grid and the same Catmull-Rom interpolant, agreeing to rounding) from the same "
           "start states (dustflow's `prepareGrains`) to the same end time. τ-level events are off "
           "(`events.tau_levels = []`) so that all contenders do the same work; the domain-exit "
           "root functions stay on in dustflow (no grain leaves the domain).",
           "* Timed: the integrations only (wall clock); building the τ grid (once per run, "
           "reported separately) and writing files are excluded. Python times are the "
           "`solve_ivp` calls.",
           f"* Error: the largest end-state difference over grains and components, each in units "
           f"of its absolute-tolerance scale (ϱ0 for ϱ and z, 1 rad for φ, v_K(ϱ0) for ϱ̇ and ż, "
           f"Ω_K(ϱ0) for φ̇), against dustflow BDF at rtol = {REF_RTOL:g}, atol = rtol/100.",
           "* Matched accuracy: dustflow runs as shipped (rtol 1e-8, atol 1e-10, Adams/BDF "
           "switching). Every other contender is tuned: the loosest rtol of the ladder "
           "1e-6, 3e-7, 1e-7, … 1e-11 (atol = rtol/100, same per-component scales; odeint and GSL "
           "integrate the state divided by the scales, as their atol is a scalar) whose error "
           "over **every grain of the problem** is at most 2 × dustflow's. ‘time / dustflow’ is "
           "the median wall time over dustflow's.",
           "* Contenders on dustflow's own C++ RHS and analytic Jacobian: CVODE variants, "
           "Boost.odeint `rosenbrock4` and `runge_kutta_dopri5`, GSL `gsl_odeiv2` `msbdf` "
           "(variable-order BDF) and `bsimp` (semi-implicit extrapolation). The scipy rows are "
           "**Python-RHS baselines** (the same equations in numpy/`math`): they measure the cost "
           "of a Python RHS as much as the integrator.",
           "* Overhead = a contender's CPU time / (its RHS evaluations × the micro-benchmark cost "
           "of one RHS + its Jacobian evaluations × the cost of one Jacobian): the integrator's "
           "own share (1 = nothing but the model).",
           f"* Median, min and max over {REPEATS} runs; the slow contenders (cvode-adams, "
           "odeint-dopri5, scipy) one run, on every grain.", ""]

    # ---- micro-benchmarks
    log("micro-benchmarks")
    mb = micro()
    ns = {k: v["real_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[v["time_unit"]] for k, v in mb.items()}
    cns = {k: v["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[v["time_unit"]] for k, v in mb.items()}
    RHS_NS.update({k: cns[k] for k in ("BM_Rhs", "BM_Jacobian") if k in cns})
    md += ["## Micro-benchmarks (Google Benchmark, `bench/micro_bench.cpp`)", "",
           "One evaluation at the first grain of problem A (ϱ = 45 R\\*, on the τ = 0.1 surface), "
           "median of 3 repetitions; wall time and CPU time (on a loaded machine the CPU time is the "
           "better measure of the cost):", "", "| what | wall ns | CPU ns |", "|---|---:|---:|"]
    names = {"BM_Rhs": "RHS `GrainProblem::rhs` (all of it)",
             "BM_Jacobian": "Jacobian `GrainProblem::jacobian` (analytic 6×6)",
             "BM_TauInterpolation": "of which: τ bicubic interpolation with gradient",
             "BM_DiscSample": "of which: disc sample (D, τ, T, gravity, gas + gradients)",
             "BM_ForcesEvaluate": "of which: local forces (sample + μ + β)",
             "BM_EquationsOfMotionOnly": "of which: the algebra of eqs. 6–8",
             "BM_JacobianAlgebraOnly": "of which: the Jacobian algebra",
             "BM_KluBatchJacobianAssembly/64": "KLU batch: sparse Jacobian assembly, 64 grains (per call)"}
    for k, label in names.items():
        if k in ns:
            md.append(f"| {label} | {ns[k]:.0f} | {cns[k]:.0f} |")
    one = mb.get("BM_IntegrateOneGrainA/0")
    if one:
        total_ns = cns["BM_IntegrateOneGrainA/0"]  # CPU times: robust against the shared cores
        rhs_ns = one["rhs_evals"] * cns["BM_Rhs"]
        jac_ns = one["jac_evals"] * cns["BM_Jacobian"]
        md += ["", f"One whole grain of problem A (20 orbits, as shipped; CPU times): {total_ns / 1e6:.2f} ms, "
               f"{one['steps']:.0f} steps, {one['rhs_evals']:.0f} RHS and {one['jac_evals']:.0f} "
               f"Jacobian evaluations. **Overhead = total / RHS time = "
               f"{total_ns / rhs_ns:.1f}** (RHS {rhs_ns / 1e6:.2f} ms, Jacobians "
               f"{jac_ns / 1e6:.3f} ms; the rest is CVODE's step machinery and dustflow's per-step "
               f"work: stiffness check, h_max, root functions, dense output); "
               f"{total_ns / one['steps']:.0f} ns per step."]
    md.append("")

    summaries = {}
    # ---- A
    orbits_a = ORBITS_A
    A = problem_a()
    lines, summaries["A"] = compare(A, CPP + PYC)
    md += ["## A. Four-grain Herbig Ae rim, radial-only, 20 orbits", "",
           f"`inputs/herbig_ae_rim.toml`, t_end = {orbits_a} × {ORBIT_DAYS} d. dustflow's error at "
           f"its shipped tolerance: {summaries['A']['target']:.1e}.", ""] + lines + [""]

    # ---- B
    B = problem_b()
    lines, summaries["B"] = compare(B, CPP + PYC)
    md += ["## B. 1000 grains over the rim surface layer, 5 orbits", "",
           "`bench/problems/B_rim_layer.toml`: `[[seeds]] kind = \"random\"`, n = 1000, "
           "ϱ = 44.5–57.5 R\\*, τ = 0.1–1 (log-uniform), 2 μm, co-moving with the gas, 337.5 d. "
           "Every contender is tuned and timed on all grains (the error is over all of them); "
           "the slow ones (cvode-adams, odeint-dopri5, scipy) are timed once, at their tuned "
           "rtol." + (" **BENCH_QUICK: the first 20 grains only.**" if QUICK else ""),
           ""] + lines + [""]

    # ---- CVODE's own options on A and B
    log("CVODE options")
    md += options_section(A, B)

    # ---- C
    cbase = os.path.join(ROOT, "bench", "problems", "C_stiffness_base.toml")
    cfile = os.path.join(WORK, "C_stiffness.toml")
    targets = [1, 1e-8] if QUICK else [1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]
    grains = run([BENCH, "place", cbase, "--rho", "50", "--zrho", "0.02", "--stokes",
                  ",".join(repr(x) for x in targets)]).stdout
    open(cfile, "w").write(open(cbase).read() + "\n" + grains)
    orbit50 = ORBIT_DAYS * (50 / 44.28) ** 1.5
    md += ["## C. Stiffness sweep: single grains deep in the disc, St = 1 … 10⁻⁸, 5 orbits", "",
           "`bench/problems/C_stiffness_base.toml` + grains placed by `dustflow_bench place`: at "
           "ϱ = 50 R\\*, a 2 μm grain at the height where St = Ω_K/μ equals the target (St = 1 at "
           "z/ϱ ≈ 0.07), down to z/ϱ = 0.02; smaller St at that depth with proportionally smaller "
           "grains (St ∝ a; down to 2.5×10⁻⁵ μm: a numerical stiffness test, not a physical grain). "
           "Radiation off; start on the terminal-velocity solution (`velocity = \"steady\"`); "
           f"5 orbits at ϱ = 50 ({5 * orbit50:.0f} d). Explicit contenders are stopped after "
           "2×10⁶ steps (‘max_steps’). Each grain is its own problem, tuned separately.", ""]
    ctab = ["| St (start) | contender | rtol | median wall | steps | steps / orbit | RHS | Jac | "
            "error | time / dustflow | status |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    c_summary = []
    for i, st in enumerate(targets):
        P = Problem(f"C{i}", cfile, [f"integrator.t_end_days={5 * orbit50:g}",
                                     f"output.cadence_days={5 * orbit50:g}"], f"C{i}")
        P.setargs += ["--only", str(i)]
        P.ref = P.cpp("cvode-bdf", REF_RTOL, 1, atol=REF_RTOL * 1e-2, tag="_ref")
        base = P.cpp("cvode-auto", 1e-8, REPEATS, atol=1e-10)
        target = error(base, P.ref)
        bmed = stats(base)[0]
        entry = {"St": st, "auto_steps": base["steps"], "auto": bmed, "rows": {}}
        ctab.append(f"| {st:.0e} | **dustflow** (auto) | 1e-08 | {fmt_t(bmed)} | {base['steps']} | "
                    f"{base['steps'] / 5:.0f} | {base['rhs']} | {base['jac']} | {target:.1e} | 1.00 | "
                    f"{base['grains'][0]['status']} |")
        free = P.cpp("cvode-auto", 1e-8, REPEATS, atol=1e-10, tag="_nohmax",
                     extra=("--set", "integrator.max_step_orbits=100", "--set",
                            "integrator.max_step_length_rstar=1e6"))
        fm = stats(free)[0]
        ctab.append(f"| {st:.0e} | dustflow (auto), h_max off | 1e-08 | {fmt_t(fm)} | {free['steps']} | "
                    f"{free['steps'] / 5:.0f} | {free['rhs']} | {free['jac']} | {error(free, P.ref):.1e} | "
                    f"{fm / bmed:.2f} | {free['grains'][0]['status']} |")
        entry["nohmax"] = fm
        for c in ["cvode-bdf", "cvode-adams", "odeint-rosenbrock4", "odeint-dopri5", "gsl-msbdf",
                  "gsl-bsimp", "scipy-radau", "scipy-lsoda"]:
            is_py = c.startswith("scipy")
            pe = ("--only", str(i))
            if c in ("cvode-adams", "odeint-dopri5") and st < 1e-3:
                res = P.cpp(c, 1e-8, 1)  # capped at 2e6 steps: shows the blow-up
                rtol, err = 1e-8, error(res, P.ref)
            else:
                rtol, err, _ = tune(P, c, target, py_extra=pe)
                res = P.any(c, rtol, 3 if is_py else (REPEATS if err != float("inf") else 1),
                            py_extra=pe)
                err = error(res, P.ref)
            med = stats(res)[0]
            g = res["grains"][0]
            entry["rows"][c] = {"median": med, "steps": res["steps"], "error": err, "status": g["status"]}
            reached = f" at t = {g['t_end'] / res['t_end']:.2g} t_end" if g["status"] != "reached_t_end" else ""
            label = c + (" (Python-RHS baseline)" if is_py else "")
            ctab.append(f"| {st:.0e} | {label} | {rtol:.0e} | {fmt_t(med)} | {res['steps']} | "
                        f"{res['steps'] / 5:.0f} | {res['rhs']} | {res['jac']} | {err:.1e} | "
                        f"{med / bmed:.2f} | {g['status']}{reached} |")
        log(f"C St={st:g}: auto {base['steps']} steps, {fmt_t(bmed)}")
        c_summary.append(entry)
    md += ctab + [""]
    s1 = c_summary[0]["auto_steps"]
    worst = max(e["auto_steps"] for e in c_summary)
    md += [f"dustflow's steps over the sweep: " + ", ".join(
        f"St {e['St']:.0e}: {e['auto_steps']}" for e in c_summary) +
        f". Largest / (St = 1) = {worst / s1:.2f}.", ""]
    summaries["C"] = c_summary

    # ---- D: T Tau inner edge on the synthetic wind (P3 §3.3)
    wind = os.path.join(ROOT, "outputs", "ttau_wind")
    if not os.path.exists(os.path.join(wind, "grid.out")):
        log("D: writing the synthetic wind (dustflow make-wind)")
        run([DUSTFLOW, "make-wind", os.path.join(ROOT, "inputs", "ttau_inner_edge_norad.toml"), "-o", wind])
    d_days = 30
    D = Problem("D", os.path.join(ROOT, "inputs", "ttau_inner_edge_stellar.toml"),
                ["events.tau_levels=[]", f"integrator.t_end_days={d_days}",
                 f"output.cadence_days={d_days}"], "D", first=4 if QUICK else 0)
    lines, summaries["D"] = compare(D, [c for c in CPP + PYC if not c.startswith("gsl")])
    md += ["## D. T Tau inner edge on the synthetic MHD wind, stellar radiation pressure, 30 d", "",
           "`inputs/ttau_inner_edge_stellar.toml` (24 grains of 2 μm, ρ = 1000 kg m⁻³, across the "
           "rim, P3 Fig. 8) on `outputs/ttau_wind` (`dustflow make-wind`, 0.232-d snapshots), "
           f"{d_days} d. dustflow stops at every snapshot time (the fields are piecewise linear in "
           "time, P3 eqs. 11-12); odeint and scipy integrate straight across them. The Python "
           "contenders use the same node fields (dumped) with the same bilinear/linear "
           "interpolation and finite-difference Jacobians; every contender runs all grains, the "
           "slow ones once (GSL's contenders are not run here: the environment is time-dependent "
           "and their wrapper sets ∂f/∂t = 0). dustflow's error at "
           f"its shipped tolerance: {summaries['D']['target']:.1e}.", ""] + lines + [""]

    # ---- KLU batch: when it wins and loses
    log("klu-batch study")
    kl = ["| case | per-grain (cvode-auto) | klu-batch | batch / per-grain | errors (per-grain, batch) |",
          "|---|---:|---:|---:|---|"]
    for bs in (8, 64, 256):
        a_ = B.cpp("cvode-auto", 1e-8, 3)
        b_ = B.cpp("klu-batch", 1e-8, 3, extra=("--batch-size", str(bs)), tag=f"_bs{bs}")
        kl.append(f"| B (similar grains, no τ events), batch_size {bs} | {fmt_t(stats(a_)[0])} | "
                  f"{fmt_t(stats(b_)[0])} | {stats(b_)[0] / stats(a_)[0]:.2f} | "
                  f"{error(a_, B.ref):.1e}, {error(b_, B.ref):.1e} |")
    Bev = Problem("Bev", B.config, ["events.tau_levels=[0.1, 0.3, 1.0]"], "Bev")
    a_ = Bev.cpp("cvode-auto", 1e-8, 3)
    b_ = Bev.cpp("klu-batch", 1e-8, 3)
    kl.append(f"| B with τ events at 0.1, 0.3, 1 (every grain crosses some), batch_size 64 | "
              f"{fmt_t(stats(a_)[0])} | {fmt_t(stats(b_)[0])} | {stats(b_)[0] / stats(a_)[0]:.2f} | — |")
    Cb = Problem("Call", cfile, [f"integrator.t_end_days={5 * orbit50:g}",
                                 f"output.cadence_days={5 * orbit50:g}"], "Call")
    a_ = Cb.cpp("cvode-auto", 1e-8, 3)
    b_ = Cb.cpp("klu-batch", 1e-8, 3)
    kl.append(f"| C, all 9 grains in one batch (St = 1 … 10⁻⁸: dissimilar) | {fmt_t(stats(a_)[0])} | "
              f"{fmt_t(stats(b_)[0])} | {stats(b_)[0] / stats(a_)[0]:.2f} | steps: {a_['steps']} per-grain total, "
              f"{b_['steps'] // 9} per batch |")
    a_ = A.cpp("cvode-auto", 1e-8, REPEATS)
    b_ = A.cpp("klu-batch", 1e-8, REPEATS)
    kl.append(f"| A, 4 grains in one batch | {fmt_t(stats(a_)[0])} | {fmt_t(stats(b_)[0])} | "
              f"{stats(b_)[0] / stats(a_)[0]:.2f} | {error(a_, A.ref):.1e}, {error(b_, A.ref):.1e} |")
    md += ["## KLU batch mode (`integrator.linear_solver = \"klu-batch\"`)", "",
           "Same tolerances as shipped (rtol 1e-8); the batch's error test uses the largest "
           "per-grain WRMS norm, so each grain meets the per-grain tolerance. Times of the whole "
           "problem:", ""] + kl + [""]

    # ---- scaling
    log("scaling: threads")
    sc = ["| measurement | 1 worker | 2 workers | speed-up | parallel efficiency |", "|---|---:|---:|---:|---:|"]
    t1 = B.cpp("cvode-auto", 1e-8, 3, extra=("--threads", "1"), tag="_t1")
    t2 = B.cpp("cvode-auto", 1e-8, 3, extra=("--threads", "2"), tag="_t2")
    m1, m2 = stats(t1)[0], stats(t2)[0]
    sc.append(f"| B, threads (integration only, `dustflow_bench --threads`) | {fmt_t(m1)} | {fmt_t(m2)} | "
              f"{m1 / m2:.2f} | {m1 / m2 / 2:.0%} |")
    summaries["threads_eff"] = m1 / m2 / 2
    log("scaling: MPI")
    mpirun = shutil.which("mpirun")
    if mpirun:
        cli = [DUSTFLOW, "run", B.config, "-q", "--force", "-o", os.path.join(WORK, "B_mpi.nc")]
        base_cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np"]
        w1 = [peak_rss_of(base_cmd + ["1"] + cli)[0] for _ in range(3)]
        w2 = [peak_rss_of(base_cmd + ["2"] + cli)[0] for _ in range(3)]
        e1, e2 = statistics.median(w1), statistics.median(w2)
        sc.append(f"| B, MPI ranks (`mpirun -np N dustflow run`, end to end incl. τ grid per rank "
                  f"and the merged netCDF) | {fmt_t(e1)} | {fmt_t(e2)} | {e1 / e2:.2f} | {e1 / e2 / 2:.0%} |")
        wt1 = [peak_rss_of(cli + ["--threads", "1"])[0] for _ in range(3)]
        wt2 = [peak_rss_of(cli + ["--threads", "2"])[0] for _ in range(3)]
        f1, f2 = statistics.median(wt1), statistics.median(wt2)
        sc.append(f"| B, `dustflow run --threads N` (end to end) | {fmt_t(f1)} | {fmt_t(f2)} | "
                  f"{f1 / f2:.2f} | {f1 / f2 / 2:.0%} |")
        summaries["mpi_eff"] = e1 / e2 / 2
    build_s = t1.get("env_build_s", float("nan"))
    md += ["## Scaling", "", f"Building the environment (τ grid, 4 threads) takes {build_s:.2f} s per "
           "process and is part of the end-to-end rows only.", ""] + sc + [""]
    log("scaling: per-grain cost")
    gl = ["| grains | wall (integration) | per grain | steps per grain | peak RSS, dustflow_bench | "
          "peak RSS, `dustflow run` (journal + netCDF) |", "|---:|---:|---:|---:|---:|---:|"]
    n = 10
    while n <= SCALING_MAX:
        path = os.path.join(WORK, f"scal_{n}.toml")
        sets = seeds_config(n, path, ORBIT_DAYS)
        S = Problem(f"scal{n}", path, sets, "")
        reps = 3 if n <= 10000 else 1
        r = S.cpp("cvode-auto", 1e-8, reps)
        med = stats(r)[0]
        _, rss_cli = peak_rss_of([DUSTFLOW, "run", path, "-q", "--force", "-o",
                                  os.path.join(WORK, f"scal_{n}.nc")] +
                                 sum((["--set", s] for s in sets), []))
        gl.append(f"| {n} | {fmt_t(med)} | {fmt_t(med / n)} | {r['steps'] / n:.0f} | "
                  f"{r['peak_rss_kb'] / 1024:.0f} MB | {rss_cli / 1024:.0f} MB |")
        log(f"scaling N={n}: {fmt_t(med / n)} per grain")
        n *= 10
    md += [f"Per-grain cost as the ensemble grows (B's seeding, 1 orbit = {ORBIT_DAYS} d to keep the "
           f"run short, 1 thread; 3 runs up to 10⁴, 1 run above):", ""] + gl + [""]

    # ---- targets
    def faster(prob, c):  # contender time / dustflow time (> 1: dustflow faster)
        r = summaries[prob]["rows"].get(c)
        return r["ratio"] if r else float("nan")  # the tables' "time / dustflow"
    tgt = ["## Targets", "", "| target | measured | met? |", "|---|---|---|"]
    for prob in ("A", "B"):
        for c in ("odeint-rosenbrock4", "gsl-msbdf", "gsl-bsimp"):
            f = faster(prob, c)
            tgt.append(f"| {prob}: ≥ 2× faster than {c} at matched accuracy | {f:.2f}× | "
                       f"{'yes' if f >= 2 else 'no'} |")
    stiff = summaries["C"][-1]
    r4 = stiff["rows"]["odeint-rosenbrock4"]["median"] / stiff["auto"]
    r4f = stiff["rows"]["odeint-rosenbrock4"]["median"] / stiff["nohmax"]
    tgt.append(f"| C at St = 10⁻⁸: at least as fast as odeint rosenbrock4 | {r4:.2f}× as shipped; "
               f"{r4f:.2f}× with h_max off (< 1: slower) | {'yes' if r4 >= 1 else 'no'} |")
    if one:
        ov = total_ns / (one["rhs_evals"] * cns["BM_Rhs"])
        tgt.append(f"| overhead (total / RHS time, one grain of A) ≤ 3 | {ov:.1f} | {'yes' if ov <= 3 else 'no'} |")
    tA = faster("A", "scipy-lsoda")
    tB = faster("B", "scipy-lsoda")
    tgt += [f"| (Python-RHS baseline) scipy LSODA / dustflow on A, B | {tA:.0f}×, {tB:.0f}× | — |",
            f"| steps within 2× of St = 1 down to 10⁻⁸ | max/St=1 = {worst / s1:.2f} | {'yes' if worst / s1 <= 2 else 'no'} |",
            f"| parallel efficiency on 2 workers ≥ 90 % | threads {summaries['threads_eff']:.0%}"
            + (f", MPI {summaries['mpi_eff']:.0%}" if 'mpi_eff' in summaries else "") +
            f" | {'yes' if summaries['threads_eff'] >= 0.9 else 'no'} |", ""]
    md += tgt
    md += ["## Log", "", "```"] + log_lines + [f"total {time.time() - T_START:.0f} s", "```", ""]
    open(os.path.join(OUT, "BENCHMARKS.md"), "w").write("\n".join(md))
    json.dump(summaries, open(os.path.join(OUT, "summary.json"), "w"), indent=1, default=str)
    print(f"wrote {os.path.join(OUT, 'BENCHMARKS.md')} in {time.time() - T_START:.0f} s")


if __name__ == "__main__":
    sys.exit(main())
