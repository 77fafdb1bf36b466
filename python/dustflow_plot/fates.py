"""Fate maps of a seeded ensemble (docs/outputs.md "Grain temperature, sublimation and residence
times"): per [[variants]] entry, over grain radius x start tau, the fraction of grains per
fate, the median time to escape and the median residence time above a temperature level.

The start tau of a grain is its first sample's ``tau``, grouped to 3 significant digits (a
[[seeds]] tau grid gives exact levels). Escape means status escaped_outward or
left_domain_vertically; its time is ``time_to_fate``. The residence time is
``time_above_<level>K``.
"""
from __future__ import annotations

import csv
import math

import numpy as np

from dustflow.files.errors import DustflowInputError

FATES = ("escaped", "accreted", "sublimated", "reached_t_end", "other")
_FATE_OF_STATUS = {"escaped_outward": "escaped", "left_domain_vertically": "escaped",
                   "accreted_inward": "accreted", "sublimated": "sublimated",
                   "reached_t_end": "reached_t_end"}


def fate_of(status_name):
    """The fate class of a status name (max_steps, solver_failure, stopped_at_tau: other)."""
    return _FATE_OF_STATUS.get(status_name, "other")


def _level_name(level_k):
    text = f"{level_k:.10g}".replace(".", "p")
    return f"time_above_{text}K"


def _level_variable(run, level_k):
    """The run's residence-time variable for level_k [K]; an input error if it has none."""
    var = _level_name(level_k)
    if run.grains and var not in run.grains[0].attrs:
        raise DustflowInputError(run.path, f"has no variable {var} (expected a run with "
                                           f"analysis.temperature_levels_k holding {level_k:g})")
    return var


def _group_tau(tau):
    return float(f"{tau:.3g}")


def fates_table(run, level_k=1000.0):
    """Rows (dicts) per (variant, grain radius [um], start tau): n, the count and fraction of
    each fate, the median time to escape [d] over the escaped grains and the median time above
    level_k [d] over all grains (NaN where there is none)."""
    var = _level_variable(run, level_k)
    cells = {}
    for g in run:
        a = g.attrs
        key = (a.get("variant_name", ""), float(a["grain_radius"]),
               _group_tau(float(g.tau.values[0])))
        cells.setdefault(key, []).append(g)
    rows = []
    for (variant, radius, tau0), grains in sorted(cells.items()):
        fates = [fate_of(g.attrs.get("status_name", "")) for g in grains]
        row = {"variant": variant, "grain_radius_um": radius, "start_tau": tau0, "n": len(grains)}
        for f in FATES:
            row[f"n_{f}"] = fates.count(f)
        for f in FATES:
            row[f"fraction_{f}"] = fates.count(f) / len(grains)
        esc = [float(g.attrs["time_to_fate"]) for g, f in zip(grains, fates) if f == "escaped"]
        row["median_time_to_escape_d"] = float(np.median(esc)) if esc else math.nan
        row[f"median_{var}_d"] = float(np.median([float(g.attrs[var]) for g in grains]))
        rows.append(row)
    return rows


def fates_summary(run, level_k=1000.0, layer_tau=1.0):
    """One row per variant. The surface layer is every grain whose start tau (grouped as in
    fates_table) is <= layer_tau. largest_escaping_radius_um: the largest grain radius of which
    at least one layer grain escapes; half_escape_radius_um: the largest radius of which at
    least half of the layer grains escape (NaN where none); layer_escaped_fraction: the escaped
    fraction of the layer (all radii); median_time_above_<level>K_{all,layer}_d: the median
    residence time above level_k [d] over all grains and over the layer."""
    var = _level_variable(run, level_k)
    groups = {}
    for g in run:
        a = g.attrs
        in_layer = _group_tau(float(g.tau.values[0])) <= layer_tau
        groups.setdefault(a.get("variant_name", ""), []).append(
            (float(a["grain_radius"]), in_layer, fate_of(a.get("status_name", "")) == "escaped",
             float(a[var])))
    out = []
    for v, grains in groups.items():
        layer = [x for x in grains if x[1]]
        per_radius = {}
        for radius, _, escaped, _ in layer:
            n, e = per_radius.get(radius, (0, 0))
            per_radius[radius] = (n + 1, e + escaped)
        any_esc = [r for r, (n, e) in per_radius.items() if e > 0]
        half = [r for r, (n, e) in per_radius.items() if e >= 0.5 * n]
        median = lambda xs: float(np.median([x[3] for x in xs])) if xs else math.nan
        out.append({
            "variant": v, "n": len(grains), "n_layer": len(layer),
            "largest_escaping_radius_um": max(any_esc) if any_esc else math.nan,
            "half_escape_radius_um": max(half) if half else math.nan,
            "layer_escaped_fraction": (sum(x[2] for x in layer) / len(layer)
                                       if layer else math.nan),
            f"median_{var}_all_d": median(grains),
            f"median_{var}_layer_d": median(layer),
        })
    return out


def write_csv(rows, stream):
    """The table as CSV with a header line."""
    if not rows:
        return
    w = csv.DictWriter(stream, fieldnames=list(rows[0].keys()), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{v:.10g}" if isinstance(v, float) else v) for k, v in r.items()})


def _grid(rows, key):
    radii = sorted({r["grain_radius_um"] for r in rows})
    taus = sorted({r["start_tau"] for r in rows})
    z = np.full((len(taus), len(radii)), np.nan)
    for r in rows:
        z[taus.index(r["start_tau"]), radii.index(r["grain_radius_um"])] = r[key]
    return np.array(radii), np.array(taus), z


def _edges(v):
    v = np.asarray(v, dtype=float)
    if v.size == 1:
        return np.array([v[0] / 1.5, v[0] * 1.5])
    lv = np.log(v)
    mid = 0.5 * (lv[1:] + lv[:-1])
    return np.exp(np.concatenate([[2 * lv[0] - mid[0]], mid, [2 * lv[-1] - mid[-1]]]))


def fates_figure(run, rows, level_k=1000.0, size=None, dpi=100.0, title=None):
    """Panels: one row per variant; columns the fractions escaped, accreted and sublimated,
    the median time to escape [d] and the median time above level_k [d], each over grain
    radius x start tau (log axes; white: no value). fig.fate_axes[i][j] is panel (i, j)."""
    import matplotlib.pyplot as plt
    variants = sorted({r["variant"] for r in rows}, key=lambda v: (run.variants.index(v)
                                                                  if v in run.variants else 0))
    var = _level_name(level_k)
    cols = [("fraction_escaped", "fraction escaped", "cividis", (0.0, 1.0)),
            ("fraction_accreted", "fraction accreted", "cividis", (0.0, 1.0)),
            ("fraction_sublimated", "fraction sublimated", "cividis", (0.0, 1.0)),
            ("median_time_to_escape_d", "median time to escape [d]", "viridis", None),
            (f"median_{var}_d", f"median time above {level_k:g} K [d]", "magma", None)]
    n = len(variants)
    fig, axes = plt.subplots(n, len(cols), figsize=size or (19.0, 3.4 * n), dpi=dpi,
                             squeeze=False, constrained_layout=True)
    for i, v in enumerate(variants):
        sub = [r for r in rows if r["variant"] == v]
        for j, (key, label, cmap, lim) in enumerate(cols):
            ax = axes[i][j]
            radii, taus, z = _grid(sub, key)
            finite = z[np.isfinite(z)]
            vmin, vmax = lim or ((float(finite.min()), float(finite.max())) if finite.size
                                 else (0.0, 1.0))
            mesh = ax.pcolormesh(_edges(radii), _edges(taus), np.ma.masked_invalid(z), cmap=cmap,
                                 vmin=vmin, vmax=vmax if vmax > vmin else vmin + 1.0)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("grain radius [um]")
            ax.set_ylabel("start tau")
            ax.set_title(f"{v + ': ' if v else ''}{label}", fontsize=9)
            fig.colorbar(mesh, ax=ax)
    fig.suptitle(title or run.title)
    fig.fate_axes = axes
    fig.fate_columns = [c[0] for c in cols]
    return fig
