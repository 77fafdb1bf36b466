"""dustflow-plot fates: on a small real seeded ensemble (two variants over grain radius x start
tau at the Herbig Ae rim), the fate counts add up to the ensemble, the CSV on stdout matches the
netCDF file read independently, and the map's pixels have the colours of the table's values."""
import contextlib
import csv
import io
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import support
import matplotlib
from dustflow_plot import cli, fates
from dustflow_plot.reader import open_trajectories

FIELD = os.path.join(support.ROOT, "inputs", "herbig_ae_rim_field.nc")
RADII, N_RHO, N_TAU = (0.3, 2.0, 8.0), 2, 3
CONFIG = f"""
[radiation]
mode = "radial"
[integrator]
t_end_days = 40.0
[events]
sublimation_temperature_k = 1450.0
[output]
cadence_days = 5.0
title = "fates test run"
[[seeds]]
kind = "grid"
rho_rstar = [45.0, 47.0]
tau = [0.03, 1.0]
n_rho = {N_RHO}
n_tau = {N_TAU}
radius_um = [{", ".join(str(r) for r in RADII)}]
[[variants]]
name = "field"
set = ["radiation.mode=\\"field\\"", "radiation.field_file=\\"{FIELD}\\""]
[[variants]]
name = "radial"
set = ["radiation.mode=\\"radial\\""]
"""


def plot(*args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(list(args))
    return rc, out.getvalue(), err.getvalue()


class FatesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="dustflow_fates_test_")
        cls.addClassCleanup(shutil.rmtree, cls.dir, True)
        cfg = os.path.join(cls.dir, "fates.toml")
        with open(cfg, "w") as fh:
            fh.write(CONFIG)
        cls.run_path = os.path.join(cls.dir, "fates.nc")
        r = subprocess.run([support.binary(), "run", cfg, "-q", "-o", cls.run_path],
                           capture_output=True, text=True, timeout=170)
        if r.returncode != 0:
            raise RuntimeError(r.stderr)
        cls.png = os.path.join(cls.dir, "fates.png")
        cls.rc, cls.stdout, cls.stderr = plot("fates", cls.run_path, "-o", cls.png)
        cls.rows = list(csv.DictReader(io.StringIO(cls.stdout)))

    def test_fate_counts_add_up_to_the_ensemble(self):
        self.assertEqual(self.rc, 0, self.stderr)
        per_cell = N_RHO
        n_total = 0
        for row in self.rows:
            n = int(row["n"])
            self.assertEqual(n, per_cell, row)
            self.assertEqual(sum(int(row[f"n_{f}"]) for f in fates.FATES), n, row)
            self.assertAlmostEqual(sum(float(row[f"fraction_{f}"]) for f in fates.FATES), 1.0)
            n_total += n
        ds = netCDF4_dataset(self.run_path)
        self.assertEqual(n_total, ds.dimensions["trajectory"].size)
        self.assertEqual(len(self.rows), 2 * len(RADII) * N_TAU)   # variants x radii x taus
        # Every variant has all of its grains.
        for v in ("field", "radial"):
            self.assertEqual(sum(int(r["n"]) for r in self.rows if r["variant"] == v),
                             len(RADII) * N_TAU * N_RHO)

    def test_csv_matches_the_netcdf(self):
        ds = netCDF4_dataset(self.run_path)
        status_names = ds["status"].flag_meanings.split()
        variant_names = ds["variant"].flag_meanings.split()
        row_size = ds["rowSize"][:]
        first = np.concatenate([[0], np.cumsum(row_size)[:-1]])
        tau0 = ds["tau"][:][first]
        cells = {}
        for i in range(ds.dimensions["trajectory"].size):
            key = (variant_names[int(ds["variant"][i])], float(ds["grain_radius"][i]),
                   float(f"{tau0[i]:.3g}"))
            cells.setdefault(key, []).append(i)
        self.assertEqual(len(cells), len(self.rows))
        for row in self.rows:
            idx = cells[(row["variant"], float(row["grain_radius_um"]), float(row["start_tau"]))]
            status = [status_names[int(ds["status"][i])] for i in idx]
            escaped = [i for i, s in zip(idx, status)
                       if s in ("escaped_outward", "left_domain_vertically")]
            self.assertEqual(int(row["n_escaped"]), len(escaped))
            self.assertEqual(int(row["n_accreted"]), status.count("accreted_inward"))
            self.assertEqual(int(row["n_sublimated"]), status.count("sublimated"))
            self.assertEqual(int(row["n_reached_t_end"]), status.count("reached_t_end"))
            t_esc = float(row["median_time_to_escape_d"])
            if escaped:
                self.assertAlmostEqual(t_esc, float(np.median(ds["time_to_fate"][escaped])),
                                       places=6)
                # time_to_fate is the end time of an escaped grain
                np.testing.assert_allclose(ds["time_to_fate"][escaped], ds["end_time"][escaped])
            else:
                self.assertTrue(math.isnan(t_esc))
            self.assertAlmostEqual(float(row["median_time_above_1000K_d"]),
                                   float(np.median(ds["time_above_1000K"][idx])), places=6)

    def test_summary_matches_the_netcdf(self):
        rc, out, err = plot("fates", self.run_path, "--summary", "--layer-tau", "0.2", "-o",
                            os.path.join(self.dir, "summary.png"))
        self.assertEqual(rc, 0, err)
        summary = {r["variant"]: r for r in csv.DictReader(io.StringIO(out))}
        ds = netCDF4_dataset(self.run_path)
        status_names = ds["status"].flag_meanings.split()
        variant_names = ds["variant"].flag_meanings.split()
        first = np.concatenate([[0], np.cumsum(ds["rowSize"][:])[:-1]])
        tau0 = ds["tau"][:][first]
        self.assertEqual(set(summary), set(variant_names))
        for v, row in summary.items():
            idx = [i for i in range(ds.dimensions["trajectory"].size)
                   if variant_names[int(ds["variant"][i])] == v]
            layer = [i for i in idx if float(f"{tau0[i]:.3g}") <= 0.2]
            esc = {i for i in layer if status_names[int(ds["status"][i])]
                   in ("escaped_outward", "left_domain_vertically")}
            self.assertEqual(int(row["n"]), len(idx))
            self.assertEqual(int(row["n_layer"]), len(layer))
            self.assertAlmostEqual(float(row["layer_escaped_fraction"]), len(esc) / len(layer))
            radii = {float(ds["grain_radius"][i]) for i in esc}
            largest = float(row["largest_escaping_radius_um"])
            if radii:
                self.assertAlmostEqual(largest, max(radii), places=6)
            else:
                self.assertTrue(math.isnan(largest))
            for key, grains in (("all", idx), ("layer", layer)):
                self.assertAlmostEqual(float(row[f"median_time_above_1000K_{key}_d"]),
                                       float(np.median(ds["time_above_1000K"][grains])), places=6)

    def test_the_ensemble_has_more_than_one_fate(self):
        # Not a target, a check that the map is not trivial: the field lifts grains out.
        self.assertGreater(sum(int(r["n_escaped"]) for r in self.rows if r["variant"] == "field"), 0)
        self.assertGreater(sum(int(r["n_reached_t_end"]) for r in self.rows), 0)

    def test_map_pixels_have_the_colours_of_the_table(self):
        run = open_trajectories(self.run_path)
        rows = fates.fates_table(run)
        fig = fates.fates_figure(run, rows)
        path = os.path.join(self.dir, "direct.png")
        fig.savefig(path)
        img = support.read_png(path)
        w, h = fig.get_size_inches() * fig.dpi
        self.assertEqual(img.shape[:2], (int(round(h)), int(round(w))))
        cmap = matplotlib.colormaps["cividis"]
        checked = 0
        for i, v in enumerate(("field", "radial")):
            ax = fig.fate_axes[i][0]     # fraction escaped, colour range [0, 1]
            if v == "field":   # escaped fractions 0, 0.5 and 1 at least: three colours
                self.assertGreater(support.n_colours(img, support.axes_box(fig, ax)), 2)
            for r in (r for r in rows if r["variant"] == v):
                row, col = support.data_to_pixel(fig, ax, [r["grain_radius_um"]], [r["start_tau"]])
                got = img[int(round(row[0])), int(round(col[0]))]
                want = np.array(cmap(r["fraction_escaped"])[:3])
                np.testing.assert_allclose(got, want, atol=0.02, err_msg=str(r))
                checked += 1
        self.assertEqual(checked, len(rows))
        import matplotlib.pyplot as plt
        plt.close(fig)

    def test_written_png_and_bad_level(self):
        self.assertTrue(os.path.getsize(self.png) > 0)
        rc, _, err = plot("fates", self.run_path, "--level", "1234", "-o",
                          os.path.join(self.dir, "x.png"))
        self.assertEqual(rc, 2)
        self.assertIn("time_above_1234K", err)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "x.png")))


def netCDF4_dataset(path):
    import netCDF4
    ds = netCDF4.Dataset(path)
    ds.set_auto_mask(False)
    return ds


if __name__ == "__main__":
    unittest.main()
