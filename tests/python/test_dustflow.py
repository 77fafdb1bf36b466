"""Tests of the Python package dustflow (python/dustflow/): the in-process engine against the
dustflow executable, configurations as path / TOML text / dict with --set-style overrides, the
GIL released during a run, input errors with file, key and line, and dustflow.open."""
import os
import subprocess
import tempfile
import time

import numpy as np
import pytest
import xarray as xr

from gil_ticker import assert_gil_released

import dustflow

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.path.abspath(os.environ.get("DUSTFLOW_BINARY", os.path.join(ROOT, "build", "dustflow")))

# Two grains at the Herbig Ae rim (P3 Table 1 defaults), 20 days, output every 2 days.
CONFIG = """
[integrator]
t_end_days = 20.0
[output]
cadence_days = 2.0
[[grains]]
label = "a"
rho_rstar = 46.0
tau = 0.1
[[grains]]
label = "b"
rho_rstar = 46.0
tau = 1.0
"""

# 3 x 3 grains in (rho, tau) grouped into 4 Lagrangian cells (P3 sec. 2.3).
CELLS = {
    "integrator": {"t_end_days": 20.0},
    "output": {"cadence_days": 2.0},
    "seeds": [{"kind": "grid", "rho_rstar": [44.5, 57.5], "tau": [0.1, 1.0], "n_rho": 3,
               "n_tau": 3, "cells": True, "velocity": "gas"}],
}


@pytest.fixture()
def workdir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "two.toml").write_text(CONFIG)
    return tmp_path


def test_in_process_run_equals_the_executable(workdir):
    ds = dustflow.run("two.toml")
    subprocess.run([BINARY, "run", "two.toml", "-o", "cli.nc", "-q"], check=True)
    cli = dustflow.open("cli.nc").dataset
    assert ds.sizes == cli.sizes
    for v in ("time", "rho", "z", "phi", "v_rho", "v_z", "omega", "tau", "event_time"):
        np.testing.assert_array_equal(ds[v].values, cli[v].values, err_msg=v)
    assert ds.attrs["featureType"] == "trajectory"
    assert ds["time"].attrs["units"] == "days since 2000-01-01 00:00:00"
    assert ds["time"].dtype.kind == "f"  # float days
    assert ds.attrs["source"].startswith("dustflow 0.1.0 (git ")


def test_text_dict_and_overrides_give_the_same_run(workdir):
    from_path = dustflow.run("two.toml", integrator__t_end_days=10.0)
    from_text = dustflow.run(CONFIG, set={"integrator.t_end_days": 10.0})
    as_dict = {"integrator": {"t_end_days": 10.0}, "output": {"cadence_days": 2.0},
               "grains": [{"label": "a", "rho_rstar": 46.0, "tau": 0.1},
                          {"label": "b", "rho_rstar": 46.0, "tau": 1.0}]}
    from_dict = dustflow.run(as_dict)
    for ds in (from_text, from_dict):
        np.testing.assert_array_equal(ds["rho"].values, from_path["rho"].values)
    assert float(from_path["time"].max()) == pytest.approx(10.0, abs=1e-9)  # the override
    assert list(from_path["end_time"].values) == pytest.approx([10.0, 10.0], abs=1e-9)
    assert not [f for f in os.listdir(workdir) if f.startswith(".dustflow-config-")]


def test_writes_the_file_when_asked(workdir):
    path = dustflow.run("two.toml", output="out/run.nc")
    assert path == "out/run.nc" and os.path.isfile(path)
    with pytest.raises(dustflow.DustflowInputError, match="exists; use --force"):
        dustflow.run("two.toml", output="out/run.nc")
    dustflow.run("two.toml", output="out/run.nc", force=True)


def test_run_returns_the_path_given_as_output_else_a_dataset(workdir):
    # The docstring of dustflow.run: a path writes that file and returns its path; no output
    # returns the trajectories as an xarray.Dataset.
    written = dustflow.run("two.toml", output="given.nc")
    assert isinstance(written, str) and written == "given.nc"
    assert os.path.isfile(workdir / "given.nc")
    import pathlib
    assert dustflow.run("two.toml", output=pathlib.Path("as_path.nc")) == "as_path.nc"
    in_memory = dustflow.run("two.toml")
    assert isinstance(in_memory, xr.Dataset)
    with xr.open_dataset("given.nc", decode_times=False) as on_disk:
        np.testing.assert_array_equal(in_memory["rho"].values, on_disk["rho"].values)


def test_repr_of_an_opened_file_counts_grains_events_and_cells(workdir):
    dustflow.run(CELLS, output="cells.nc")
    run = dustflow.open("cells.nc")
    assert repr(run) == (f"<dustflow Trajectories 'cells.nc': 9 grains, "
                         f"{run.dataset.sizes['event']} events, 4 cells>")
    dustflow.run("two.toml", output="two.nc")
    two = dustflow.open("two.nc")
    assert repr(two) == (f"<dustflow Trajectories 'two.nc': 2 grains, {len(two.events)} events, "
                         f"no cells>")


def test_the_gil_is_released_during_a_run(workdir):
    assert_gil_released(lambda: dustflow.run("two.toml", integrator__t_end_days=400.0))


def test_input_errors_carry_file_key_and_line(workdir):
    (workdir / "bad.toml").write_text(CONFIG.replace("t_end_days = 20.0", "max_steps = 2e6"))
    with pytest.raises(dustflow.DustflowInputError) as err:
        dustflow.run("bad.toml")
    e = err.value
    assert e.file == "bad.toml" and e.key == "integrator.max_steps" and e.line == 3, vars(e)
    assert "expected an integer" in str(e)
    with pytest.raises(dustflow.DustflowInputError) as err:
        dustflow.run("two.toml", integrator__no_such_key=1)
    assert err.value.key == "integrator.no_such_key", vars(err.value)
    with pytest.raises(dustflow.DustflowInputError) as err:
        dustflow.run("missing.toml")
    assert err.value.file == "missing.toml"
    assert isinstance(err.value, ValueError)


def test_open_gives_grains_events_positions_config_and_cells(workdir):
    dustflow.run(CELLS, output="cells.nc")
    run = dustflow.open("cells.nc")
    assert len(run) == 9
    g = run[4]
    assert g.attrs["status_name"] == "reached_t_end"
    np.testing.assert_allclose(g.time.values[:11], np.arange(0.0, 21.0, 2.0), atol=1e-9)
    assert g.time.values[-1] == pytest.approx(20.0, abs=1e-9)  # the final state
    # positions(t) interpolates each grain linearly between its samples
    p = run.positions(5.0)
    expected = np.interp(5.0, g.time.values, g.rho.values)
    assert float(p.rho[4]) == pytest.approx(expected, rel=1e-12)
    # events: a pandas DataFrame, one row per event of the indexed ragged array
    ev = run.events
    assert len(ev) == run.dataset.sizes["event"]
    assert {"trajectory", "time", "kind_name", "rho", "z"} <= set(ev.columns)
    # the effective configuration as a dict
    assert run.config["integrator"]["t_end_days"] == 20.0
    assert run.config["seeds"][0]["n_rho"] == 3
    # the cell volume ratios V/V0: 1 at t = 0 by definition
    vr = run.cell_volume_ratios
    assert vr.shape == (4, 11)
    np.testing.assert_allclose(vr.values[:, 0], 1.0, rtol=1e-12)
    assert np.all(np.isfinite(vr.values))


def test_effective_config_and_fields(workdir):
    cfg = dustflow.effective_config("two.toml", integrator__rtol=1e-7)
    assert cfg["integrator"]["rtol"] == 1e-7 and cfg["star"]["radius_rsun"] == 2.0
    f = dustflow.fields("two.toml", fields__n_rho=11, fields__n_z=5)
    assert f["D"].shape == (5, 11)
    assert f["rho"].attrs["axis"] == "X"
    # P3 eq. 1: D = 1 on the midplane at R_in ... decreasing outward as (rho/R_in)^-p
    assert np.all(np.diff(f["D"].values[0][np.isfinite(f["D"].values[0])]) < 0)
