"""P3 Fig. 1 (and, with a timeline, Fig. 3): rho-z paths [R*] over a field colour map."""
from __future__ import annotations

from .. import common as C
from .fields import FieldBackground
from .layout import (CORNERS, auto_inset_box, inset_location, legend_location, path_extent,
                     selections, time_text)
from .path_lines import LineStyles, PathsPanel, TimeDots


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
    sels = selections(runs, grains)
    fig = C.new_figure(size, dpi)
    ax = fig.add_subplot()
    xs, ys = path_extent(runs, sels)
    axl, ayl = C.auto_limits(xs, ys)
    xlim, ylim = xlim or axl, ylim or ayl
    background = FieldBackground(fig, fields, field, log, cmap, fields_path, notes, xs, ys,
                                 tau_levels)
    background.draw(ax, True)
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
        box = auto_inset_box(runs, sels, xlim, ylim) if inset == "auto" else inset
        where = inset_location(runs, sels, xlim, ylim, box)
        taken = (CORNERS.get((where[0], where[1])),)
        iax = C.add_inset(ax, *box, loc=where)
        background.draw(iax, False)
        panels.append(PathsPanel(iax, runs, sels, styles, lw=lw * 0.8))
        if timeline is not None:
            dots.append(TimeDots(iax, runs, sels, timeline, fontsize=6.5, refine=refine_times))
        iax.set_xlim(*box[0])
        iax.set_ylim(*box[1])
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc=legend_location(runs, sels, xlim, ylim, taken), fontsize=7,
                  framealpha=0.85)
    if title is None:
        title = runs[0].title if len(runs) == 1 else ""
        title = C.title_for_styles(title, set(styles.style.values()))
    ax.set_title(C.wrap_title(fig, title, 9), fontsize=9)
    clock = time_text(ax, t) if t is not None else None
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
