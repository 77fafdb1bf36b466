"""The layout shared by the views: round steps, grain selections, inset boxes and
their corners, the legend corner, the time label and the panel grids (lengths in R*)."""
from __future__ import annotations

import math

import numpy as np

from .. import common as C


def nice_step(span, n=6):
    raw = span / max(n, 1)
    if raw <= 0:
        return 1.0
    e = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if raw <= m * e:
            return m * e
    return 10 * e


def selections(runs, grains):
    return [run.select(grains) for run in runs]


def rim_box(r0, z0, xlim, ylim):
    """Inset box on the rim: around the start points when they are clustered,
    else on the innermost of them (the inner disc edge)."""
    r0, z0 = np.asarray(r0, float), np.asarray(z0, float)
    wx, wy = xlim[1] - xlim[0], ylim[1] - ylim[0]
    if np.ptp(r0) > 0.3 * wx:
        inner = r0 <= r0.min() + 0.15 * wx
        r0, z0 = r0[inner], z0[inner]
    hx = max(0.6 * np.ptp(r0), 0.06 * wx)
    hy = max(0.6 * np.ptp(z0), 0.06 * wy)
    cx, cy = 0.5 * (r0.max() + r0.min()), 0.5 * (z0.max() + z0.min())
    return (cx - hx, cx + hx), (max(cy - hy, ylim[0]), cy + hy)


def auto_inset_box(runs, sels, xlim, ylim):
    r0 = [run.grains[i].rho.values[0] for run, s in zip(runs, sels) for i in s]
    z0 = [run.grains[i].z.values[0] for run, s in zip(runs, sels) for i in s]
    return rim_box(r0, z0, xlim, ylim)


CORNERS = {(0.02, 0.03): "lower left", (0.58, 0.03): "lower right",
           (0.02, 0.56): "upper left", (0.58, 0.56): "upper right"}


def _corner_counts(runs, sels, xlim, ylim):
    pts = [np.column_stack([run.grains[i].rho.values, run.grains[i].z.values])
           for run, s in zip(runs, sels) for i in s]
    pts = np.concatenate(pts) if pts else np.zeros((0, 2))
    u = (pts[:, 0] - xlim[0]) / (xlim[1] - xlim[0])
    v = (pts[:, 1] - ylim[0]) / (ylim[1] - ylim[0])
    return {c: int(((u > c[0]) & (u < c[0] + 0.40) & (v > c[1]) & (v < c[1] + 0.40)).sum())
            for c in CORNERS}


def legend_location(runs, sels, xlim, ylim, taken=()):
    counts = _corner_counts(runs, sels, xlim, ylim)
    free = [c for c in CORNERS if CORNERS[c] not in taken]
    return CORNERS[min(free, key=lambda c: (counts[c], c[1] > 0.5, c[0] > 0.5))]


def inset_location(runs, sels, xlim, ylim, box):
    """Put the inset in the corner of the axes with the fewest path points."""
    pts = [np.column_stack([run.grains[i].rho.values, run.grains[i].z.values])
           for run, s in zip(runs, sels) for i in s]
    pts = np.concatenate(pts) if pts else np.zeros((0, 2))
    u = (pts[:, 0] - xlim[0]) / (xlim[1] - xlim[0])
    v = (pts[:, 1] - ylim[0]) / (ylim[1] - ylim[0])
    bu = (np.array(box[0]) - xlim[0]) / (xlim[1] - xlim[0])
    bv = (np.array(box[1]) - ylim[0]) / (ylim[1] - ylim[0])
    best, where = None, (0.58, 0.56, 0.40, 0.40)
    for x0 in (0.02, 0.58):
        for y0 in (0.03, 0.56):
            inside = ((u > x0) & (u < x0 + 0.40) & (v > y0) & (v < y0 + 0.40)).sum()
            overlap_box = not (bu[1] < x0 or bu[0] > x0 + 0.4 or bv[1] < y0 or bv[0] > y0 + 0.4)
            score = inside + (10 * len(u) + 1) * overlap_box
            if best is None or score < best:
                best, where = score, (x0, y0, 0.40, 0.40)
    return where


def time_text(ax, t, loc="upper left"):
    x, ha = (0.03, "left") if "left" in loc else (0.97, "right")
    y, va = (0.96, "top") if "upper" in loc else (0.04, "bottom")
    return ax.text(x, y, "" if t is None else C.days_text(t), transform=ax.transAxes,
                   ha=ha, va=va, fontsize=9, zorder=6, path_effects=C.THIN_HALO)


def path_extent(runs, sels):
    xs = [run.grains[i].rho.values for run, s in zip(runs, sels) for i in s]
    ys = [run.grains[i].z.values for run, s in zip(runs, sels) for i in s]
    return xs, ys


def _grid(n, ncols):
    ncols = ncols or (2 if n == 4 else min(n, 3))
    return int(math.ceil(n / ncols)), ncols


def panel_axes(fig, n, ncols, sharex=True):
    nrows, ncols = _grid(n, ncols)
    axs = fig.subplots(nrows, ncols, sharex=sharex, sharey=sharex, squeeze=False)
    flat = list(axs.ravel())
    for a in flat[n:]:
        a.set_visible(False)
    for k, a in enumerate(flat[:n]):
        r, c = divmod(k, ncols)
        if r == nrows - 1 or k + ncols >= n:
            a.set_xlabel(C.RHO_LABEL)
            a.tick_params(labelbottom=True)
        if c == 0:
            a.set_ylabel(C.Z_LABEL)
    return flat[:n]


def panel_size(n, ncols, size):
    if size is not None:
        return size
    nrows, ncols = _grid(n, ncols)
    return (min(3.3 * ncols + 0.9, 13.0), min(2.7 * nrows + 0.4, 11.0))
