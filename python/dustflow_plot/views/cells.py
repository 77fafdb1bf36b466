"""P3 Fig. 4: the Lagrangian cells, greyscale by V/V0, under the tau contours."""
from __future__ import annotations

import matplotlib.colors as mcolors
import matplotlib.ticker as mticker
import numpy as np
from matplotlib.collections import PolyCollection

from .. import common as C
from dustflow.files.errors import DustflowInputError, UsageError
from .layout import panel_axes, panel_size, rim_box, time_text


class CellsPanel:
    def __init__(self, ax, run, norm, tau, inset_box=None):
        self.run = run
        self.coll = PolyCollection([], cmap=C.CELL_CMAP, norm=norm, edgecolors="face",
                                   linewidths=0.2, zorder=1)
        ax.add_collection(self.coll)
        self.axes = [ax]
        self.colls = [self.coll]
        if tau is not None:
            C.draw_tau_contours(ax, *tau, legend=False, color=C.CELL_TAU_COLOUR, lw=1.2)
        if inset_box is not None:
            iax = C.add_inset(ax, *inset_box)
            c2 = PolyCollection([], cmap=C.CELL_CMAP, norm=norm, edgecolors="face",
                                linewidths=0.2, zorder=1)
            iax.add_collection(c2)
            if tau is not None:
                C.draw_tau_contours(iax, *tau, legend=False, color=C.CELL_TAU_COLOUR, lw=1.2)
            self.colls.append(c2)
            self.axes.append(iax)
        self.clock = time_text(ax, None, "lower right")

    def update(self, t):
        verts, ratio, valid = self.run.cell_geometry(t)
        for c in self.colls:
            c.set_verts(list(verts[valid]))
            c.set_array(ratio[valid])
        self.clock.set_text(C.days_text(t))


def _cells_extent(run, days):
    xs, ys, rmin, rmax = [], [], 1.0, 1.0
    for t in days:
        v, r, ok = run.cell_geometry(t)
        xs.append(v[ok][..., 0].ravel())
        ys.append(v[ok][..., 1].ravel())
        if ok.any():
            rmin = min(rmin, float(np.nanmin(r[ok])))
            rmax = max(rmax, float(np.nanmax(r[ok])))
    return xs, ys, rmin, rmax


def cells_figure(run, days, fields=None, inset=None, xlim=None, ylim=None, vmin=None, vmax=None,
                 ncols=None, size=None, dpi=100, title=None, extent_days=None):
    """P3 Fig. 4: the Lagrangian cells at the given days, greyscale by V/V0 on a
    log scale from black (vmin: default 1, the initial volume; compressed cells,
    V/V0 < vmin, are blue) to light grey (vmax: default the largest V/V0, at
    least 10 vmin), under orange tau = 0.1 (dashed) and 1 (solid) contours.
    Needs the run's cell table (run.cells).
    extent_days: the days whose cells set the automatic limits and V/V0 range
    (default: ``days``; the animation passes all its frame times)."""
    run.require_cells()
    days = list(days)
    if not days:
        raise UsageError("cells needs at least one day (--days)")
    xs, ys, _, rmax = _cells_extent(run, days if extent_days is None else extent_days)
    if not any(len(x) for x in xs):
        raise DustflowInputError(run.path, "no Lagrangian cell is alive at the requested days "
                                           f"({', '.join(f'{d:g}' for d in days)})")
    axl, ayl = C.auto_limits(xs, ys)
    xlim, ylim = xlim or axl, ylim or ayl
    # black at V/V0 = 1 (the paper's initial "black zone"); compressed cells (V/V0 < vmin)
    # take the colour map's blue "under" colour, so they cannot pass for the tau contours
    lo = vmin or 1.0
    norm = mcolors.LogNorm(lo, vmax or max(rmax, 10.0 * lo), clip=False)
    tau = C.fields_tau(fields)
    fig = C.new_figure(panel_size(len(days), ncols, size), dpi)
    axs = panel_axes(fig, len(days), ncols)
    box = None
    if inset:
        if inset == "auto":
            v0, _, ok0 = run.cell_geometry(days[0])
            pts = v0[ok0].reshape(-1, 2)
            box = rim_box(pts[:, 0], pts[:, 1], xlim, ylim)
        else:
            box = inset
    panels = []
    for a, t in zip(axs, days):
        p = CellsPanel(a, run, norm, tau, inset_box=box)
        p.update(t)
        a.set_xlim(*xlim)
        a.set_ylim(*ylim)
        if len(p.axes) > 1:
            p.axes[1].set_xlim(*box[0])
            p.axes[1].set_ylim(*box[1])
        panels.append(p)
    cb = fig.colorbar(panels[0].coll, ax=axs, shrink=0.8, pad=0.01, extend="both", aspect=30)
    cb.set_label(r"cell volume $V/V_0$")
    cb.ax.yaxis.set_major_locator(mticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    cb.ax.yaxis.set_major_formatter(mticker.FuncFormatter(lambda v, _: f"{v:g}"))
    cb.ax.yaxis.set_minor_formatter(mticker.NullFormatter())
    fig.suptitle(C.wrap_title(fig, title if title is not None else run.title, 9, 0.9), fontsize=9)
    fig.dustflow_axes = {"main": axs[0], "inset": panels[0].axes[1] if box else None, "panels": axs}
    fig.dustflow_update = panels[0].update if len(panels) == 1 else None
    fig.dustflow_view = "cells"
    return fig
