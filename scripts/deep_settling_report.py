#!/usr/bin/env python3
"""Stiff deep-disc settling against the terminal-velocity solution (docs/fates.md "Stiff deep-disc
settling"; the analytic law of validation/03_stratified_settling).

In the Herbig Ae disc (P3 eq. 1) the gas density at fixed ϱ is Gaussian in z,
D ∝ exp(-u) with u = z²/2H², 2H² = R_in² (ϱ/R_in)^(2m) / h0, and the drag rate μ ∝ D (P3 eq. 9;
T^½ is constant to 10⁻³ in these layers). In the terminal limit ż = -Ω² z/μ, so
    E1(u(t)) = E1(u0) + 2 St0 Ω t,    St0 = Ω/μ at the midplane,
with St0 taken from the first sample's local Stokes number, St0 = St(z0) e^(-u0). Per grain the
script compares the time to settle from z0 to z0/2 (u0 → u0/4), interpolated between samples,
with (E1(u0/4) - E1(u0)) / (2 St0 Ω); for grains that do not get there it compares z(t_end).
It prints one CSV row per grain radius and a summary of the steps (n_bdf_steps/n_steps,
n_method_switches).
    /usr/bin/python3 scripts/deep_settling_report.py outputs/herbig_ae_deep_settling.nc
"""
import re
import sys

import numpy as np
import xarray as xr
from scipy.special import exp1


def disc_parameters(config_text):
    """(R_in [R*], m, h0) from the effective configuration stored in the file."""
    disc = config_text.split("[disc]", 1)[1].split("\n[", 1)[0]
    get = lambda k: float(re.search(rf"^{k} = (\S+)", disc, re.M).group(1))
    return get("r_in_rstar"), get("m"), get("h0")


def grains(ds):
    """Per grain: radius [um], the samples (t [d], ϱ, z [R*], St) and the counters."""
    ends = np.cumsum(ds.rowSize.values)
    starts = ends - ds.rowSize.values
    t, rho, z, st = (ds[v].values for v in ("time", "rho", "z", "stokes"))
    for i, (a, b) in enumerate(zip(starts, ends)):
        yield (float(ds.grain_radius.values[i]), t[a:b], rho[a:b], z[a:b], st[a:b])


def settle(t, rho, z, st, r_in, m, h0, t0_d):
    """(measured, predicted) time to z0/2 [d], or (nan, nan) and the z(t_end)/z0 pair."""
    u = z**2 * h0 / (r_in**2 * (rho / r_in) ** (2 * m))
    st0 = st[0] * np.exp(-u[0])
    omega = rho[0] ** -1.5 / t0_d                      # Ω_K [rad/d] (G M* = 1 in R*, t0)
    rate = 2.0 * st0 * omega                           # d E1(u)/dt [1/d]
    t_pred = (exp1(u[0] / 4.0) - exp1(u[0])) / rate
    below = np.nonzero(np.abs(z) <= 0.5 * z[0])[0]
    if below.size:
        k = below[0]
        f = (0.5 * z[0] - z[k - 1]) / (z[k] - z[k - 1])
        return t[k - 1] + f * (t[k] - t[k - 1]), t_pred, st[0], None
    e1_end = exp1(u[0]) + rate * t[-1]
    lo, hi = 1e-12, u[0]                               # E1 decreasing: bisect u_pred(t_end)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if exp1(mid) > e1_end else (lo, mid)
    z_pred = z[0] * np.sqrt(0.5 * (lo + hi) / u[0])
    return np.nan, t_pred, st[0], (z[-1] / z[0], z_pred / z[0])


def main(path):
    ds = xr.open_dataset(path, decode_times=False)
    r_in, m, h0 = disc_parameters(ds.attrs["dustflow_config"])
    t0_d = ds.attrs["time_unit_s"] / 86400.0
    rows = {}
    for a, t, rho, z, st in grains(ds):
        rows.setdefault(a, []).append(settle(t, rho, z, st, r_in, m, h0, t0_d))
    print("grain_radius_um,n,n_settled_to_half,median_t_half_d,max_rel_err_t_half,"
          "max_abs_err_z_end_over_z0,max_start_stokes")
    for a in sorted(rows):
        r = rows[a]
        meas = np.array([x[0] for x in r])
        pred = np.array([x[1] for x in r])
        ok = np.isfinite(meas)
        rel = np.abs(meas[ok] / pred[ok] - 1.0)
        zend = [abs(x[3][0] - x[3][1]) for x in r if x[3] is not None]
        print(f"{a:.4g},{len(r)},{ok.sum()},{np.median(meas[ok]) if ok.any() else np.nan:.4g},"
              f"{rel.max() if rel.size else np.nan:.3g},{max(zend) if zend else np.nan:.3g},"
              f"{max(x[2] for x in r):.3g}")
    steps, bdf = int(ds.n_steps.sum()), int(ds.n_bdf_steps.sum())
    print(f"# steps {steps}, with BDF {bdf} ({100.0 * bdf / steps:.1f} %), method switches "
          f"{int(ds.n_method_switches.sum())} (grains with any: "
          f"{int((ds.n_method_switches > 0).sum())} of {ds.sizes['trajectory']})")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: deep_settling_report.py RUN.nc")
    sys.exit(main(sys.argv[1]))
