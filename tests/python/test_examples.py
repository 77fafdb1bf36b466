"""The Python example python/examples/fig1.py (P3 Fig. 1) runs and draws a non-blank PNG."""
import os
import subprocess
import sys

import numpy as np

import dustflow

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_fig1_draws_the_paths(tmp_path):
    png = tmp_path / "fig1.png"
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(dustflow.__file__)))
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=package_dir)
    subprocess.run([sys.executable, os.path.join(ROOT, "python", "examples", "fig1.py"), str(png),
                    "20"], check=True, cwd=tmp_path, env=env, timeout=240)
    assert png.is_file()
    import matplotlib.image
    img = matplotlib.image.imread(str(png))[..., :3]
    assert img.shape[0] > 200 and img.shape[1] > 300
    drawn = np.any(img < 0.9, axis=-1)  # pixels darker than near-white
    assert 0.005 < drawn.mean() < 0.5, drawn.mean()
    # coloured path pixels (not grey axes or contours): the grains were drawn
    colour = img.max(axis=-1) - img.min(axis=-1) > 0.2
    assert colour.sum() > 200, colour.sum()
