"""Validation case 9: error against rtol over five decades for cases 2 and 5."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "common"))
sys.path.insert(0, os.path.join(ROOT, "02_damped_oscillator"))
sys.path.insert(0, os.path.join(ROOT, "05_radiation_orbit"))
import vcommon as vc  # noqa: E402
import oscillator  # noqa: E402
import orbit  # noqa: E402

RTOLS = [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10]
MIN_SLOPE = 0.5      # fitted d log(error) / d log(rtol) must be at least this
# Global errors are not strictly monotone in rtol (phase errors of an orbit can cancel at one
# tolerance); the pass criterion is the fitted slope and the net fall over five decades, and
# the largest single-step rise is reported.
MIN_FALL = 10.0 ** (5 * MIN_SLOPE)  # error(1e-5) / error(1e-10) at least this
BETA = 0.2
ORBITS = 20


def oscillator_series(args, stokes):
    toml = os.path.join(ROOT, "02_damped_oscillator", "input.toml")
    errs, steps = [], []
    for rt in RTOLS:
        r = oscillator.run_one(args, vc, toml, stokes, rtol=rt, name="osc_st%g_rtol%g" % (stokes, rt),
                               atol=rt * 1e-3)
        errs.append(r["rel_err_z"])
        steps.append(r["steps"])
    return errs, steps


def orbit_series(args):
    toml = os.path.join(ROOT, "05_radiation_orbit", "input.toml")
    q = BETA / 1.6625  # B = 1.6625 <Q>* for the case-5 star and grain
    r0 = 10.0
    a = r0 * (1 - BETA) / (1 - 2 * BETA)
    period = 2 * np.pi * a ** 1.5 / np.sqrt(1 - BETA)
    t0 = vc.time_unit_s(args, toml)
    errs, e_energy, steps = [], [], []
    for rt in RTOLS:
        out = vc.run_dustflow(args, toml, "orbit_rtol%g" % rt, [
            "integrator.rtol=%r" % rt, "integrator.atol=%r" % (rt * 1e-3),
            "integrator.t_end_days=%r" % vc.days(t0, ORBITS * period),
            "output.cadence_days=%r" % vc.days(t0, period / 50),
            'grains=[{label="beta", rho_rstar=%r, z_rstar=0.0, velocity="keplerian", '
            'q_star=%r}]' % (r0, q)])
        tr = vc.Run(out).trajectories[0]
        res = orbit.analyse(tr)
        errs.append(res["dpos"])
        e_energy.append(res["dE"])
        steps.append(tr.n_steps)
    return errs, e_energy, steps


def judge(errs):
    slope = vc.slope_loglog(RTOLS, errs)
    rises = [errs[i + 1] / errs[i] for i in range(len(errs) - 1)]
    ok = slope >= MIN_SLOPE and errs[0] / errs[-1] >= MIN_FALL
    return slope, max(rises), ok


def body(case):
    args = case.args
    series = []
    e1, s1 = oscillator_series(args, 1.0)
    series.append(("case 2, St = 1 (Adams)", "max |z - z_exact| / z0", e1, s1))
    e2, s2 = oscillator_series(args, 1e-4)
    series.append(("case 2, St = 1e-4 (BDF)", "max |z - z_exact| / z0", e2, s2))
    e3, e3E, s3 = orbit_series(args)
    series.append(("case 5, beta = 0.2, %d orbits" % ORBITS, "max |x - x_Kepler| / a", e3, s3))
    series.append(("case 5, beta = 0.2, %d orbits" % ORBITS, "max |E - E0| / |E0|", e3E, s3))
    rows, all_pass, slopes = [], True, []
    for name, metric, errs, steps in series:
        slope, rise, ok = judge(errs)
        all_pass &= ok
        slopes.append(slope)
        rows.append([name, metric] + list(errs) + ["%.2f" % slope, "%.2f" % rise, ok])
    case.set_row("fitted slope d log(error)/d log(rtol), rtol 1e-5 ... 1e-10",
                 ">= %g, error falling" % MIN_SLOPE, ", ".join("%.2f" % s for s in slopes),
                 "min %.2f" % min(slopes), ">= %g" % MIN_SLOPE, all_pass)
    case.note("Each series reruns a case at rtol = 1e-5 ... 1e-10 with atol = 1e-3 rtol, and "
              "measures the global error against the exact solution (case 2: the damped "
              "oscillator; case 5: Kepler's equation for the reduced-gravity orbit, and the "
              "energy drift). Pass: least-squares slope of log error against log rtol >= %g "
              "and the error at 1e-10 at least %.0f times below that at 1e-5 (the largest "
              "rise between neighbouring tolerances is reported, not judged). Steps per run: %s."
              % (MIN_SLOPE, MIN_FALL, "; ".join("%s: %s" % (n, ", ".join(str(x) for x in st))
                                               for n, _, _, st in series[:3])))
    case.table("Error against rtol", ["series", "error"] + ["rtol %g" % r for r in RTOLS] +
               ["slope", "max rise", "pass"], rows)
    fig, ax = vc.plt.subplots(figsize=(6.5, 4.5))
    for (name, metric, errs, _), sl in zip(series, slopes):
        ax.loglog(RTOLS, errs, "o-", label="%s: %s (slope %.2f)" % (name, metric, sl))
    ax.loglog(RTOLS, RTOLS, "k:", lw=0.8, label="error = rtol")
    ax.set(xlabel="rtol", ylabel="global error", title="convergence with the tolerance")
    ax.invert_xaxis()
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 9, "Convergence with the tolerance", body)
