"""The views of dustflow-plot, as functions returning matplotlib Figures, one module each.

Each figure carries ``fig.dustflow_axes`` (a dict: 'main', 'inset', 'panels')
and, for the 2-D views, ``fig.dustflow_update(t)`` which redraws the dynamic
part at time t [d] (used by the animations).

* :func:`paths_figure`     — P3 Fig. 1: rho-z paths over a field colour map (paths.py).
* :func:`timeline_figure`  — P3 Fig. 3: paths with dots labelled in days (timeline.py).
* :func:`paths3d_figure`   — P3 Fig. 2: 3-D Cartesian paths with the tau = 1 surface (paths3d.py).
* :func:`cells_figure`     — P3 Fig. 4: Lagrangian cells, greyscale by V/V0 (cells.py).
* :func:`snapshots_figure` — P3 Figs. 7-13: grains over gas-density contours (snapshots.py).

Shared parts: layout.py (inset and legend corners, panel grids, the time label),
path_lines.py (line styles, paths up to a time, labelled time dots) and fields.py
(the field colour map and tau contours behind the rho-z paths).
"""
from .cells import CellsPanel, cells_figure
from .layout import CORNERS
from .path_lines import LineStyles, PathsPanel, TimeDots
from .paths import paths_figure
from .paths3d import paths3d_figure
from .snapshots import SnapshotPanel, snapshots_figure
from .timeline import timeline_figure, timeline_times

__all__ = ["paths_figure", "timeline_figure", "timeline_times", "paths3d_figure", "cells_figure",
           "snapshots_figure", "LineStyles", "PathsPanel", "TimeDots", "CellsPanel",
           "SnapshotPanel", "CORNERS"]
