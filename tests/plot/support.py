"""Shared fixtures for the dustflow-plot tests: a small real run made with the
dustflow binary ($DUSTFLOW_BINARY), its fields file, a variant run, copies
with a Lagrangian cell table, a synthetic MHD series in the expected layout,
and pixel checks on rendered PNGs."""
from __future__ import annotations

import atexit
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SHARED = os.environ.get("DUSTFLOW_SHARED_DIR", os.path.join(ROOT, "..", "shared"))  # or elsewhere
PLUTO_FIXTURES = os.path.join(SHARED, "fixtures", "pluto")


def needs_shared(test, relative):
    """Skips `test` (a unittest.TestCase) when ../shared/`relative` is absent, or fails it with
    DUSTFLOW_REQUIRE_SHARED=1 (scripts/run_tests.sh, the full suite); tests/support/shared_data.h
    is the C++ side."""
    path = os.path.join(SHARED, relative)
    if os.path.exists(path):
        return
    why = "needs ../shared/%s (%s is absent)" % (relative, path)
    if os.environ.get("DUSTFLOW_REQUIRE_SHARED") == "1":
        test.fail(why)
    test.skipTest(why)
sys.path.insert(0, os.path.join(ROOT, "python"))
os.environ.setdefault("MPLBACKEND", "Agg")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.image as mimage  # noqa: E402
import netCDF4  # noqa: E402

SCRIPT = os.path.join(ROOT, "python", "dustflow-plot")
MAKE_FIGURES = os.path.join(ROOT, "scripts", "make_figures.sh")
PYTHON = "/usr/bin/python3"

# 3 x 3 grid of grains (rho fastest) at the Herbig Ae rim, 60 days, output every day.
N_RHO, N_Z = 3, 3
RHOS, ZS = (45.0, 45.5, 46.0), (1.9, 2.15, 2.4)
T_END, CADENCE = 60.0, 1.0
CONFIG = """
[star]
luminosity_lsun = 35.0
temperature_k = 10000.0
radius_rsun = 2.0
mass_msun = 2.0
[disc]
model = "herbig_ae"
r_in_rstar = 44.28
p = 2.0
m = 1.25
h0 = 1800.0
rim_width_rin = 0.005
[grain]
radius_um = 2.0
density_kg_m3 = 3000.0
q_star = 2.0
[radiation]
mode = "radial"
[integrator]
t_end_days = {t_end}
[events]
r_min_rstar = 20.0
r_max_rstar = 120.0
max_z_over_rho = 0.5
tau_levels = [0.1, 1.0]
[output]
cadence_days = {cadence}
title = "plot test run"
[fields]
rho_min_rstar = 42.0
rho_max_rstar = 56.0
z_min_rstar = 0.0
z_max_rstar = 5.0
n_rho = 71
n_z = 51
""".format(t_end=T_END, cadence=CADENCE) + "".join(
    f'[[grains]]\nlabel = "g{i}{j}"\nrho_rstar = {r}\nz_rstar = {z}\n'
    for j, z in enumerate(ZS) for i, r in enumerate(RHOS))


# A real Lagrangian-cell run: a 4 x 3 grid between the tau = 0.1 and 1 surfaces.
SEEDS_CONFIG = """
[integrator]
t_end_days = 60.0
[output]
cadence_days = 2.0
title = "plot test cells"
[[seeds]]
kind = "grid"
label = "cell"
rho_rstar = [45.0, 46.5]
tau = [0.1, 1.0]
n_rho = 4
n_tau = 3
cells = true
"""
# A T Tau run in a synthetic MHD wind: the wind is a PLUTO series from make-wind.
TTAU_CONFIG = """
[star]
luminosity_lsun = 0.67
temperature_k = 3700.0
radius_rsun = 2.0
mass_msun = 0.5
[disc]
model = "mhd_wind"
[mhd]
directory = "wind"
[wind]
duration_days = 12.0
n_r = 60
n_theta = 50
[grain]
radius_um = 4.0
density_kg_m3 = 1000.0
[radiation]
mode = "off"
[integrator]
t_end_days = 10.0
[events]
r_min_rstar = 3
r_max_rstar = 38
max_z_over_rho = 0.6
[output]
cadence_days = 0.2
title = "plot test T Tau"
""" + "".join(f"[[grains]]\nrho_rstar = {r}\nz_rstar = {z}\n"
              for r in (6.6, 7.0, 7.4) for z in (0.2, 0.4))
VARIANTS = """
[[variants]]
name = "radial"
set = []
[[variants]]
name = "off"
set = ["radiation.mode=off"]
"""


def binary():
    """$DUSTFLOW_BINARY (set by CTest: missing means a failure), else build/dustflow
    (the tests are skipped if absent)."""
    b = os.environ.get("DUSTFLOW_BINARY")
    if b:
        if not os.access(b, os.X_OK):
            raise RuntimeError(f"DUSTFLOW_BINARY={b} is not an executable "
                               "(build the dustflow target)")
        return b
    b = os.path.join(ROOT, "build", "dustflow")
    if not os.access(b, os.X_OK):
        raise unittest.SkipTest(f"dustflow binary not found ({b}); set DUSTFLOW_BINARY")
    return b


class Sample:
    """The sample input files, made once for a given dustflow binary and shared
    by the test processes (a cache directory keyed on the binary, its mtime and
    this file); each process writes its outputs to its own temporary directory."""

    _instance = None

    @classmethod
    def get(cls):
        if cls._instance is None:
            cls._instance = cls()
        return cls._instance

    def __init__(self):
        self.bin = binary()
        self.out = tempfile.mkdtemp(prefix="dustflow_plot_test_")
        atexit.register(shutil.rmtree, self.out, True)
        with open(__file__, "rb") as fh:
            key = hashlib.sha1(f"{os.path.realpath(self.bin)} {os.stat(self.bin).st_mtime_ns} "
                               .encode() + fh.read()).hexdigest()[:16]
        self.dir = os.path.join(tempfile.gettempdir(), f"dustflow_plot_sample_{key}")
        self.config = self.inp("sample.toml")
        self.run = self.inp("run.nc")
        self.variant = self.inp("run_off.nc")
        self.fields = self.inp("run_fields.nc")   # found automatically next to run.nc
        self.cells_run = self.inp("run_cells.nc")
        self.cells_ratio_run = self.inp("run_cells_ratio.nc")
        self.mhd = self.inp("mhd_series.nc")
        self.empty = self.inp("empty.nc")
        self.seeds_config = self.inp("seeds.toml")
        self.seeds_run = self.inp("seeds_cells.nc")       # real cell table ([[seeds]] cells)
        self.variants_config = self.inp("variants.toml")
        self.variants_run = self.inp("variants.nc")       # [[variants]] in one file
        self.seeds_variants_config = self.inp("seeds_variants.toml")
        self.seeds_variants_run = self.inp("seeds_variants.nc")  # cells of two variants
        self.ttau_config = self.inp("ttau.toml")
        self.wind = self.inp("wind")                      # PLUTO series (make-wind)
        self.ttau_run = self.inp("ttau.nc")               # its [mhd] directory is "wind"
        if not os.path.exists(os.path.join(self.dir, "complete")):
            self._build()

    def _build(self):
        import glob
        import time
        for old in glob.glob(os.path.join(tempfile.gettempdir(), "dustflow_plot_sample_*")):
            try:   # caches of older binaries, untouched for a day
                if time.time() - os.stat(old).st_mtime > 86400:
                    shutil.rmtree(old, True)
            except OSError:
                pass
        tmp = tempfile.mkdtemp(prefix="dustflow_plot_sample_tmp_")
        at = lambda name: os.path.join(tmp, os.path.basename(name))  # noqa: E731
        with open(at(self.config), "w") as fh:
            fh.write(CONFIG)
        self._dustflow("run", at(self.config), "-o", at(self.run), "-q")
        self._dustflow("run", at(self.config), "-o", at(self.variant), "-q",
                       "--set", "radiation.mode=off")
        self._dustflow("fields", at(self.config), "-o", at(self.fields))
        write_cell_table(at(self.run), at(self.cells_run), with_ratio=False)
        write_cell_table(at(self.run), at(self.cells_ratio_run), with_ratio=True)
        write_mhd_series(at(self.mhd))
        write_empty_run(at(self.empty))
        # Features of newer dustflow builds; the tests using them skip when they are missing.
        with open(at(self.seeds_config), "w") as fh:
            fh.write(SEEDS_CONFIG)
        self._dustflow("run", at(self.seeds_config), "-o", at(self.seeds_run), "-q",
                       optional=True)
        with open(at(self.variants_config), "w") as fh:
            fh.write(CONFIG + VARIANTS)
        self._dustflow("run", at(self.variants_config), "-o", at(self.variants_run), "-q",
                       optional=True)
        with open(at(self.seeds_variants_config), "w") as fh:
            fh.write(SEEDS_CONFIG + VARIANTS)
        self._dustflow("run", at(self.seeds_variants_config), "-o", at(self.seeds_variants_run),
                       "-q", optional=True)
        with open(at(self.ttau_config), "w") as fh:
            fh.write(TTAU_CONFIG)
        self._dustflow("make-wind", at(self.ttau_config), "-o", at(self.wind), "-q",
                       optional=True)
        if os.path.isdir(at(self.wind)):
            self._dustflow("run", at(self.ttau_config), "-o", at(self.ttau_run), "-q",
                           optional=True)
        open(os.path.join(tmp, "complete"), "w").close()
        try:
            os.rename(tmp, self.dir)          # atomic: parallel test processes are safe
        except OSError:                       # another process got there first
            shutil.rmtree(tmp, True)

    def inp(self, name):
        """A sample input file (shared, read only)."""
        return os.path.join(self.dir, name)

    def path(self, name):
        """An output file of this test process."""
        return os.path.join(self.out, name)

    def require(self, path, what):
        if not os.path.exists(path):
            raise unittest.SkipTest(f"this dustflow build does not support {what}")
        return path

    def _dustflow(self, *args, optional=False):
        r = subprocess.run([self.bin, *args], capture_output=True, text=True, timeout=120)
        if r.returncode != 0 and not optional:
            raise RuntimeError(f"dustflow {' '.join(args)} failed: {r.stderr}")


def grid_corners(n_rho=N_RHO, n_z=N_Z):
    k = lambda i, j: j * n_rho + i  # noqa: E731
    return np.array([[k(i, j), k(i + 1, j), k(i + 1, j + 1), k(i, j + 1)]
                     for j in range(n_z - 1) for i in range(n_rho - 1)])


def write_cell_table(src, dst, with_ratio):
    """Copy of a run with a Lagrangian-cell table appended, in dustflow's layout:
    cell_corners(cell, cell_corner) and optionally cell_volume_ratio(cell, cell_time)
    with cell_time(cell_time) [d] (hand-made values, to tell them from computed ones)."""
    shutil.copy(src, dst)
    corners = grid_corners()
    with netCDF4.Dataset(dst, "a") as ds:
        ds.createDimension("cell", len(corners))
        ds.createDimension("cell_corner", 4)
        v = ds.createVariable("cell_corners", "i4", ("cell", "cell_corner"))
        v[:] = corners
        v.long_name = "indices along trajectory of the four corner grains (counter-clockwise)"
        if with_ratio:
            ds.createDimension("cell_time", 3)
            t = ds.createVariable("cell_time", "f8", ("cell_time",))
            t[:] = [0.0, 30.0, 60.0]
            t.units = "d"
            r = ds.createVariable("cell_volume_ratio", "f8", ("cell", "cell_time"))
            r[:] = [[1.0, 2.0 + k, 4.0 + 2 * k] for k in range(len(corners))]
            r.units = "1"


def write_mhd_series(path, cylindrical=True):
    """A synthetic gas-density series in the expected layout (docs/plotting.md):
    gas_density(time, z, rho) [kg m-3] and tau(time, z, rho), snapshots every 5 d."""
    rho = np.linspace(42.0, 56.0, 57)
    z = np.linspace(0.0, 5.0, 41)
    t = np.arange(0.0, T_END + 0.1, 5.0)
    R, Z = np.meshgrid(rho, z)
    with netCDF4.Dataset(path, "w") as d:
        d.title = "synthetic MHD series (test)"
        for n, v in (("time", t), ("z", z), ("rho", rho)):
            d.createDimension(n, len(v))
        for n, v, u in (("time", t, "d"), ("z", z, "1391400000 m"), ("rho", rho, "1391400000 m")):
            x = d.createVariable(n, "f8", (n,))
            x[:] = v
            x.units = u
        g = d.createVariable("gas_density", "f8", ("time", "z", "rho"))
        g.units = "kg m-3"
        tau = d.createVariable("tau", "f8", ("time", "z", "rho"))
        for k, tt in enumerate(t):
            H = 0.014 * R * (1.0 + 0.2 * np.sin(tt / 10.0))
            g[k] = 1e-6 * (R / 45.0) ** -2 * np.exp(-Z ** 2 / (2 * H ** 2)) + 1e-14
            tau[k] = 1e3 * np.exp(-Z ** 2 / (2 * H ** 2)) * np.clip((R - 44.28) / 0.5, 0, 1)


def write_empty_run(path):
    """A trajectory file with the dustflow layout but no grain at all."""
    with netCDF4.Dataset(path, "w") as d:
        d.featureType = "trajectory"
        d.Conventions = "CF-1.8"
        d.createDimension("trajectory", 0)
        d.createDimension("obs", 0)
        d.createVariable("rowSize", "i4", ("trajectory",)).sample_dimension = "obs"
        for n in ("time", "rho", "phi", "z"):
            d.createVariable(n, "f8", ("obs",))


# ------------------------------------------------------------ pixel checks
def read_png(path):
    img = mimage.imread(path)
    return img[..., :3] if img.ndim == 3 else np.dstack([img] * 3)


def axes_box(fig, ax):
    """Pixel box (row0, row1, col0, col1) of an axes in the saved image."""
    bb = ax.get_window_extent()
    h = fig.bbox.height
    return (int(round(h - bb.y1)), int(round(h - bb.y0)), int(round(bb.x0)), int(round(bb.x1)))


def data_to_pixel(fig, ax, x, y, z=None):
    """(row, col) of data points in the saved image (3-D axes when z is given)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if z is not None:
        from mpl_toolkits.mplot3d import proj3d
        x, y, _ = proj3d.proj_transform(x, y, np.asarray(z, float), ax.get_proj())
    disp = ax.transData.transform(np.column_stack([x, y]))
    return fig.bbox.height - disp[:, 1], disp[:, 0]


def n_colours(img, box):
    r0, r1, c0, c1 = box
    sub = (img[r0:r1, c0:c1] * 255).astype(np.uint8).reshape(-1, 3)
    return len(np.unique(sub, axis=0))


def dark_near(img, row, col, radius=3, level=0.2):
    r, c = int(round(row)), int(round(col))
    sub = img[max(r - radius, 0):r + radius + 1, max(c - radius, 0):c + radius + 1]
    return bool(sub.size) and bool((sub.max(axis=-1) < level).any())


def pixels_inside(fig, ax, img, verts, margin=2):
    """RGB of the image pixels inside a data-space polygon and at least
    ``margin`` pixels away from its edges."""
    from matplotlib.path import Path
    rows, cols = data_to_pixel(fig, ax, verts[:, 0], verts[:, 1])
    poly = Path(np.column_stack([cols, rows]))
    r0, r1 = max(int(rows.min()) - 1, 0), min(int(rows.max()) + 2, img.shape[0])
    c0, c1 = max(int(cols.min()) - 1, 0), min(int(cols.max()) + 2, img.shape[1])
    rr, cc = np.mgrid[r0:r1, c0:c1]
    mask = poly.contains_points(np.column_stack([cc.ravel() + 0.5, rr.ravel() + 0.5]))
    mask = mask.reshape(rr.shape)
    for _ in range(margin):   # erode: keep pixels whose 4 neighbours are inside too
        m = np.zeros_like(mask)
        m[1:-1, 1:-1] = (mask[1:-1, 1:-1] & mask[:-2, 1:-1] & mask[2:, 1:-1] &
                         mask[1:-1, :-2] & mask[1:-1, 2:])
        mask = m
    return img[rr[mask], cc[mask]]
