"""The rho-z paths as lines: one line style per run and variant, the paths drawn up
to a time t [d], and the dots labelled with the time in days along them."""
from __future__ import annotations

import math

import numpy as np

from .. import common as C
from .layout import nice_step


def grain_until(g, t):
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
            rr, zz, cur = grain_until(g, t)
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
    step = nice_step(tt[-1] - tt[0], 4)
    own = np.arange(math.ceil(tt[0] / step - 1e-9) * step, tt[-1] + 1e-9, step)
    return sorted(set(float(t) for t in own) | set(on))
