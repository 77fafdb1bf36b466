"""The views of dustflow-plot, as functions returning matplotlib Figures.

Each figure carries ``fig.dustflow_axes`` (a dict: 'main', 'inset', 'panels')
and, for the 2-D views, ``fig.dustflow_update(t)`` which redraws the dynamic
part at time t [d] (used by the animations).

* :func:`paths_figure`     — P3 Fig. 1: rho-z paths over a field colour map.
* :func:`timeline_figure`  — P3 Fig. 3: paths with dots labelled in days.
* :func:`paths3d_figure`   — P3 Fig. 2: 3-D Cartesian paths with the tau = 1 surface.
* :func:`cells_figure`     — P3 Fig. 4: Lagrangian cells, greyscale by V/V0.
* :func:`snapshots_figure` — P3 Figs. 7-13: grains over gas-density contours.
"""
from __future__ import annotations

import math

import matplotlib.colors as mcolors
import matplotlib.ticker as mticker
import numpy as np
from matplotlib.collections import LineCollection, PolyCollection

from . import common as C
from .reader import DustflowInputError, UsageError


# ---------------------------------------------------------------- helpers
def _nice_step(span, n=6):
    raw = span / max(n, 1)
    if raw <= 0:
        return 1.0
    e = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if raw <= m * e:
            return m * e
    return 10 * e


def _grain_until(g, t):
    """(rho, z) of grain g up to time t (with the interpolated point at t)."""
    tt, r, z = g.time.values, g.rho.values, g.z.values
    if t is None:
        return r, z, None
    if tt.size == 0 or t < tt[0]:
        return r[:0], z[:0], None
    k = np.searchsorted(tt, t, side="right")
    rr, zz = r[:k], z[:k]
    cur = None
    if t <= tt[-1] + 1e-9:
        cur = (float(np.interp(t, tt, r)), float(np.interp(t, tt, z)))
        rr, zz = np.append(rr, cur[0]), np.append(zz, cur[1])
    return rr, zz, cur


def _selections(runs, grains):
    return [run.select(grains) for run in runs]


def _rim_box(r0, z0, xlim, ylim):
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


def _auto_inset_box(runs, sels, xlim, ylim):
    r0 = [run.grains[i].rho.values[0] for run, s in zip(runs, sels) for i in s]
    z0 = [run.grains[i].z.values[0] for run, s in zip(runs, sels) for i in s]
    return _rim_box(r0, z0, xlim, ylim)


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


def _legend_location(runs, sels, xlim, ylim, taken=()):
    counts = _corner_counts(runs, sels, xlim, ylim)
    free = [c for c in CORNERS if CORNERS[c] not in taken]
    return CORNERS[min(free, key=lambda c: (counts[c], c[1] > 0.5, c[0] > 0.5))]


def _inset_location(runs, sels, xlim, ylim, box):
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


class LineStyles:
    """One line style per (run, variant) drawn: the first solid, then dashed,
    dotted, dash-dot (``single`` when only one is drawn); with legend entries."""

    def __init__(self, runs, sels, run_labels=None, single=None):
        self.keys, self.labels = [], []
        for k, (run, sel) in enumerate(zip(runs, sels)):
            for i in sel:
                key = (k, run.grains[i].attrs.get("variant_name"))
                if key not in self.keys:
                    self.keys.append(key)
                    parts = []
                    if len(runs) > 1:
                        parts.append(run_labels[k] if run_labels and k < len(run_labels)
                                     else run.title)
                    if key[1] is not None and len(run.variants) > 1:
                        parts.append(key[1])
                    self.labels.append(", ".join(parts))
        n = len(self.keys)
        self.style = {key: (single if single and n == 1 else C.RUN_STYLES[j % 4])
                      for j, key in enumerate(self.keys)}

    def of(self, k, g):
        return self.style[(k, g.attrs.get("variant_name"))]

    def legend_entries(self, ax, lw, **kw):
        if len(self.keys) > 1:
            for key, lab in zip(self.keys, self.labels):
                ax.plot([], [], color="black", lw=lw, ls=self.style[key], label=lab, **kw)


class PathsPanel:
    """The rho-z paths of several runs on one axes; update(t) shows them up to t."""

    def __init__(self, ax, runs, sels, styles, lw=1.8, markers=True, label_grains=False,
                 fontsize=7):
        self.items = []
        for k, (run, sel) in enumerate(zip(runs, sels)):
            for i in sel:
                ls = styles.of(k, run.grains[i])
                g = run.grains[i]
                (line,) = ax.plot(g.rho.values, g.z.values, ls=ls, color="black", lw=lw,
                                  path_effects=C.HALO, zorder=3, solid_capstyle="round")
                (mark,) = ax.plot([], [], "o", ms=4, color="black", mec="white", mew=0.8,
                                  zorder=4, visible=False)
                text = None
                if label_grains:
                    text = ax.annotate(g.attrs["label"], (g.rho.values[-1], g.z.values[-1]),
                                       xytext=(3, 2), textcoords="offset points",
                                       fontsize=fontsize - 1, path_effects=C.THIN_HALO,
                                       clip_on=True, zorder=5)
                self.items.append((g, line, mark, text))
        self.markers = markers

    def update(self, t):
        for g, line, mark, text in self.items:
            rr, zz, cur = _grain_until(g, t)
            line.set_data(rr, zz)
            if self.markers and cur is not None:
                mark.set_data([cur[0]], [cur[1]])
                mark.set_visible(True)
            else:
                mark.set_visible(False)
            if text is not None and len(rr):
                text.xy = (rr[-1], zz[-1])


class TimeDots:
    """Dots at given times along each path, labelled with the time in days."""

    def __init__(self, ax, runs, sels, times, fontsize=7, labels=True, refine=False):
        self.dots = []
        for run, sel in zip(runs, sels):
            for i in sel:
                g = run.grains[i]
                tt = g.time.values
                for t in (_grain_times(tt, times) if refine else times):
                    if tt.size == 0 or t < tt[0] - 1e-9 or t > tt[-1] + 1e-9:
                        continue
                    r = float(np.interp(t, tt, g.rho.values))
                    z = float(np.interp(t, tt, g.z.values))
                    (d,) = ax.plot([r], [z], "o", ms=3.2, color="black", mec="white", mew=0.6,
                                   zorder=4)
                    txt = None
                    if labels:
                        txt = ax.annotate(f"{t:g}", (r, z), xytext=(2.5, 2.5),
                                          textcoords="offset points", fontsize=fontsize,
                                          path_effects=C.THIN_HALO, zorder=5, clip_on=True)
                    self.dots.append((t, d, txt))

        self.hidden = set()

    def thin_labels(self, ax, min_sep=0.035):
        """Hide labels closer than min_sep (axes fraction) to one already shown."""
        shown = []
        to_axes = ax.transAxes.inverted()
        for k, (td, d, txt) in enumerate(self.dots):
            if txt is None:
                continue
            p = to_axes.transform(ax.transData.transform(txt.xy))
            if any(np.hypot(*(p - q)) < min_sep for q in shown):
                self.hidden.add(k)
            else:
                shown.append(p)

    def update(self, t):
        for k, (td, d, txt) in enumerate(self.dots):
            vis = t is None or td <= t + 1e-9
            d.set_visible(vis)
            if txt is not None:
                txt.set_visible(vis and k not in self.hidden)


def _grain_times(tt, times, n_min=3):
    """The dot times [d] on a path of output times tt [d]: ``times``, plus a finer round
    step of the path's own when fewer than n_min of them fall on it (a grain escaping
    after 15 d on a 100-d step would show only its "0")."""
    if tt.size < 2:
        return list(times)
    on = [t for t in times if tt[0] - 1e-9 <= t <= tt[-1] + 1e-9]
    if len(on) >= n_min:
        return list(times)
    step = _nice_step(tt[-1] - tt[0], 4)
    own = np.arange(math.ceil(tt[0] / step - 1e-9) * step, tt[-1] + 1e-9, step)
    return sorted(set(float(t) for t in own) | set(on))


def _time_text(ax, t, loc="upper left"):
    x, ha = (0.03, "left") if "left" in loc else (0.97, "right")
    y, va = (0.96, "top") if "upper" in loc else (0.04, "bottom")
    return ax.text(x, y, "" if t is None else C.days_text(t), transform=ax.transAxes,
                   ha=ha, va=va, fontsize=9, zorder=6, path_effects=C.THIN_HALO)


def _note_uncovered(fields, xs, ys, path, notes):
    """A note when the paths leave the fields grid (the colour map would stop short)."""
    if notes is None or not xs:
        return
    rho, z = fields["rho"].values, fields["z"].values
    x1 = max(float(np.nanmax(x)) for x in xs)
    y1 = max(float(np.nanmax(y)) for y in ys)
    if x1 > rho.max() + 1e-9 or y1 > z.max() + 1e-9:
        notes(f"{path or 'fields file'}: the grid (rho <= {rho.max():g}, z <= {z.max():g} R*) "
              f"does not cover the paths (to rho = {x1:.4g}, z = {y1:.4g} R*); widen "
              "[fields] rho_max_rstar / z_max_rstar to the [events] domain")


def _path_extent(runs, sels):
    xs = [run.grains[i].rho.values for run, s in zip(runs, sels) for i in s]
    ys = [run.grains[i].z.values for run, s in zip(runs, sels) for i in s]
    return xs, ys


# ------------------------------------------------------------ paths / timeline
def paths_figure(runs, fields=None, field="auto", log=None, cmap=C.DEFAULT_CMAP, inset=None,
                 xlim=None, ylim=None, grains=None, run_labels=None, label_grains=False,
                 title=None, size=(6.4, 4.8), dpi=100, t=None, timeline=None, fields_path=None,
                 tau_levels=(0.1, 1.0), notes=None, refine_times=False):
    """P3 Fig. 1 (and, with ``timeline``, Fig. 3).

    runs: list of Run — the first drawn solid, the next dashed, dotted, dash-dot.
    fields: Dataset from open_fields, or None (no colour map, no tau contours).
    field: variable to colour by; 'auto' = f_theta, or beta_rho if f_theta is
        zero everywhere; 'none' = no colour map.
    inset: None, 'auto', or ((rho0, rho1), (z0, z1)) — zoom on the rim.
    timeline: None, or a sequence of times [d] marked with labelled dots.
    t: draw the paths only up to t [d] (animation frame).
    refine_times: short paths (escaping grains) get dots at a finer step of their own.
    """
    sels = _selections(runs, grains)
    fig = C.new_figure(size, dpi)
    ax = fig.add_subplot()
    xs, ys = _path_extent(runs, sels)
    axl, ayl = C.auto_limits(xs, ys)
    xlim, ylim = xlim or axl, ylim or ayl
    da, name = (None, None)
    if fields is not None:
        da, name = C.resolve_field(fields, field, fields_path, notes=notes)
        _note_uncovered(fields, xs, ys, fields_path, notes)
    tau = C.fields_tau(fields)

    def background(a, colorbar):
        if da is not None:
            C.draw_field(a, da, name, log=log, cmap=cmap, colorbar=colorbar, fig=fig)
        if tau is not None:
            C.draw_tau_contours(a, *tau, levels=tau_levels, legend=colorbar)

    background(ax, True)
    styles = LineStyles(runs, sels, run_labels, single=":" if timeline is not None else None)
    lw = 1.3 if timeline is not None else 1.8
    panels = [PathsPanel(ax, runs, sels, styles, lw=lw, label_grains=label_grains)]
    dots = []
    if timeline is not None:
        dots.append(TimeDots(ax, runs, sels, timeline, refine=refine_times))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel(C.RHO_LABEL)
    ax.set_ylabel(C.Z_LABEL)
    # legend: tau contours plus one entry per run / variant when overlaying
    styles.legend_entries(ax, lw)
    iax, taken = None, ()
    if inset:
        box = _auto_inset_box(runs, sels, xlim, ylim) if inset == "auto" else inset
        where = _inset_location(runs, sels, xlim, ylim, box)
        taken = (CORNERS.get((where[0], where[1])),)
        iax = C.add_inset(ax, *box, loc=where)
        background(iax, False)
        panels.append(PathsPanel(iax, runs, sels, styles, lw=lw * 0.8))
        if timeline is not None:
            dots.append(TimeDots(iax, runs, sels, timeline, fontsize=6.5, refine=refine_times))
        iax.set_xlim(*box[0])
        iax.set_ylim(*box[1])
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc=_legend_location(runs, sels, xlim, ylim, taken), fontsize=7,
                  framealpha=0.85)
    if title is None:
        title = runs[0].title if len(runs) == 1 else ""
        title = C.title_for_styles(title, set(styles.style.values()))
    ax.set_title(C.wrap_title(fig, title, 9), fontsize=9)
    clock = _time_text(ax, t) if t is not None else None
    for d, a in zip(dots, [ax, iax]):
        d.thin_labels(a)

    def update(tt):
        for p in panels:
            p.update(tt)
        for d in dots:
            d.update(tt)
        if clock is not None:
            clock.set_text(C.days_text(tt))

    update(t)
    fig.dustflow_axes = {"main": ax, "inset": iax, "panels": [ax]}
    fig.dustflow_update = update
    fig.dustflow_view = "timeline" if timeline is not None else "paths"
    return fig


def timeline_times(runs, every=None, at=None, grains=None):
    if at:
        return sorted(float(t) for t in at)
    sels = _selections(runs, grains)
    t_end = max(float(run.grains[i].time.values[-1]) for run, s in zip(runs, sels) for i in s)
    step = every or _nice_step(t_end, 8)
    return list(np.arange(0.0, t_end + 1e-9, step))


def timeline_figure(run, every=None, at=None, **kw):
    """P3 Fig. 3: dotted paths with dots labelled by the time in days
    (every ``every`` days, or at the times ``at``; default: a round step giving
    about six dots on the longest path; a path shorter than three steps, such as an
    escaping grain's, gets a finer round step of its own unless ``at`` is given)."""
    runs = run if isinstance(run, (list, tuple)) else [run]
    kw.setdefault("field", "none")
    times = timeline_times(runs, every, at, kw.get("grains"))
    return paths_figure(runs, timeline=times, refine_times=not at, **kw)


# ------------------------------------------------------------------- 3-D
def paths3d_figure(runs, fields=None, grains=None, elev=22.0, azim=-60.0, surface=True,
                   surface_phi=None, title=None, size=(6.4, 5.2), dpi=100,
                   run_labels=None, z_scale=0.45):
    """P3 Fig. 2: Cartesian x, y, z [R*] paths with the tau = 1 surface of the
    fields file revolved about the rotation axis, over ``surface_phi`` =
    (phi0, phi1) degrees (default: the half ring behind the paths as seen from
    the viewpoint, so that the surface never hides them)."""
    sels = _selections(runs, grains)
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


# ---------------------------------------------------------------- panels
def _grid(n, ncols):
    ncols = ncols or (2 if n == 4 else min(n, 3))
    return int(math.ceil(n / ncols)), ncols


def _panel_axes(fig, n, ncols, sharex=True):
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


def _panel_size(n, ncols, size):
    if size is not None:
        return size
    nrows, ncols = _grid(n, ncols)
    return (min(3.3 * ncols + 0.9, 13.0), min(2.7 * nrows + 0.4, 11.0))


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
        self.clock = _time_text(ax, None, "lower right")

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
    fig = C.new_figure(_panel_size(len(days), ncols, size), dpi)
    axs = _panel_axes(fig, len(days), ncols)
    box = None
    if inset:
        if inset == "auto":
            v0, _, ok0 = run.cell_geometry(days[0])
            pts = v0[ok0].reshape(-1, 2)
            box = _rim_box(pts[:, 0], pts[:, 1], xlim, ylim)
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
        self.clock = _time_text(ax, None, "upper right")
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
    fig = C.new_figure(_panel_size(len(days), ncols, size), dpi)
    axs = _panel_axes(fig, len(days), ncols)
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
