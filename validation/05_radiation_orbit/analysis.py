"""Validation case 5: radiation pressure without drag: bound/escaping orbits, conservation."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
sys.path.insert(0, HERE)
import vcommon as vc  # noqa: E402
import orbit  # noqa: E402

TOL = 1e-8  # relative, over 100 orbits; = 1e4 rtol at rtol = 1e-12


def body(case):
    args = case.args
    toml = vc.case_toml(args)
    cfg = vc.load_toml(toml)
    rtol = cfg["integrator"]["rtol"]
    run = vc.Run(vc.run_dustflow(args, toml, "orbits", threads=2))
    rows, worst, all_pass, res = [], 0.0, True, []
    for tr in run.trajectories:
        r = orbit.analyse(tr)
        res.append(r)
        if r["bound"]:
            # e from E and h is ill-conditioned for small e:
            # |de/e| <= (1 - e^2)/(2 e^2) (|dE/E| + 2 |dh/h|), so its tolerance carries that factor.
            cond_e = 1.5 * (1 - r["e_th"] ** 2) / r["e_th"] ** 2
            errs = [r["dE"], r["dh"], r["da"], r["de"] / cond_e]
            ok = (r["status"] == "reached_t_end" and r["orbits"] >= 100.0 and max(errs) <= TOL)
            rows.append([r["beta"], "bound", "%.1f" % r["orbits"], r["steps"], r["dE"], r["dh"],
                         "a=%.6g (%.2e)" % (r["a_th"], r["da"]),
                         "e=%.6g (%.2e)" % (r["e_th"], r["de"]), r["dpos"], ok])
        else:
            errs = [r["dE"], r["dh"], r["dvinf"]]
            ok = r["status"] == "escaped_outward" and max(errs) <= TOL
            rows.append([r["beta"], "escapes (%s at r=%.0f)" % (r["status"], r["r_end"]), "-",
                         r["steps"], r["dE"], r["dh"],
                         "v_inf=%.6g (%.2e)" % (r["vinf_th"], r["dvinf"]), "-", "-", ok])
        worst = max(worst, max(errs))
        all_pass &= ok
    case.set_row("max relative drift of E, h (and error of a, e, v_inf) over 100 orbits",
                 "conserved; e = beta/(1-beta), a = a0(1-beta)/(1-2beta)", worst, worst, TOL,
                 all_pass)
    case.note("Five grains from the circular Keplerian orbit at r0 = 10 R* (uniform model, "
              "point-mass gravity, mu = 0, tau = 0, radial radiation pressure, beta = B from the "
              "file's beta0), rtol = %g. Bound grains run >= 100 periods of their orbit; a and "
              "e are the osculating elements from E and h at every sample (the table gives the "
              "theory value and the max relative error). 'pos err' is the max distance from the "
              "exact Kepler-equation orbit divided by a (information: the phase error grows "
              "along 100 orbits). The error of e is divided by its condition number 1.5 (1 - e^2)/e^2 with respect to E and h before it is compared with the tolerance. Escaping grains run to r_max = 200 R* and v_inf = sqrt(2E)."
              % rtol)
    case.table("Orbits", ["beta", "fate", "orbits", "steps", "rel dE", "rel dh", "a (err)",
                          "e (err)", "pos err / a", "pass"], rows)
    fig, ax = vc.plt.subplots(1, 2, figsize=(11, 4.5))
    curves = []
    for r in res:
        x, y = r["rho"] * np.cos(r["phi"]), r["rho"] * np.sin(r["phi"])
        ax[0].plot(x, y, lw=0.6, label="beta=%.2g" % r["beta"])
        curves.append((r["t"][1:], np.abs(r["E"] - r["E"][0])[1:] / abs(r["E"][0]),
                       {"lw": 0.8, "label": "beta=%.2g" % r["beta"]}))
    ax[0].set(xlabel="x [R*]", ylabel="y [R*]", title="orbits", aspect="equal",
              xlim=(-60, 60), ylim=(-60, 60))
    ax[0].legend(fontsize=7)
    vc.error_panel(ax[1], curves, TOL, "tolerance", "t [t0]", "|E - E0| / |E0|",
                   "energy conservation", floor=1e-17)
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 5, "Radiation pressure without drag", body)
