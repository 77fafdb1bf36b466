"""The field background of the rho-z views: the colour map of a fields-file variable and
the tau = 0.1, 1 contours, with a note when the paths leave the fields grid [R*]."""
from __future__ import annotations

import numpy as np

from .. import common as C


def note_uncovered(fields, xs, ys, path, notes):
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


class FieldBackground:
    """The colour map of ``field`` and the tau contours of ``fields`` (None: neither),
    drawn on the main axes with a colour bar and the contour legend, on an inset without.

    xs, ys: the paths' rho, z [R*], checked against the fields grid (a note when uncovered).
    """

    def __init__(self, fig, fields, field, log, cmap, fields_path, notes, xs, ys, tau_levels):
        self.fig, self.log, self.cmap, self.tau_levels = fig, log, cmap, tau_levels
        self.da, self.name = (None, None)
        if fields is not None:
            self.da, self.name = C.resolve_field(fields, field, fields_path, notes=notes)
            note_uncovered(fields, xs, ys, fields_path, notes)
        self.tau = C.fields_tau(fields)

    def draw(self, ax, colorbar):
        if self.da is not None:
            C.draw_field(ax, self.da, self.name, log=self.log, cmap=self.cmap,
                         colorbar=colorbar, fig=self.fig)
        if self.tau is not None:
            C.draw_tau_contours(ax, *self.tau, levels=self.tau_levels, legend=colorbar)
