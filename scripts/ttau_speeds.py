#!/usr/bin/python3
"""The two competing speeds at the T Tau inner edge (P3 §3.3; docs/ttau.md):
the gas inflow speed -v_ϱ, which Epstein drag imposes on a grain of St << 1, and the
radiation-pressure terminal speed β_ϱ/(r² μ) (P3 eqs. 9-10; β includes e^-τ), along the
τ = 1 surface of the synthetic wind at t = 0 (z/ϱ ≈ 0.13, where P3 places the stopping) and
along the inflow layer z/ϱ = 0.1 inside the disc (where the grains of the inner-edge inputs drift
in), for the grain of inputs/ttau_inner_edge_stellar.toml
(a = 2 μm, ρ = 1000 kg m^-3).

Runs dustflow (make-wind, mhd-info --to-netcdf, fields) in a temporary folder, so it also goes
through the netCDF series path. Usage (from anywhere; Debian python):
    /usr/bin/python3 scripts/ttau_speeds.py [--dustflow build/dustflow] [-o docs/img/ttau_speeds.png]
"""
import argparse
import os
import subprocess
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import netCDF4  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INPUT = os.path.join(ROOT, "inputs", "ttau_inner_edge_stellar.toml")
R_THICK = 6.38  # R_in^thick [R*] (P3 Table 1)


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def gas_v_rho(nc_path, rho, z):
    """Gas v_ϱ = v_r sinθ + v_θ cosθ [v0] of snapshot 0, bilinear in (r, θ) between cell centres
    as MhdWindEnvironment samples it (docs/ttau_wind.md "Environment")."""
    with netCDF4.Dataset(nc_path) as d:
        r_c = 0.5 * (d["x1_left"][:] + d["x1_right"][:])
        t_c = 0.5 * (d["x2_left"][:] + d["x2_right"][:])
        v_r = d["vx1"][0, 0].astype(float)
        v_t = d["vx2"][0, 0].astype(float)
    tt, _ = np.meshgrid(t_c, r_c, indexing="ij")
    v = v_r * np.sin(tt) + v_t * np.cos(tt)  # node values [j_θ, i_r]
    r, th = np.hypot(rho, z), np.arctan2(rho, z)
    i = np.clip(np.searchsorted(r_c, r) - 1, 0, len(r_c) - 2)
    j = np.clip(np.searchsorted(t_c, th) - 1, 0, len(t_c) - 2)
    wr = np.clip((r - r_c[i]) / (r_c[i + 1] - r_c[i]), 0, 1)
    wt = np.clip((th - t_c[j]) / (t_c[j + 1] - t_c[j]), 0, 1)
    return ((1 - wr) * (1 - wt) * v[j, i] + wr * (1 - wt) * v[j, i + 1] +
            (1 - wr) * wt * v[j + 1, i] + wr * wt * v[j + 1, i + 1])


def surface(z, tau_col, level):
    """Height of the τ = level surface in one column (τ falls with height): the highest
    crossing, linear in ln τ; NaN if the column never reaches the level."""
    ok = np.isfinite(tau_col) & (tau_col > 0)
    zc, tc = z[ok], tau_col[ok]
    above = np.nonzero(tc >= level)[0]
    if len(above) == 0 or above[-1] == len(tc) - 1:
        return np.nan
    k = above[-1]
    a, b = np.log(tc[k]), np.log(tc[k + 1])
    return zc[k] + (np.log(level) - a) / (b - a) * (zc[k + 1] - zc[k])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dustflow", default=os.path.join(ROOT, "build", "dustflow"))
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "docs", "img", "ttau_speeds.png"))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        wind, nc, fields = (os.path.join(tmp, n) for n in ("wind", "wind.nc", "fields.nc"))
        run([args.dustflow, "make-wind", INPUT, "-o", wind, "-q", "--set", "wind.duration_days=0.3"])
        run([args.dustflow, "mhd-info", wind, "--to-netcdf", nc])
        run([args.dustflow, "fields", INPUT, "-o", fields, "--set", f'mhd.directory="{nc}"',
             "--set", "integrator.t_end_days=0.2", "--set", "fields.rho_min_rstar=5.5",
             "--set", "fields.rho_max_rstar=9", "--set", "fields.n_rho=71",
             "--set", "fields.z_min_rstar=0", "--set", "fields.z_max_rstar=1.8",
             "--set", "fields.n_z=721"])
        with netCDF4.Dataset(fields) as d:
            rho, z = d["rho"][:].astype(float), d["z"][:].astype(float)
            tau, mu = d["tau"][:].astype(float), d["mu"][:].astype(float)
            beta_rho = d["beta_rho"][:].astype(float)
        # v0 = sqrt(GM*/R*) for M* = 0.5 Msun, R* = 2 Rsun (P3 Table 1) [m/s]
        v0 = np.sqrt(6.6743e-11 * 0.5 * 1.98847e30 / (2 * 6.957e8))
        curves = {}
        for name in ("tau=1", "z/rho=0.1"):
            if name == "tau=1":
                zs = np.array([surface(z, tau[:, i], 1.0) for i in range(len(rho))])
            else:
                zs = 0.1 * rho
            ok = np.isfinite(zs)
            rr, zz = rho[ok], zs[ok]
            # β_ϱ, μ, τ linear in z between the fields rows (Δz = 0.0025 R*); gas v_ϱ there
            ir = np.nonzero(ok)[0]
            iz = np.clip(np.searchsorted(z, zz), 1, len(z) - 1)
            w = (zz - z[iz - 1]) / (z[iz] - z[iz - 1])

            def at(f):
                return (1 - w) * f[iz - 1, ir] + w * f[iz, ir]
            v_rad = at(beta_rho) / ((rr ** 2 + zz ** 2) * at(mu)) * v0
            v_gas = -gas_v_rho(nc, rr, zz) * v0  # inflow speed (> 0 inward)
            curves[name] = (rr, zz, v_gas, v_rad, at(tau))
    fig, ax = plt.subplots(figsize=(5.6, 3.6), dpi=110)
    labels = {"tau=1": r"$\tau = 1$ surface", "z/rho=0.1": r"inflow layer $z/\varrho = 0.1$"}
    for name, style in (("tau=1", "-"), ("z/rho=0.1", "--")):
        rr, zz, v_gas, v_rad, _ = curves[name]
        ax.plot(rr, np.where(v_gas > 0, v_gas, np.nan), "C0" + style,
                label=r"gas inflow $-v_\varrho$, " + labels[name])
        ax.plot(rr, np.where(v_rad > 1e-3, v_rad, np.nan), "C3" + style,
                label=r"radiation $\beta_\varrho/(r^2\mu)$, " + labels[name])
    ax.axvline(R_THICK, color="0.5", lw=0.8)
    ax.text(R_THICK + 0.03, 0.97, r"$R_{in}^{thick}$", transform=ax.get_xaxis_transform(),
            va="top", fontsize=8, color="0.4")
    ax.set_yscale("log")
    ax.set_ylim(1e-1, 1e4)
    ax.set_xlabel(r"$\varrho$ [R$_*$] along the surface")
    ax.set_ylabel(r"speed [m s$^{-1}$]")
    ax.set_title(r"T Tau inner edge, $a$ = 2 $\mu$m, $\rho_d$ = 1000 kg m$^{-3}$, $t$ = 0",
                 fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3, which="both", lw=0.4)
    fig.tight_layout()
    os.makedirs(os.path.dirname(args.output), exist_ok=True)
    fig.savefig(args.output, dpi=110)
    print(f"wrote {args.output} ({os.path.getsize(args.output) / 1024:.0f} kB)")
    for name in curves:
        rr, zz, v_gas, v_rad, tt = curves[name]
        for target in (6.0, 6.5, 7.0, 8.0):
            k = int(np.argmin(abs(rr - target)))
            if abs(rr[k] - target) > 0.1:
                continue
            print(f"{name}: rho = {rr[k]:.2f} R*, z/rho = {zz[k] / rr[k]:.3f}, tau = {tt[k]:.3g}: "
                  f"gas inflow {v_gas[k]:.0f} m/s, radiation terminal {v_rad[k]:.3g} m/s")

if __name__ == "__main__":
    main()
