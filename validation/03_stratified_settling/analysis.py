"""Validation case 3: stratified Epstein settling in the terminal limit (E1 law)."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
import vcommon as vc  # noqa: E402
from expint import e1, e1_inverse  # noqa: E402

C = 20.0


def analyse(run):
    tr = run.trajectories[0]
    a = run.config["analytic"]
    omega, st0, h = a["omega_per_t0"], a["stokes"], a["scale_height_rstar"]
    z0 = tr.z[0]
    u0 = z0 * z0 / (2 * h * h)
    target = e1(u0) + 2.0 * st0 * omega * tr.t
    z_pred = h * np.sqrt(2.0 * e1_inverse(target))
    u = np.maximum(tr.z, 1e-300) ** 2 / (2 * h * h)
    st_max = st0 * np.exp(u0)
    return {"t": tr.t, "z": tr.z, "z_pred": z_pred, "z0": z0, "u0": u0, "st0": st0,
            "omega": omega, "E1": e1(u), "E1_pred": target, "st_max": st_max,
            "err": np.max(np.abs(tr.z - z_pred)), "steps": tr.n_steps,
            "status": tr.status_name, "methods": sorted(set(int(m) for m in tr.method)),
            "rho0": tr.rho[0]}


def body(case):
    args = case.args
    toml = vc.case_toml(args)
    cfg = vc.load_toml(toml)
    rtol, atol = cfg["integrator"]["rtol"], cfg["integrator"]["atol"]
    main = analyse(vc.Run(vc.run_dustflow(args, toml, "st0_1e-6")))
    model_err = main["st_max"] ** 2 * (2 + 2 * main["u0"])
    tol = C * (rtol + atol * main["rho0"] / main["z0"]) + model_err
    rel = main["err"] / main["z0"]
    ok = main["status"] == "reached_t_end" and rel <= tol
    # Sensitivity: St0 = 1e-3 is outside the terminal limit (St_local up to 0.023).
    t0 = vc.time_unit_s(args, toml)
    t_end = (2.5 - e1(main["u0"])) / (2 * 1e-3 * main["omega"])
    side = analyse(vc.Run(vc.run_dustflow(args, toml, "st0_1e-3", [
        "analytic.stokes=1e-3", "integrator.t_end_days=%r" % vc.days(t0, float(t_end)),
        "output.cadence_days=%r" % vc.days(t0, float(t_end) / 400)])))
    case.set_row("max |z - z_pred| / z0, z_pred from E1(u) = E1(u0) + 2 St0 Omega t",
                 "0 (terminal limit, St_local <= %.1e)" % main["st_max"], rel, rel, tol, ok)
    case.note("Stratified Epstein layer mu = (Omega/St0) exp(-z^2/2H^2), Omega = 1e-3 /t0, "
              "H = 1 R*, z0 = 2.5 H, grain released at rest, integrated to t = %.3g t0 "
              "(E1 from %.3g to %.3g). Tolerance = C (rtol + atol rho0/z0) + St_max^2 (2 + 2 u0) "
              "with C = %g; the second term bounds the O(St_local^2) error of the terminal "
              "approximation (%.1e here)." % (main["t"][-1], main["E1_pred"][0],
                                            main["E1_pred"][-1], C, model_err))
    case.table("Runs", ["St0", "St_local max", "method", "steps", "max |z - z_pred|/z0",
                        "O(St^2) model error", "role"],
               [[main["st0"], main["st_max"], "/".join("adams bdf".split()[m]
                                                       for m in main["methods"]),
                 main["steps"], rel, model_err, "test (pass: %s)" % ("yes" if ok else "NO")],
                [side["st0"], side["st_max"], "/".join("adams bdf".split()[m]
                                                       for m in side["methods"]),
                 side["steps"], side["err"] / side["z0"],
                 side["st_max"] ** 2 * (2 + 2 * side["u0"]),
                 "sensitivity only: outside the terminal limit"]])
    fig, ax = vc.plt.subplots(1, 2, figsize=(10, 4))
    curves = []
    for r, name in ((main, "St0=1e-6"), (side, "St0=1e-3")):
        x = 2 * r["st0"] * r["omega"] * r["t"]
        ax[0].plot(x, r["E1"], lw=1.5, label=name + " dustflow")
        ax[0].plot(x, r["E1_pred"], "k:", lw=0.8)
        curves.append((x[1:], np.abs(r["z"] - r["z_pred"])[1:] / r["z0"], {"lw": 1, "label": name}))
    ax[0].set(xlabel="2 St0 Omega t", ylabel="E1(z^2/2H^2)", title="E1 law (dotted: prediction)")
    ax[0].legend(fontsize=7)
    vc.error_panel(ax[1], curves, tol, "tolerance (St0=1e-6)", "2 St0 Omega t",
                   "|z - z_pred| / z0", "deviation")
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 3, "Stratified Epstein settling (terminal limit)", body)
