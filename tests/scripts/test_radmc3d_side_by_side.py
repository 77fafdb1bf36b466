"""bench/radmc3d_side_by_side.py: skipped without radmc3d; the RADMC-3D input files it writes
parse back and their dust density gives P3 eq. 2's radial optical depth; its Mie routine meets
the large-x, Rayleigh and Bohren & Huffman values; and with a stand-in radmc3d that writes a
constant temperature the report's differences are that constant minus dustflow's field."""
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile
import tomllib
import unittest

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(ROOT, "bench", "radmc3d_side_by_side.py")
CONFIG = os.path.join(ROOT, "inputs", "herbig_ae_rim.toml")
FIELD = os.path.join(ROOT, "inputs", "herbig_ae_rim_field_bands.nc")
R_SUN_CM = 6.957e10  # nominal solar radius [cm]

spec = importlib.util.spec_from_file_location("radmc3d_side_by_side", SCRIPT)
bench = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench)


def run(*args, env=None):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                          cwd=ROOT, env=env)


def numbers(path):
    """Every number of a RADMC-3D file, comment lines (#) left out."""
    with open(path) as f:
        return [float(v) for ln in f if not ln.startswith("#") for v in ln.split()]


def read_grid(workdir):
    """(n_r, n_θ, n_φ), r walls [cm], θ walls [rad], φ walls [rad] of amr_grid.inp."""
    v = numbers(os.path.join(workdir, "amr_grid.inp"))
    assert v[:4] == [1, 0, 100, 0] and v[4:7] == [1, 1, 0], v[:7]
    n = [int(x) for x in v[7:10]]
    walls = np.array(v[10:])
    assert walls.size == n[0] + n[1] + n[2] + 3, (walls.size, n)
    r, th = walls[: n[0] + 1], walls[n[0] + 1: n[0] + n[1] + 2]
    return n, r, th, walls[n[0] + n[1] + 2:]


def read_kappa(workdir):
    """λ [μm], κ_abs, κ_sca [cm² g⁻¹], g of the dustkappa file dustopac.inp names."""
    with open(os.path.join(workdir, "dustopac.inp")) as f:
        name = f.read().split()[5]
    v = numbers(os.path.join(workdir, f"dustkappa_{name}.inp"))
    assert v[0] == 3
    rows = np.array(v[2:]).reshape(int(v[1]), 4)
    return rows.T


def kappa_ext_star_cm2_g(workdir, t_star_k):
    """κ_ext averaged over the star's B_λ (P3 eq. 5), trapezoid in ln λ, from the file."""
    lam_um, k_abs, k_sca, _ = read_kappa(workdir)
    lam_cm = lam_um * 1e-4
    b_lam = lam_cm ** -5 / np.expm1(1.4387769 / (lam_cm * t_star_k))  # hc/k = 1.4387769 cm K
    w, ln_lam = b_lam * lam_um, np.log(lam_um)
    return np.trapz(w * (k_abs + k_sca), ln_lam) / np.trapz(w, ln_lam)


def tau_eq2_midplane(disc, x_rin):
    """P3 eq. 2 on the midplane: τ(x) = C ∫ D S dx' (x, x' in R_in; D = x'^-p, S the rim
    step), by the trapezoid rule on 2·10⁶ points from 0.5 R_in."""
    xs = np.linspace(0.5, x_rin, 2_000_001)
    step = 1.0 / (1.0 + np.exp(-(xs - 1.0) / disc.get("rim_width_rin", 0.005)))
    return disc.get("tau_coefficient", 790.0) * np.trapz(xs ** -disc["p"] * step, xs)


class SkipTest(unittest.TestCase):
    def test_without_radmc3d_it_skips(self):
        env = {k: v for k, v in os.environ.items() if k != "RADMC3D"}
        p = run(env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("radmc3d not given: skipped", p.stdout)

    def test_a_missing_executable_is_an_error(self):
        p = run("--radmc3d", os.path.join(ROOT, "no-such-radmc3d"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("not found", p.stderr)


class InputFilesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.workdir = cls.tmp.name
        p = run("--write-only", "--workdir", cls.workdir)
        assert p.returncode == 0, p.stderr
        with open(CONFIG, "rb") as f:
            cls.config = tomllib.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_grid_parses_back(self):
        n, r, th, phi = read_grid(self.workdir)
        self.assertEqual(n[2], 1)
        self.assertTrue(np.all(np.diff(r) > 0) and np.all(np.diff(th) > 0))
        self.assertAlmostEqual(phi[0], 0.0)
        self.assertAlmostEqual(phi[1], 2 * math.pi)
        np.testing.assert_allclose(th + th[::-1], math.pi, atol=1e-12)  # both hemispheres
        r_in_cm = self.config["disc"]["r_in_rstar"] * self.config["star"]["radius_rsun"] * R_SUN_CM
        self.assertLess(r[0], 0.5 * r_in_cm)  # the cavity is on the grid
        self.assertLess(np.diff(r)[np.searchsorted(r, r_in_cm)] / r_in_cm, 5e-4)  # rim resolved

    def test_density_temperature_layout_and_star(self):
        n, *_ = read_grid(self.workdir)
        rho = numbers(os.path.join(self.workdir, "dust_density.inp"))
        self.assertEqual(rho[:3], [1, n[0] * n[1], 1])
        self.assertEqual(len(rho), 3 + n[0] * n[1])
        self.assertTrue(min(rho[3:]) >= 0.0 and max(rho[3:]) > 0.0)
        lam = numbers(os.path.join(self.workdir, "wavelength_micron.inp"))
        star = numbers(os.path.join(self.workdir, "stars.inp"))
        self.assertEqual(star[:3], [2, 1, lam[0]])
        self.assertAlmostEqual(star[3] / (self.config["star"]["radius_rsun"] * R_SUN_CM), 1.0, 9)
        self.assertEqual(star[8: 8 + len(lam) - 1], lam[1:])
        self.assertEqual(star[-1], -self.config["star"]["temperature_k"])  # blackbody
        lam_k, k_abs, k_sca, g = read_kappa(self.workdir)
        np.testing.assert_allclose(lam_k, lam[1:])
        self.assertTrue(np.all(k_abs > 0) and np.all(k_sca > 0) and np.all(abs(g) < 1))
        with open(os.path.join(self.workdir, "radmc3d.inp")) as f:
            control = dict(ln.split()[::2] for ln in f if "=" in ln)
        self.assertEqual(control["nphot"], "5000000")
        self.assertEqual(control["scattering_mode_max"], "2")

    def test_midplane_optical_depth_is_eq2(self):
        n, r_cm, th, _ = read_grid(self.workdir)
        rho = np.array(numbers(os.path.join(self.workdir, "dust_density.inp"))[3:])
        rho = rho.reshape((n[0], n[1]), order="F")
        j = n[1] // 2  # the walls are symmetric: cells j-1 and j touch the midplane
        rho_mid = 0.5 * (rho[:, j - 1] + rho[:, j])
        kappa = kappa_ext_star_cm2_g(self.workdir, self.config["star"]["temperature_k"])
        tau_cells = np.concatenate([[0.0], np.cumsum(rho_mid * kappa * np.diff(r_cm))])
        r_in_cm = self.config["disc"]["r_in_rstar"] * self.config["star"]["radius_rsun"] * R_SUN_CM
        for target in (1.0, 1.002, 1.01, 1.5, 2.5):
            i = int(np.argmin(abs(r_cm / r_in_cm - target)))
            expected = tau_eq2_midplane(self.config["disc"], r_cm[i] / r_in_cm)
            self.assertAlmostEqual(tau_cells[i] / expected, 1.0, delta=0.02,
                                   msg=f"r = {r_cm[i] / r_in_cm} R_in: {tau_cells[i]} vs {expected}")


class MieTest(unittest.TestCase):
    def test_large_size_parameter_tends_to_2(self):
        errors = [abs(bench.bhmie(x, 1.5 + 0.01j)[0] - 2.0) for x in (200.0, 1000.0, 5000.0)]
        self.assertLess(errors[-1], 0.01)
        self.assertTrue(errors[0] > errors[1] > errors[2], errors)

    def test_rayleigh_limit(self):
        for m in (1.7 + 0.3j, 1.5 + 0.01j, 3.1 + 0.4j):
            x = 1e-3
            q_ext, q_sca, g = bench.bhmie(x, m)
            q_abs_rayleigh = 4 * x * ((m * m - 1) / (m * m + 2)).imag
            self.assertAlmostEqual((q_ext - q_sca) / q_abs_rayleigh, 1.0, delta=1e-4)
            q_sca_rayleigh = 8 / 3 * x ** 4 * abs((m * m - 1) / (m * m + 2)) ** 2
            self.assertAlmostEqual(q_sca / q_sca_rayleigh, 1.0, delta=1e-3)
            self.assertLess(abs(g), 1e-4)

    def test_bohren_huffman_case(self):
        # Bohren & Huffman (1983) Appendix A's example: m = 1.55, radius 0.525 um at
        # 0.6328 um (x = 5.213): Q_ext = Q_sca = 3.10543; its asymmetry parameter g = 0.63314
        # is the value Mie codes' test tables give for this case (not in B&H's listing).
        q_ext, q_sca, g = bench.bhmie(2 * math.pi * 0.525 / 0.6328, 1.55 + 0j)
        self.assertAlmostEqual(q_ext, 3.10543, places=5)
        self.assertAlmostEqual(q_sca, 3.10543, places=5)
        self.assertAlmostEqual(g, 0.63314, delta=2e-5)

    def test_stellar_mean_matches_the_config(self):
        lnk = bench.read_lnk(os.path.join(ROOT, "data", "optical", "ol-mg50-Dorschner1995.lnk"))
        lam_um = np.exp(np.linspace(math.log(0.05), math.log(1000.0), 861))  # dustflow's grid
        table = bench.opacity_table(lnk, lam_um, 2.0, 3.0)
        q_star = bench.stellar_mean(lam_um, table["q_ext"], 10000.0)
        self.assertAlmostEqual(q_star, 2.22275, places=4)  # inputs/herbig_ae_rim.toml q_star


FAKE_RADMC3D = """#!{python}
import sys
assert sys.argv[1:2] == ["mctherm"], sys.argv
v = open("amr_grid.inp").read().split()
n_cells = int(v[7]) * int(v[8]) * int(v[9])
with open("dust_temperature.dat", "w") as f:
    f.write("1\\n%d\\n1\\n" % n_cells + "{t_k}\\n" * n_cells)
"""


class RunAndCompareTest(unittest.TestCase):
    T_K = 1234.5  # the stand-in's constant temperature [K]

    def run_fake(self, out_name):
        tmp = tempfile.TemporaryDirectory()
        self.addCleanup(tmp.cleanup)
        fake = os.path.join(tmp.name, "radmc3d")
        with open(fake, "w") as f:
            f.write(FAKE_RADMC3D.format(python=sys.executable, t_k=self.T_K))
        os.chmod(fake, 0o755)
        out, work = os.path.join(tmp.name, out_name), os.path.join(tmp.name, "work")
        p = run("--radmc3d", fake, "--workdir", work, "--out", out, "--photons", "1000")
        self.assertEqual(p.returncode, 0, p.stderr)
        return out, work

    def test_report_gives_the_constant_minus_dustflow(self):
        out, work = self.run_fake("report.json")
        self.assertTrue(os.path.exists(os.path.join(work, "dust_temperature.dat")))
        with open(out) as f:
            report = json.load(f)
        rows = report["comparison"]
        kinds = {row["point"].split(",")[0].split(" surface")[0] for row in rows}
        self.assertTrue({"midplane tau = 0.1", "midplane tau = 1", "tau = 0.1", "tau = 1",
                         "cavity"} <= kinds, kinds)
        for row in rows:
            self.assertAlmostEqual(row["t_radmc3d_k"], self.T_K, places=6)
            self.assertAlmostEqual(row["dt_k"], self.T_K - row["t_dustflow_k"], places=6)
            self.assertAlmostEqual(row["dt_relative"], row["dt_k"] / row["t_dustflow_k"], places=9)
        rim = next(r for r in rows if r["point"] == "midplane tau = 1")
        self.assertAlmostEqual(rim["t_dustflow_k"], 1483.5, delta=15.0)  # radfield_summary
        self.assertIn("total", report["dustflow"]["timing"])
        self.assertGreaterEqual(report["radmc3d"]["wall_s"], 0.0)
        self.assertGreater(report["radmc3d"]["peak_memory_mb"], 0.0)

    def test_markdown_report(self):
        out, _ = self.run_fake("report.md")
        with open(out) as f:
            text = f.read()
        self.assertIn("| RADMC-3D `mctherm` |", text)
        self.assertIn("| cavity, r = 0.5 R_in |", text)
        self.assertIn(f"{self.T_K:.1f}", text)


if __name__ == "__main__":
    unittest.main()
