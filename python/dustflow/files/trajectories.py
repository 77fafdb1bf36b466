"""The trajectory files of ``dustflow run``: the CF-1.8 contiguous ragged array as one
xarray Dataset per grain, the root-event table and the Lagrangian cell table.

Units: lengths in stellar radii R*, times in days, velocities in km/s.
"""
from __future__ import annotations

import copy
import fnmatch
import math
import os

import numpy as np
import xarray as xr

from .errors import DustflowInputError
from .netcdf_file import looks_like, open_netcdf

# Variables along dimension obs, copied into each grain's Dataset when present.
OBS_VARIABLES = ("rho", "phi", "z", "v_rho", "omega", "v_z", "tau", "stokes", "method")


def _scalar(v):
    v = v.item() if hasattr(v, "item") else v
    if isinstance(v, bytes):
        v = v.decode()
    return v


def _flag_name(var, value):
    meanings = str(var.attrs.get("flag_meanings", "")).split()
    values = np.atleast_1d(var.attrs.get("flag_values", np.arange(len(meanings))))
    for m, fv in zip(meanings, values):
        if int(fv) == int(value):
            return m
    return str(int(value))


class Run:
    """A dustflow trajectory file, split into per-grain Datasets.

    Attributes
    ----------
    path : str
    dataset : xarray.Dataset — the raw file, as stored.
    grains : list of xarray.Dataset — one per trajectory (see :meth:`grain`).
    events : xarray.Dataset — dimension ``event``; variables ``trajectory``
        (index into ``grains``), ``label``, ``time`` [d], ``kind`` and
        ``kind_name``, ``direction``, ``tau_level``, ``rho``, ``phi``, ``z``,
        ``v_rho``, ``omega``, ``v_z`` (the ``event_`` prefix removed).
    cells : xarray.Dataset or None — the Lagrangian cell table (``corners``
        (cell, corner) and, if stored, ``volume_ratio`` (cell, cell_time) and
        ``volume0`` (cell)),
        None when the file has none.
    labels : list of str — the grains' labels (they repeat across variants).
    variants : list of str — the run's [[variants]] names ([] if none); each
        grain's ``attrs["variant_name"]`` says which one it belongs to.
    attrs : dict — global attributes (title, dustflow_config, stellar_radius_m...).
    """

    def __init__(self, path, ds):
        self.path = os.fspath(path)
        self.dataset = ds
        self.attrs = dict(ds.attrs)
        self.title = str(ds.attrs.get("title", "")) or os.path.basename(self.path)
        self.grains = self._split(ds)
        self.labels = [g.attrs["label"] for g in self.grains]
        self.variants = (str(ds["variant"].attrs.get("flag_meanings", "")).split()
                         if "variant" in ds.variables else [])
        self.events = self._events(ds)
        self.cells = self._cells(ds)

    # -- construction ---------------------------------------------------
    def _split(self, ds):
        n_traj = ds.sizes.get("trajectory", 0)
        sizes = np.asarray(ds["rowSize"].values, dtype=np.int64).ravel()
        n_obs = ds.sizes.get("obs", 0)
        if n_traj == 0 or sizes.size == 0:
            raise DustflowInputError(self.path, "empty run: the file holds no trajectories "
                                                "(expected at least one grain)")
        if sizes.sum() != n_obs or (sizes < 0).any():
            raise DustflowInputError(self.path, f"inconsistent ragged array: sum(rowSize) = "
                                                f"{sizes.sum()} but dimension obs = {n_obs}")
        if n_obs == 0:
            raise DustflowInputError(self.path, "empty run: no trajectory has any observation")
        starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        per_traj = [v for v in ds.data_vars if ds[v].dims == ("trajectory",)]
        obs_vars = [v for v in OBS_VARIABLES if v in ds.variables and ds[v].dims == ("obs",)]
        obs_vars += [v for v in ds.data_vars
                     if ds[v].dims == ("obs",) and v not in obs_vars and v != "time"]
        time = np.asarray(ds["time"].values, dtype=float)
        grains = []
        for i in range(n_traj):
            s = slice(int(starts[i]), int(starts[i] + sizes[i]))
            coords = {"time": ("time", time[s], dict(ds["time"].attrs))}
            data = {v: ("time", ds[v].values[s], dict(ds[v].attrs)) for v in obs_vars}
            g = xr.Dataset(data, coords=coords)
            if "rho" in g and "phi" in g:
                r_attrs = {"units": ds["rho"].attrs.get("units", ""), "unit_name": "R_star"}
                g["x"] = ("time", g.rho.values * np.cos(g.phi.values),
                          dict(r_attrs, long_name="Cartesian x = rho cos(phi)"))
                g["y"] = ("time", g.rho.values * np.sin(g.phi.values),
                          dict(r_attrs, long_name="Cartesian y = rho sin(phi)"))
            attrs = {"index": i}
            for v in per_traj:
                attrs[v] = _scalar(ds[v].values[i])
            attrs.setdefault("label", f"grain_{i}")
            if not attrs["label"]:
                attrs["label"] = f"grain_{i}"
            if "status" in ds.variables:
                attrs["status_name"] = _flag_name(ds["status"], attrs["status"])
            if "variant" in ds.variables and ds["variant"].dims == ("trajectory",):
                attrs["variant_name"] = _flag_name(ds["variant"], attrs["variant"])
            g.attrs = attrs
            grains.append(g)
        return grains

    def _events(self, ds):
        ev = [v for v in ds.variables if ds[v].dims == ("event",)]
        data = {}
        for v in ev:
            name = v[len("event_"):] if v.startswith("event_") else v
            data[name] = ("event", ds[v].values, dict(ds[v].attrs))
        out = xr.Dataset(data)
        if "trajectory" in out and out.sizes.get("event", 0):
            idx = out["trajectory"].values.astype(int)
            out["label"] = ("event", np.array([self.grains[i].attrs["label"]
                                               if 0 <= i < len(self.grains) else "?"
                                               for i in idx], dtype=object))
        if "kind" in out and "event_kind" in ds:
            out["kind_name"] = ("event", np.array([_flag_name(ds["event_kind"], k)
                                                   for k in out["kind"].values], dtype=object))
        return out

    def _cells(self, ds):
        if "cell_corners" not in ds.variables:
            return None
        c = ds["cell_corners"]
        if c.ndim != 2 or c.shape[1] != 4 or c.dims[0] != "cell":
            raise DustflowInputError(self.path, f"cell_corners has dimensions {c.dims} "
                                                f"{c.shape}; expected (cell, 4)")
        corners = np.asarray(c.values, dtype=np.int64)
        if corners.size and (corners.min() < 0 or corners.max() >= len(self.grains)):
            raise DustflowInputError(self.path, "cell_corners holds indices outside dimension "
                                                f"trajectory (0..{len(self.grains) - 1})")
        out = xr.Dataset({"corners": (("cell", "corner"), corners, dict(c.attrs))})
        if "cell_volume0" in ds.variables and ds["cell_volume0"].dims == ("cell",):
            out["volume0"] = ("cell", np.asarray(ds["cell_volume0"].values, float),
                              dict(ds["cell_volume0"].attrs))
        if "cell_volume_ratio" in ds.variables:
            vr = ds["cell_volume_ratio"]
            if vr.dims[0] != "cell" or vr.ndim != 2:
                raise DustflowInputError(self.path, f"cell_volume_ratio has dimensions {vr.dims}; "
                                                    "expected (cell, cell_time)")
            tdim = vr.dims[1]
            if tdim not in ds.variables:
                raise DustflowInputError(self.path, f"cell_volume_ratio needs the coordinate "
                                                    f"variable {tdim}({tdim}) [d]")
            out = out.assign_coords(cell_time=("cell_time", np.asarray(ds[tdim].values, float)))
            out["volume_ratio"] = (("cell", "cell_time"), np.asarray(vr.values, float),
                                   dict(vr.attrs))
        return out

    # -- access ---------------------------------------------------------
    def __len__(self):
        return len(self.grains)

    def __iter__(self):
        return iter(self.grains)

    def __getitem__(self, key):
        return self.grain(key)

    def __repr__(self):
        return (f"<dustflow Run {self.path!r}: {len(self)} grains, "
                f"{self.events.sizes.get('event', 0)} events, "
                f"{'no' if self.cells is None else self.cells.sizes['cell']} cells>")

    def grain(self, key, variant=None):
        """The Dataset of one grain, by index, label, or "variant/label" (a label
        repeats across the [[variants]] of a run; plain labels give the first).

        Dimension ``time`` [d]; variables rho, phi, z [R*], v_rho, v_z [km s-1],
        omega [rad d-1], tau, stokes, method, plus derived Cartesian x, y [R*].
        ``attrs`` hold the per-trajectory values: label, status, status_name,
        grain_radius [um], grain_density, beta0, rho0, z0, end_time, ...
        """
        if isinstance(key, (int, np.integer)):
            return self.grains[int(key)]
        if variant is None and "/" in key and key not in self.labels:
            variant, key = key.split("/", 1)
        for g in self.grains:
            if g.attrs["label"] == key and variant in (None, g.attrs.get("variant_name")):
                return g
        raise KeyError(f"{self.path}: no grain labelled {key!r} (labels: {', '.join(self.labels)})")

    def select(self, patterns):
        """Indices of grains whose label, or "variant/label", matches any of the
        shell patterns (all grains when patterns is empty)."""
        if not patterns:
            return list(range(len(self)))
        names = [(lab, f"{g.attrs.get('variant_name', '')}/{lab}")
                 for lab, g in zip(self.labels, self.grains)]
        out = [i for i, (lab, full) in enumerate(names)
               if any(fnmatch.fnmatchcase(lab, p) or fnmatch.fnmatchcase(full, p)
                      for p in patterns)]
        if not out:
            raise DustflowInputError(self.path, f"no grain label matches {', '.join(patterns)} "
                                                f"(labels: {', '.join(self.labels)})")
        return out

    @property
    def rstar_m(self):
        return float(self.attrs.get("stellar_radius_m", math.nan))

    @property
    def t_max(self):
        return max(float(g.time.values[-1]) for g in self.grains if g.sizes["time"])

    def output_times(self):
        """Sorted union of the output times of all grains [d]."""
        t = np.concatenate([g.time.values for g in self.grains])
        return np.unique(np.round(t, 9))

    def positions(self, t, variables=("rho", "z", "phi", "tau")):
        """Positions of all grains at time t [d], linearly interpolated.

        Returns a Dataset on dimension ``trajectory`` with the requested
        variables and ``alive`` (False where the grain's integration had already
        ended, or not yet started; those entries are NaN).
        """
        out = {v: np.full(len(self), np.nan) for v in variables}
        alive = np.zeros(len(self), bool)
        for i, g in enumerate(self.grains):
            tt = g.time.values
            if tt.size == 0 or t < tt[0] - 1e-9 or t > tt[-1] + 1e-9:
                continue
            alive[i] = True
            for v in variables:
                out[v][i] = np.interp(t, tt, g[v].values)
        data = {v: ("trajectory", out[v]) for v in variables}
        data["alive"] = ("trajectory", alive)
        labels = np.array(self.labels, dtype=object)
        return xr.Dataset(data, coords={"label": ("trajectory", labels)})

    def only_variant(self, name):
        """This run restricted to one [[variants]] entry: its grains, and the cells whose four
        corners are all its grains (corner indices renumbered). The events keep only its
        grains' rows when the table names them by index."""
        if name not in self.variants:
            raise DustflowInputError(self.path, f"has no variant '{name}' (variants: "
                                                f"{', '.join(self.variants) or 'none'})")
        keep = [i for i, g in enumerate(self.grains) if g.attrs.get("variant_name") == name]
        index = {old: new for new, old in enumerate(keep)}
        out = copy.copy(self)
        out.grains = [self.grains[i] for i in keep]
        out.labels = [self.labels[i] for i in keep]
        out.variants = [name]
        if self.cells is not None:
            corners = np.asarray(self.cells["corners"].values, int)
            mine = np.array([all(int(c) in index for c in row) for row in corners], bool)
            cells = self.cells.isel(cell=np.flatnonzero(mine))
            renumbered = np.vectorize(index.get)(corners[mine]) if mine.any() else corners[mine]
            out.cells = cells.assign(corners=(("cell", "corner"), np.asarray(renumbered, int),
                                              dict(self.cells["corners"].attrs)))
        if self.events is not None and "trajectory" in getattr(self.events, "columns", []):
            ev = self.events[self.events["trajectory"].isin(keep)].copy()
            ev["trajectory"] = ev["trajectory"].map(index)
            out.events = ev
        return out

    def require_cells(self):
        if self.cells is None:
            raise DustflowInputError(
                self.path, "has no Lagrangian cell table (expected cell_corners(cell, 4), "
                           "written for [[seeds]] with cells = true); or pass --grid "
                           "N_RHO N_Z if the grains were listed as an N_RHO x N_Z grid")
        return self.cells

    def cell_geometry(self, t):
        """Corner positions and V/V0 of every cell at time t [d].

        Returns (verts, ratio, valid): verts (ncell, 4, 2) in (rho, z) [R*],
        ratio (ncell,) the volume relative to t = 0, valid (ncell,) False where
        a corner grain is no longer integrated.  V/V0 is taken from
        ``cell_volume_ratio`` when stored (interpolated in cell_time), else
        computed as V = 2 pi rho_centroid * area (docs/model.md section 4).
        """
        cells = self.require_cells()
        corners = cells["corners"].values
        pos = self.positions(t, ("rho", "z"))
        verts = np.stack([pos.rho.values[corners], pos.z.values[corners]], axis=-1)
        valid = pos.alive.values[corners].all(axis=1)
        if "volume_ratio" in cells:
            ot = cells["cell_time"].values
            vr = cells["volume_ratio"].values
            ratio = np.array([np.interp(t, ot, row, left=np.nan, right=np.nan) for row in vr])
        else:
            pos0 = self.positions(min(g.time.values[0] for g in self.grains), ("rho", "z"))
            v0 = np.stack([pos0.rho.values[corners], pos0.z.values[corners]], axis=-1)
            ratio = cell_volume(verts) / cell_volume(v0)
        valid &= np.isfinite(ratio)
        return verts, ratio, valid


def cell_volume(verts):
    """Volume 2 pi rho_c A of axisymmetric cells from (..., n, 2) (rho, z) corners."""
    x, y = verts[..., 0], verts[..., 1]
    xs, ys = np.roll(x, -1, axis=-1), np.roll(y, -1, axis=-1)
    cross = x * ys - xs * y
    a = 0.5 * cross.sum(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        rc = ((x + xs) * cross).sum(axis=-1) / (6.0 * a)
    rc = np.where(np.abs(a) > 0, rc, x.mean(axis=-1))
    return 2.0 * np.pi * np.abs(rc * a)


def cells_from_grid(run, n_rho, n_z):
    """Attach a cell table to ``run`` for grains listed as an n_rho x n_z grid.

    Grain k = i_z * n_rho + i_rho (rho varying fastest, as the [[grains]] are
    usually written).  Each cell joins four neighbours, counter-clockwise in
    (rho, z).  Returns the cell Dataset (also stored as ``run.cells``).
    """
    if n_rho < 2 or n_z < 2 or n_rho * n_z != len(run):
        raise DustflowInputError(run.path, f"--grid {n_rho} {n_z} needs n_rho, n_z >= 2 and "
                                           f"n_rho * n_z = number of grains ({len(run)})")
    k = lambda i, j: j * n_rho + i  # noqa: E731
    corners = [[k(i, j), k(i + 1, j), k(i + 1, j + 1), k(i, j + 1)]
               for j in range(n_z - 1) for i in range(n_rho - 1)]
    run.cells = xr.Dataset({"corners": (("cell", "corner"), np.array(corners, np.int64))})
    return run.cells


def open_trajectories(path):
    """Open a dustflow trajectory file (``dustflow run``) as a :class:`Run`.

    >>> run = open_trajectories("outputs/herbig_ae_rim.nc")
    >>> g = run["rim_tau1_a"]             # xarray.Dataset, dimension time [d]
    >>> g.rho.values, g.z.values          # path in R*
    >>> run.events.to_dataframe()         # root events (needs pandas)
    >>> run.positions(100.0)              # all grains at t = 100 d
    """
    expected = "a dustflow trajectory file written by `dustflow run`"
    ds = open_netcdf(path, expected)
    missing = [v for v in ("rowSize", "time", "rho", "z") if v not in ds.variables]
    if ds.attrs.get("featureType") != "trajectory" or missing:
        what = looks_like(ds)
        useful = what != "not a dustflow output" and "trajectory" not in what
        hint = f"; it looks like {what}" if useful else ""
        raise DustflowInputError(path, f"not a dustflow trajectory file (expected featureType = "
                                       f"\"trajectory\" with rowSize, time, rho, z){hint}")
    return Run(path, ds)
