"""scripts/rim_figure.py on a small mixture field written here: it draws one panel per species
and one of f_theta into a PNG, refuses to replace an existing file without --force, and fails
with exit 2 naming the file for a field without species."""
import os
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "rim_figure.py")


def write_field(path, species=True):
    import netCDF4
    r = np.linspace(0.9, 1.6, 15)
    th = np.radians(np.linspace(80.0, 90.0, 11))
    rr, tt = np.meshgrid(r, th, indexing="ij")
    tau = np.clip((rr - 1.0) * 200.0, 0.0, None) * np.exp(-((90.0 - np.degrees(tt)) / 4.0) ** 2)
    with netCDF4.Dataset(path, "w") as ds:
        ds.createDimension("r", r.size)
        ds.createDimension("theta", th.size)
        ds.createVariable("r", "f8", ("r",))[:] = r
        ds.createVariable("theta", "f8", ("theta",))[:] = th
        for name, v in (("tau", tau), ("f_theta", -0.1 * np.exp(-tau)), ("f_r", np.exp(-tau))):
            ds.createVariable(name, "f8", ("theta", "r"))[:] = v.T
        if not species:
            return
        ds.createDimension("species", 2)
        ds.createVariable("species_radius_um", "f8", ("species",))[:] = [2.0, 0.1]
        t = np.stack([1500.0 / np.sqrt(rr), 1800.0 / np.sqrt(rr)])
        w = np.stack([(rr > 1.0).astype(float), (rr > 1.05).astype(float)])
        ds.createVariable("species_temperature", "f8", ("species", "theta", "r"))[:] = \
            np.swapaxes(t, 1, 2)
        ds.createVariable("species_presence", "f8", ("species", "theta", "r"))[:] = \
            np.swapaxes(w, 1, 2)
        ds.species_labels = "big small"


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


class RimFigureTest(unittest.TestCase):
    def test_draws_a_png(self):
        with tempfile.TemporaryDirectory() as d:
            field, out = os.path.join(d, "f.nc"), os.path.join(d, "rim.png")
            write_field(field)
            p = run(field, "-o", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(out, "rb") as f:
                head = f.read(24)
            self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
            width, height = struct.unpack(">II", head[16:24])
            self.assertGreater(width, 2.5 * height)  # three panels side by side
            p = run(field, "-o", out)
            self.assertEqual(p.returncode, 2)
            self.assertIn("--force", p.stderr)
            self.assertEqual(run(field, "-o", out, "--force").returncode, 0)

    def test_a_field_without_species_fails_clearly(self):
        with tempfile.TemporaryDirectory() as d:
            field = os.path.join(d, "grey.nc")
            write_field(field, species=False)
            p = run(field, "-o", os.path.join(d, "x.png"))
            self.assertEqual(p.returncode, 2)
            self.assertIn("grey.nc", p.stderr)
            self.assertIn("species_temperature", p.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "x.png")))


if __name__ == "__main__":
    unittest.main()
