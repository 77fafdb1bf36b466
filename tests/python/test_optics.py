"""dustflow.optics against the numbers the C++ optics tests assert (tests/optics/) and the
`dustflow optics` executable: <Q>* of Dorschner olivine (P3 eq. 5) and B of P3 eq. 4."""
import os
import re
import subprocess

import numpy as np
import pytest

import dustflow

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.path.abspath(os.environ.get("DUSTFLOW_BINARY", os.path.join(ROOT, "build", "dustflow")))
# The measured optical constants of the repository (data/optical/README.md).
OLIVINE = os.path.join(ROOT, "data", "optical", "ol-mg50-Dorschner1995.lnk")


def beta_by_hand(lum_lsun, mass_msun, density_kg_m3, a_um, q):
    """P3 eq. 4: B = 0.19 (L/L_sun)(M_sun/M)(3000 kg m-3/rho)(1 um/a) <Q>*."""
    return 0.19 * lum_lsun / mass_msun * (3000.0 / density_kg_m3) / a_um * q


def test_two_micron_olivine_around_the_herbig_ae_star():
    q = dustflow.optics(OLIVINE, 2.0, tstar_k=10000.0)
    # tests/optics/planck_average_test.cpp: 2 < <Q_ext>* < 2.5, 0.5 < <Q_pr>* < <Q_ext>*, the
    # captured and extrapolated flux fractions of the 0.05-1000 um band and the 0.2-500 um table.
    assert 2.0 < float(q.q_ext) < 2.5
    assert 0.5 < float(q.q_pr) < float(q.q_ext)
    assert float(q.captured_fraction) == pytest.approx(1.0 - 1.4515105e-09, abs=1e-14)
    assert float(q.extrapolated_fraction) == pytest.approx(0.0667299414, abs=1e-9)
    # inputs/herbig_ae_rim.toml's q_star = 2.22275, printed by `dustflow optics` (README).
    assert float(q.q_ext) == pytest.approx(2.22275, abs=5e-6)
    assert float(q.beta_ext) == pytest.approx(beta_by_hand(35, 2, 3000, 2.0, float(q.q_ext)),
                                              rel=1e-12)
    assert float(q.beta_pr) == pytest.approx(beta_by_hand(35, 2, 3000, 2.0, float(q.q_pr)),
                                             rel=1e-12)
    assert q.radius_um.ndim == 0 and q.attrs["source"] == OLIVINE


def test_the_averages_equal_the_executable():
    q = dustflow.optics(OLIVINE, 0.5, tstar_k=3700.0)
    out = subprocess.run([BINARY, "optics", "--lnk", OLIVINE, "--radius-um", "0.5", "--tstar",
                          "3700"], check=True, capture_output=True, text=True).stdout
    q_ext = float(re.search(r"<Q_ext>\* = ([0-9.]+)", out).group(1))
    q_pr = float(re.search(r"<Q_pr>\*  = ([0-9.]+)", out).group(1))
    assert float(q.q_ext) == pytest.approx(q_ext, abs=5e-6)  # printed with 5 decimals
    assert float(q.q_pr) == pytest.approx(q_pr, abs=5e-6)
    # the spectral table: the report's seven wavelengths
    np.testing.assert_allclose(q.wavelength_um, [0.3, 0.55, 1.0, 2.2, 5.0, 10.0, 20.0])


def test_a_radius_array_is_the_beta_sweep():
    radii = np.array([0.2, 1.0, 50.0])
    herbig = dustflow.optics(OLIVINE, radii)
    assert herbig.q_ext.dims == ("radius_um",) and herbig.sizes["radius_um"] == 3
    # tests/optics/optics_report_test.cpp: around the Herbig Ae star beta(1 um) > 1 and
    # beta(50 um) < 1; large grains tend to the extinction limit <Q_ext>* = 2 (0.05).
    assert float(herbig.beta_ext[1]) > 1.0 > float(herbig.beta_ext[2])
    assert float(herbig.q_ext[2]) == pytest.approx(2.0, abs=0.05)
    np.testing.assert_allclose(herbig.beta_ext, beta_by_hand(35, 2, 3000, radii, herbig.q_ext),
                               rtol=1e-12)
    # The T Tau star of P3 Table 1 (L* + L_acc = 0.743 L_sun, 0.5 M_sun, 3700 K): beta > 1 only
    # for the 0.2 um grain of this grid (docs/optics_beta_sweep.md).
    ttau = dustflow.optics(OLIVINE, radii, tstar_k=3700.0, luminosity_lsun=0.743, mass_msun=0.5)
    assert list(ttau.beta_ext.values > 1.0) == [True, False, False]
    assert np.all(ttau.q_pr <= ttau.q_ext)
    # B is proportional to 1/rho_grain at fixed <Q>* (P3 eq. 4).
    light = dustflow.optics(OLIVINE, radii, density=1000.0)
    np.testing.assert_allclose(light.beta_ext, 3.0 * herbig.beta_ext, rtol=1e-12)
    np.testing.assert_array_equal(light.q_ext, herbig.q_ext)


def test_mie_efficiencies_per_wavelength_are_consistent():
    q = dustflow.optics(OLIVINE, [0.1, 2.0])
    assert q.Q_ext_lambda.dims == ("radius_um", "wavelength_um")
    # Q_ext = Q_sca + Q_abs and Q_pr = Q_ext - g Q_sca at every wavelength (Bohren & Huffman).
    np.testing.assert_allclose(q.Q_ext_lambda, q.Q_sca_lambda + q.Q_abs_lambda, rtol=1e-12)
    np.testing.assert_allclose(q.Q_pr_lambda, q.Q_ext_lambda - q.g_lambda * q.Q_sca_lambda,
                               rtol=1e-12)
    # Rayleigh regime at 20 um for a 0.1 um grain (x = 0.03): almost no scattering.
    assert float(q.Q_sca_lambda[0, -1]) < 1e-4 * float(q.Q_abs_lambda[0, -1])


def test_bad_arguments_and_tables_are_input_errors(tmp_path):
    with pytest.raises(dustflow.DustflowInputError, match="radius_um: expected radii > 0"):
        dustflow.optics(OLIVINE, [1.0, 0.0])
    with pytest.raises(dustflow.DustflowInputError, match="tstar_k: expected a stellar"):
        dustflow.optics(OLIVINE, 1.0, tstar_k=30000.0)
    with pytest.raises(dustflow.DustflowInputError, match="density"):
        dustflow.optics(OLIVINE, 1.0, density=-1.0)
    bad = tmp_path / "bad.lnk"
    bad.write_text("# lambda n k\n0.5 1.7 0.03\n1.0 x 0.03\n")
    with pytest.raises(dustflow.DustflowInputError) as err:
        dustflow.optics(bad, 1.0)
    assert err.value.file == str(bad) and err.value.line == 3, vars(err.value)
    with pytest.raises(dustflow.DustflowInputError) as err:
        dustflow.optics(tmp_path / "none.lnk", 1.0)
    assert "none.lnk" in str(err.value)
