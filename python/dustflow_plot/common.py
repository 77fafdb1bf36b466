"""Shared drawing helpers: field maps, tau contours, insets, line styles, saving."""
from __future__ import annotations

import os
import re

import matplotlib

if os.environ.get("MPLBACKEND") is None:
    matplotlib.use("Agg")

import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.patheffects as pe  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import numpy as np  # noqa: E402

from dustflow.files.errors import DustflowInputError  # noqa: E402
from dustflow.files.fields import field_variable  # noqa: E402

RHO_LABEL = r"$\varrho$ [R$_*$]"
Z_LABEL = r"$z$ [R$_*$]"
# Perceptually uniform with monotonic lightness: survives greyscale printing.
DEFAULT_CMAP = "cividis"
# Lagrangian cells: black at V/V0 = 1 (the paper's "black zone"), lighter as they dilute;
# compressed cells (V/V0 below the scale) in blue, so that they cannot pass for the black tau
# contours, which the cells view draws in orange (CELL_TAU_COLOUR).
CELL_CMAP = mcolors.LinearSegmentedColormap.from_list("cells_grey", ["black", "0.88"])
CELL_CMAP.set_under("#2166ac")
CELL_CMAP.set_over("white")
CELL_TAU_COLOUR = "#f28e2b"
# Tick labels of the zoom insets [pt]: readable, at most INSET_TICKS labels per axis.
INSET_LABEL_PT = 7.5
INSET_TICKS = 3
RUN_STYLES = ["-", "--", ":", "-."]
HALO = [pe.Stroke(linewidth=3.2, foreground="white"), pe.Normal()]
THIN_HALO = [pe.Stroke(linewidth=2.2, foreground="white"), pe.Normal()]

FIELD_LABELS = {
    "f_theta": r"$\mathfrak{f}_\theta$ (non-radial radiation pressure)",
    "f_r": r"$\mathfrak{f}_r$",
    "beta_rho": r"$\beta_\varrho$ (radial radiation pressure strength)",
    "beta_z": r"$\beta_z$",
    "tau": r"radial optical depth $\tau$",
    "temperature": r"$T$ [K]",
    "D": r"gas density / rim midplane density",
    "dust_density": r"dust density / rim midplane density",
    "mu": r"drag coefficient $\mu$",
    "stokes": r"Stokes number",
}
LOG_BY_DEFAULT = {"tau", "D", "dust_density", "mu", "stokes"}


def new_figure(size, dpi):
    """A constrained-layout figure of exactly round(size * dpi) pixels."""
    size = tuple((round(v * dpi) + 0.01) / dpi for v in size)  # Agg truncates to whole pixels
    fig = plt.figure(figsize=size, dpi=dpi, layout="constrained")
    fig.dustflow_axes = {}
    return fig


def save_figure(fig, path, dpi=None):
    """Write fig at its own size (no tight cropping: the pixel size is figsize * dpi)."""
    ext = os.path.splitext(path)[1].lower().lstrip(".") or "png"
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise DustflowInputError(path, "output directory does not exist")
    # Written whole or not at all: to PATH.tmp-<pid>, then renamed onto PATH.
    tmp = f"{path}.tmp-{os.getpid()}"
    try:
        fig.savefig(tmp, dpi=dpi or fig.dpi, format=ext)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return path


def field_is_constant(da):
    v = np.asarray(da.values, float)
    v = v[np.isfinite(v)]
    return v.size == 0 or np.nanmax(v) == np.nanmin(v)


def resolve_field(fields, name, path=None, notes=None):
    """The (z, rho) DataArray to colour by; name 'auto' means f_theta, or beta_rho
    when f_theta is zero everywhere (runs with radial-only radiation pressure)."""
    if name in (None, "none"):
        return None, None
    if name == "auto":
        if "f_theta" in fields and not field_is_constant(fields["f_theta"]):
            name = "f_theta"
        elif "beta_rho" in fields:
            name = "beta_rho"
            if notes is not None:
                notes(f"{path or 'fields file'}: f_theta is zero everywhere (radial-only "
                      "radiation pressure); colouring by beta_rho instead (--field f_theta "
                      "forces it)")
        else:
            return None, None
    return field_variable(fields, name, path), name


def _regular(x):
    d = np.diff(x)
    return x.size > 1 and np.all(d > 0) and np.allclose(d, d[0], rtol=1e-6, atol=0)


def smooth_map(ax, x, y, vals, cmap, norm, zorder=0):
    """Colour map of vals(y, x): a bilinearly interpolated image on regular 1-D
    grids (fast, also for animations), else a Gouraud/nearest pcolormesh.
    NaN (outside the domain) stays transparent."""
    vals = np.ma.masked_invalid(vals)
    if x.ndim == 1 and y.ndim == 1 and _regular(x) and _regular(y):
        dx, dy = 0.5 * (x[1] - x[0]), 0.5 * (y[1] - y[0])
        extent = (x[0] - dx, x[-1] + dx, y[0] - dy, y[-1] + dy)
        return ax.imshow(vals, origin="lower", extent=extent,
                         aspect="auto", interpolation="bilinear", cmap=cmap, norm=norm,
                         zorder=zorder)
    shading = "gouraud" if not np.ma.is_masked(vals) else "nearest"
    return ax.pcolormesh(x, y, vals, cmap=cmap, norm=norm, shading=shading, rasterized=True,
                         zorder=zorder)


def draw_field(ax, da, name, log=None, cmap=DEFAULT_CMAP, colorbar=True, fig=None,
               vmin=None, vmax=None):
    """pcolormesh of a (z, rho) field; log colour scale for positive fields when asked."""
    vals = np.asarray(da.values, float)
    if log is None:
        log = name in LOG_BY_DEFAULT
    finite = vals[np.isfinite(vals)]
    label = FIELD_LABELS.get(name, da.attrs.get("long_name", name))
    units = da.attrs.get("units", "1")
    if units not in ("1", "", None) and "[" not in label:
        label += f" [{units}]"
    if log:
        pos = finite[finite > 0]
        if pos.size == 0:
            log = False
        else:
            lo = vmin or max(pos.min(), pos.max() * 1e-6)
            norm = mcolors.LogNorm(lo, vmax or pos.max())
            vals = np.where(vals > 0, vals, np.nan)
    if not log:
        lo = vmin if vmin is not None else (finite.min() if finite.size else 0.0)
        hi = vmax if vmax is not None else (finite.max() if finite.size else 1.0)
        if hi <= lo:
            hi = lo + 1.0
        norm = mcolors.Normalize(lo, hi)
    mesh = smooth_map(ax, da["rho"].values, da["z"].values, vals, cmap, norm)
    if colorbar and fig is not None:
        cb = fig.colorbar(mesh, ax=ax, shrink=0.9, pad=0.01)
        cb.set_label(label + ("" if not field_is_constant(da) else " (constant)"))
    return mesh


def draw_tau_contours(ax, rho, z, tau, levels=(0.1, 1.0), color="black", lw=0.9, legend=True,
                      label="tau", all_dashed=False):
    """tau = 0.1 dashed and tau = 1 solid (P3 Figs. 1, 3, 4), or both dashed
    (the eps surfaces of Figs. 7-13); thin black with a white halo."""
    tau = np.asarray(tau, float)
    if not np.isfinite(tau).any():
        return []
    styles = {0.1: "--", 1.0: "--" if all_dashed else "-"}
    artists = []
    for lev in levels:
        if not (np.nanmin(tau) < lev < np.nanmax(tau)):
            continue
        cs = ax.contour(rho, z, tau, levels=[lev], colors=color, linewidths=lw,
                        linestyles=styles.get(lev, ":"), zorder=2)
        for c in cs.collections:
            c.set_path_effects(THIN_HALO)
        artists.append(cs)
        if legend:
            sym = r"\tau" if label == "tau" else r"\varepsilon"
            txt = rf"${sym} = {lev:g}$" if label == "tau" else rf"$\varepsilon = e^{{-{lev:g}}}$"
            ax.plot([], [], color=color, lw=lw, ls=styles.get(lev, ":"), label=txt)
    return artists


def fields_tau(fields):
    if fields is None or "tau" not in fields:
        return None
    t = fields["tau"].transpose("z", "rho")
    return t["rho"].values, t["z"].values, t.values


def tau_contour_polyline(rho, z, tau, level=1.0):
    """Longest polyline (N, 2) of the tau = level contour in (rho, z), or None."""
    fig = plt.figure()
    try:
        cs = fig.add_subplot().contour(rho, z, tau, levels=[level])
        segs = cs.allsegs[0]
    finally:
        plt.close(fig)
    if not segs:
        return None
    return max(segs, key=len)


def auto_limits(xs, ys, pad=0.08, include_zero_z=True, min_span=(0.0, 0.0)):
    """Limits around the points, padded; spans at least min_span = (fx, fz)
    times the mean |x| (so that a compact group of grains keeps its context)."""
    x = np.concatenate([np.asarray(a, float) for a in xs]) if xs else np.array([0.0, 1.0])
    y = np.concatenate([np.asarray(a, float) for a in ys]) if ys else np.array([0.0, 1.0])
    x, y = x[np.isfinite(x)], y[np.isfinite(y)]
    x0, x1 = x.min(), x.max()
    y0, y1 = y.min(), y.max()
    xm = abs(0.5 * (x0 + x1))
    grow = 0.5 * max(min_span[0] * xm - (x1 - x0), 0.0)
    x0, x1 = x0 - grow, x1 + grow
    y1 = max(y1, y0 + min_span[1] * xm)
    if include_zero_z and y0 >= 0:
        y0 = 0.0
    dx = (x1 - x0) or max(abs(x0) * 0.05, 1.0)
    dy = (y1 - y0) or max(abs(y0) * 0.05, 1.0)
    return (x0 - pad * dx, x1 + pad * dx), (max(y0 - pad * dy, 0.0) if y0 >= 0 else y0 - pad * dy,
                                            y1 + pad * dy)




def add_inset(ax, xlim, ylim, loc=(0.58, 0.56, 0.40, 0.40)):
    """An inset axes zoomed on (xlim, ylim), with the zoom box drawn on ax."""
    iax = ax.inset_axes(loc)
    iax.set_xlim(*xlim)
    iax.set_ylim(*ylim)
    iax.tick_params(labelsize=INSET_LABEL_PT, length=2.5, pad=1.5)
    iax.xaxis.set_major_locator(MaxNLocator(INSET_TICKS, prune="lower"))
    iax.yaxis.set_major_locator(MaxNLocator(INSET_TICKS, prune="lower"))
    for s in iax.spines.values():
        s.set_linewidth(0.8)
    ax.indicate_inset_zoom(iax, edgecolor="0.3", lw=0.7)
    return iax


def days_text(t):
    return f"{t:.3g} d" if t < 100 else f"{t:.0f} d"


STYLE_WORDS = {"-": "solid", "--": "dashed", ":": "dotted", "-.": "dash-dot"}
_STYLE = r"(solid|dashed|dotted|dash-dot)(?: lines?)?"


def title_for_styles(title, drawn):
    """The title without the line-style words (solid, dashed, dotted, dash-dot, as in
    "(P3 Fig. 1, dashed lines)") of the styles not drawn: ``drawn`` is the set of
    matplotlib line styles of the paths in the figure."""
    names = {STYLE_WORDS[s] for s in drawn if s in STYLE_WORDS}

    def keep(m):
        return m.group(1) in names

    out = re.sub(r"\s*\(" + _STYLE + r"\)", lambda m: m.group(0) if keep(m) else "", title)
    out = re.sub(r",\s*" + _STYLE + r"(?=\))", lambda m: m.group(0) if keep(m) else "", out)
    out = re.sub(r"\(" + _STYLE + r",\s*", lambda m: m.group(0) if keep(m) else "(", out)
    return out


def _words(text):
    """text split at spaces outside $...$ (mathtext stays in one piece)."""
    words, cur, math = [], "", False
    for ch in text:
        if ch == "$":
            math = not math
        if ch == " " and not math:
            if cur:
                words.append(cur)
            cur = ""
        else:
            cur += ch
    return words + ([cur] if cur else [])


def wrap_title(fig, text, fontsize, width_frac=0.8):
    """text broken at spaces into lines no wider than width_frac of the figure (so that a
    long run title is not clipped at the figure's edges)."""
    if not text:
        return text
    renderer = fig.canvas.get_renderer()
    limit = width_frac * fig.get_figwidth() * fig.dpi
    probe = fig.text(0, 0, "", fontsize=fontsize)
    try:
        lines = []
        for word in _words(text):
            trial = f"{lines[-1]} {word}" if lines else word
            probe.set_text(trial)
            if lines and probe.get_window_extent(renderer).width > limit:
                lines.append(word)
            elif lines:
                lines[-1] = trial
            else:
                lines.append(word)
    finally:
        probe.remove()
    return "\n".join(lines)
