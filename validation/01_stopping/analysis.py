"""Validation case 1: stopping in uniform gas, gravity off, mu = 1e-2 ... 1e6."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import vcommon as vc  # noqa: E402

MUS = [1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6]
C = 20.0  # tolerance factor: |error| <= C (rtol |y| + atol_y)


def exact(t, mu, v0, u):
    e = np.exp(-mu * t)
    v = v0 * e + u * (1.0 - e)
    dx = u * t + (v0 - u) * (-np.expm1(-mu * t)) / mu
    return v, dx


def body(case):
    args = case.args
    toml = vc.case_toml(args)
    cfg = vc.load_toml(toml)
    rtol, atol = cfg["integrator"]["rtol"], cfg["integrator"]["atol"]
    t0 = vc.time_unit_s(args, toml)
    rows, worst, all_pass = [], 0.0, True
    curves = []
    for mu in MUS:
        t_end = 12.0 / mu
        out = vc.run_dustflow(args, toml, "mu_%g" % mu, [
            "analytic.mu_per_t0=%r" % mu,
            "integrator.t_end_days=%r" % vc.days(t0, t_end),
            "output.cadence_days=%r" % vc.days(t0, t_end / 300.0)])
        run = vc.Run(out)
        tr = run.trajectories[0]
        rho0 = tr.rho[0]
        v0h = 1.0 / np.sqrt(rho0)              # "keplerian" start: azimuthal speed rho^-1/2
        u = run.config["analytic"]["gas_velocity_rstar_per_t0"]
        uz = u[2]
        t = tr.t
        # Horizontal motion in Cartesian coordinates: straight line along +y from (rho0, 0).
        x, y = tr.rho * np.cos(tr.phi), tr.rho * np.sin(tr.phi)
        vx = tr.v_rho * np.cos(tr.phi) - tr.rho * tr.omega * np.sin(tr.phi)
        vy = tr.v_rho * np.sin(tr.phi) + tr.rho * tr.omega * np.cos(tr.phi)
        vh_ex, dh_ex = exact(t, mu, v0h, 0.0)
        vz_ex, dz_ex = exact(t, mu, 0.0, uz)
        # Integrator error weights (atol is relative to the start scales rho0, v_K(rho0)).
        w_pos_h = rtol * np.max(np.hypot(x, y)) + atol * rho0
        w_pos_z = rtol * np.max(np.abs(tr.z)) + atol * rho0
        w_vel_h = rtol * v0h + atol * v0h
        w_vel_z = rtol * abs(uz) + atol * v0h
        err = {
            "v_h": np.max(np.hypot(vx, vy - vh_ex)) / w_vel_h,
            "dx_h": np.max(np.hypot(x - rho0, y - dh_ex)) / w_pos_h,
            "v_z": np.max(np.abs(tr.v_z - vz_ex)) / w_vel_z,
            "dx_z": np.max(np.abs(tr.z - dz_ex)) / w_pos_z,
        }
        rel = {
            "v_h": np.max(np.hypot(vx, vy - vh_ex)) / v0h,
            "v_z": np.max(np.abs(tr.v_z - vz_ex)) / abs(uz),
            "dx_h": np.max(np.hypot(x - rho0, y - dh_ex)) / np.max(np.hypot(x, y)),
            "dx_z": np.max(np.abs(tr.z - dz_ex)) / np.max(np.abs(tr.z)),
        }
        ok = tr.status_name == "reached_t_end" and max(err.values()) <= C
        all_pass &= ok
        worst = max(worst, max(err.values()))
        methods = sorted(set(int(m) for m in tr.method))
        rows.append([mu, 1.0 / (mu * rho0 ** 1.5), "/".join("adams bdf".split()[m] for m in methods),
                     tr.n_steps, rel["v_h"], rel["v_z"], rel["dx_h"], rel["dx_z"],
                     max(err.values()), ok])
        curves.append((mu, t * mu, tr.v_z / uz, vz_ex / uz, np.hypot(vx, vy) / v0h, vh_ex / v0h))
    case.set_row("max error / (rtol|y| + atol) over v, dx; 9 mu values",
                 "0 (exact solution)", worst, worst, C, all_pass)
    case.note("Uniform gas, gravity off. Horizontal: v0 = v_K(100 R*) = 0.1 R*/t0, u = 0 "
              "(a straight line in Cartesian coordinates, through the curvilinear terms); "
              "vertical: v0 = 0, u = 0.05 R*/t0. Each run covers 12 stopping times with 300 "
              "samples. rtol = %g, atol = %g; the error of each component is measured in units "
              "of the integrator's error weight rtol|y| + atol_y and must stay below C = %g. "
              "Columns 'rel' give max |error| / scale (speed scale v0 or u, position scale "
              "max |y|). For mu >> 1 the displacement (v0 - u)/mu lies below the position "
              "resolution rtol |x| and dx checks mostly u t." % (rtol, atol, C))
    case.table("Stopping runs", ["mu [1/t0]", "St = Omega_K/mu", "method", "steps",
                                 "rel err v_h", "rel err v_z", "rel err dx_h", "rel err dx_z",
                                 "max err / weight", "pass"], rows)
    fig, ax = vc.plt.subplots(1, 2, figsize=(10, 4))
    for mu, tm, vz, vze, vh, vhe in curves:
        l, = ax[0].plot(tm, vz, lw=1.5, label="mu=%g" % mu)
        ax[0].plot(tm, vze, "k:", lw=0.8)
        ax[1].plot(tm, vh, lw=1.5, color=l.get_color())
        ax[1].plot(tm, vhe, "k:", lw=0.8)
    ax[0].set(xlabel="mu t", ylabel="v_z / u", title="vertical: v0 = 0 -> u (dotted: exact)")
    ax[1].set(xlabel="mu t", ylabel="|v_h| / v0", yscale="log",
              title="horizontal: v0 -> 0 (dotted: exact)")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 1, "Stopping in uniform gas", body)
