"""The `threads` argument (a whole number from 1 to dustflow.THREADS_MAX, else ValueError naming
it) and two Python threads running dustflow.run at once: the files of serial runs, and no
HDF5-DIAG error stacks on stderr."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import xarray as xr

import dustflow

SHORT = "[integrator]\nt_end_days = 10.0\n[[grains]]\nrho_rstar = 46.0\ntau = 0.1\n"


@pytest.mark.parametrize("threads", [-1, 0, True, False, 1.5, 2.0, "2",
                                     dustflow.THREADS_MAX + 1])
def test_threads_must_be_a_whole_number_from_one_to_the_bound(threads):
    for call in (dustflow.run, dustflow.radfield):
        with pytest.raises(ValueError, match="threads"):
            call(SHORT, threads=threads)


def test_threads_accepts_numpy_integers_and_the_bound(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    a = dustflow.run(SHORT, threads=np.int64(2))
    b = dustflow.run(SHORT, threads=dustflow.THREADS_MAX)
    np.testing.assert_array_equal(a["rho"].values, b["rho"].values)


@pytest.mark.parametrize("value", ["0", "-2", "two", "1.5", str(dustflow.THREADS_MAX + 1)])
def test_the_default_threads_variable_is_checked_and_named(monkeypatch, value):
    monkeypatch.setenv("DUSTFLOW_THREADS", value)
    for call in (dustflow.run, dustflow.radfield):
        with pytest.raises(ValueError, match="DUSTFLOW_THREADS"):
            call(SHORT)
    with pytest.raises(ValueError, match="threads"):  # an explicit argument is still checked
        dustflow.run(SHORT, threads=0)


def test_the_default_threads_come_from_the_variable_or_one(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("DUSTFLOW_THREADS", raising=False)
    one = dustflow.run(SHORT)
    monkeypatch.setenv("DUSTFLOW_THREADS", "2")
    two = dustflow.run(SHORT)
    monkeypatch.setenv("DUSTFLOW_THREADS", "")
    empty = dustflow.run(SHORT)
    np.testing.assert_array_equal(one["rho"].values, two["rho"].values)
    np.testing.assert_array_equal(one["rho"].values, empty["rho"].values)


# Each thread runs a different configuration: 12 grains of radius 1 or 3 um, 100 days.
CHILD = textwrap.dedent("""
    import sys, threading
    import dustflow
    CONFIG = '''
    [integrator]
    t_end_days = 100.0
    [output]
    cadence_days = 5.0
    [grain]
    radius_um = %s
    [[seeds]]
    kind = "grid"
    rho_rstar = [44.5, 55.0]
    tau = [0.1, 1.0]
    n_rho = 4
    n_tau = 3
    '''
    radii = ("1.0", "3.0")
    for r in radii:
        dustflow.run(CONFIG % r, output="serial_%s.nc" % r, threads=1)
    returned = {}
    def work(r):
        returned[r] = dustflow.run(CONFIG % r, threads=1)                     # a Dataset
        dustflow.run(CONFIG % r, output="threaded_%s.nc" % r, threads=1)      # a file
    threads = [threading.Thread(target=work, args=(r,)) for r in radii]
    for t in threads: t.start()
    for t in threads: t.join()
    for r in radii:
        returned[r].to_netcdf("returned_%s.nc" % r)
    print("done", flush=True)
""")


def _settings(ds):
    """The effective configuration without what names the files: its "read from" comment (a
    temporary file for TOML text) and output.path."""
    return [line for line in ds.attrs["dustflow_config"].splitlines()
            if not line.startswith("#") and not line.startswith("path = ")]


def _same_numbers(a_path, b_path):
    """Every variable of the two files bitwise equal; the global attributes equal but for the
    history and the names of the files."""
    with xr.open_dataset(a_path, decode_times=False) as a, \
            xr.open_dataset(b_path, decode_times=False) as b:
        assert sorted(a.variables) == sorted(b.variables)
        for v in a.variables:
            np.testing.assert_array_equal(a[v].values, b[v].values, err_msg=v)
        drop = {"history", "date_created", "dustflow_config"}
        assert ({k: str(x) for k, x in a.attrs.items() if k not in drop}
                == {k: str(x) for k, x in b.attrs.items() if k not in drop})
        assert _settings(a) == _settings(b)


def test_two_threads_give_the_files_of_serial_runs_and_no_hdf5_diagnostics(tmp_path):
    (tmp_path / "child.py").write_text(CHILD)
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(dustflow.__file__))))
    done = subprocess.run([sys.executable, "child.py"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=600, env=env)
    assert done.returncode == 0, done.stderr
    assert "HDF5-DIAG" not in done.stderr, done.stderr[:2000]
    for r in ("1.0", "3.0"):
        _same_numbers(tmp_path / f"serial_{r}.nc", tmp_path / f"threaded_{r}.nc")
        _same_numbers(tmp_path / f"serial_{r}.nc", tmp_path / f"returned_{r}.nc")
