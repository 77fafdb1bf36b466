"""dustflow — dust-grain trajectories in protoplanetary discs, from Python.

::

    import dustflow
    ds = dustflow.run("inputs/herbig_ae_rim.toml", integrator__t_end_days=100)
    q = dustflow.optics("data/optical/ol-mg50-Dorschner1995.lnk", [0.5, 2.0])  # <Q>*, beta
    env = dustflow.environment("inputs/herbig_ae_rim.toml")
    env.tau(rho, z)      # numpy arrays of (rho, z) [R*]
    run = dustflow.open("outputs/herbig_ae_rim.nc")
    run.events           # pandas.DataFrame, one row per root event
    run.positions(50.0)  # every grain at t = 50 d

The engine is dustflow's C++ library (the module dustflow._native, built by CMake), run
in-process with the GIL released. Inputs are the CLI's TOML configurations (docs/configuration.md);
outputs are the CLI's CF-1.8 netCDF files (docs/outputs.md).
"""
import contextlib
import importlib
import os
import re
import shutil
import tempfile
import threading
import tomllib

import numpy as np
import pandas as pd
import xarray as xr

from .files import DustflowInputError as _ReaderInputError
from .files import Run as _Run
from .files import netcdf_file as _netcdf_file
from .files import open_trajectories as _open_trajectories

class _Engine:
    """The compiled engine dustflow._native, imported on first use: reading files (and the
    plotting package, which reads through dustflow.files) never loads it. A copy without the
    engine reads files only: its commands raise ImportError saying why (_no_engine)."""

    _module = None

    @property
    def loaded(self):
        return _Engine._module is not None

    def __getattr__(self, name):
        if _Engine._module is None:
            try:
                module = importlib.import_module("._native", __name__)
            except ImportError as missing:
                from . import _no_engine as module
                module.reason = str(missing)
            finally:
                globals()["_native"] = self  # the import set the package's attribute to the module
            _Engine._module = module
        return getattr(_Engine._module, name)


_native = _Engine()


@contextlib.contextmanager
def _netcdf_lock():
    """The engine's lock around the netCDF library (io/netcdf_lock.h) for one read or write of
    the package: the library is not thread-safe, and another thread's engine call may be using
    it. Only a loaded engine can be, so without one nothing is locked."""
    held = _native.loaded
    if held:
        _native.netcdf_acquire()
    try:
        yield
    finally:
        if held:
            _native.netcdf_release()


_netcdf_file.LIBRARY_LOCK = _netcdf_lock



def __getattr__(name):
    """`__version__`: the engine's version, read when asked for (it loads the engine)."""
    if name == "__version__":
        return _native.version
    raise AttributeError(f"module 'dustflow' has no attribute {name!r}")

__all__ = ["run", "fields", "radfield", "open", "effective_config", "optics", "environment",
           "Environment", "gas_grid", "DustflowInputError", "Trajectories", "THREADS_MAX",
           "__version__"]


class DustflowInputError(ValueError):
    """Bad input: the configuration, a ``--set`` override or a data file.

    Attributes: ``file`` (the file named, or None), ``key`` (the configuration key, e.g.
    ``"integrator.max_steps"``, or None), ``line`` (int or None) and ``message`` (the full
    one-line message, as the CLI prints it after "dustflow: error: ").
    """

    def __init__(self, message, file=None, key=None, line=None):
        super().__init__(message)
        self.message, self.file, self.key, self.line = message, file, key, line


_KEY_LINE = re.compile(r"^(?:unknown key '(?P<ukey>[^']+)'|(?P<key>[A-Za-z_][\w.\[\]]*))"
                       r"(?: \(line (?P<line>\d+)\))?")


def _input_error(message):
    """DustflowInputError from the engine's "FILE: KEY (line N): what" message."""
    file = key = line = None
    head, sep, rest = message.partition(": ")
    if sep and (os.path.sep in head or "." in head or head.startswith("<")):
        file = head
        m = _KEY_LINE.match(rest)
        if m:
            key = m.group("ukey") or m.group("key")
            line = int(m.group("line")) if m.group("line") else None
            if key and "." not in key and not m.group("ukey") and m.group("line") is None:
                key = None  # a plain word of the message, not a key
    return DustflowInputError(message, file=file, key=key, line=line)


# --- configuration: path, TOML text or dict; --set-style overrides -------------------------

def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"no TOML form for {type(v).__name__} value {v!r}")


def _dict_to_toml(d):
    """TOML text of a configuration dict: {section: {key: value}}, lists of dicts as [[arrays]]."""
    lines = []
    for section, body in d.items():
        if isinstance(body, dict):
            lines.append(f"[{section}]")
            lines += [f"{k} = {_toml_value(v)}" for k, v in body.items()]
        elif isinstance(body, (list, tuple)) and all(isinstance(x, dict) for x in body):
            for table in body:
                lines.append(f"[[{section}]]")
                lines += [f"{k} = {_toml_value(v)}" for k, v in table.items()]
        else:
            raise TypeError(f"configuration section {section!r}: expected a table (dict) or an "
                            f"array of tables (list of dicts), got {type(body).__name__}")
    return "\n".join(lines) + "\n"


def _overrides(overrides, set):
    """--set strings "section.key=value": keyword arguments section__key=value, then `set`."""
    out = [f"{k.replace('__', '.')}={_toml_value(v)}" for k, v in overrides.items()]
    for k, v in (set or {}).items():
        out.append(f"{k}={_toml_value(v)}")
    return out


class _ConfigFile:
    """The configuration as a file the engine reads: the path itself, or TOML text written to a
    temporary file in `base_dir` (relative paths in it resolve against the configuration's
    folder, as for the CLI), removed afterwards."""

    def __init__(self, config, base_dir):
        self.path, self._tmp = None, None
        if isinstance(config, dict):
            config = _dict_to_toml(config)
        if isinstance(config, os.PathLike) or (isinstance(config, str) and "\n" not in config
                                               and "=" not in config):
            self.path = os.fspath(config)
            if not os.path.isfile(self.path):
                raise DustflowInputError(f"{self.path}: cannot open the configuration file "
                                         "(does it exist?)", file=self.path)
            return
        if not isinstance(config, str):
            raise TypeError("config: expected a TOML path, TOML text or a dict")
        fd, self._tmp = tempfile.mkstemp(prefix=".dustflow-config-", suffix=".toml",
                                         dir=base_dir or os.getcwd())
        with os.fdopen(fd, "w") as f:
            f.write(config)
        self.path = self._tmp

    @property
    def is_temporary(self):
        return self._tmp is not None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self._tmp and os.path.exists(self._tmp):
            os.remove(self._tmp)


def _call(fn, cfg, *args):
    """fn(cfg.path, *args) on an engine thread (:func:`_engine`); an engine InputError becomes
    DustflowInputError, naming TOML text or a dict as "<configuration text>" instead of its
    temporary file."""
    try:
        return _engine(fn, cfg.path, *args)
    except _native.InputError as e:
        message = str(e)
        if cfg.is_temporary:
            message = message.replace(cfg.path, "<configuration text>")
        raise _input_error(message) from None


# --- Ctrl-C: the engine runs on a worker thread and is asked to wind down -------------------

_WAIT_SLICE_S = 0.1  # the calling thread runs Python's signal handlers this often [s]
_calls_lock = threading.Lock()
_calls_running = 0  # engine calls in progress in this process
_interrupted = False  # Ctrl-C stopped one of them; cleared when the last one returns


def _begin_call():
    global _calls_running
    with _calls_lock:
        _calls_running += 1


def _end_call():
    global _calls_running, _interrupted
    with _calls_lock:
        _calls_running -= 1
        if _calls_running == 0 and _interrupted:
            _interrupted = False
            _native.clear_interrupt()


def _wait(finished):
    """Waits for the engine thread to set `finished`, in slices of _WAIT_SLICE_S in which Python
    runs its signal handlers. When one raises (KeyboardInterrupt for Ctrl-C, or what the user's
    own SIGINT handler raises), the engine is asked to wind down, the wait goes on to its end (a
    further Ctrl-C meanwhile is absorbed) and the exception is re-raised. The request is
    process-wide: it also stops the engine calls of other threads, and is renewed in every slice
    until the last call returns. (An Event, not Thread.join: Python 3.11 marks a thread stopped
    when a signal interrupts its join.)"""
    global _interrupted
    try:
        while not finished.wait(_WAIT_SLICE_S):
            if _interrupted:
                _native.request_interrupt()
    except BaseException:
        with _calls_lock:
            _interrupted = True
        _native.request_interrupt()
        while not finished.is_set():
            try:
                finished.wait(_WAIT_SLICE_S)
            except KeyboardInterrupt:
                pass
        raise


def _engine(fn, *args):
    """fn(*args), a command of the engine (which releases the GIL), run on a worker thread while
    the calling thread waits in :func:`_wait`: its result, or its exception re-raised."""
    outcome, finished = {}, threading.Event()

    def work():
        try:
            outcome["value"] = fn(*args)
        except BaseException as e:  # pylint: disable=broad-except; re-raised by the caller
            outcome["error"] = e
        finally:
            finished.set()

    worker = threading.Thread(target=work, name="dustflow engine", daemon=True)
    _begin_call()
    try:
        worker.start()
        _wait(finished)
    finally:
        _end_call()
    if "error" in outcome:
        raise outcome.pop("error")
    return outcome["value"]


def _note_interrupted_run(error, output):
    """Adds to a run's KeyboardInterrupt where its grains are: the journal of the chosen
    `output`, or the complete file when the run had finished."""
    if output is None:
        return
    out = os.fspath(output)
    if os.path.exists(out + ".journal"):
        error.add_note(f"dustflow: the grains completed so far are kept in {out}.journal; "
                       f"finish with dustflow.run(..., output={out!r}, resume=True) or "
                       f"dustflow run CONFIG --resume -o {out}")
    elif os.path.exists(out):
        error.add_note(f"dustflow: the run had finished: {out} is complete")


# --- threads, outputs ---------------------------------------------------------------------

THREADS_MAX = 256  # the largest `threads` of one call (worker threads of the engine)


THREADS_VARIABLE = "DUSTFLOW_THREADS"  # the environment variable of the default `threads`


def _threads(threads):
    """`threads` checked: an int (not a bool, not a float) of 1 to THREADS_MAX. None takes
    $DUSTFLOW_THREADS (a whole number of the same range), or 1 where it is unset or empty."""
    if threads is None:
        text = os.environ.get(THREADS_VARIABLE, "").strip()
        if not text:
            return 1
        try:
            threads = int(text, 10)
        except ValueError:
            raise ValueError(f"{THREADS_VARIABLE}: expected a whole number of worker threads "
                             f"from 1 to {THREADS_MAX}, got {text!r}") from None
        if not 1 <= threads <= THREADS_MAX:
            raise ValueError(f"{THREADS_VARIABLE}: expected a whole number of worker threads "
                             f"from 1 to {THREADS_MAX}, got {text!r}")
        return threads
    if (isinstance(threads, (bool, np.bool_)) or not isinstance(threads, (int, np.integer))
            or not 1 <= threads <= THREADS_MAX):
        raise ValueError(f"threads: expected a whole number of worker threads from 1 to "
                         f"{THREADS_MAX}, got {threads!r}")
    return int(threads)


def _output_or_temp(output, suffix):
    if output is not None:
        return os.fspath(output), None
    tmpdir = tempfile.mkdtemp(prefix="dustflow-")
    return os.path.join(tmpdir, "out" + suffix), tmpdir


def _load(path):
    _native.quiet_hdf5()  # HDF5 prints per thread; xarray reads on the calling thread
    with _netcdf_lock(), xr.open_dataset(path, decode_times=False) as ds:
        return ds.load()


def _remove(tmpdir):
    """Removes the temporary folder of an output=None call with whatever it holds (a journal)."""
    if tmpdir:
        shutil.rmtree(tmpdir, ignore_errors=True)


# --- the subcommands ---------------------------------------------------------------------

def run(config, *, output=None, threads=None, force=False, resume=False, set=None, base_dir=None,
        **overrides):
    """Integrates the configured grains (``dustflow run``) in-process.

    Parameters
    ----------
    config : str, path-like or dict
        A TOML path, TOML text, or a dict ``{section: {key: value}}`` (``[[grains]]`` and
        ``[[seeds]]`` as lists of dicts). Relative paths inside TOML text or a dict resolve against
        `base_dir`.
    output : str or path-like, optional
        None returns the trajectories as a Dataset; a path writes that file and returns its path.
    threads : int, optional
        Worker threads (``--threads``): a whole number from 1 to ``dustflow.THREADS_MAX`` (256);
        a bool, a float or anything else raises ValueError. None (the default) takes the
        environment variable ``DUSTFLOW_THREADS``, or 1 where it is unset.
    force : bool
        Overwrite an existing `output`.
    resume : bool
        Finish the run that a Ctrl-C stopped (``--resume``): the grains kept in
        ``OUTPUT.journal`` are not integrated again. Needs `output`.
    set : dict, optional
        ``--set`` overrides, ``{"integrator.t_end_days": 100}``.
    base_dir : str, optional
        The folder against which relative paths of TOML text or a dict resolve (default: the
        current directory).
    **overrides
        ``--set``-style keyword overrides: ``integrator__t_end_days=100`` for
        ``--set integrator.t_end_days=100``.

    Returns
    -------
    xarray.Dataset or str
        With ``output=None`` the file's CF layout (a contiguous ragged array on ``obs``, times as
        float days, ``decode_times=False``); with `output`, the path of the written file.

    Raises
    ------
    DustflowInputError
        Bad input (the configuration, an override, a data file).
    ValueError
        `threads` is not a whole number from 1 to ``THREADS_MAX``; `resume` without `output`.
    KeyboardInterrupt
        Ctrl-C: the integration stops within about a second (a configuration still being
        prepared, e.g. its environment, is finished first) and no temporary folder is left.
        With ``output=None`` nothing is kept; with `output` the grains completed so far stay in
        ``OUTPUT.journal`` (the exception's note says so), and ``run(..., output=OUTPUT,
        resume=True)`` or ``dustflow run CONFIG --resume -o OUTPUT`` finishes the run. The stop
        is process-wide: runs of other threads stop too and raise KeyboardInterrupt.
    """
    threads = _threads(threads)
    if resume and output is None:
        raise ValueError("resume: needs the output of the interrupted run (output=...)")
    path, tmpdir = _output_or_temp(output, ".nc")
    try:
        with _ConfigFile(config, base_dir) as cfg:
            status = _call(_native.run, cfg, _overrides(overrides, set), path, threads,
                           bool(force), bool(resume))
        if status != 0:  # a Ctrl-C that reached another thread's call
            raise KeyboardInterrupt(f"dustflow run stopped by Ctrl-C (status {status})")
        return path if tmpdir is None else _load(path)
    except KeyboardInterrupt as e:
        _note_interrupted_run(e, output)
        raise
    finally:
        _remove(tmpdir)


def fields(config, *, output=None, force=False, set=None, base_dir=None, **overrides):
    """The environment on the ``[fields]`` (rho, z) grid (``dustflow fields``).

    The variables are D, dust_density, tau, temperature, mu, stokes, beta_rho, beta_z, f_r and
    f_theta (docs/getting_started.md, "Subcommands"). `config`, `set`, `base_dir` and
    `**overrides` are as for :func:`run`.

    Returns
    -------
    xarray.Dataset or str
        The fields, or with `output` the path of the written netCDF file.

    Raises
    ------
    KeyboardInterrupt
        Ctrl-C, raised once the grid is computed (it is not stopped midway); no temporary
        folder is left.
    """
    path, tmpdir = _output_or_temp(output, ".nc")
    try:
        with _ConfigFile(config, base_dir) as cfg:
            _call(_native.fields, cfg, _overrides(overrides, set), path, bool(force))
        return path if tmpdir is None else _load(path)
    finally:
        _remove(tmpdir)


def radfield(config, *, output=None, threads=None, force=False, set=None, base_dir=None,
             **overrides):
    """The non-radial radiation-pressure field f(r, theta) of the disc (``dustflow radfield``).

    Grey radiative equilibrium, or multi-band with ``radfield.spectral = "bands"``
    (docs/model.md §7, §7.1). `config`, `threads`, `set`, `base_dir` and `**overrides` are as for
    :func:`run`.

    Returns
    -------
    xarray.Dataset or str
        The field in the import format, or with `output` the path of the written file.

    Raises
    ------
    RuntimeError
        The iteration did not converge (the output's ``radfield_summary`` attribute says how far
        it got).
    ValueError
        `threads` is not a whole number from 1 to ``THREADS_MAX``.
    KeyboardInterrupt
        Ctrl-C, raised once the iteration ends (it is not stopped midway); no temporary folder is
        left.
    """
    threads = _threads(threads)
    path, tmpdir = _output_or_temp(output, ".nc")
    try:
        with _ConfigFile(config, base_dir) as cfg:
            status = _call(_native.radfield, cfg, _overrides(overrides, set), path, threads,
                           bool(force))
        ds = path if tmpdir is None else _load(path)
    finally:
        _remove(tmpdir)
    if status != 0:
        raise RuntimeError("dustflow radfield: the iteration did not converge "
                           "(radfield_summary attribute of the output)")
    return ds


def effective_config(config, *, set=None, base_dir=None, **overrides):
    """The effective configuration: defaults included, overrides applied.

    `config`, `set`, `base_dir` and `**overrides` are as for :func:`run`.

    Returns
    -------
    dict
        ``{section: {key: value}}``, what ``dustflow check`` prints as TOML.
    """
    with _ConfigFile(config, base_dir) as cfg:
        return tomllib.loads(_call(_native.effective_config, cfg, _overrides(overrides, set)))


# --- optics: <Q>* and beta of a grain ------------------------------------------------------

_LNK_LINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+): ")


def optics(lnk, radius_um=2.0, *, tstar_k=10000.0, density=3000.0, luminosity_lsun=35.0,
           mass_msun=2.0):
    """Mie efficiencies and their stellar averages (``dustflow optics``).

    Parameters
    ----------
    lnk : str or path-like
        The optical-constant table (``.lnk``: lambda [um] n k), e.g.
        ``data/optical/ol-mg50-Dorschner1995.lnk``.
    radius_um : float or array-like
        Grain radius [um]: a number, or an array (the sweep).
    tstar_k : float
        Stellar temperature T* [K] of the Planck spectrum (52-22000 K).
    density : float
        Grain density [kg m-3] (the .lnk header's is not used).
    luminosity_lsun, mass_msun : float
        The star of beta [L_sun, M_sun]; default the Herbig Ae star of P3 sec. 2.1. For the T Tau
        star of P3 Table 1 use L* + L_acc = 0.743 and M = 0.5.

    Returns
    -------
    xarray.Dataset
        On dimension ``radius_um`` [um] (a scalar coordinate for a scalar radius): ``q_ext`` and
        ``q_pr``, <Q_ext>* (P3 eq. 5, the paper's choice) and <Q_pr>* = <Q_ext - g Q_sca>* [1];
        ``beta_ext`` and ``beta_pr``, B = 0.19 (L/L_sun)(M_sun/M)(3000 kg m-3/rho)(1 um/a) <Q>*
        (P3 eq. 4), the radiation/gravity ratio of the unattenuated star [1];
        ``captured_fraction``, the Planck flux fraction inside the 0.05-1000 um quadrature band
        [1]; ``extrapolated_fraction``, the flux fraction where n, k are held at the table's ends
        [1]. On (radius_um, wavelength_um) at the report's wavelengths 0.3-20 um: ``Q_ext_lambda``,
        ``Q_sca_lambda``, ``Q_abs_lambda``, ``g_lambda``, ``Q_pr_lambda`` [1]. Attribute
        ``source``: the table read.

    Raises
    ------
    DustflowInputError
        An unreadable table (with its file and line) or an argument out of range.
    """
    radii = np.asarray(radius_um, dtype=float)
    try:
        out = _native.optics(os.fspath(lnk), [float(a) for a in radii.ravel()], float(tstar_k),
                             float(density), float(luminosity_lsun), float(mass_msun))
    except _native.InputError as e:
        message = str(e)
        m = _LNK_LINE.match(message)
        if m:
            raise DustflowInputError(message, file=m.group("file"),
                                     line=int(m.group("line"))) from None
        raise _input_error(message) from None
    dims, wdims = ("radius_um",), ("radius_um", "wavelength_um")
    nw = len(out["wavelength_um"])
    data = {k: (dims, np.asarray(out[k]), {"units": "1"})
            for k in ("q_ext", "q_pr", "beta_ext", "beta_pr", "captured_fraction",
                      "extrapolated_fraction")}
    for name in ("q_ext", "q_sca", "q_abs", "g", "q_pr"):
        values = np.asarray(out["spectral_" + name]).reshape(radii.size, nw)
        data[name.replace("q_", "Q_") + "_lambda"] = (wdims, values, {"units": "1"})
    ds = xr.Dataset(data, coords={"radius_um": (dims, radii.ravel(), {"units": "um"}),
                                  "wavelength_um": (("wavelength_um",),
                                                    np.asarray(out["wavelength_um"]),
                                                    {"units": "um"})},
                    attrs={"source": out["source"], "tstar_k": float(tstar_k),
                           "density_kg_m3": float(density),
                           "luminosity_lsun": float(luminosity_lsun),
                           "mass_msun": float(mass_msun)})
    return ds.isel(radius_um=0) if radii.ndim == 0 else ds


# --- the environment on numpy arrays ---------------------------------------------------------

class Environment:
    """The environment of a configuration and the coupling of its ``[grain]`` to it, on numpy
    arrays (made by :func:`environment`).

    The same code and numbers as a run and ``dustflow fields``: the engine's environment builder
    and the ``[grain]``'s forces. Every method takes arrays (or numbers) `rho`, `z`, the
    cylindrical radius and height [R*], and `t`, the time [d] (used by the time-dependent MHD wind
    only; default 0), broadcast against each other, and returns numpy arrays of the broadcast
    shape. Points outside the ``[events]`` domain (r_min_rstar <= r <= r_max_rstar,
    abs(z) <= max_z_over_rho rho) give NaN.

    Attributes
    ----------
    config : dict
        The effective configuration.
    B : float
        beta0, P3 eq. 4 of the ``[grain]``; 0 with ``radiation.mode = "off"``.
    drag_coefficient : float
        K of mu = K T^1/2 D (P3 eq. 9).
    time_unit_s : float
        t0 [s], sqrt(R*^3 / G M*).
    velocity_unit_km_s : float
        R*/t0 [km s-1].
    """

    def __init__(self, model, config_toml):
        self._model = model
        self.config = tomllib.loads(config_toml)
        self.beta0 = model.beta0
        self.drag_coefficient = model.drag_coefficient
        self.time_unit_s = model.time_unit_s
        self.velocity_unit_km_s = model.velocity_unit_m_s / 1000.0

    def sample(self, rho, z, t=0.0):
        """Everything at once: a dict of arrays with the keys gas_density, dust_density, tau,
        temperature_k, grain_temperature_k, mu, stokes, stopping_time_days, beta_rho, beta_z,
        f_r, f_theta, v_rho, v_phi, v_z (units: the methods of the same names)."""
        r, zz, tt = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (rho, z, t)))
        shape = r.shape
        flat = [np.ascontiguousarray(a.ravel()) for a in (r, zz, tt)]
        out = {k: np.asarray(v).reshape(shape)
               for k, v in self._model.evaluate(*flat).items()}
        with np.errstate(divide="ignore"):  # t0/mu: inf without drag, NaN outside the domain
            out["stopping_time_days"] = self.time_unit_s / 86400.0 / out["mu"]
        for k in ("v_rho", "v_phi", "v_z"):
            out[k] = out[k] * self.velocity_unit_km_s
        return out

    def gas_density(self, rho, z, t=0.0):
        """Gas density: D of P3 eq. 1, relative to the rim midplane [1] (the Herbig Ae disc and
        the analytic environments); rho_gas [kg m-3] for disc.model = "mhd_wind"."""
        return self.sample(rho, z, t)["gas_density"]

    def dust_density(self, rho, z, t=0.0):
        """Dust density relative to the rim midplane, D times the rim step [1]."""
        return self.sample(rho, z, t)["dust_density"]

    def tau(self, rho, z, t=0.0):
        """Radial visual optical depth from the star, P3 eq. 2 [1]."""
        return self.sample(rho, z, t)["tau"]

    def temperature(self, rho, z, t=0.0):
        """Gas temperature [K] (the [R] law of VCh21 sec. 5.2 for the Herbig Ae disc)."""
        return self.sample(rho, z, t)["temperature_k"]

    def grain_temperature(self, rho, z, t=0.0):
        """Temperature of the [grain] [K] (docs/outputs.md, "Grain temperature")."""
        return self.sample(rho, z, t)["grain_temperature_k"]

    def mu(self, rho, z, t=0.0):
        """Drag coefficient mu = t0/t_stop of the [grain] (P3 eq. 9) [1]."""
        return self.sample(rho, z, t)["mu"]

    def stopping_time(self, rho, z, t=0.0):
        """Stopping time t_stop = t0/mu of the [grain] [d] (inf without drag)."""
        return self.sample(rho, z, t)["stopping_time_days"]

    def stokes(self, rho, z, t=0.0):
        """Local Stokes number Omega_K/mu = 1/(mu rho^3/2) of the [grain] [1]."""
        return self.sample(rho, z, t)["stokes"]

    def beta(self, rho, z, t=0.0):
        """(beta_rho, beta_z): radiation pressure over stellar gravity, P3 eqs. 3-4 [1]:
        beta_rho = B (f_r rho/r + f_theta z/r), beta_z = B (f_r z/r - f_theta rho/r)."""
        s = self.sample(rho, z, t)
        return s["beta_rho"], s["beta_z"]

    def f(self, rho, z, t=0.0):
        """(f_r, f_theta): the scaled radiation pressure vector of P3 eq. 3 [1] felt by the
        [grain]: e^-tau r-hat for radiation.mode = "radial", the field table's for "field"
        and "ttau_field", 0 for "off"."""
        s = self.sample(rho, z, t)
        return s["f_r"], s["f_theta"]

    def gas_velocity(self, rho, z, t=0.0):
        """(v_rho, v_phi, v_z): the gas velocity [km s-1]."""
        s = self.sample(rho, z, t)
        return s["v_rho"], s["v_phi"], s["v_z"]


def environment(config, *, variant=None, set=None, base_dir=None, **overrides):
    """The environment of a configuration as an :class:`Environment` on numpy arrays.

    Builds the environment once (the Herbig Ae tau grid takes a few seconds) with the GIL
    released. `config`, `set`, `base_dir` and `**overrides` are as for :func:`run`.

    Parameters
    ----------
    variant : str, optional
        The name of one of the configuration's ``[[variants]]`` (e.g. ``"field"`` in
        ``inputs/herbig_ae_rim.toml``), whose settings are applied after the overrides.

    Raises
    ------
    DustflowInputError
        Bad input.
    KeyboardInterrupt
        Ctrl-C, raised once the environment is built (the build is not stopped midway).
    """
    with _ConfigFile(config, base_dir) as cfg:
        model = _call(_native.EnvironmentModel, cfg, _overrides(overrides, set), variant or "")
    return Environment(model, model.effective_config)


# --- a user environment from numpy arrays on an (r, theta) grid -------------------------------

_G_MSUN_M3_S2, _R_SUN_M = 1.32712440018e20, 6.957e8  # IAU 2015 nominal (src/core/units.h)
_K_B_J_K, _M_H_KG = 1.380649e-23, 1.6735575e-27


def _edges(centres, name):
    """Cell edges whose midpoints are exactly `centres` (the nodes the wind environment uses)."""
    c = np.asarray(centres, dtype=float)
    if c.ndim != 1 or c.size < 2 or not np.all(np.diff(c) > 0) or not np.all(np.isfinite(c)):
        raise DustflowInputError(f"{name}: expected >= 2 strictly increasing finite node values")
    left = np.empty_like(c)
    left[0] = c[0] - 0.5 * (c[1] - c[0])
    for i in range(1, c.size):
        left[i] = 2.0 * c[i - 1] - left[i - 1]
    right = 2.0 * c - left
    if not (np.all(right > left) and np.all(left[1:] >= left[:-1])):
        raise DustflowInputError(f"{name}: no cells are centred on these nodes (the spacing "
                                 "changes too abruptly); expected a smoothly spaced grid")
    return left, right


def _gas_arrays(fields, shape):
    """The fields broadcast to `shape`, checked: finite, rho >= 0, T > 0."""
    arrays = {}
    for name, value in fields.items():
        try:
            a = np.broadcast_to(np.asarray(value, dtype=float), shape)
        except ValueError:
            raise DustflowInputError(f"{name}: shape {np.shape(value)}; expected {shape} "
                                     "(times, theta, r) or one broadcasting to it") from None
        if not np.all(np.isfinite(a)):
            raise DustflowInputError(f"{name}: expected finite values on the (theta, r) grid")
        arrays[name] = a
    if np.any(arrays["density_kg_m3"] < 0.0) or np.any(arrays["temperature_k"] <= 0.0):
        raise DustflowInputError("density_kg_m3, temperature_k: expected rho >= 0 and T > 0 K")
    return arrays


def gas_grid(path, r_rstar, theta_rad, *, density_kg_m3, v_r_km_s, v_theta_km_s, v_phi_km_s,
             temperature_k, times_days=None, mass_msun=2.0, radius_rsun=2.0, mu_mol=2.3,
             duration_days=1.0e5):
    """Writes a gas given on an (r, theta) grid as a netCDF series of the MHD-wind environment.

    The file is the "netCDF series" of docs/ttau_wind.md. The run then treats the gas as the
    wind environment does (docs/model.md §5-6): Epstein drag from rho_gas and T; tau = the
    integral of kappa xi(r) rho_gas dr outward from the grid's inner edge, with the dust-to-gas
    ratio xi(r) of ``[mhd]`` (``mhd.kappa_m2_kg``, ``mhd.xi_thick``, ``mhd.r_in_thin_rstar``,
    ``mhd.r_in_thick_rstar``: set them to the dust of this gas); beta with L* + L_acc unless
    ``mhd.include_accretion_luminosity = false``. Between nodes the fields are bilinear in
    (r, theta), held as float32.

    Parameters
    ----------
    path : str or path-like
        The netCDF file to write.
    r_rstar : array-like
        Node radii r [R*], increasing; the tau integral starts half a cell inside the first.
    theta_rad : array-like
        Node colatitudes theta [rad], increasing; 0 is the upper pole, pi/2 the midplane.
    density_kg_m3, v_r_km_s, v_theta_km_s, v_phi_km_s, temperature_k : array-like
        Gas density [kg m-3] (>= 0), velocity components [km s-1] and temperature [K], each of
        shape (len(times_days), len(theta_rad), len(r_rstar)) or broadcasting to it.
    times_days : array-like, optional
        Snapshot times [d], strictly increasing, the first is t = 0 of the run; the fields are
        linear in time between them (P3 eqs. 11-12). None: a steady gas (two equal snapshots at 0
        and `duration_days`).
    mass_msun, radius_rsun : float
        The star [M_sun, R_sun]; velocities and lengths are stored in its units.
    mu_mol : float
        Mean molecular weight of p = rho k T / (mu_mol m_H).
    duration_days : float
        The steady gas's time span [d]; it must cover ``integrator.t_end_days``.

    Returns
    -------
    dict
        The ``set=`` settings that make :func:`run` or :func:`environment` use the file:
        ``disc.model = "mhd_wind"`` with this file, T from the file
        (``mhd.temperature = "pressure"``) and the star of the grid.

    Raises
    ------
    DustflowInputError
        Unusable arrays (not finite, negative density, non-positive temperature, cells outside
        r > 0 and 0 <= theta <= pi).
    """
    r = np.asarray(r_rstar, dtype=float)
    theta = np.asarray(theta_rad, dtype=float)
    r_left, r_right = _edges(r, "r_rstar")
    t_left, t_right = _edges(theta, "theta_rad")
    if r_left[0] <= 0.0 or t_left[0] < 0.0 or t_right[-1] > np.pi:
        raise DustflowInputError("r_rstar, theta_rad: expected cells inside r > 0 and "
                                 "0 <= theta <= pi")
    days = np.array([0.0, duration_days] if times_days is None else times_days, dtype=float)
    if days.ndim != 1 or days.size < 2 or not np.all(np.diff(days) > 0):
        raise DustflowInputError("times_days: expected >= 2 strictly increasing times [d]")
    arrays = _gas_arrays({"density_kg_m3": density_kg_m3, "v_r_km_s": v_r_km_s,
                          "v_theta_km_s": v_theta_km_s, "v_phi_km_s": v_phi_km_s,
                          "temperature_k": temperature_k}, (days.size, theta.size, r.size))
    length_m = radius_rsun * _R_SUN_M
    v0_m_s = np.sqrt(mass_msun * _G_MSUN_M3_S2 / length_m)  # code velocity R*/t0
    rho0 = float(arrays["density_kg_m3"].max()) or 1.0  # code density unit [kg m-3]
    rho = arrays["density_kg_m3"] / rho0
    # p = rho k T / (mu_mol m_H), in code units rho0 v0^2
    prs = rho * arrays["temperature_k"] * _K_B_J_K / (mu_mol * _M_H_KG * v0_m_s ** 2)
    code = {"rho": rho, "vx1": arrays["v_r_km_s"] * 1e3 / v0_m_s,
            "vx2": arrays["v_theta_km_s"] * 1e3 / v0_m_s,
            "vx3": arrays["v_phi_km_s"] * 1e3 / v0_m_s, "prs": prs}
    dims = ("time", "x3", "x2", "x1")
    data = {k: (dims, v[:, None, :, :], {"units": "1"}) for k, v in code.items()}
    for axis, (left, right) in (("x1", (r_left, r_right)), ("x2", (t_left, t_right)),
                                ("x3", (np.zeros(1), np.array([2.0 * np.pi])))):
        data[axis + "_left"], data[axis + "_right"] = ((axis,), left), ((axis,), right)
    t0_s = length_m / v0_m_s  # the code time unit t0 = R*/v0 [s]
    t0_days = t0_s / 86400.0
    data["code_time"] = (("time",), days / t0_days, {"units": "1", "long_name":
                         "snapshot time in PLUTO code units t / t0 (global attribute time_unit_s)"})
    time_attrs = {"standard_name": "time", "units": "days since 2000-01-01 00:00:00",
                  "calendar": "standard", "axis": "T"}
    ds = xr.Dataset(data, coords={"time": ("time", days, time_attrs)},
                    attrs={"dustflow_format": "mhd_series 1", "Conventions": "CF-1.8",
                           "pluto_geometry": "SPHERICAL", "dimensions": np.int32(2),
                           "density_unit_kg_m3": rho0, "time_unit_s": t0_s,
                           "source": f"dustflow.gas_grid (dustflow {_native.version})"})
    with _netcdf_lock():
        ds.to_netcdf(os.fspath(path), engine="netcdf4", format="NETCDF4")
    return {"disc.model": "mhd_wind", "mhd.directory": os.path.abspath(os.fspath(path)),
            "mhd.format": "netcdf", "mhd.temperature": "pressure", "mhd.pressure_name": "prs",
            "mhd.mu_mol": float(mu_mol), "star.mass_msun": float(mass_msun),
            "star.radius_rsun": float(radius_rsun)}


# --- reading a trajectory file -----------------------------------------------------------

class Trajectories(_Run):
    """A dustflow trajectory file, opened by :func:`open`.

    ``run[i]`` or ``run["label"]`` is one grain as an xarray.Dataset on dimension time [d] (rho,
    phi, z [R*], v_rho, v_z [km s-1], omega [rad d-1], tau, stokes; attributes status_name,
    grain_radius, ...). ``run.events`` is a pandas.DataFrame, one row per root event
    (trajectory index, label, time [d], kind_name, direction, tau_level, rho, phi, z, ...).
    ``run.positions(t)`` gives every grain at time t [d] (an xarray.Dataset on dimension
    trajectory); ``run.grains`` is the list of grains, ``run.dataset`` the file as stored.
    """

    def __init__(self, base):  # pylint: disable=super-init-not-called
        self.__dict__.update(base.__dict__)  # the reader's split of the file, not redone
        self.event_table = self.events  # the events as an xarray.Dataset
        self.events = pd.DataFrame({k: self.events[k].values for k in self.events.data_vars})

    def __repr__(self):  # events is a DataFrame here: its rows are the events
        cells = "no" if self.cells is None else self.cells.sizes["cell"]
        return (f"<dustflow Trajectories {self.path!r}: {len(self)} grains, "
                f"{len(self.events)} events, {cells} cells>")

    @property
    def config(self):
        """The effective configuration of the run (its ``dustflow_config`` attribute), as a dict."""
        return tomllib.loads(str(self.attrs.get("dustflow_config", "")))

    @property
    def cell_volume_ratios(self):
        """V/V0 (cell, cell_time) of a Lagrangian-cell run (P3 Fig. 4), or None."""
        if self.cells is None or "volume_ratio" not in self.cells:
            return None
        return self.cells["volume_ratio"]


def open(path):
    """Opens a dustflow trajectory file (``dustflow run`` output).

    Returns
    -------
    Trajectories
        The grains, events and configuration of the file.

    Raises
    ------
    DustflowInputError
        The file is missing or is not a dustflow trajectory file.
    """
    try:
        base = _open_trajectories(path)
    except _ReaderInputError as e:
        raise DustflowInputError(str(e), file=e.path) from None
    return Trajectories(base)
