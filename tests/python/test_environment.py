"""dustflow.environment: the Herbig Ae disc of P3 sec. 2 on numpy arrays, against the closed
forms of docs/model.md sec. 4 and the C++ tests (tests/physics/herbig_ae_disc_test.cpp), and against
`dustflow fields`, which evaluates the same code on its grid."""
import os

import numpy as np
import pytest

from gil_ticker import assert_gil_released

import dustflow

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
RIM = os.path.join(ROOT, "inputs", "herbig_ae_rim.toml")
GM_SUN_M3_S2, R_SUN_M = 1.32712440018e20, 6.957e8  # IAU 2015 nominal values

# The P3 Table 1 defaults (R_in = 44.28 R*, p = 2, m = 1.25, h0 = 1800, w = 0.005 R_in, 35 L_sun,
# 2 M_sun, 2 R_sun, 10000 K), a 2 um grain with <Q>* = 2, radial-only radiation pressure.
DEFAULTS = {"integrator": {"t_end_days": 1.0}, "grains": [{"rho_rstar": 46.0, "tau": 0.1}]}


@pytest.fixture(scope="module")
def disc():
    return dustflow.environment(DEFAULTS)


def test_density_is_p3_eq1(disc):
    d = disc.config["disc"]
    assert (d["r_in_rstar"], d["p"], d["m"], d["h0"]) == (44.28, 2.0, 1.25, 1800.0)
    rho = np.array([44.28, 50.0, 60.0, 60.0, 100.0])
    z = np.array([0.0, 0.0, 3.0, -3.0, 10.0])
    x, zeta = rho / 44.28, z / 44.28
    expected = x ** -2.0 * np.exp(-1800.0 * zeta ** 2 / x ** 2.5)
    np.testing.assert_allclose(disc.gas_density(rho, z), expected, rtol=1e-14)
    assert disc.gas_density(44.28, 0.0) == 1.0  # D = 1 on the rim midplane
    # the dust has the logistic rim step, 1/2 at R_in
    assert disc.dust_density(44.28, 0.0) == pytest.approx(0.5, rel=1e-14)


def test_midplane_tau_is_790_times_one_minus_rin_over_rho(disc):
    # docs/model.md sec. 4: tau_mid = 790 (1 - R_in/rho) plus the rim-smoothing offset
    # 790 p (w/R_in)^2 pi^2/6 = 0.065 (tolerance as in MidplaneTauMatches790).
    rho = np.array([46.0, 50.0, 60.0, 80.0, 110.0])
    expected = 790.0 * (1.0 - 44.28 / rho) + 790.0 * 2.0 * 0.005 ** 2 * np.pi ** 2 / 6
    np.testing.assert_allclose(disc.tau(rho, 0.0), expected, rtol=1e-4)
    # mirror symmetric in z
    np.testing.assert_array_equal(disc.tau(60.0, [-2.0, 2.0])[0], disc.tau(60.0, 2.0))


def test_radial_only_field_and_beta(disc):
    rho, z = np.meshgrid(np.linspace(44.0, 110.0, 23), np.linspace(-12.0, 12.0, 9))
    tau = disc.tau(rho, z)
    f_r, f_theta = disc.f(rho, z)
    inside = np.isfinite(tau)
    assert inside.sum() > 100
    # P3 eq. 3 radial-only: f = e^-tau r-hat
    np.testing.assert_allclose(f_r[inside], np.exp(-tau[inside]), rtol=1e-14)
    assert np.all(f_theta[inside] == 0.0)
    # P3 eq. 4: B = 0.19 (35/2)(3000/3000)(1/2) 2; beta = B e^-tau (rho/r, z/r)
    b = 0.19 * 35.0 / 2.0 / 2.0 * 2.0
    assert disc.beta0 == pytest.approx(b, rel=1e-14)
    r = np.hypot(rho, z)
    beta_rho, beta_z = disc.beta(rho, z)
    np.testing.assert_allclose(beta_rho[inside], (b * f_r * rho / r)[inside], rtol=1e-13)
    np.testing.assert_allclose(beta_z[inside], (b * f_r * z / r)[inside], rtol=1e-13, atol=0)
    # B is proportional to 1/a at fixed <Q>*: a 1 um grain feels twice the beta
    small = dustflow.environment(DEFAULTS, grain__radius_um=1.0)
    np.testing.assert_allclose(small.beta(rho, z)[0][inside], 2.0 * beta_rho[inside], rtol=1e-13)
    off = dustflow.environment(DEFAULTS, radiation__mode="off")
    assert off.beta0 == 0.0 and np.all(off.beta(rho, z)[0][inside] == 0.0)


def test_temperature_drag_and_gas_velocity(disc):
    # [R] temperature law, optically thick (tau = 90 at rho = 50): T = T* (1/2r)^1/2 4^1/4
    assert float(disc.temperature(50.0, 0.0)) == pytest.approx(10000.0 / np.sqrt(50.0), rel=1e-9)
    # P3 eq. 9: mu = K T^1/2 D, K = 6.07e-4 / a_um (R_sun/R*) t0 [s] (3000/rho_grain)
    t0 = np.sqrt((2.0 * R_SUN_M) ** 3 / (2.0 * GM_SUN_M3_S2))
    assert disc.time_unit_s == pytest.approx(t0, rel=1e-14)
    k = 6.07e-4 / 2.0 / 2.0 * t0
    rho = np.array([44.28 * 1.06, 60.0, 90.0])
    s = disc.sample(rho, 0.0)
    np.testing.assert_allclose(s["mu"], k * np.sqrt(s["temperature_k"]) * s["gas_density"],
                               rtol=1e-12)
    # the rim midplane at T = 1500 K: mu = 19 (docs/model.md sec. 4)
    assert k * np.sqrt(1500.0) == pytest.approx(19.0, abs=0.5)
    # Stokes number Omega_K/mu and the stopping time t0/mu [d]
    np.testing.assert_allclose(s["stokes"], rho ** -1.5 / s["mu"], rtol=1e-13)
    np.testing.assert_allclose(disc.stopping_time(rho, 0.0), t0 / s["mu"] / 86400.0, rtol=1e-13)
    # Keplerian gas: v_phi = sqrt(G M* / rho) [km s-1]
    v_rho, v_phi, v_z = disc.gas_velocity(rho, 0.0)
    kepler = np.sqrt(2.0 * GM_SUN_M3_S2 / (rho * 2.0 * R_SUN_M)) / 1e3
    np.testing.assert_allclose(v_phi, kepler, rtol=1e-12)
    assert np.all(v_rho == 0.0) and np.all(v_z == 0.0)


def test_broadcasting_and_the_domain(disc):
    rho = np.linspace(30.0, 130.0, 11)[:, None]
    z = np.array([0.0, 5.0, 40.0])
    tau = disc.tau(rho, z)
    assert tau.shape == (11, 3)
    r = np.hypot(rho, z)
    outside = (r < 20.0) | (r > 120.0) | (np.abs(z) > 0.5 * rho)  # the [events] domain
    assert outside.any() and (~outside).any()
    assert np.all(np.isnan(tau[outside])) and np.all(np.isfinite(tau[~outside]))
    assert np.ndim(disc.tau(50.0, 0.0)) == 0


def test_equals_dustflow_fields_on_its_grid():
    fields = dustflow.fields(RIM, fields__n_rho=21, fields__n_z=9)
    env = dustflow.environment(RIM)
    rho, z = np.meshgrid(fields["rho"].values, fields["z"].values)
    s = env.sample(rho, z)
    for name, key in (("D", "gas_density"), ("tau", "tau"), ("temperature", "temperature_k"),
                      ("mu", "mu"), ("beta_rho", "beta_rho"), ("f_r", "f_r")):
        np.testing.assert_array_equal(s[key], fields[name].values, err_msg=name)


def test_the_field_variant_has_a_nonradial_component():
    env = dustflow.environment(RIM, variant="field")
    assert env.config["radiation"]["mode"] == "field"
    rho, z = np.meshgrid(np.linspace(45.0, 110.0, 14), np.linspace(0.5, 15.0, 8))
    f_r, f_theta = env.f(rho, z)
    ok = np.isfinite(f_theta)
    assert ok.sum() > 50
    assert np.abs(f_theta[ok]).max() > 1e-3  # the rim's own infrared light (P3 Fig. 1)
    # f_theta is odd in z (docs/model.md sec. 3 mirror symmetry)
    np.testing.assert_allclose(env.f(60.0, -3.0)[1], -env.f(60.0, 3.0)[1], rtol=1e-12)
    with pytest.raises(dustflow.DustflowInputError, match='no variant named "nope"'):
        dustflow.environment(RIM, variant="nope")


def test_input_errors_and_the_gil_during_the_build(tmp_path):
    with pytest.raises(dustflow.DustflowInputError) as err:
        dustflow.environment(DEFAULTS, disc__no_such_key=1.0)
    assert err.value.key == "disc.no_such_key", vars(err.value)
    # A disc no other test uses, so that its tau grid is built here (about 2 s), not shared.
    assert_gil_released(lambda: dustflow.environment(DEFAULTS, disc__h0=1799.5))
