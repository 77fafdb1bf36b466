"""PLUTO output folders as gas-density series (the MHD input of dustflow).

A folder holds ``grid.out``, ``dbl.out`` or ``flt.out`` (one line per dump:
``nstep time dt nstep single_file|multiple_files little|big var1 var2 ...``)
and ``data.NNNN.dbl|flt`` (or ``VAR.NNNN.dbl|flt`` for multiple_files).  The data
are in code units: length R*, time t0 = R*/sqrt(GM*/R*) (the run's
``time_unit_s`` attribute), density rho0 (``density_unit_kg_m3``: the argument,
else DIR/dustflow_wind.toml as written by ``dustflow make-wind``, else the
run's [mhd] configuration).  Meridional grids only: SPHERICAL (r, theta) or
CYLINDRICAL (R, z).
"""
from __future__ import annotations

import os
import re

import numpy as np

from .errors import DustflowInputError
from .mhd_series import MHDSeries

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None


def _read_grid(folder):
    path = os.path.join(folder, "grid.out")
    if not os.path.exists(path):
        raise DustflowInputError(folder, "not a PLUTO output folder (no grid.out); snapshots "
                                         "needs the MHD series")
    geometry = None
    body = []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#"):
                m = re.search(r"GEOMETRY:\s*(\w+)", line)
                if m:
                    geometry = m.group(1).upper()
            elif line.strip():
                body.append(line.split())
    edges, k = [], 0
    try:
        while k < len(body) and len(edges) < 3:
            n = int(body[k][0])
            rows = body[k + 1:k + 1 + n]
            if len(rows) != n:
                raise ValueError
            edges.append(np.array([[float(r[1]), float(r[2])] for r in rows]))
            k += 1 + n
    except (ValueError, IndexError):
        raise DustflowInputError(path, "cannot parse the PLUTO grid file (expected, per "
                                       "dimension, a count and then 'i x_left x_right' lines)")
    return geometry, [e.mean(axis=1) for e in edges]


def _read_list(folder, fmt):
    names = [f"{f}.out" for f in ((fmt,) if fmt in ("dbl", "flt") else ("dbl", "flt"))]
    for name in names:
        path = os.path.join(folder, name)
        if os.path.exists(path):
            dumps = []
            with open(path) as fh:
                for line in fh:
                    w = line.split()
                    if len(w) < 7:
                        continue
                    dumps.append({"n": int(w[0]), "time": float(w[1]), "mode": w[4],
                                  "endian": w[5], "vars": w[6:]})
            if not dumps:
                raise DustflowInputError(path, "lists no dump")
            return name[:3], path, dumps
    raise DustflowInputError(folder, f"not a PLUTO output folder (no {' or '.join(names)})")


def _density_unit(folder, run, given):
    if given:
        return float(given), "argument"
    wind = os.path.join(folder, "dustflow_wind.toml")
    if os.path.exists(wind):
        with open(wind) as fh:
            m = re.search(r"^\s*density_unit_kg_m3\s*=\s*([0-9.eE+-]+)", fh.read(), re.M)
        if m:
            return float(m.group(1)), wind
    mhd = run_mhd_config(run)
    if mhd.get("density_unit_kg_m3", 0) > 0:
        return float(mhd["density_unit_kg_m3"]), f"{run.path} [mhd]"
    raise DustflowInputError(folder, "PLUTO densities are in code units: give the unit with "
                                     "--density-unit KG_M3 (or put dustflow_wind.toml in the "
                                     "folder)")


def run_config(run):
    """The run's effective configuration (dustflow_config attribute) as a dict."""
    text = run.attrs.get("dustflow_config", "") if run is not None else ""
    if not text or tomllib is None:
        return {}
    try:
        return tomllib.loads(text)
    except Exception:  # noqa: BLE001  (a malformed attribute: no defaults from it)
        return {}


def run_mhd_config(run):
    return run_config(run).get("mhd", {}) if run is not None else {}


def mhd_folder_of_run(run):
    """The PLUTO folder named by the run's [mhd] directory, if it can be found
    (as recorded, relative to the configuration's folder or to the run file, or
    a folder of the same name next to the run file)."""
    d = run_mhd_config(run).get("directory", "")
    if not d:
        return None
    cands = [d]
    m = re.search(r"read from (\S+)", str(run.attrs.get("dustflow_config", "")).split("\n")[0])
    if m:
        cands.append(os.path.join(os.path.dirname(m.group(1)), d))
    here = os.path.dirname(os.path.abspath(run.path))
    cands.append(os.path.join(here, d))
    # the run and its wind moved together: a folder of that name next to the run file
    cands.append(os.path.join(here, os.path.basename(os.path.normpath(d))))
    return next((c for c in cands if os.path.isdir(c)), None)


def open_pluto(folder, run=None, density_unit_kg_m3=None, first_dump=None, time_unit_s=None,
               fmt="auto", density_name="rho"):
    """A PLUTO folder as an MHDSeries (densities in kg m-3, times in days since
    ``first_dump``, default the run's [mhd] first_dump or 0).  Dumps listed but
    missing on disc are skipped, with a note in ``series.notes``."""
    folder = os.fspath(folder)
    geometry, centres = _read_grid(folder)
    if geometry not in ("SPHERICAL", "CYLINDRICAL"):
        raise DustflowInputError(folder, f"PLUTO geometry {geometry}: snapshots needs a "
                                         "meridional grid, SPHERICAL (r, theta) or CYLINDRICAL "
                                         "(R, z)")
    ext, listpath, dumps = _read_list(folder, fmt)
    if time_unit_s is None:
        time_unit_s = float(run.attrs.get("time_unit_s", 0)) if run is not None else 0.0
    if not time_unit_s > 0:
        raise DustflowInputError(folder, "needs the PLUTO time unit R*/sqrt(GM*/R*): open it "
                                         "with the run (its time_unit_s attribute)")
    unit, _ = _density_unit(folder, run, density_unit_kg_m3)
    if first_dump is None:
        first_dump = int(run_mhd_config(run).get("first_dump", 0))
    if not 0 <= first_dump < len(dumps):
        raise DustflowInputError(listpath, f"first_dump = {first_dump}, but the list has "
                                           f"{len(dumps)} dumps")
    n1, n2 = len(centres[0]), len(centres[1])
    n3 = len(centres[2]) if len(centres) > 2 else 1
    size = n1 * n2 * n3
    dtype = np.dtype(np.float64 if ext == "dbl" else np.float32)
    notes, kept = [], []
    t_first = dumps[first_dump]["time"]
    for d in dumps[first_dump:]:
        if density_name not in d["vars"]:
            raise DustflowInputError(listpath, f"dump {d['n']} has no variable {density_name!r} "
                                               f"(variables: {' '.join(d['vars'])})")
        if d["mode"] == "single_file":
            f = os.path.join(folder, f"data.{d['n']:04d}.{ext}")
            offset = d["vars"].index(density_name) * size
        else:
            f = os.path.join(folder, f"{density_name}.{d['n']:04d}.{ext}")
            offset = 0
        if not os.path.exists(f):
            notes.append(f"{f}: listed in {os.path.basename(listpath)} but missing; skipped")
            continue
        kept.append((f, offset, (d["time"] - t_first) * time_unit_s / 86400.0,
                     dtype.newbyteorder("<" if d["endian"] == "little" else ">")))
    if not kept:
        raise DustflowInputError(folder, f"none of the dumps listed in "
                                         f"{os.path.basename(listpath)} is present")

    def load(n):
        f, offset, _, dt = kept[n]
        arr = np.fromfile(f, dtype=dt, count=size, offset=offset * dt.itemsize)
        if arr.size != size:
            raise DustflowInputError(f, f"too short: expected {size} values of {density_name} "
                                        f"for the {n1} x {n2} grid of grid.out")
        return arr.reshape(n3, n2, n1)[0].astype(float) * unit

    a, b = np.meshgrid(centres[0], centres[1])        # shape (n2, n1)
    if geometry == "SPHERICAL":
        X, Z = a * np.sin(b), a * np.cos(b)
    else:
        X, Z = a, b
    times = np.array([k[2] for k in kept])
    return MHDSeries(folder, X, Z, times, load, None, cylindrical=geometry == "CYLINDRICAL",
                     notes=notes)
