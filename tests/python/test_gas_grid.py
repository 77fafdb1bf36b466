"""dustflow.gas_grid: a steady gas given as numpy arrays on an (r, theta) grid, read by the MHD
wind environment: the environment's values at the nodes, tau = kappa xi rho (r - r_edge) for a
uniform gas, and grains run through it (a Keplerian orbit kept, Epstein settling)."""
import numpy as np
import pytest

import dustflow

GM_M3_S2, RSTAR_M = 2.0 * 1.32712440018e20, 2.0 * 6.957e8  # 2 M_sun, 2 R_sun (IAU 2015)
RHO_GAS, T_GAS = 1e-9, 1000.0  # [kg m-3], [K]

CONFIG = {
    "integrator": {"t_end_days": 10.0},
    "output": {"cadence_days": 1.0},
    "events": {"r_min_rstar": 2.5, "r_max_rstar": 29.0, "max_z_over_rho": 0.5},
    # the dust-to-gas ratio xi = xi_thick (0.01) everywhere on the grid (r >= 2 R*)
    "mhd": {"r_in_thin_rstar": 0.5, "r_in_thick_rstar": 0.6},
    "radiation": {"mode": "off"},
    "grains": [{"label": "midplane", "rho_rstar": 10.0, "z_rstar": 0.0},
               {"label": "above", "rho_rstar": 10.0, "z_rstar": 1.0}],
}


@pytest.fixture(scope="module")
def keplerian(tmp_path_factory):
    """A uniform, isothermal gas in Keplerian rotation v_phi = sqrt(G M* / rho)."""
    r = np.linspace(2.0, 30.0, 141)
    theta = np.linspace(np.pi / 2 - 0.6, np.pi / 2 + 0.6, 61)
    rr, tt = np.meshgrid(r, theta)
    v_phi = np.sqrt(GM_M3_S2 / (rr * np.sin(tt) * RSTAR_M)) / 1e3
    path = tmp_path_factory.mktemp("gas") / "keplerian.nc"
    settings = dustflow.gas_grid(path, r, theta, density_kg_m3=RHO_GAS, v_r_km_s=0.0,
                                 v_theta_km_s=0.0, v_phi_km_s=v_phi, temperature_k=T_GAS)
    return r, theta, settings


def test_the_environment_at_the_nodes(keplerian):
    r, theta, settings = keplerian
    env = dustflow.environment(CONFIG, set=settings)
    rr, tt = np.meshgrid(r[2:-2:7], theta[5:-5:11])
    rho, z = rr * np.sin(tt), rr * np.cos(tt)
    s = env.sample(rho, z)
    ok = np.isfinite(s["tau"])
    assert ok.sum() > 20
    # values as given (held as float32)
    np.testing.assert_allclose(s["gas_density"][ok], RHO_GAS, rtol=1e-6)
    np.testing.assert_allclose(s["temperature_k"][ok], T_GAS, rtol=1e-5)
    np.testing.assert_allclose(s["v_phi"][ok], np.sqrt(GM_M3_S2 / (rho * RSTAR_M))[ok] / 1e3,
                               rtol=1e-6)
    assert np.all(np.abs(s["v_rho"][ok]) < 1e-6) and np.all(np.abs(s["v_z"][ok]) < 1e-6)
    # tau = kappa xi rho_gas (r - r_edge) along each ray, kappa = 250 m2 kg-1, xi = 0.01, the
    # inner edge half a cell inside the first node (docs/model.md sec. 5)
    r_edge = r[0] - 0.5 * (r[1] - r[0])
    expected = 250.0 * 0.01 * RHO_GAS * (rr - r_edge) * RSTAR_M
    np.testing.assert_allclose(s["tau"][ok], expected[ok], rtol=1e-5)
    # Epstein drag (docs/model.md sec. 6): mu = t0 rho_gas v_th / (rho_grain a), 2 um, 3000 kg m-3
    v_th = np.sqrt(8 * 1.380649e-23 * T_GAS / (np.pi * 2.3 * 1.6735575e-27))
    mu = env.time_unit_s * RHO_GAS * v_th / (3000.0 * 2e-6)
    np.testing.assert_allclose(s["mu"][ok], mu, rtol=1e-5)


def test_grains_keep_their_orbit_and_settle(keplerian):
    _, _, settings = keplerian
    ds = dustflow.run(CONFIG, set=settings)
    start = np.concatenate([[0], np.cumsum(ds.rowSize.values)])
    mid, above = (ds.isel(obs=slice(start[i], start[i + 1])) for i in range(2))
    assert list(ds.status.values) == [0, 0]  # both reached t_end
    # co-moving with Keplerian gas on the midplane: a circular orbit
    np.testing.assert_allclose(mid.rho.values, 10.0, rtol=1e-6)
    np.testing.assert_allclose(mid.z.values, 0.0, atol=1e-12)
    # St ~ 0.02: the terminal settling speed v_z = -Omega_z^2 t_stop z, so
    # z = z0 exp(-t / (mu r^3)) in scaled units (Omega_z^2 = 1/r^3 for a point mass)
    env = dustflow.environment(CONFIG, set=settings)
    mu = float(env.mu(10.0, 1.0))
    t_scaled = above.time.values * 86400.0 / env.time_unit_s
    expected = np.exp(-t_scaled / (mu * np.hypot(10.0, 1.0) ** 3))
    np.testing.assert_allclose(above.z.values, expected, rtol=3e-3)
    assert above.z.values[-1] < 0.9


def test_a_time_dependent_gas_is_linear_between_snapshots(tmp_path):
    # P3 eqs. 11-12: K(t) = K_n (1 - dt) + K_n+1 dt between snapshots at 0, 2 and 6 d
    r, theta = np.linspace(2.0, 30.0, 57), np.linspace(np.pi / 2 - 0.6, np.pi / 2 + 0.6, 25)
    density = np.array([1.0, 3.0, 2.0])[:, None, None] * RHO_GAS
    temperature = np.array([800.0, 1000.0, 1600.0])[:, None, None]
    settings = dustflow.gas_grid(tmp_path / "varying.nc", r, theta, density_kg_m3=density,
                                 v_r_km_s=0.0, v_theta_km_s=0.0, v_phi_km_s=100.0,
                                 temperature_k=temperature, times_days=[10.0, 12.0, 16.0])
    env = dustflow.environment(CONFIG, set=settings, integrator__t_end_days=6.0)
    t = np.array([0.0, 1.0, 2.0, 5.0, 6.0])
    np.testing.assert_allclose(env.gas_density(10.0, 0.0, t),
                               RHO_GAS * np.array([1.0, 2.0, 3.0, 2.25, 2.0]), rtol=1e-6)
    np.testing.assert_allclose(env.temperature(10.0, 0.0, t), [800, 900, 1000, 1450, 1600],
                               rtol=1e-5)
    # tau follows the density: kappa xi rho (r - r_edge) at each time
    r_edge = r[0] - 0.5 * (r[1] - r[0])
    np.testing.assert_allclose(env.tau(10.0, 0.0, [0.0, 2.0]),
                               250.0 * 0.01 * RHO_GAS * np.array([1.0, 3.0]) * (10.0 - r_edge)
                               * RSTAR_M, rtol=1e-5)
    with pytest.raises(dustflow.DustflowInputError, match="shorter than integrator.t_end_days"):
        dustflow.environment(CONFIG, set=settings, integrator__t_end_days=7.0)


def test_unusable_arrays_are_input_errors(tmp_path):
    r, theta = np.linspace(2.0, 30.0, 15), np.linspace(1.0, 2.0, 4)
    kw = dict(density_kg_m3=1e-9, v_r_km_s=0.0, v_theta_km_s=0.0, v_phi_km_s=0.0,
              temperature_k=1000.0)
    with pytest.raises(dustflow.DustflowInputError, match="r_rstar: expected >= 2 strictly"):
        dustflow.gas_grid(tmp_path / "a.nc", r[::-1], theta, **kw)
    with pytest.raises(dustflow.DustflowInputError, match="density_kg_m3, temperature_k"):
        dustflow.gas_grid(tmp_path / "a.nc", r, theta, **dict(kw, temperature_k=-1.0))
    with pytest.raises(dustflow.DustflowInputError, match="v_phi_km_s: expected finite"):
        dustflow.gas_grid(tmp_path / "a.nc", r, theta, **dict(kw, v_phi_km_s=np.nan))
    with pytest.raises(dustflow.DustflowInputError, match="times_days: expected >= 2"):
        dustflow.gas_grid(tmp_path / "a.nc", r, theta, times_days=[1.0, 1.0], **kw)
    with pytest.raises(dustflow.DustflowInputError, match="expected cells inside r > 0"):
        dustflow.gas_grid(tmp_path / "a.nc", np.linspace(1.0, 30.0, 3), theta, **kw)
    wrong = r"density_kg_m3: shape \(3, 15\); expected \(2, 4, 15\)"
    with pytest.raises(dustflow.DustflowInputError, match=wrong):
        dustflow.gas_grid(tmp_path / "a.nc", r, theta, **dict(kw, density_kg_m3=np.ones((3, 15))))
