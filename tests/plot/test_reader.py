"""open_trajectories and friends on a real dustflow run."""
import ast
import os
import shutil
import unittest

import numpy as np
import xarray as xr

import support
from dustflow_plot import (DustflowInputError, cells_from_grid, field_variable, open_fields,
                           open_mhd, open_trajectories)
from dustflow_plot.reader import cell_volume


class ReaderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.s = support.Sample.get()
        cls.traj = open_trajectories(cls.s.run)

    def test_ragged_array_split_per_grain(self):
        raw = xr.load_dataset(self.s.run, decode_times=False)
        sizes = raw.rowSize.values
        self.assertEqual(len(self.traj), support.N_RHO * support.N_Z)
        self.assertEqual(self.traj.labels[:3], ["g00", "g10", "g20"])
        start = 0
        for g, n in zip(self.traj, sizes):
            self.assertIsInstance(g, xr.Dataset)
            self.assertEqual(g.sizes["time"], n)
            np.testing.assert_array_equal(g.rho.values, raw.rho.values[start:start + n])
            np.testing.assert_array_equal(g.time.values, raw.time.values[start:start + n])
            start += n
        g = self.traj["g11"]
        self.assertAlmostEqual(float(g.rho[0]), 45.5, places=9)
        self.assertAlmostEqual(float(g.z[0]), 2.15, places=9)
        self.assertEqual(g.time.attrs["units"], "days since 2000-01-01 00:00:00")
        self.assertEqual(g.rho.attrs["unit_name"], "R_star")
        self.assertEqual(g.attrs["status_name"], "reached_t_end")
        self.assertAlmostEqual(g.attrs["grain_radius"], 2.0)
        np.testing.assert_allclose(np.hypot(g.x, g.y), g.rho, rtol=1e-12)
        self.assertEqual(self.traj.t_max, support.T_END)

    def test_events_table(self):
        ev = self.traj.events
        raw = xr.load_dataset(self.s.run, decode_times=False)
        self.assertEqual(ev.sizes.get("event", 0), raw.sizes["event"])
        if ev.sizes["event"]:
            self.assertIn("kind_name", ev)
            self.assertTrue(set(ev.kind_name.values) <= {"r_min", "r_max", "z_limit", "tau_0p1",
                                                         "tau_1"})
            i = int(ev.trajectory[0])
            self.assertEqual(ev.label.values[0], self.traj.labels[i])

    def test_positions_interpolate(self):
        g = self.traj["g00"]
        t = 10.5
        pos = self.traj.positions(t)
        self.assertTrue(pos.alive.all())
        self.assertAlmostEqual(float(pos.rho[0]), 0.5 * float(g.rho[10] + g.rho[11]), places=12)
        late = self.traj.positions(support.T_END + 5)
        self.assertFalse(late.alive.any())
        self.assertTrue(np.isnan(late.rho).all())
        self.assertEqual(len(self.traj.output_times()), int(support.T_END / support.CADENCE) + 1)

    def test_select(self):
        self.assertEqual(self.traj.select(["g0*"]), [0, 3, 6])
        with self.assertRaises(DustflowInputError) as cm:
            self.traj.select(["nope"])
        self.assertIn("g00", str(cm.exception))

    def test_cells_absent_then_from_grid_and_table(self):
        run = open_trajectories(self.s.run)
        self.assertIsNone(run.cells)
        with self.assertRaises(DustflowInputError) as cm:
            run.cell_geometry(0.0)
        self.assertIn("cell_corners", str(cm.exception))
        cells = cells_from_grid(run, support.N_RHO, support.N_Z)
        self.assertEqual(cells.sizes["cell"], 4)
        verts, ratio, ok = run.cell_geometry(0.0)
        self.assertTrue(ok.all())
        np.testing.assert_allclose(ratio, 1.0)
        np.testing.assert_allclose(verts[0], [[45, 1.9], [45.5, 1.9], [45.5, 2.15], [45, 2.15]])
        stored = open_trajectories(self.s.cells_run)
        np.testing.assert_array_equal(stored.cells.corners.values, cells.corners.values)
        v1, r1, _ = stored.cell_geometry(30.0)
        v2, r2, _ = run.cell_geometry(30.0)
        np.testing.assert_allclose(r1, r2)
        with_ratio = open_trajectories(self.s.cells_ratio_run)
        _, r3, _ = with_ratio.cell_geometry(15.0)
        np.testing.assert_allclose(r3, [1.5 + 0.5 * k for k in range(4)])  # stored values used
        with self.assertRaises(DustflowInputError):
            cells_from_grid(run, 2, 2)

    def test_variants(self):
        run = open_trajectories(self.s.require(self.s.variants_run, "[[variants]]"))
        self.assertEqual(run.variants, ["radial", "off"])
        self.assertEqual(len(run), 2 * support.N_RHO * support.N_Z)
        self.assertEqual(run["g00"].attrs["variant_name"], "radial")
        off = run.grain("off/g00")
        self.assertEqual(off.attrs["variant_name"], "off")
        self.assertEqual(run.select(["off/*"]), list(range(9, 18)))
        self.assertEqual(run.select(["g00"]), [0, 9])

    def test_one_variant_of_a_cell_run(self):
        """only_variant keeps one [[variants]] entry: its grains, and its cells with the corner
        indices renumbered onto them (the same V/V0 as in the whole file)."""
        run = open_trajectories(self.s.require(self.s.seeds_variants_run,
                                               "[[seeds]] cells with [[variants]]"))
        self.assertEqual(run.variants, ["radial", "off"])
        self.assertEqual(run.cells.sizes["cell"], 2 * 3 * 2)
        off = run.only_variant("off")
        self.assertEqual(len(off.grains), len(run.grains) // 2)
        self.assertEqual({g.attrs["variant_name"] for g in off.grains}, {"off"})
        self.assertEqual(off.cells.sizes["cell"], 3 * 2)
        corners = off.cells["corners"].values
        self.assertEqual(corners.min(), 0)
        self.assertEqual(corners.max(), len(off.grains) - 1)
        whole = [i for i, row in enumerate(run.cells["corners"].values)
                 if run.grains[row[0]].attrs["variant_name"] == "off"]
        np.testing.assert_array_equal(off.cells["volume_ratio"].values,
                                      run.cells["volume_ratio"].values[whole])
        with self.assertRaises(DustflowInputError) as e:
            run.only_variant("field")
        self.assertIn("radial, off", str(e.exception))

    def test_real_cell_table(self):
        """dustflow's own cell table: the stored V/V0 agrees with the
        reader's 2 pi rho_c A from the corner positions."""
        run = open_trajectories(self.s.require(self.s.seeds_run, "[[seeds]] with cells"))
        cells = run.cells
        self.assertEqual(cells.sizes["cell"], 3 * 2)
        self.assertIn("volume_ratio", cells)
        v0, r0, ok0 = run.cell_geometry(0.0)
        self.assertTrue(ok0.all())
        np.testing.assert_allclose(r0, 1.0)
        np.testing.assert_allclose(cell_volume(v0), cells.volume0.values, rtol=1e-9)
        for t in (20.0, 60.0):
            v, stored, ok = run.cell_geometry(t)
            computed = cell_volume(v) / cell_volume(v0)
            np.testing.assert_allclose(stored[ok], computed[ok], rtol=1e-6)

    def test_pluto_fixtures(self):
        from dustflow.files.pluto import open_pluto
        support.needs_shared(self, "fixtures/pluto/cylindrical-2d-dbl")
        support.needs_shared(self, "fixtures/pluto/polar-2d-flt")
        cyl = os.path.join(support.PLUTO_FIXTURES, "cylindrical-2d-dbl")
        m = open_pluto(cyl, density_unit_kg_m3=2.0, time_unit_s=86400.0)
        np.testing.assert_allclose(m.times, [0.0, 4.994092, 9.98998, 15.0])
        self.assertEqual(m.X.shape, (90, 50))                        # (x2 = z, x1 = R)
        self.assertAlmostEqual(float(m.X[0, 0]), 0.1)               # cell centres
        raw = np.fromfile(os.path.join(cyl, "data.0001.dbl"), "<f8", count=50 * 90)
        logd, _ = m.at(m.times[1])
        np.testing.assert_allclose(10 ** logd.ravel(), 2.0 * raw)  # rho0 = 2 kg m-3
        # a listed dump missing on disc is skipped, with a note
        part = self.s.path("pluto_missing")
        shutil.copytree(cyl, part)
        os.remove(os.path.join(part, "data.0002.dbl"))
        m = open_pluto(part, density_unit_kg_m3=1.0, time_unit_s=86400.0)
        self.assertEqual(len(m.times), 3)
        self.assertIn("data.0002.dbl", m.notes[0])
        with self.assertRaises(DustflowInputError) as cm:
            open_pluto(part, time_unit_s=86400.0)                  # no density unit
        self.assertIn("--density-unit", str(cm.exception))
        with self.assertRaises(DustflowInputError) as cm:
            open_mhd(os.path.join(support.PLUTO_FIXTURES, "polar-2d-flt"), density_unit_kg_m3=1)
        self.assertIn("POLAR", str(cm.exception))

    def test_pluto_series_of_a_run(self):
        run = open_trajectories(self.s.require(self.s.ttau_run, "make-wind / mhd_wind"))
        from dustflow.files.pluto import mhd_folder_of_run
        folder = mhd_folder_of_run(run)
        self.assertEqual(os.path.realpath(folder), os.path.realpath(self.s.wind))
        m = open_mhd(folder, run=run)                  # units from the run + dustflow_wind.toml
        self.assertAlmostEqual(m.times[1], 0.232, places=6)   # 0.1 P*, in days
        self.assertGreaterEqual(m.times[-1], 10.0)
        logd, _ = m.at(3.3)
        self.assertTrue(-25 < np.nanmin(logd) < np.nanmax(logd) < 0)   # kg m-3

    def test_cell_volume(self):
        # unit square at rho in [10, 11]: V = 2 pi * 10.5 * 1
        sq = np.array([[10, 0], [11, 0], [11, 1], [10, 1]], float)
        self.assertAlmostEqual(cell_volume(sq), 2 * np.pi * 10.5)
        self.assertAlmostEqual(cell_volume(sq[::-1]), 2 * np.pi * 10.5)

    def test_fields_and_mhd(self):
        f = open_fields(self.s.fields)
        tau = field_variable(f, "tau")
        self.assertEqual(tau.dims, ("z", "rho"))
        with self.assertRaises(DustflowInputError) as cm:
            field_variable(f, "nonsense", self.s.fields)
        self.assertIn("f_theta", str(cm.exception))
        m = open_mhd(self.s.mhd)
        logd, t = m.at(2.5)
        d0, _ = m.at(0.0)
        d5, _ = m.at(5.0)
        np.testing.assert_allclose(10 ** logd, 0.5 * (10 ** d0 + 10 ** d5), rtol=1e-10)
        self.assertEqual(t.shape, logd.shape)

    def test_bad_files(self):
        with self.assertRaises(DustflowInputError) as cm:
            open_trajectories(self.s.fields)
        self.assertIn("fields file", str(cm.exception))
        with self.assertRaises(DustflowInputError) as cm:
            open_trajectories(self.s.empty)
        self.assertIn("empty run", str(cm.exception))
        with self.assertRaises(DustflowInputError) as cm:
            open_fields(self.s.run)
        self.assertIn("trajectory file", str(cm.exception))
        with self.assertRaises(DustflowInputError) as cm:
            open_mhd(self.s.fields)
        self.assertIn("MHD series", str(cm.exception))
        with self.assertRaises(DustflowInputError) as cm:
            open_trajectories(self.s.path("missing.nc"))
        self.assertIn("missing.nc: no such file", str(cm.exception))


class ModuleLayoutTest(unittest.TestCase):
    """The reader is split into errors, netCDF opening, trajectories, fields, MHD series and
    PLUTO modules, and the views into one module each; no module may import itself back
    through its relative imports (reader.py and pluto.py once imported each other)."""

    def relative_imports(self, package="dustflow_plot", root=None):
        root = root or os.path.join(support.ROOT, "python", *package.split("."))
        graph = {}
        for folder, _, files in os.walk(root):
            for f in (f for f in files if f.endswith(".py")):
                path = os.path.join(folder, f)
                parts = package.split(".") + os.path.relpath(path, root)[:-3].split(os.sep)
                pkg = parts[:-1]
                if parts[-1] == "__init__":
                    parts = pkg
                deps = set()
                with open(path) as fh:
                    tree = ast.parse(fh.read())
                for node in ast.walk(tree):
                    if isinstance(node, ast.ImportFrom) and node.level:
                        base = pkg[:len(pkg) - (node.level - 1)]
                        if node.module:
                            deps.add(".".join(base + [node.module]))
                        else:
                            deps.update(".".join(base + [a.name]) for a in node.names)
                    elif isinstance(node, ast.ImportFrom) and node.module:
                        deps.add(node.module)
                    elif isinstance(node, ast.Import):
                        deps.update(a.name for a in node.names)
                name = ".".join(parts)
                graph[name] = deps - {name}
        return graph

    def test_no_import_cycle(self):
        graph = {**self.relative_imports(), **self.relative_imports("dustflow.files")}
        for start in graph:
            seen, todo = set(), list(graph[start])
            while todo:
                m = todo.pop()
                if m not in seen:
                    seen.add(m)
                    todo.extend(graph.get(m, ()))
            self.assertNotIn(start, seen, f"{start} imports itself back")
        self.assertIn("dustflow.files.errors", graph["dustflow.files.pluto"])
        self.assertNotIn("dustflow.files", graph["dustflow.files.pluto"])

    def test_the_python_core_never_imports_the_plotting_package(self):
        core = self.relative_imports("dustflow")
        for module, deps in core.items():
            for d in deps:
                self.assertFalse(d.split(".")[0] in ("dustflow_plot", "matplotlib"),
                                 f"{module} imports {d}")

    def test_reader_names_are_the_modules_own(self):
        from dustflow.files import errors, fields, mhd, mhd_series, trajectories
        from dustflow_plot import reader
        self.assertIs(reader.DustflowInputError, errors.DustflowInputError)
        self.assertIs(reader.UsageError, errors.UsageError)
        self.assertIs(reader.open_trajectories, trajectories.open_trajectories)
        self.assertIs(reader.Run, trajectories.Run)
        self.assertIs(reader.open_fields, fields.open_fields)
        self.assertIs(reader.open_mhd, mhd.open_mhd)
        self.assertIs(reader.MHDSeries, mhd_series.MHDSeries)


if __name__ == "__main__":
    unittest.main()
