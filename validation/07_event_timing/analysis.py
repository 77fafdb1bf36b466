"""Validation case 7: tau-crossing event times and directions against analytic times."""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
import vcommon as vc  # noqa: E402

TOL = 1e-8  # relative crossing-time error


def expected_oscillator(z0, omega, tau0, h_tau, levels, t_end):
    """(t, level index, direction) of every tau-level crossing of z = z0 cos(Omega t)."""
    out = []
    for k, lev in enumerate(levels):
        if lev >= tau0:
            continue
        zk = h_tau * math.sqrt(2 * math.log(tau0 / lev))
        if zk >= abs(z0):
            continue
        th = math.acos(zk / abs(z0))
        n = 0
        while True:
            base = 2 * math.pi * n
            cands = [(base + th, +1), (base + math.pi - th, -1), (base + math.pi + th, +1),
                     (base + 2 * math.pi - th, -1)]
            if cands[0][0] / omega > t_end:
                break
            for theta, d in cands:
                if theta / omega <= t_end:
                    out.append((theta / omega, k, d))
            n += 1
    return sorted(out)


def expected_ramp(rho0, u, tau0, rho_tau, l_tau, levels, t_end):
    out = []
    for k, lev in enumerate(levels):
        t = (rho_tau + l_tau * lev / tau0 - rho0) / u
        if 0 < t <= t_end:
            out.append((t, k, +1))
    return sorted(out)


def compare(tr, expected, n_levels):
    ev = tr.events
    tau_mask = (ev["kind"] >= 3) if len(ev) else np.array([], bool)
    got = sorted(zip(ev["t"][tau_mask], ev["kind"][tau_mask] - 3, ev["direction"][tau_mask])) \
        if len(ev) else []
    n_ok = len(got) == len(expected)
    worst, dirs_ok, kinds_ok = 0.0, True, True
    for (tg, kg, dg), (te, ke, de) in zip(got, expected):
        worst = max(worst, abs(tg - te) / te)
        dirs_ok &= int(dg) == de
        kinds_ok &= int(kg) == ke
    return {"n_got": len(got), "n_exp": len(expected), "count_ok": n_ok, "worst": worst,
            "dirs_ok": dirs_ok, "kinds_ok": kinds_ok, "got": got, "exp": expected}


def body(case):
    args = case.args
    rows, worst, all_pass = [], 0.0, True
    # 7a: oscillator
    toml = vc.case_toml(args, "oscillator.toml")
    run = vc.Run(vc.run_dustflow(args, toml, "oscillator"))
    a = run.config["analytic"]
    levels = run.config["events"]["tau_levels"]
    plots = []
    for tr in run.trajectories:
        t_end = tr.t[-1]
        z0 = tr.z[0]
        exp = expected_oscillator(z0, a["omega_per_t0"], a["tau0"], a["tau_scale_rstar"], levels,
                                  t_end)
        r = compare(tr, exp, len(levels))
        extra = ""
        if tr.label == "tau_0.3":
            z_surface = a["tau_scale_rstar"] * math.sqrt(2 * math.log(a["tau0"] / 0.3))
            dz = abs(z0 - z_surface) / z_surface
            extra = "; start z0 = %.12g vs analytic tau=0.3 surface %.12g (rel %.1e)" % (
                z0, z_surface, dz)
            r["start_ok"] = dz <= 1e-10
        ok = r["count_ok"] and r["dirs_ok"] and r["kinds_ok"] and r["worst"] <= TOL and \
            r.get("start_ok", True)
        all_pass &= ok
        worst = max(worst, r["worst"])
        rows.append(["oscillator " + tr.label + extra, "%d / %d" % (r["n_got"], r["n_exp"]),
                     r["worst"], r["dirs_ok"], r["kinds_ok"], tr.n_steps, ok])
        plots.append((tr, r, "z"))
    # 7b: radial ramp
    toml = vc.case_toml(args, "ramp.toml")
    run = vc.Run(vc.run_dustflow(args, toml, "ramp"))
    a = run.config["analytic"]
    levels = run.config["events"]["tau_levels"]
    tr = run.trajectories[0]
    exp = expected_ramp(tr.rho[0], a["gas_velocity_rstar_per_t0"][0], a["tau0"],
                        a["tau_rho0_rstar"], a["tau_scale_rstar"], levels, tr.t[-1])
    r = compare(tr, exp, len(levels))
    ok = r["count_ok"] and r["dirs_ok"] and r["kinds_ok"] and r["worst"] <= TOL
    all_pass &= ok
    worst = max(worst, r["worst"])
    rows.append(["radial ramp", "%d / %d" % (r["n_got"], r["n_exp"]), r["worst"], r["dirs_ok"],
                 r["kinds_ok"], tr.n_steps, ok])
    plots.append((tr, r, "rho"))
    case.set_row("max relative error of tau-crossing times; directions and levels",
                 "analytic crossing times", worst, worst, TOL, all_pass)
    case.note("rtol = 1e-11. 7a: undamped vertical oscillator (z = z0 cos Omega t) through "
              "tau = 2 exp(-z^2/32), levels 0.1, 0.5, 1, 1.5, over 3.5 periods; the second grain "
              "starts on the tau = 0.3 surface, so it never reaches the 0.1 level. 7b: a grain "
              "carried radially at constant speed through a linear tau ramp. Every recorded "
              "crossing is matched in time order with the analytic list; the count, the level "
              "and the direction (+1 = tau increasing) must all agree.")
    case.table("Event runs", ["run / grain", "events got / expected", "max rel time error",
                              "directions right", "levels right", "steps", "pass"], rows)
    fig, ax = vc.plt.subplots(1, 2, figsize=(11, 4))
    for tr, r, coord in plots[:2]:
        l, = ax[0].plot(tr.t, tr.z, lw=1, label=tr.label)
        for (tg, kg, dg) in r["got"]:
            zg = np.interp(tg, tr.t, tr.z)
            ax[0].plot(tg, zg, "^" if dg > 0 else "v", color=l.get_color(), ms=4)
    ax[0].set(xlabel="t [t0]", ylabel="z [R*]", title="tau crossings (^ tau up, v tau down)")
    ax[0].legend(fontsize=7)
    allerr = [(te, abs(tg - te) / te) for tr, r, _ in plots for (tg, _, _), (te, _, _)
              in zip(r["got"], r["exp"])]
    curves = [tuple(zip(*allerr)) + ({"fmt": "o", "ms": 3},)] if allerr else []
    vc.error_panel(ax[1], curves, TOL, "tolerance", "analytic crossing time [t0]",
                   "relative time error", "crossing-time errors", floor=1e-17)
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 7, "Event timing", body)
