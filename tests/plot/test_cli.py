"""The dustflow-plot command and scripts/make_figures.sh, end to end (subprocesses),
including bad input: exit code 2 and a one-line message naming the file."""
import contextlib
import io
import os
import shutil
import stat
import subprocess
import types
import unittest
import unittest.mock

import numpy as np

import support
from dustflow_plot import cli


def plot_exe(*args, timeout=120):
    """The installed executable python/dustflow-plot, in a subprocess."""
    return subprocess.run([support.SCRIPT, *args], capture_output=True, text=True,
                          timeout=timeout, env=dict(os.environ, MPLBACKEND="Agg"))


def plot(*args):
    """cli.main in-process (same code path as the executable, without the start-up cost)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli.main(list(args))
        except SystemExit as e:   # argparse usage errors
            rc = e.code
    return types.SimpleNamespace(returncode=rc, stdout=out.getvalue(), stderr=err.getvalue())


class CliTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = support.Sample.get()

    def assertBadInput(self, r, *needles):
        self.assertEqual(r.returncode, 2, r.stderr)
        lines = [ln for ln in r.stderr.splitlines() if ln.strip() and "note:" not in ln]
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        for n in needles:
            self.assertIn(n, lines[0])

    def test_cells_of_several_variants_need_a_variant(self):
        run = self.s.require(self.s.seeds_variants_run, "[[seeds]] cells with [[variants]]")
        out = self.s.path("cells_variants.png")
        self.assertBadInput(plot("cells", run, "--days", "0,20", "-o", out),
                            "seeds_variants.nc", "--variant")
        self.assertFalse(os.path.exists(out))
        r = plot("cells", run, "--days", "0,20", "--variant", "off", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(out))
        self.assertBadInput(plot("cells", run, "--days", "0", "--variant", "x", "-o", out,
                                 "--force"), "no variant 'x'")

    def test_every_view_from_the_command_line(self):
        cases = [
            ("paths", [self.s.run, self.s.variant, "--inset"], (640, 480)),
            ("paths3d", [self.s.run], (640, 520)),
            ("timeline", [self.s.run, "--at", "0,15,30"], (640, 480)),
            ("cells", [self.s.run, "--grid", "3", "3", "--days", "0,20"], None),
            ("snapshots", [self.s.run, "--mhd", self.s.mhd, "--days", "0,30"], None),
        ]
        for view, args, size in cases:
            out = self.s.path(f"cli_{view}.png")
            r = plot(view, *args, "-o", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn(f"{view} -> {out}", r.stderr)
            img = support.read_png(out)
            if size:
                self.assertEqual(img.shape[:2], (size[1], size[0]), view)
            self.assertGreater(len(set(map(tuple, img.reshape(-1, 3)[::7].round(2)))), 2, view)

    def test_dustflow_plot_help_lists_the_views(self):
        r = subprocess.run([self.s.bin, "plot", "--help"], capture_output=True, text=True,
                           timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        for view in ("paths", "paths3d", "timeline", "cells", "snapshots", "animate", "fates",
                     "info"):
            self.assertRegex(r.stdout, rf"\n\s+{view}\b", f"{view} not listed")
        self.assertIn("P3 Fig. 3", r.stdout)     # with what each view draws

    def test_ttau_snapshots_draw_tau_surfaces_from_the_environment(self):
        run_path = self.s.require(self.s.ttau_run, "make-wind / mhd_wind")
        args = cli.build_parser().parse_args(
            ["snapshots", run_path, "--mhd", self.s.wind, "--days", "0,5",
             "--xlim", "5,9", "--ylim", "0,1.5", "--size", "8,3"])
        err = io.StringIO()
        with contextlib.redirect_stderr(err), unittest.mock.patch.dict(
                os.environ, {"DUSTFLOW_BINARY": self.s.bin}):
            fig = cli.make_figure("snapshots", args)
        self.assertIn("tau surfaces from the run's environment", err.getvalue())
        self.assertIsNotNone(fig.dustflow_tau, "no tau surfaces drawn")
        out = self.s.path("ttau_tau.png")
        from dustflow_plot.common import save_figure, tau_contour_polyline
        save_figure(fig, out)
        img = support.read_png(out)
        poly = tau_contour_polyline(*fig.dustflow_tau, level=1.0)
        self.assertIsNotNone(poly, "the environment has a tau = 1 surface in the view")
        for ax in fig.dustflow_axes["panels"]:
            (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
            keep = ((poly[:, 0] > x0 + 0.05) & (poly[:, 0] < x1 - 0.05) &
                    (poly[:, 1] > y0 + 0.05) & (poly[:, 1] < y1 - 0.05))
            pts = poly[keep]
            self.assertGreater(len(pts), 3)
            rows, cols = support.data_to_pixel(fig, ax, pts[:, 0], pts[:, 1])
            hits = [support.dark_near(img, r, c, 2) for r, c in zip(rows, cols)]
            self.assertGreater(np.mean(hits), 0.6, "tau = 1 surface pixels missing")
        import matplotlib.pyplot as plt
        plt.close(fig)

    def test_inputs_fields_grids_cover_the_events_domain(self):
        import tomllib
        checked = 0
        for name in sorted(os.listdir(os.path.join(support.ROOT, "inputs"))):
            if not name.endswith(".toml"):
                continue
            with open(os.path.join(support.ROOT, "inputs", name), "rb") as fh:
                cfg = tomllib.load(fh)
            f, e = cfg.get("fields"), cfg.get("events", {})
            if not f or cfg.get("disc", {}).get("model", "herbig_ae") != "herbig_ae":
                continue
            # escaping grains run to r = r_max_rstar: the colour map must reach it
            self.assertGreaterEqual(f["rho_max_rstar"], e.get("r_max_rstar", 120.0), name)
            checked += 1
        self.assertGreater(checked, 0)

    def test_snapshots_find_the_runs_mhd_folder(self):
        run = self.s.require(self.s.ttau_run, "make-wind / mhd_wind")
        out = self.s.path("cli_snapshots_pluto.png")
        r = plot("snapshots", run, "--days", "0,5", "--density-map", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("[mhd] folder", r.stderr)
        self.assertGreater(support.n_colours(support.read_png(out), (20, 280, 60, 500)), 30)

    def test_default_output_next_to_run_and_info(self):
        d = self.s.path("default")
        os.makedirs(d, exist_ok=True)
        run = shutil.copy(self.s.run, d)
        shutil.copy(self.s.fields, d)
        r = plot("paths", run)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("no fields file", r.stderr)     # RUN_fields.nc found next to RUN
        self.assertEqual(support.read_png(os.path.join(d, "run_paths.png")).shape[:2], (480, 640))
        r = plot("info", self.s.run)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("9 grains", r.stdout)
        r = plot("info", self.s.run, "--config")
        self.assertIn("[[grains]]", r.stdout)

    def test_executable(self):
        out = self.s.path("exe_paths.png")
        r = plot_exe("paths", self.s.run, "-o", out, "--dpi", "50")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(support.read_png(out).shape[:2], (240, 320))
        self.assertBadInput(plot_exe("paths", self.s.empty), self.s.empty, "empty run")
        self.assertBadInput(plot_exe("paths", self.s.fields), self.s.fields,
                            "not a dustflow trajectory file", "fields file")
        r = plot_exe("--help")
        self.assertEqual(r.returncode, 0)
        for view in ("paths", "paths3d", "timeline", "cells", "snapshots", "animate"):
            self.assertIn(view, r.stdout)

    def test_bad_input(self):
        junk = self.s.path("junk.nc")
        with open(junk, "w") as fh:
            fh.write("not netcdf\n")
        self.assertBadInput(plot("paths", junk), junk, "not a netCDF file")
        self.assertBadInput(plot("paths", self.s.fields), self.s.fields,
                            "not a dustflow trajectory file", "fields file")
        self.assertBadInput(plot("paths", self.s.empty), self.s.empty, "empty run")
        self.assertBadInput(plot("animate", "paths", self.s.empty), self.s.empty, "empty run")
        self.assertBadInput(plot("paths", self.s.run, "--field", "bogus"), self.s.fields,
                            "'bogus'", "f_theta")
        self.assertBadInput(plot("paths", self.s.run, "--fields", self.s.run), self.s.run,
                            "not a dustflow fields file")
        self.assertBadInput(plot("cells", self.s.run, "--days", "0"), self.s.run, "cell_corners",
                            "cells = true")
        self.assertBadInput(plot("snapshots", self.s.run, "--days", "0"), self.s.run, "MHD series",
                            "[mhd]")
        self.assertBadInput(plot("snapshots", self.s.run, "--days", "0", "--mhd", self.s.fields),
                            self.s.fields, "gas_density", "MHD series")
        self.assertBadInput(plot("paths", self.s.path("nope.nc")), "nope.nc", "no such file")
        self.assertBadInput(plot("timeline", self.s.run, "--grains", "zz*"), self.s.run, "zz*")

    def test_an_existing_output_needs_force_and_no_input_or_device_is_replaced(self):
        out = self.s.path("force_paths.png")
        self.assertEqual(plot("paths", self.s.run, "-o", out, "--dpi", "40").returncode, 0)
        with open(out, "rb") as fh:
            before = fh.read()
        self.assertBadInput(plot("paths", self.s.run, "-o", out), out,
                            "the output file exists; use --force")
        self.assertBadInput(plot("fates", self.s.run, "-o", out), out, "use --force")
        with open(out, "rb") as fh:
            self.assertEqual(fh.read(), before)
        r = plot("paths", self.s.run, "-o", out, "--dpi", "50", "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(support.read_png(out).shape[:2], (240, 320))
        self.assertEqual([f for f in os.listdir(self.s.out) if ".tmp-" in f], [])
        run = shutil.copy(self.s.run, self.s.path("own.nc"))
        with open(run, "rb") as fh:
            run_bytes = fh.read()
        self.assertBadInput(plot("paths", run, "-o", run, "--force"), run,
                            "is an input of this command")
        with open(run, "rb") as fh:
            self.assertEqual(fh.read(), run_bytes)
        fifo = self.s.path("fifo.png")
        os.mkfifo(fifo)
        self.assertBadInput(plot("paths", self.s.run, "-o", fifo, "--force"), fifo,
                            "not a regular file")
        self.assertTrue(stat.S_ISFIFO(os.stat(fifo).st_mode))

    def test_sizes_and_resolutions_are_bounded_without_a_traceback(self):
        for args, needle in ((["--dpi", "100000"], "expected a resolution from 0 to 3000"),
                             (["--size", "nan,nan"], "expected finite numbers"),
                             (["--size", "0,4"], "expected W,H from 0 to 100 inch"),
                             (["--dpi", "inf"], "expected a positive number")):
            r = plot_exe("paths", self.s.run, "-o", self.s.path("big.png"), *args)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertIn(needle, r.stderr)
            self.assertNotIn("Traceback", r.stderr)
        out = self.s.path("big.png")
        self.assertBadInput(plot("paths", self.s.run, "-o", out, "--size", "100,50", "--dpi",
                                 "2000"), "200000 x 100000 pixel figure", "at most 32768")
        self.assertFalse(os.path.exists(out))

    def test_a_standard_output_that_cannot_be_written_is_exit_1_with_a_message(self):
        for view in (["fates", self.s.run], ["info", self.s.run]):
            with open("/dev/full", "w") as full:
                r = subprocess.run([support.SCRIPT, *view], stdout=full, stderr=subprocess.PIPE,
                                   text=True, timeout=120, env=dict(os.environ, MPLBACKEND="Agg"))
            self.assertEqual(r.returncode, 1, (view, r.stderr))
            self.assertEqual(r.stderr.strip(), "dustflow-plot: error: cannot write to standard "
                                               "output: No space left on device", view)
        cmd = f"set -o pipefail; {support.SCRIPT} info {self.s.run} --config | head -c 0"
        r = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("cannot write to standard output: Broken pipe", r.stderr)
        self.assertNotIn("Traceback", r.stderr)

    def test_make_figures_script(self):
        d = self.s.path("mf")
        os.makedirs(d, exist_ok=True)
        run = os.path.join(d, "scenario.nc")
        shutil.copy(self.s.run, run)
        env = dict(os.environ, DUSTFLOW_BINARY=self.s.bin, MPLBACKEND="Agg")
        r = subprocess.run([support.MAKE_FIGURES, run], capture_output=True, text=True,
                           env=env, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(d, "scenario_fields.nc")))  # made from the run
        img = support.read_png(os.path.join(d, "scenario_paths.png"))
        self.assertEqual(img.shape[:2], (480, 640))
        r = subprocess.run([support.MAKE_FIGURES, self.s.fields], capture_output=True, text=True,
                           env=env, timeout=60)
        self.assertEqual(r.returncode, 2)
        self.assertIn("not a dustflow trajectory file", r.stderr)


if __name__ == "__main__":
    unittest.main()
