"""P3 Figs. 7-13: grains over contours of log10 gas density [kg m-3] of the MHD series."""
from __future__ import annotations

import math

import matplotlib.colors as mcolors
import numpy as np
from matplotlib.collections import LineCollection

from .. import common as C
from dustflow.files.errors import DustflowInputError
from .layout import panel_axes, panel_size, time_text


def _label_spots(ax, cs, where=0.78):
    """One label position per contour level, on the part of the contour inside
    the axes' view, near ``where`` across it (so the labels stay visible)."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    xt = x0 + where * (x1 - x0)
    spots = []
    for segs in cs.allsegs:
        best = None
        for seg in segs:
            inside = seg[(seg[:, 0] > x0 + 0.03 * (x1 - x0)) & (seg[:, 0] < x1 - 0.03 * (x1 - x0)) &
                         (seg[:, 1] > y0 + 0.03 * (y1 - y0)) & (seg[:, 1] < y1 - 0.03 * (y1 - y0))]
            if len(inside):
                k = np.argmin(np.abs(inside[:, 0] - xt))
                d = abs(inside[k, 0] - xt)
                if best is None or d < best[0]:
                    best = (d, tuple(inside[k]))
        if best is not None:
            spots.append(best[1])
    return spots


class SnapshotPanel:
    def __init__(self, ax, run, sel, mhd, tail, levels, fields_tau, density_map, dnorm, cmap):
        self.ax, self.run, self.sel, self.mhd = ax, run, sel, mhd
        self.tail, self.levels, self.fields_tau = tail, levels, fields_tau
        self.density_map, self.dnorm, self.cmap = density_map, dnorm, cmap
        self.tails = LineCollection([], colors="0.55", linewidths=0.6, zorder=3)
        ax.add_collection(self.tails)
        (self.dots,) = ax.plot([], [], "o", ms=2.6, color="black", zorder=4, ls="none")
        self.dynamic = []
        self.static_tau = mhd.tau is None and fields_tau is not None
        if self.static_tau:
            C.draw_tau_contours(ax, *fields_tau, legend=False, all_dashed=True)
        self.clock = time_text(ax, None, "upper right")
        self.mesh = None

    def update(self, t):
        for a in self.dynamic:
            a.remove()
        self.dynamic = []
        logd, tau = self.mhd.at(t)
        if self.density_map:
            if self.mesh is not None:
                self.mesh.remove()
            x, z = self.mhd.X, self.mhd.Z
            if self.mhd.cylindrical:
                x, z = x[0], z[:, 0]
            self.mesh = C.smooth_map(self.ax, x, z, logd, self.cmap, self.dnorm)
        if np.isfinite(logd).any():
            cs = self.ax.contour(self.mhd.X, self.mhd.Z, logd, levels=self.levels, colors="black",
                                 linewidths=0.7, linestyles="solid", zorder=2)
            spots = _label_spots(self.ax, cs)
            lab = (self.ax.clabel(cs, fmt="%d", fontsize=6, inline=True, manual=spots)
                   if spots else [])
            self.dynamic += list(cs.collections) + list(lab)
        if tau is not None and np.isfinite(tau).any():
            for lev in (0.1, 1.0):
                if np.nanmin(tau) < lev < np.nanmax(tau):
                    cs = self.ax.contour(self.mhd.X, self.mhd.Z, tau, levels=[lev], colors="black",
                                         linewidths=0.9, linestyles="--", zorder=2)
                    self.dynamic += list(cs.collections)
        segs, px, pz = [], [], []
        for i in self.sel:
            g = self.run.grains[i]
            tt = g.time.values
            if tt.size == 0 or t < tt[0] - 1e-9 or t > tt[-1] + 1e-9:
                continue
            m = (tt >= t - self.tail) & (tt <= t)
            r = np.concatenate([[np.interp(max(t - self.tail, tt[0]), tt, g.rho.values)],
                                g.rho.values[m], [np.interp(t, tt, g.rho.values)]])
            z = np.concatenate([[np.interp(max(t - self.tail, tt[0]), tt, g.z.values)],
                                g.z.values[m], [np.interp(t, tt, g.z.values)]])
            segs.append(np.column_stack([r, z]))
            px.append(r[-1])
            pz.append(z[-1])
        self.tails.set_segments(segs)
        self.dots.set_data(px, pz)
        self.clock.set_text(C.days_text(t))


def snapshots_figure(run, mhd, days, tail=7.4, fields=None, grains=None, density_map=False,
                     levels=None, xlim=None, ylim=None, ncols=None, size=None, dpi=100,
                     cmap=C.DEFAULT_CMAP, title=None):
    """P3 Figs. 7-13: grain positions at the given days, each with a grey tail
    over the previous ``tail`` days, over solid contours of log10 gas density
    [kg m-3] (labelled with the exponent) from the MHD series ``mhd`` (open_mhd),
    and dashed eps = e^-0.1, e^-1 (tau = 0.1, 1) surfaces from the series' tau,
    or else from the fields file.  density_map adds a colour map of log10 rho."""
    if mhd is None:
        raise DustflowInputError(run.path, "snapshots needs the MHD series: pass "
                                           "--mhd SERIES.nc (layout in docs/plotting.md)")
    days = list(days)
    sel = run.select(grains)
    allv = np.concatenate([mhd.at(t)[0].ravel() for t in days])
    allv = allv[np.isfinite(allv)]
    if allv.size == 0:
        raise DustflowInputError(mhd.path, "gas density has no positive finite value")
    lo, hi = math.floor(allv.min()), math.ceil(allv.max())
    if levels is None:
        step = max(1, int(math.ceil((hi - lo) / 8)))
        levels = list(range(lo, hi + 1, step)) if hi > lo else [lo]
    dnorm = mcolors.Normalize(allv.min(), allv.max())
    if xlim is None or ylim is None:
        axl, ayl = C.auto_limits([run.grains[i].rho.values for i in sel],
                                 [run.grains[i].z.values for i in sel], pad=0.15,
                                 min_span=(0.4, 0.2))
        xlim, ylim = xlim or axl, ylim or ayl
    fig = C.new_figure(panel_size(len(days), ncols, size), dpi)
    axs = panel_axes(fig, len(days), ncols)
    panels = []
    for a, t in zip(axs, days):
        a.set_xlim(*xlim)
        a.set_ylim(*ylim)
        p = SnapshotPanel(a, run, sel, mhd, tail, levels, C.fields_tau(fields), density_map,
                          dnorm, cmap)
        p.update(t)
        panels.append(p)
    if density_map:
        cb = fig.colorbar(panels[0].mesh, ax=axs, shrink=0.9, pad=0.01)
        cb.set_label(r"$\log_{10}\,\rho_{\rm gas}$ [kg m$^{-3}$]")
    fig.suptitle(C.wrap_title(fig, (title if title is not None else run.title) +
                              r"   (contours: $\log_{10}\,\rho_{\rm gas}$ [kg m$^{-3}$])", 9, 0.9),
                 fontsize=9)
    fig.dustflow_axes = {"main": axs[0], "inset": None, "panels": axs}
    fig.dustflow_update = panels[0].update if len(panels) == 1 else None
    fig.dustflow_view = "snapshots"
    # the tau field (rho, z [R*], tau) of the static tau surfaces, None when not drawn
    fig.dustflow_tau = panels[0].fields_tau if panels[0].static_tau else None
    return fig
