"""P3 Fig. 2: Cartesian x, y, z [R*] paths with the tau = 1 surface."""
from __future__ import annotations

import numpy as np

from .. import common as C
from .layout import selections
from .path_lines import LineStyles


def paths3d_figure(runs, fields=None, grains=None, elev=22.0, azim=-60.0, surface=True,
                   surface_phi=None, title=None, size=(6.4, 5.2), dpi=100,
                   run_labels=None, z_scale=0.45):
    """P3 Fig. 2: Cartesian x, y, z [R*] paths with the tau = 1 surface of the
    fields file revolved about the rotation axis, over ``surface_phi`` =
    (phi0, phi1) degrees (default: the half ring behind the paths as seen from
    the viewpoint, so that the surface never hides them)."""
    sels = selections(runs, grains)
    fig = C.new_figure(size, dpi)
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    tau = C.fields_tau(fields)
    ext = max(max(np.nanmax(np.abs(run.grains[i].x.values)),
                  np.nanmax(np.abs(run.grains[i].y.values)))
              for run, s in zip(runs, sels) for i in s) * 1.05
    zmax = max(np.nanmax(run.grains[i].z.values) for run, s in zip(runs, sels) for i in s) * 1.1
    zmin = min(0.0, min(np.nanmin(run.grains[i].z.values) for run, s in zip(runs, sels) for i in s))
    if surface_phi is None:
        surface_phi = (azim + 90.0, azim + 270.0)
    if surface and tau is not None:
        poly = C.tau_contour_polyline(*tau, level=1.0)
        if poly is not None:
            keep = (poly[:, 0] <= ext) & (poly[:, 1] <= zmax) & (poly[:, 1] >= zmin)
            poly = poly[keep] if keep.sum() >= 2 else None
        if poly is not None:
            rp = np.linspace(*np.radians(surface_phi), 73)
            R = poly[:, 0][None, :] * np.cos(rp)[:, None]
            Y = poly[:, 0][None, :] * np.sin(rp)[:, None]
            Zs = np.broadcast_to(poly[:, 1][None, :], R.shape)
            ax.plot_surface(R, Y, Zs, color="0.65", alpha=0.35, linewidth=0, shade=True,
                            rstride=1, cstride=max(1, len(poly) // 60), zorder=1)
            ax.plot([], [], color="0.6", lw=6, alpha=0.5, label=r"$\tau = 1$ surface")
    styles = LineStyles(runs, sels, run_labels, single="--")
    for k, (run, sel) in enumerate(zip(runs, sels)):
        for i in sel:
            g = run.grains[i]
            ax.plot(g.x.values, g.y.values, g.z.values, ls=styles.of(k, g), color="black",
                    lw=1.2, zorder=3)
            ax.scatter([g.x.values[0]], [g.y.values[0]], [g.z.values[0]], s=8, color="black",
                       zorder=4, depthshade=False)
    styles.legend_entries(ax, 1.2)
    ax.scatter([0], [0], [0], marker="*", s=40, color="black", zorder=4, label="star")
    ax.set_xlim(-ext, ext)
    ax.set_ylim(-ext, ext)
    ax.set_zlim(zmin, zmax)
    ax.set_box_aspect((1, 1, z_scale))
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel(r"$x$ [R$_*$]")
    ax.set_ylabel(r"$y$ [R$_*$]")
    ax.set_zlabel(r"$z$ [R$_*$]")
    ax.legend(loc="upper left", fontsize=7)
    ax.set_title(title if title is not None else (runs[0].title if len(runs) == 1 else ""),
                 fontsize=9)
    fig.dustflow_axes = {"main": ax, "inset": None, "panels": [ax]}
    fig.dustflow_update = None
    fig.dustflow_view = "paths3d"
    return fig
