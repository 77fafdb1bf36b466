"""mp4 animations of the 2-D views (one frame per output time, or a cadence)."""
from __future__ import annotations

import os
import shutil

import numpy as np

from dustflow.files.errors import DustflowInputError, UsageError


class ToolMissing(Exception):
    """An external program (ffmpeg) is not installed."""


def frame_times(runs, cadence=None, t_start=None, t_end=None):
    """Frame times [d]: the union of the runs' output times, or every
    ``cadence`` days, within [t_start, t_end] (default: the whole run)."""
    t0 = 0.0 if t_start is None else float(t_start)
    t1 = max(run.t_max for run in runs) if t_end is None else float(t_end)
    if t1 < t0:
        raise UsageError(f"--t-end {t1:g} is before --t-start {t0:g}")
    if cadence:
        n = int(np.floor((t1 - t0) / cadence + 1e-9)) + 1
        return t0 + cadence * np.arange(n)
    t = np.unique(np.concatenate([run.output_times() for run in runs]))
    t = t[(t >= t0 - 1e-9) & (t <= t1 + 1e-9)]
    if t.size == 0:
        raise DustflowInputError(runs[0].path, f"no output time within [{t0:g}, {t1:g}] d")
    return t


def even_size(size, dpi):
    """Figure size (inches) whose pixel size is even in both directions (H.264)."""
    w, h = (int(round(s * dpi)) for s in size)
    return ((w + (w % 2)) / dpi, (h + (h % 2)) / dpi)


def write_mp4(fig, times, path, fps=10, progress=None):
    """Render fig.dustflow_update(t) for every t into an H.264 mp4 at path."""
    if shutil.which("ffmpeg") is None:
        raise ToolMissing("animate needs ffmpeg: install it with `apt-get install ffmpeg` "
                          "(or scripts/setup.sh)")
    if fig.dustflow_update is None:
        raise UsageError("this figure cannot be animated")
    from matplotlib.animation import FFMpegWriter
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise DustflowInputError(path, "output directory does not exist")
    fig.dustflow_update(float(times[0]))
    fig.canvas.draw()
    fig.set_layout_engine("none")  # freeze the layout: no jitter between frames
    writer = FFMpegWriter(fps=fps, codec="libx264",
                          extra_args=["-pix_fmt", "yuv420p", "-preset", "veryfast", "-crf", "23"],
                          metadata={"comment": "dustflow-plot animation"})
    # Written whole or not at all: to ROOT.tmp-<pid>.mp4 (ffmpeg reads the container from the
    # extension), then renamed onto path.
    root, ext = os.path.splitext(path)
    tmp = f"{root}.tmp-{os.getpid()}{ext or '.mp4'}"
    try:
        with writer.saving(fig, tmp, dpi=fig.dpi):
            for k, t in enumerate(times):
                fig.dustflow_update(float(t))
                writer.grab_frame()
                if progress:
                    progress(k + 1, len(times))
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return path
