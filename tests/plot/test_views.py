"""Every view renders on a small real run; the PNGs are checked pixel by pixel:
the expected size, more than one colour in the plot area, and dark path pixels
at the data locations (and not everywhere)."""
import os
import subprocess
import unittest

import matplotlib.pyplot as plt
import numpy as np

import support
from dustflow_plot import cells_from_grid, open_fields, open_mhd, open_trajectories
from dustflow_plot import views as V
from dustflow_plot.common import CELL_CMAP, save_figure


class ViewsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = support.Sample.get()
        cls.traj = open_trajectories(cls.s.run)
        cls.variant = open_trajectories(cls.s.variant)
        cls.fields = open_fields(cls.s.fields)

    def render(self, fig, name, size):
        path = self.s.path(name)
        save_figure(fig, path)
        img = support.read_png(path)
        self.assertEqual(img.shape[:2], (size[1], size[0]), f"{name}: pixel size")
        return img

    def check_plot_area(self, fig, ax, img, min_colours=2):
        box = support.axes_box(fig, ax)
        n = support.n_colours(img, box)
        self.assertGreater(n, min_colours - 1, "the plot area is a single colour")
        r0, r1, c0, c1 = box
        dark = (img[r0:r1, c0:c1].max(axis=-1) < 0.2).mean()
        self.assertLess(dark, 0.3, "the plot area is mostly black")
        return box

    def check_path(self, fig, ax, img, x, y, z=None, n=12, radius=3):
        """Dark pixels at n points along the data path, inside the axes."""
        k = np.linspace(0, len(x) - 1, n).astype(int)
        rows, cols = support.data_to_pixel(fig, ax, np.asarray(x)[k], np.asarray(y)[k],
                                           None if z is None else np.asarray(z)[k])
        hits = [support.dark_near(img, r, c, radius) for r, c in zip(rows, cols)]
        self.assertTrue(all(hits), f"path pixels missing at {np.flatnonzero(~np.array(hits))}")
        return rows, cols

    def check_not_everywhere(self, img, rows, cols, shift=25):
        """Control: the same points shifted off the path are mostly not dark."""
        off = [support.dark_near(img, r + shift, c, 1) for r, c in zip(rows, cols)]
        self.assertLess(np.mean(off), 0.5, "dark pixels everywhere, not just on the paths")

    # ------------------------------------------------------------ views
    def test_paths_with_field_inset_and_variant(self):
        fig = V.paths_figure([self.traj, self.variant], fields=self.fields, inset="auto",
                             run_labels=["radial", "off"], size=(6.0, 4.5), dpi=80)
        img = self.render(fig, "paths.png", (480, 360))
        ax, iax = fig.dustflow_axes["main"], fig.dustflow_axes["inset"]
        self.assertIsNotNone(iax)
        self.check_plot_area(fig, ax, img, min_colours=50)   # a colour map, not flat
        g = self.traj["g22"]   # top right of the grid: far from the inset
        rows, cols = self.check_path(fig, ax, img, g.rho.values, g.z.values)
        self.check_not_everywhere(img, rows, cols)
        # the variant (dashed) grain sinks: its end point is drawn too
        gv = self.variant["g22"]
        r, c = support.data_to_pixel(fig, ax, gv.rho.values[-1:], gv.z.values[-1:])
        self.assertTrue(support.dark_near(img, r[0], c[0], 4))
        # the inset shows the start of a grain's path
        g0 = self.traj["g11"]
        r, c = support.data_to_pixel(fig, iax, g0.rho.values[:1], g0.z.values[:1])
        self.assertTrue(support.dark_near(img, r[0], c[0], 3))
        plt.close(fig)

    def test_paths_field_choice_and_log(self):
        fig = V.paths_figure([self.traj], fields=self.fields, field="tau", log=True)
        img = self.render(fig, "paths_tau.png", (640, 480))
        ax = fig.dustflow_axes["main"]
        self.check_plot_area(fig, ax, img, min_colours=50)
        # colour map follows the data: deep in the disc (z ~ 0) differs from above it
        rows, cols = support.data_to_pixel(fig, ax, [50.0, 50.0], [0.05, 2.9])
        deep, above = img[int(rows[0]), int(cols[0])], img[int(rows[1]), int(cols[1])]
        self.assertGreater(np.abs(deep - above).sum(), 0.3)
        plt.close(fig)

    def test_paths_without_fields(self):
        fig = V.paths_figure([self.traj], fields=None)
        img = self.render(fig, "paths_nofields.png", (640, 480))
        ax = fig.dustflow_axes["main"]
        self.check_plot_area(fig, ax, img)
        g = self.traj["g02"]
        self.check_path(fig, ax, img, g.rho.values, g.z.values)
        plt.close(fig)

    def test_timeline(self):
        fig = V.timeline_figure(self.traj, every=20.0, fields=self.fields, inset="auto")
        img = self.render(fig, "timeline.png", (640, 480))
        ax = fig.dustflow_axes["main"]
        self.check_plot_area(fig, ax, img)
        g = self.traj["g21"]
        rows, cols = self.check_path(fig, ax, img, g.rho.values, g.z.values, n=8)
        # dots at t = 0, 20, 40, 60 d with their labels
        texts = sorted({t.get_text() for t in ax.texts if t.get_visible()} - {""})
        self.assertEqual(texts, ["0", "20", "40", "60"])
        for t in (20.0, 40.0):
            r, c = support.data_to_pixel(fig, ax, [np.interp(t, g.time, g.rho)],
                                         [np.interp(t, g.time, g.z)])
            self.assertTrue(support.dark_near(img, r[0], c[0], 2), f"dot at {t} d")
        plt.close(fig)

    def test_paths3d(self):
        fig = V.paths3d_figure([self.traj], fields=self.fields, size=(6.4, 5.2), dpi=100)
        img = self.render(fig, "paths3d.png", (640, 520))
        ax = fig.dustflow_axes["main"]
        self.check_plot_area(fig, ax, img, min_colours=10)
        g = self.traj["g12"]
        self.check_path(fig, ax, img, g.x.values, g.y.values, g.z.values, n=10, radius=3)
        plt.close(fig)

    def test_cells_from_table_and_grid(self):
        run = open_trajectories(self.s.cells_run)
        days = [0.0, 10.0, 30.0]
        fig = V.cells_figure(run, days, fields=self.fields, dpi=80)
        w, h = (int(round(v * 80)) for v in fig.get_size_inches())
        img = self.render(fig, "cells.png", (w, h))
        for ax, t in zip(fig.dustflow_axes["panels"], days):
            self.check_plot_area(fig, ax, img)
            verts, ratio, ok = run.cell_geometry(t)
            self.assertTrue(ok.all())
            norm = ax.collections[0].norm
            checked = 0
            for v, q in zip(verts, ratio):
                # pixels well inside the cell have its grey (V/V0 on the colour bar)
                inside = support.pixels_inside(fig, ax, img, v, margin=1)
                if len(inside) < 3:
                    continue   # a sheared cell thinner than a few pixels
                expect = np.array(CELL_CMAP(norm(q))[:3])
                self.assertLess(np.abs(np.median(inside, axis=0) - expect).max(), 0.08,
                                f"cell colour at {t} d (V/V0 = {q:.3g})")
                checked += 1
            self.assertGreater(checked, 0, f"no cell wide enough to check at {t} d")
        plt.close(fig)
        # same geometry without the table: --grid
        run2 = open_trajectories(self.s.run)
        cells_from_grid(run2, support.N_RHO, support.N_Z)
        fig = V.cells_figure(run2, [30.0], inset="auto", size=(5.0, 4.0), dpi=100)
        self.render(fig, "cells_grid.png", (500, 400))
        plt.close(fig)

    def test_snapshots_pluto_series(self):
        run = open_trajectories(self.s.require(self.s.ttau_run, "make-wind / mhd_wind"))
        mhd = open_mhd(self.s.wind, run=run)
        days = [0.0, 9.0]
        fig = V.snapshots_figure(run, mhd, days, size=(8.0, 3.0), dpi=100)
        img = self.render(fig, "snapshots_pluto.png", (800, 300))
        for ax, t in zip(fig.dustflow_axes["panels"], days):
            self.check_plot_area(fig, ax, img)
            pos = run.positions(t)
            r, c = support.data_to_pixel(fig, ax, pos.rho.values, pos.z.values)
            for rr, cc in zip(r, c):
                self.assertTrue(support.dark_near(img, rr, cc, 2), f"grain dot at {t} d")
            self.assertTrue([tx for tx in ax.texts if tx.get_text().lstrip("-").isdigit()])
        plt.close(fig)

    def test_variants_in_one_file(self):
        run = open_trajectories(self.s.require(self.s.variants_run, "[[variants]]"))
        fig = V.paths_figure([run], fields=self.fields, field="none")
        img = self.render(fig, "variants.png", (640, 480))
        ax = fig.dustflow_axes["main"]
        labels = ax.get_legend_handles_labels()[1]
        self.assertIn("radial", labels)
        self.assertIn("off", labels)
        styles = {ln.get_linestyle() for ln in ax.lines if len(ln.get_xdata()) > 2}
        self.assertEqual(styles, {"-", "--"})
        for key in ("radial/g20", "off/g20"):
            g = run.grain(key)
            self.check_path(fig, ax, img, g.rho.values, g.z.values, n=6, radius=4)
        plt.close(fig)

    def test_cells_real_table(self):
        run = open_trajectories(self.s.require(self.s.seeds_run, "[[seeds]] with cells"))
        days = [0.0, 30.0]
        fig = V.cells_figure(run, days, fields=self.fields, inset="auto", size=(8.0, 3.5),
                             dpi=100)
        img = self.render(fig, "cells_real.png", (800, 350))
        ax = fig.dustflow_axes["main"]
        self.check_plot_area(fig, ax, img)
        verts, ratio, ok = run.cell_geometry(0.0)
        inside = support.pixels_inside(fig, ax, img, verts[0], margin=1)
        self.assertGreater(len(inside), 3)
        self.assertLess(np.median(inside, axis=0).max(), 0.05)   # V/V0 = 1 is black
        plt.close(fig)

    def test_snapshots(self):
        mhd = open_mhd(self.s.mhd)
        days = [0.0, 20.0, 40.0]
        fig = V.snapshots_figure(self.traj, mhd, days, density_map=True, dpi=80, size=(9.0, 3.2))
        img = self.render(fig, "snapshots.png", (720, 256))
        for ax, t in zip(fig.dustflow_axes["panels"], days):
            self.check_plot_area(fig, ax, img, min_colours=30)
            pos = self.traj.positions(t)
            r, c = support.data_to_pixel(fig, ax, pos.rho.values, pos.z.values)
            for rr, cc in zip(r, c):
                self.assertTrue(support.dark_near(img, rr, cc, 2), f"grain dot at {t} d")
            # contour labels: decimal exponents of the gas density
            labels = [tx.get_text() for tx in ax.texts if tx.get_text().lstrip("-").isdigit()]
            self.assertTrue(labels, "density contour labels")
        # grey tails: at t = 40 d the position 3 days earlier is on a grey, not white, pixel
        ax = fig.dustflow_axes["panels"][2]
        g = self.traj["g22"]
        r, c = support.data_to_pixel(fig, ax, [np.interp(37.0, g.time, g.rho)],
                                     [np.interp(37.0, g.time, g.z)])
        self.assertTrue(support.dark_near(img, r[0], c[0], 2, level=0.75))
        plt.close(fig)

    # ------------------------------------------------------- figure defects
    def check_title_inside(self, fig, text_artist):
        fig.canvas.draw()
        bb = text_artist.get_window_extent()
        self.assertGreaterEqual(bb.x0, 2.0, "title clipped at the left edge")
        self.assertLessEqual(bb.x1, fig.bbox.width - 2.0, "title clipped at the right edge")

    def test_long_titles_fit_and_name_only_drawn_line_styles(self):
        run = open_trajectories(self.s.run)
        run.title = ("Herbig Ae inner rim, radiation pressure with the non-radial component of "
                     "the grey radiative-equilibrium field (P3 Fig. 1, dashed lines)")
        for fig in (V.paths_figure([run], fields=self.fields, inset="auto"),
                    V.timeline_figure(run, every=20.0, inset="auto")):
            ax = fig.dustflow_axes["main"]
            self.check_title_inside(fig, ax.title)
            text = ax.title.get_text()
            # one run alone is drawn solid (paths) or dotted (timeline): no "dashed"
            self.assertNotIn("dashed", text)
            self.assertIn("(P3 Fig. 1)", text)
            self.assertIn("non-radial component", text)
            img = self.render(fig, f"title_{fig.dustflow_view}.png", (640, 480))
            # dark title pixels in the top band, none in the outermost columns
            band = img[:int(0.1 * img.shape[0])]
            self.assertTrue((band.max(axis=-1) < 0.3).any(), "no title pixels")
            plt.close(fig)
        # the styles that are drawn stay named: two variants, solid and dashed
        run = open_trajectories(self.s.require(self.s.variants_run, "[[variants]]"))
        run.title = "rim: radial-only (solid), off (dashed), P3 Fig. 1 (dotted lines)"
        fig = V.paths_figure([run], fields=self.fields, field="none")
        text = fig.dustflow_axes["main"].title.get_text().replace("\n", " ")
        self.assertEqual(text, "rim: radial-only (solid), off (dashed), P3 Fig. 1")
        plt.close(fig)

    def test_inset_tick_labels_readable_and_apart(self):
        fig = V.paths_figure([self.traj], fields=self.fields, inset="auto")
        fig.canvas.draw()
        iax = fig.dustflow_axes["inset"]
        boxes = []
        for lab in iax.get_xticklabels() + iax.get_yticklabels():
            if lab.get_visible() and lab.get_text():
                self.assertGreaterEqual(lab.get_fontsize(), 7.0, "inset tick label size [pt]")
                boxes.append(lab.get_window_extent())
        self.assertGreaterEqual(len(boxes), 4)
        for i, a in enumerate(boxes):
            for b in boxes[i + 1:]:
                self.assertFalse(a.overlaps(b), f"inset tick labels overlap: {a} {b}")
        plt.close(fig)

    def test_paths_leaving_the_fields_grid_are_noted(self):
        notes = []
        narrow = self.fields.isel(rho=slice(0, 10))    # rho <= 43.8 R*: the paths leave it
        fig = V.paths_figure([self.traj], fields=narrow, notes=notes.append)
        plt.close(fig)
        self.assertTrue([n for n in notes if "does not cover the paths" in n], notes)
        notes.clear()
        fig = V.paths_figure([self.traj], fields=self.fields, notes=notes.append)
        plt.close(fig)
        self.assertFalse([n for n in notes if "does not cover" in n], notes)

    def test_cells_compressed_and_tau_contours_distinct(self):
        run = open_trajectories(self.s.cells_run)
        t = 30.0
        verts, ratio, ok = run.cell_geometry(t)
        vmin = float(np.median(ratio[ok]))     # half the cells below the scale
        fig = V.cells_figure(run, [t], fields=self.fields, vmin=vmin, size=(6.4, 4.8), dpi=100)
        img = self.render(fig, "cells_colours.png", (640, 480))
        ax = fig.dustflow_axes["main"]
        checked = 0
        for v, q in zip(verts[ok], ratio[ok]):
            inside = support.pixels_inside(fig, ax, img, v, margin=1)
            if q >= vmin or len(inside) < 3:
                continue
            r, g, b = np.median(inside, axis=0)
            # compressed: blue, far from the black of V/V0 = vmin and of the contours
            self.assertGreater(b - r, 0.3, f"compressed cell (V/V0 = {q:.3g}) not blue")
            checked += 1
        self.assertGreater(checked, 0, "no compressed cell wide enough to check")
        # the tau = 1 contour is orange, not black
        from dustflow_plot.common import fields_tau, tau_contour_polyline
        poly = tau_contour_polyline(*fields_tau(self.fields), level=1.0)
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        poly = poly[(poly[:, 0] > x0) & (poly[:, 0] < x1) & (poly[:, 1] > y0) & (poly[:, 1] < y1)]
        self.assertGreater(len(poly), 5)
        rows, cols = support.data_to_pixel(fig, ax, poly[::5, 0], poly[::5, 1])
        orange = 0
        for rr, cc in zip(rows, cols):
            sub = img[int(rr) - 2:int(rr) + 3, int(cc) - 2:int(cc) + 3].reshape(-1, 3)
            orange += bool(((sub[:, 0] > 0.8) & (sub[:, 2] < 0.4) & (sub[:, 1] > 0.4)).any())
        self.assertGreater(orange, 0.7 * len(rows), "tau = 1 contour pixels not orange")
        plt.close(fig)


class EscapingTimelineTest(unittest.TestCase):
    """timeline on the default Herbig Ae run: the grains escaping after about 15 d get
    dots labelled in days along their paths, not only their "0"."""

    @classmethod
    def setUpClass(cls):
        cls.s = support.Sample.get()
        cls.path = cls.s.path("herbig_300d.nc")
        r = subprocess.run([cls.s.bin, "run", os.path.join(support.ROOT, "inputs",
                                                           "herbig_ae_rim.toml"),
                            "-o", cls.path, "-q", "--set", "integrator.t_end_days=300"],
                           capture_output=True, text=True, timeout=300,
                           cwd=support.ROOT)
        if r.returncode != 0:
            raise RuntimeError(r.stderr)
        # the radial-only and band-field grains (the sublimation rim's leave too, labels thinned
        # where their paths crowd)
        whole = open_trajectories(cls.path)
        cls.herbig = whole.only_variant("field") if "field" in whole.variants else whole

    def test_escaping_grains_labelled_along_their_paths(self):
        esc = [g for g in self.herbig if g.attrs.get("status_name") == "escaped_outward"]
        self.assertTrue(esc, "the default run has escaping grains")
        fig = V.timeline_figure(self.herbig)   # a 50-d step: the escaping paths end at ~15 d
        path = self.s.path("timeline_escape.png")
        save_figure(fig, path)
        img = support.read_png(path)
        ax = fig.dustflow_axes["main"]
        for g in esc:
            tt = g.time.values
            labels = [tx for tx in ax.texts if tx.get_visible() and tx.get_text()
                      and float(tx.get_text()) <= tt[-1] + 1e-9
                      and np.hypot(tx.xy[0] - np.interp(float(tx.get_text()), tt, g.rho.values),
                                   tx.xy[1] - np.interp(float(tx.get_text()), tt, g.z.values))
                      < 1e-6]
            later = [tx for tx in labels if float(tx.get_text()) > 0]   # "0" may be thinned
            self.assertGreaterEqual(len(later), 2, f"{g.attrs['label']}: labels "
                                    f"{[tx.get_text() for tx in labels]}")
            t = float(labels[-1].get_text())
            r, c = support.data_to_pixel(fig, ax, [np.interp(t, tt, g.rho.values)],
                                         [np.interp(t, tt, g.z.values)])
            self.assertTrue(support.dark_near(img, r[0], c[0], 2), f"dot at {t} d")
        plt.close(fig)


if __name__ == "__main__":
    unittest.main()
