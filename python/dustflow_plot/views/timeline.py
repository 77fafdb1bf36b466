"""P3 Fig. 3: dotted rho-z paths with dots labelled by the time in days."""
from __future__ import annotations

import numpy as np

from .layout import nice_step, selections
from .paths import paths_figure


def timeline_times(runs, every=None, at=None, grains=None):
    if at:
        return sorted(float(t) for t in at)
    sels = selections(runs, grains)
    t_end = max(float(run.grains[i].time.values[-1]) for run, s in zip(runs, sels) for i in s)
    step = every or nice_step(t_end, 8)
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
