"""Validation case 4: radial drift v_r and azimuthal lag in sub-Keplerian gas, St 1e-4 ... 10."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
import vcommon as vc  # noqa: E402

TOL = 0.01  # 1 %; the linear drift theory itself is accurate to O(eta)
RUNS = [(1e-4, 0.0), (1e-3, 0.0), (1e-2, 0.0), (0.1, 0.0), (0.5, 0.0), (1.0, 0.0), (3.0, 0.0),
        (10.0, 0.0), (1.0, -5e-5)]


def body(case):
    args = case.args
    toml = vc.case_toml(args)
    t0 = vc.time_unit_s(args, toml)
    rho0 = 100.0
    omega0 = rho0 ** -1.5
    rows, worst, all_pass, curves = [], 0.0, True, []
    for st, ur in RUNS:
        t_s = st / omega0
        # Transients (epicycles, start offset ~ eta v_K) decay as e^-t/t_stop: compare once
        # they are below 1e-4 of the smallest predicted signal, eta v_K/(1 + St^2).
        t_after = max(t_s * np.log(1e4 * (1 + st * st)), 2 * np.pi / omega0)
        t_end = t_after + max(3.0 * t_s, 2.0 * 2 * np.pi / omega0)
        name = "st_%g" % st + ("_inflow" if ur else "")
        out = vc.run_dustflow(args, toml, name, [
            "analytic.stokes=%r" % st,
            "analytic.gas_velocity_rstar_per_t0=[%r, 0.0, 0.0]" % ur,
            "integrator.t_end_days=%r" % vc.days(t0, t_end),
            "output.cadence_days=%r" % vc.days(t0, t_end / 600)])
        run = vc.Run(out)
        tr = run.trajectories[0]
        eta = run.config["analytic"]["eta"]
        vk = tr.rho ** -0.5
        vr_pred = (ur - 2 * st * eta * vk) / (1 + st * st)
        dvphi_pred = -eta * vk - 0.5 * st * vr_pred   # = -eta vK/(1+St^2) for ur = 0
        dvphi = tr.rho * tr.omega - vk
        m = tr.t >= t_after
        e_vr = np.max(np.abs(tr.v_rho[m] - vr_pred[m]) / np.abs(vr_pred[m]))
        e_vphi = np.max(np.abs(dvphi[m] - dvphi_pred[m]) / np.abs(dvphi_pred[m]))
        ok = tr.status_name == "reached_t_end" and max(e_vr, e_vphi) <= TOL
        all_pass &= ok
        worst = max(worst, e_vr, e_vphi)
        rows.append([st, ur, "%.3g" % (t_after * omega0 / (2 * np.pi)), tr.rho[-1],
                     np.median(tr.v_rho[m] / vk[m]), np.median(vr_pred[m] / vk[m]), e_vr,
                     np.median(dvphi[m] / vk[m]), e_vphi, tr.n_steps, ok])
        curves.append((st, ur, tr.t * omega0 / (2 * np.pi), tr.v_rho / vk, vr_pred / vk,
                       t_after * omega0 / (2 * np.pi)))
    case.set_row("max relative error of v_r and v_phi - v_K after transients, St 1e-4 ... 10",
                 "NSH86 / TL02 drift law", worst, worst, TOL, all_pass)
    case.note("Sub-Keplerian gas with eta = 1e-3 and constant St (mu = Omega_K(rho)/St), grain "
              "released at rho = 100 R* co-moving with the gas; rtol = 1e-8. The laws are "
              "evaluated at the grain's current rho (it drifts). Transients decay as "
              "exp(-t/t_stop); samples after max(t_stop ln(1e4 (1 + St^2)), 1 orbit), when the "
              "start offset has decayed below 1e-4 of the smallest predicted signal "
              "eta v_K/(1 + St^2), are compared. The last row adds a constant gas inflow v_r,gas = -5e-5 "
              "R*/t0; there the azimuthal law is v_phi - v_K = -eta v_K - St v_r/2 (the angular "
              "momentum balance), which reduces to -eta v_K/(1+St^2) for v_r,gas = 0. The 1 % "
              "tolerance allows for the terms of relative order eta that the linear theory neglects.")
    case.table("Drift runs", ["St", "v_r,gas", "compared after [orbits]", "rho_end [R*]",
                              "v_r/v_K", "predicted", "rel err v_r", "(v_phi-v_K)/v_K",
                              "rel err v_phi", "steps", "pass"], rows)
    fig, ax = vc.plt.subplots(figsize=(7, 4.5))
    for st, ur, orb, vr, vp, ta in curves:
        l, = ax.semilogy(orb, np.maximum(-vr, 1e-12), lw=1.3,
                         label="St=%g%s" % (st, " inflow" if ur else ""))
        ax.semilogy(orb, -vp, "k:", lw=0.8)
    ax.set(xlabel="t [orbits at 100 R*]", ylabel="-v_r / v_K",
           title="radial drift (dotted: NSH86/TL02 law)", ylim=(1e-8, 1e-2))
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 4, "Radial drift in sub-Keplerian gas", body)
