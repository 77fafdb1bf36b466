"""Exact damped oscillator z'' = -W^2 z - mu z', z(0) = z0, z'(0) = 0 (validation case 2)."""
import numpy as np


def exact(t, omega, mu, z0):
    """(z, z') at times t. lambda_{1,2} = (-mu +- sqrt(mu^2 - 4 W^2))/2, lambda_1 lambda_2 = W^2."""
    t = np.asarray(t, float)
    disc = mu * mu - 4.0 * omega * omega
    if disc == 0.0:  # critical damping: double root lambda = -mu/2
        lam = -0.5 * mu
        e = np.exp(lam * t)
        return z0 * (1.0 - lam * t) * e, -z0 * lam * lam * t * e
    s = np.sqrt(complex(disc))
    lam2 = 0.5 * (-mu - s)           # no cancellation for disc > 0
    lam1 = omega * omega / lam2      # the slow root, from lambda_1 lambda_2 = W^2
    e1, e2 = np.exp(lam1 * t), np.exp(lam2 * t)
    z = z0 * (lam2 * e1 - lam1 * e2) / (lam2 - lam1)
    v = z0 * lam1 * lam2 * (e1 - e2) / (lam2 - lam1)
    return z.real, v.real


def slow_rate(omega, mu):
    """|Re lambda| of the slowest mode."""
    disc = mu * mu - 4.0 * omega * omega
    if disc <= 0.0:
        return 0.5 * mu
    return omega * omega / (0.5 * (mu + np.sqrt(disc)))


def run_one(args, vc, toml, stokes, rtol=None, name=None, samples=400, atol=None):
    """Runs the oscillator at this St (and rtol) and returns a dict of results."""
    cfg = vc.load_toml(toml)
    omega = cfg["analytic"]["omega_per_t0"]
    rtol = cfg["integrator"]["rtol"] if rtol is None else rtol
    atol = cfg["integrator"]["atol"] if atol is None else atol
    mu = omega / stokes
    t_end = max(5.0 / slow_rate(omega, mu), 3.0 * 2.0 * np.pi / omega)
    t0 = vc.time_unit_s(args, toml)
    out = vc.run_dustflow(args, toml, name or "st_%g" % stokes, [
        "analytic.stokes=%r" % stokes, "integrator.rtol=%r" % rtol, "integrator.atol=%r" % atol,
        "integrator.t_end_days=%r" % vc.days(t0, t_end),
        "output.cadence_days=%r" % vc.days(t0, t_end / samples)])
    run = vc.Run(out)
    tr = run.trajectories[0]
    mu_file = omega / run.config["analytic"]["stokes"]
    z0 = tr.z[0]
    z_ex, v_ex = exact(tr.t, omega, mu_file, z0)
    err_z = np.max(np.abs(tr.z - z_ex))
    weight = rtol * abs(z0) + atol * tr.rho[0]
    return {"stokes": stokes, "mu": mu_file, "t_end": t_end, "t": tr.t, "z": tr.z, "z_ex": z_ex,
            "v_z": tr.v_z, "v_ex": v_ex, "z0": z0, "err_z": err_z, "rel_err_z": err_z / abs(z0),
            "err_over_weight": err_z / weight, "steps": tr.n_steps, "status": tr.status_name,
            "methods": sorted(set(int(m) for m in tr.method)), "switches": tr.n_method_switches,
            "rtol": rtol, "rhs": tr.n_rhs_evals}
