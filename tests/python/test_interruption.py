"""Ctrl-C during dustflow.run (SIGINT sent to a Python process running one): the run stops within
about a second with KeyboardInterrupt, leaves no dustflow-* folder in the temporary directory,
and keeps the journal of a chosen output, which resume=True finishes with the numbers of an
uninterrupted run. Failed calls leave no temporary folder either."""
import glob
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
import xarray as xr

import dustflow

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
RIM = os.path.join(ROOT, "inputs", "herbig_ae_rim.toml")
PACKAGE_PATH = os.path.dirname(os.path.dirname(os.path.abspath(dustflow.__file__)))


def long_rim_config():
    """inputs/herbig_ae_rim.toml with 20 x 20 more grains on its (rho, tau) rim and 300000 days
    at rtol 1e-11 (808 grains: 8-30 s of integration on one thread, after a 2-5 s build), long
    enough that a run which ignored Ctrl-C would go on beyond the 2 s allowed."""
    field = os.path.join(ROOT, "inputs", "herbig_ae_rim_field_bands.nc")
    with open(RIM) as f:
        text = f.read().replace('"herbig_ae_rim_field_bands.nc"', '"' + field + '"')
    # the radial-only and band-field variants only (the sublimation rim's reads more files)
    start = text.index('[[variants]]\nname = "sublimation_rim"')
    text = text[:start] + text[text.index("\n\n", start) + 2:]
    return text + textwrap.dedent("""
        [[seeds]]
        kind = "grid"
        rho_rstar = [44.5, 50.0]
        tau = [0.1, 1.0]
        n_rho = 20
        n_tau = 20
        """)


# The child's overrides: long, finely resolved paths (t_end [d], cadence [d]).
SET = {"integrator.t_end_days": 300000.0, "output.cadence_days": 2000.0,
       "integrator.rtol": 1e-11, "integrator.atol": 1e-13}

# The child runs long_rim_config() with SIGINT handled by Python's default handler
# (KeyboardInterrupt) or, with "own-handler", by a handler of its own raising Stop; it prints the
# time the exception reached it, the exception's notes, whether the handler is still the one
# installed before the call, and how many engine threads still run (0: the engine has stopped).
CHILD = textwrap.dedent("""
    import signal, sys, threading, time
    import dustflow
    SET = SET_HERE
    config, output = sys.argv[1], (sys.argv[2] if sys.argv[2] != "-" else None)
    class Stop(Exception):
        pass
    def own_handler(sig, frame):
        raise Stop()
    expected, handler = KeyboardInterrupt, signal.getsignal(signal.SIGINT)
    if sys.argv[3] == "own-handler":
        expected, handler = Stop, own_handler
        signal.signal(signal.SIGINT, own_handler)
    try:
        dustflow.run(config, output=output, threads=1, set=SET)
    except expected as e:
        print("stopped %.6f" % time.time(), flush=True)
        for note in getattr(e, "__notes__", []):
            print(note, flush=True)
        print("handler kept" if signal.getsignal(signal.SIGINT) is handler else "handler lost")
        engine = [t for t in threading.enumerate() if t is not threading.main_thread()]
        print("engine threads %d" % len(engine), flush=True)
        sys.exit(42)
    print("finished %.6f" % time.time(), flush=True)
""").replace("SET_HERE", repr(SET))

ALLOWED_S = 2.0  # from SIGINT to KeyboardInterrupt [s]


def _wait_for(pattern, child, timeout_s=120.0):
    """Waits until a file matching `pattern` exists (the run's journal: integration has begun)."""
    start = time.monotonic()
    while not glob.glob(pattern):
        if child.poll() is not None:
            pytest.fail(f"the run ended before its journal appeared: {child.communicate()}")
        if time.monotonic() - start > timeout_s:
            child.kill()
            pytest.fail(f"no {pattern} after {timeout_s} s")
        time.sleep(0.05)


def _interrupt_child(child, timeout_s):
    """After half a second (some grains complete) sends SIGINT to `child` and waits at most
    `timeout_s` for it: (time sent, stdout, stderr)."""
    time.sleep(0.5)
    sent = time.time()
    child.send_signal(signal.SIGINT)
    try:
        out, err = child.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        child.kill()
        pytest.fail(f"the run went on for {timeout_s} s after SIGINT")
    return sent, out, err


def _interrupt(tmp_path, output, handler="default"):
    """Starts the child on long_rim_config(), sends SIGINT 0.5 s after its journal appears, and
    returns (seconds from SIGINT to the exception, stdout, stderr, the child's TMPDIR)."""
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    (tmp_path / "long.toml").write_text(long_rim_config())
    (tmp_path / "child.py").write_text(CHILD)
    env = dict(os.environ, TMPDIR=str(scratch), PYTHONPATH=PACKAGE_PATH)
    child = subprocess.Popen([sys.executable, "child.py", "long.toml", output or "-", handler],
                             cwd=tmp_path, env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    journal = str(tmp_path / output) if output else str(scratch / "dustflow-*" / "out.nc")
    _wait_for(journal + ".journal", child)
    sent, out, err = _interrupt_child(child, 60)
    assert child.returncode == 42, (child.returncode, out, err)
    assert "engine threads 0" in out, out  # stopped, not left running
    raised = float(out.split("stopped ")[1].split()[0])
    return raised - sent, out, err, scratch


def test_ctrl_c_stops_a_run_with_keyboard_interrupt_and_leaves_no_temporary_folder(tmp_path):
    seconds, out, err, scratch = _interrupt(tmp_path, None)
    assert seconds < ALLOWED_S, f"KeyboardInterrupt {seconds:.2f} s after SIGINT"
    assert os.listdir(scratch) == [], os.listdir(scratch)  # no dustflow-* folder, no journal
    assert "handler kept" in out


def test_ctrl_c_runs_the_users_own_handler_at_once_and_leaves_it_installed(tmp_path):
    seconds, out, err, scratch = _interrupt(tmp_path, None, handler="own-handler")
    assert seconds < ALLOWED_S, f"the handler's exception {seconds:.2f} s after SIGINT"
    assert "handler kept" in out
    assert os.listdir(scratch) == []


def test_ctrl_c_keeps_the_journal_of_a_chosen_output_and_resume_finishes_it(tmp_path,
                                                                            monkeypatch):
    seconds, out, err, scratch = _interrupt(tmp_path, "long.nc")
    assert seconds < ALLOWED_S, f"KeyboardInterrupt {seconds:.2f} s after SIGINT"
    assert os.listdir(scratch) == []
    assert (tmp_path / "long.nc.journal").exists() and not (tmp_path / "long.nc").exists()
    assert "resume=True" in out and "long.nc.journal" in out  # the exception's note
    monkeypatch.chdir(tmp_path)  # the configuration and output named as the child named them
    resumed = dustflow.run("long.toml", output="long.nc", resume=True, threads=2, set=SET)
    assert not (tmp_path / "long.nc.journal").exists()
    fresh = dustflow.run("long.toml", threads=2, set=SET)
    with xr.open_dataset(resumed, decode_times=False) as ds:
        for v in ("time", "rho", "z", "phi", "v_rho", "v_z", "tau", "event_time"):
            np.testing.assert_array_equal(ds[v].values, fresh[v].values, err_msg=v)


def test_resume_needs_an_output():
    with pytest.raises(ValueError, match="resume"):
        dustflow.run("any.toml", resume=True)


@pytest.fixture()
def scratch_tmpdir(tmp_path, monkeypatch):
    """The temporary directory of this process pointed at an empty folder."""
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    monkeypatch.setattr("tempfile.tempdir", str(scratch))
    monkeypatch.chdir(tmp_path)
    return scratch


@pytest.mark.parametrize("config", [
    "missing.toml",                                   # no such file
    "[integrator]\nmax_steps = -3\n",                 # refused by the engine
    "[integrator]\nno_such_key = 1\n",              # an unknown key
])
def test_a_failed_call_leaves_no_temporary_folder(scratch_tmpdir, config):
    for call in (dustflow.run, dustflow.fields, dustflow.radfield):
        with pytest.raises(dustflow.DustflowInputError):
            call(config)
        assert os.listdir(scratch_tmpdir) == [], (call.__name__, os.listdir(scratch_tmpdir))


def test_a_completed_call_leaves_no_temporary_folder(scratch_tmpdir):
    ds = dustflow.run("[integrator]\nt_end_days = 10.0\n[[grains]]\nrho_rstar = 46.0\n"
                      "tau = 0.1\n")
    assert ds.sizes["trajectory"] == 1
    assert os.listdir(scratch_tmpdir) == []


# Two runs at once, one on a second thread: a Ctrl-C (which reaches the main thread) stops both,
# each raising KeyboardInterrupt and keeping its journal.
TWO_THREADS = textwrap.dedent("""
    import threading, time
    import dustflow
    SET = SET_HERE
    other = {}
    def work():
        try:
            dustflow.run("long.toml", output="b.nc", threads=1, set=SET)
            other["end"] = "finished"
        except KeyboardInterrupt:
            other["end"] = "stopped %.6f" % time.time()
    t = threading.Thread(target=work)
    t.start()
    try:
        dustflow.run("long.toml", output="a.nc", threads=1, set=SET)
        print("main finished", flush=True)
    except KeyboardInterrupt:
        print("main stopped %.6f" % time.time(), flush=True)
    t.join()
    print("other", other["end"], flush=True)
""").replace("SET_HERE", repr(SET))


def test_ctrl_c_stops_the_runs_of_other_threads_too(tmp_path):
    (tmp_path / "long.toml").write_text(long_rim_config())
    (tmp_path / "two.py").write_text(TWO_THREADS)
    child = subprocess.Popen([sys.executable, "two.py"], cwd=tmp_path,
                             env=dict(os.environ, PYTHONPATH=PACKAGE_PATH),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _wait_for(str(tmp_path / "a.nc.journal"), child)
    _wait_for(str(tmp_path / "b.nc.journal"), child)
    sent, out, err = _interrupt_child(child, 120)
    assert child.returncode == 0, (out, err)
    main = float(out.split("main stopped ")[1].split()[0])
    other = float(out.split("other stopped ")[1].split()[0])
    assert max(main, other) - sent < ALLOWED_S, (main - sent, other - sent)
    for name in ("a", "b"):
        assert (tmp_path / f"{name}.nc.journal").exists()
        assert not (tmp_path / f"{name}.nc").exists()
