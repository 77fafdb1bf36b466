"""dustflow — dust-grain trajectories in protoplanetary discs, from Python.

    import dustflow
    ds = dustflow.run("inputs/herbig_ae_rim.toml", integrator__t_end_days=100)
    run = dustflow.open("outputs/herbig_ae_rim.nc")
    run.events          # pandas.DataFrame, one row per root event
    run.positions(50.0)  # every grain at t = 50 d

The engine is dustflow's C++ library (the module dustflow._native, built by CMake), run
in-process with the GIL released. Inputs are the CLI's TOML configurations (README
"Configuration"); outputs are the CLI's CF-1.8 netCDF files (README "Outputs").
"""
import os
import re
import tempfile
import tomllib

import numpy as np
import pandas as pd
import xarray as xr

from . import _native
from dustflow_plot.reader import DustflowInputError as _ReaderInputError
from dustflow_plot.reader import Run as _Run
from dustflow_plot.reader import open_trajectories as _open_trajectories

__version__ = _native.version
__all__ = ["run", "fields", "radfield", "open", "effective_config", "DustflowInputError",
           "Trajectories", "__version__"]


class DustflowInputError(ValueError):
    """Bad input: the configuration, a --set override or a data file.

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
    """fn(cfg.path, *args); an engine InputError becomes DustflowInputError, naming TOML text or
    a dict as "<configuration text>" instead of its temporary file."""
    try:
        return fn(cfg.path, *args)
    except _native.InputError as e:
        message = str(e)
        if cfg.is_temporary:
            message = message.replace(cfg.path, "<configuration text>")
        raise _input_error(message) from None


def _output_or_temp(output, suffix):
    if output is not None:
        return os.fspath(output), None
    tmpdir = tempfile.mkdtemp(prefix="dustflow-")
    return os.path.join(tmpdir, "out" + suffix), tmpdir


def _load_and_clean(path, tmpdir):
    try:
        with xr.open_dataset(path, decode_times=False) as ds:
            return ds.load()
    finally:
        if tmpdir:
            for name in os.listdir(tmpdir):
                os.remove(os.path.join(tmpdir, name))
            os.rmdir(tmpdir)


# --- the subcommands ---------------------------------------------------------------------

def run(config, *, output=None, threads=1, force=False, set=None, base_dir=None, **overrides):
    """Integrates the configured grains (``dustflow run``) in-process.

    config: a TOML path, TOML text, or a dict {section: {key: value}} ([[grains]] and
      [[seeds]] as lists of dicts). Relative paths inside TOML text or a dict resolve against
      `base_dir` (default: the current directory).
    overrides: --set-style, ``integrator__t_end_days=100`` for ``--set integrator.t_end_days=100``;
      or ``set={"integrator.t_end_days": 100}``.
    output: None returns the trajectories as an xarray.Dataset (the file's CF layout, times as
      float days, decode_times=False); a path writes that file and returns its path.
    threads: worker threads (--threads). force: overwrite an existing `output`.
    Raises DustflowInputError for bad input; RuntimeError if interrupted.
    """
    path, tmpdir = _output_or_temp(output, ".nc")
    with _ConfigFile(config, base_dir) as cfg:
        status = _call(_native.run, cfg, _overrides(overrides, set), path, int(threads),
                       bool(force))
    if status != 0:
        raise RuntimeError(f"dustflow run ended with status {status} (interrupted)")
    return path if tmpdir is None else _load_and_clean(path, tmpdir)


def fields(config, *, output=None, force=False, set=None, base_dir=None, **overrides):
    """The environment on the [fields] (rho, z) grid (``dustflow fields``): D, tau,
    temperature, mu, stokes, beta and f; an xarray.Dataset, or the file `output`."""
    path, tmpdir = _output_or_temp(output, ".nc")
    with _ConfigFile(config, base_dir) as cfg:
        _call(_native.fields, cfg, _overrides(overrides, set), path, bool(force))
    return path if tmpdir is None else _load_and_clean(path, tmpdir)


def radfield(config, *, output=None, threads=1, force=False, set=None, base_dir=None,
             **overrides):
    """The radiation-pressure field f(r, theta) of the disc (``dustflow radfield``); an
    xarray.Dataset, or the file `output`. Raises RuntimeError if the iteration did not converge."""
    path, tmpdir = _output_or_temp(output, ".nc")
    with _ConfigFile(config, base_dir) as cfg:
        status = _call(_native.radfield, cfg, _overrides(overrides, set), path, int(threads),
                       bool(force))
    ds = path if tmpdir is None else _load_and_clean(path, tmpdir)
    if status != 0:
        raise RuntimeError("dustflow radfield: the iteration did not converge "
                           "(radfield_summary attribute of the output)")
    return ds


def effective_config(config, *, set=None, base_dir=None, **overrides):
    """The effective configuration (defaults included, overrides applied) as a dict."""
    with _ConfigFile(config, base_dir) as cfg:
        return tomllib.loads(_call(_native.effective_config, cfg, _overrides(overrides, set)))


# --- reading a trajectory file -----------------------------------------------------------

class Trajectories(_Run):
    """A dustflow trajectory file (``dustflow.open``).

    run[i] or run["label"]: one grain as an xarray.Dataset on dimension time [d] (rho, phi, z
      [R*], v_rho, v_z [km s-1], omega [rad d-1], tau, stokes; attrs: status_name, grain_radius...).
    run.events: pandas.DataFrame, one row per root event (trajectory index, label, time [d],
      kind_name, direction, tau_level, rho, phi, z, ...).
    run.positions(t): every grain at time t [d] (xarray.Dataset on dimension trajectory).
    run.config: the effective configuration of the run, as a dict.
    run.cell_volume_ratios: V/V0 (cell, cell_time) of the Lagrangian cells, or None.
    run.dataset: the file as stored.
    """

    def __init__(self, base):  # pylint: disable=super-init-not-called
        self.__dict__.update(base.__dict__)  # the reader's split of the file, not redone
        self.event_table = self.events  # the events as an xarray.Dataset
        self.events = pd.DataFrame({k: self.events[k].values for k in self.events.data_vars})

    @property
    def config(self):
        return tomllib.loads(str(self.attrs.get("dustflow_config", "")))

    @property
    def cell_volume_ratios(self):
        if self.cells is None or "volume_ratio" not in self.cells:
            return None
        return self.cells["volume_ratio"]


def open(path):
    """Opens a dustflow trajectory file (``dustflow run`` output) as Trajectories."""
    try:
        base = _open_trajectories(path)
    except _ReaderInputError as e:
        raise DustflowInputError(str(e), file=e.path) from None
    return Trajectories(base)
