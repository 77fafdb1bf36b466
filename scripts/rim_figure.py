#!/usr/bin/python3
"""The converged inner rim of a grain-mixture field of `dustflow radfield` (docs/radiation_field.md
"Grain mixtures and the sublimation rim"): one panel per species with its temperature [K], its
sublimation front (where half of D of P3 eq. 1 is present: species_dust / D = 1/2, D from the
file's recorded [disc]; files without it: species_presence = 1/2) and the tau = 0.1 and tau = 1
surfaces of the mixture, and a last panel with f_theta and the same surfaces; axes rho and z in
units of R_in.

  /usr/bin/python3 scripts/rim_figure.py FIELD.nc -o rim.png [--rho 0.9,1.6] [--z 0,0.2]

Exit 2 with a message for a file that is not a mixture field or an existing output.
"""
import argparse
import os
import sys

import numpy as np


def fail(msg):
    print(f"rim_figure: error: {msg}", file=sys.stderr)
    sys.exit(2)


def pair(text):
    try:
        a, b = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected LO,HI, got '{text}'")
    if not (np.isfinite(a) and np.isfinite(b) and b > a):
        raise argparse.ArgumentTypeError(f"expected finite LO < HI, got '{text}'")
    return a, b


def read_field(path):
    """r [R_in], theta [rad] and the (species, r, theta) arrays of a mixture field."""
    import netCDF4
    try:
        ds = netCDF4.Dataset(path)
    except OSError as e:
        fail(f"{path}: cannot be read as netCDF ({e})")
    with ds:
        need = ["r", "theta", "tau", "f_theta", "species_temperature", "species_presence"]
        missing = [v for v in need if v not in ds.variables]
        if missing:
            fail(f"{path}: not a grain-mixture field of dustflow radfield (missing "
                 f"{', '.join(missing)})")
        r = np.asarray(ds["r"][:], float)
        th = np.asarray(ds["theta"][:], float)

        def rt(name):  # as (..., r, theta)
            v = ds[name]
            a = np.asarray(v[:], float)
            dims = v.dimensions
            if dims[-2:] == ("theta", "r"):
                a = np.swapaxes(a, -1, -2)
            return a
        labels = getattr(ds, "species_labels", "").split()
        config = getattr(ds, "dustflow_config", "")
        radius = np.asarray(ds["species_radius_um"][:], float)
        t = rt("species_temperature")
        if len(labels) != t.shape[0]:
            labels = [f"species {k}" for k in range(t.shape[0])]
        presence = rt("species_presence")
        disc = recorded_disc(config)
        if disc is not None and "species_dust" in ds.variables:
            rr, tt = np.meshgrid(r, th, indexing="ij")
            x, zeta = rr * np.sin(tt), rr * np.cos(tt)  # ϱ, z in R_in
            d = x ** -disc["p"] * np.exp(-disc["h0"] * zeta ** 2 * x ** (-2.0 * disc["m"]))
            with np.errstate(invalid="ignore", divide="ignore"):
                presence = np.where(d > 0, rt("species_dust") / np.where(d > 0, d, 1.0), 0.0)
        return dict(r=r, theta=th, tau=rt("tau"), f_theta=rt("f_theta"), temperature=t,
                    presence=presence, labels=labels, radius=radius)


def recorded_disc(config):
    """p, m, h0 of P3 eq. 1 from the effective configuration the file records (None if absent)."""
    try:
        import tomllib
        disc = tomllib.loads(config).get("disc", {})
        return {k: float(disc[k]) for k in ("p", "m", "h0")}
    except Exception:
        return None


def draw(field, out, rho_lim, z_lim):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rr, tt = np.meshgrid(field["r"], field["theta"], indexing="ij")
    rho, z = rr * np.sin(tt), rr * np.cos(tt)
    import warnings
    warnings.filterwarnings("ignore", message=".*not monotonically.*")  # (ϱ, z) of an (r, θ) grid
    ns = field["temperature"].shape[0]
    fig, axes = plt.subplots(1, ns + 1, figsize=(4.2 * (ns + 1), 3.6), sharey=True,
                             constrained_layout=True)

    def surfaces(ax):
        cs = ax.contour(rho, z, field["tau"], levels=[0.1, 1.0], colors=["w", "k"],
                        linestyles=["--", "-"], linewidths=1.0)
        ax.clabel(cs, fmt={0.1: "τ=0.1", 1.0: "τ=1"}, fontsize=7)
        ax.set_xlim(*rho_lim)
        ax.set_ylim(*z_lim)
        ax.set_xlabel("ϱ / R_in")

    for s in range(ns):
        ax = axes[s]
        m = ax.pcolormesh(rho, z, field["temperature"][s], shading="auto", cmap="inferno",
                          vmin=500.0, vmax=2500.0)
        ax.contour(rho, z, field["presence"][s], levels=[0.5], colors="c", linewidths=1.5)
        surfaces(ax)
        ax.set_title(f"{field['labels'][s]} ({field['radius'][s]:g} μm): T [K], its dust edge (cyan)")
        fig.colorbar(m, ax=ax, shrink=0.85)
    ax = axes[-1]
    lim = np.nanmax(np.abs(field["f_theta"]))
    m = ax.pcolormesh(rho, z, field["f_theta"], shading="auto", cmap="RdBu_r", vmin=-lim, vmax=lim)
    surfaces(ax)
    ax.set_title("f_θ (grey grain)")
    fig.colorbar(m, ax=ax, shrink=0.85)
    axes[0].set_ylabel("z / R_in")
    fig.savefig(out, dpi=150)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="rim_figure", description=__doc__.split("\n\n")[0])
    ap.add_argument("field", metavar="FIELD.nc")
    ap.add_argument("-o", "--output", required=True, metavar="OUT.png")
    ap.add_argument("--rho", type=pair, default=(0.9, 1.6), metavar="LO,HI",
                    help="rho range [R_in] (default 0.9,1.6)")
    ap.add_argument("--z", type=pair, default=(0.0, 0.2), metavar="LO,HI",
                    help="z range [R_in] (default 0,0.2)")
    ap.add_argument("--force", action="store_true", help="replace an existing output")
    a = ap.parse_args(argv)
    if os.path.abspath(a.output) == os.path.abspath(a.field):
        fail(f"{a.output}: is the input field")
    if os.path.exists(a.output) and not a.force:
        fail(f"{a.output}: exists; use --force to replace it")
    draw(read_field(a.field), a.output, a.rho, a.z)
    return 0


if __name__ == "__main__":
    sys.exit(main())
