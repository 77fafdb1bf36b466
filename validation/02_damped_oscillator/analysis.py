"""Validation case 2: vertical settling as a damped oscillator, St = 10 ... 1e-6."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
sys.path.insert(0, HERE)
import vcommon as vc  # noqa: E402
import oscillator  # noqa: E402

STOKES = [10.0, 1.0, 0.5, 0.1, 1e-2, 1e-4, 1e-6]
C = 20.0          # max |z - z_exact| <= C (rtol z0 + atol rho0)
STEP_BOUND = 1000  # stiff cases (St <= 1e-2): BDF steps, independent of the stiffness


def body(case):
    args = case.args
    toml = vc.case_toml(args)
    rows, worst, all_pass, results = [], 0.0, True, []
    for st in STOKES:
        r = oscillator.run_one(args, vc, toml, st)
        results.append(r)
        stiff = st <= 1e-2
        ok = r["status"] == "reached_t_end" and r["err_over_weight"] <= C
        if stiff:
            ok &= r["steps"] <= STEP_BOUND and r["methods"] == [1]
        all_pass &= ok
        worst = max(worst, r["err_over_weight"])
        regime = "oscillating" if st > 0.5 else ("critical" if st == 0.5 else "overdamped")
        rows.append([st, r["mu"], regime, r["t_end"], "/".join("adams bdf".split()[m]
                                                             for m in r["methods"]),
                     r["steps"], "%.1e" % (r["mu"] * r["t_end"]) if stiff else "-",
                     r["rel_err_z"], r["err_over_weight"], ok])
    case.set_row("max |z - z_exact| / (rtol z0 + atol rho0), 7 St values", "0 (exact solution)",
                 worst, worst, C, all_pass)
    case.note("Omega = 1e-3 /t0 (= Omega_K at rho = 100 R*), z0 = 10 R*, z'(0) = 0, "
              "rtol = 1e-8, atol = 1e-12. Each St runs to 5 e-foldings of the slowest mode "
              "(at least 3 periods), 400 samples. Stiff cases (St <= 1e-2) must run with BDF "
              "only and take at most %d steps; 'mu t_end' is the order of the step count an "
              "explicit or Adams method would need (its stability limit h ~ 1/mu)." % STEP_BOUND)
    case.table("Damped-oscillator runs", ["St", "mu [1/t0]", "regime", "t_end [t0]", "method",
                                          "steps", "mu t_end", "max |dz|/z0",
                                          "err / weight", "pass"], rows)
    fig, ax = vc.plt.subplots(1, 2, figsize=(10, 4))
    curves = []
    for r in results:
        x = r["t"] / r["t_end"]
        l, = ax[0].plot(x, r["z"] / r["z0"], lw=1.4, label="St=%g" % r["stokes"])
        ax[0].plot(x, r["z_ex"] / r["z0"], "k:", lw=0.8)
        curves.append((x[1:], np.abs(r["z"] - r["z_ex"])[1:] / r["z0"],
                       {"lw": 1, "color": l.get_color()}))
    ax[0].set(xlabel="t / t_end", ylabel="z / z0", title="z(t) (dotted: exact)")
    ax[0].legend(fontsize=7)
    vc.error_panel(ax[1], curves, C * 1e-8, "C rtol", "t / t_end", "|z - z_exact| / z0", "error")
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 2, "Damped vertical oscillator", body)
