"""The MHD gas-density series: a PLUTO output folder (pluto.py) or a netCDF file in the
layout of docs/plotting.md, as an :class:`MHDSeries` (densities in kg m-3, times in days)."""
from __future__ import annotations

import os

import numpy as np

from .errors import DustflowInputError
from .mhd_series import MHDSeries
from .netcdf_file import looks_like, open_netcdf
from .pluto import open_pluto

DENSITY_NAMES = ("gas_density", "rho_gas", "density")


def open_mhd(path, run=None, density_unit_kg_m3=None, first_dump=None):
    """Open a gas-density snapshot series: a PLUTO output folder (the MHD input of
    dustflow; see :func:`dustflow_plot.pluto.open_pluto` for the units,
    taken from ``run`` when given), or a netCDF file in this layout
    (docs/plotting.md):

    * cylindrical: dimensions (time, z, rho), coordinates time [d], z, rho [R*];
    * or spherical: dimensions (time, theta, r), theta [rad] from the rotation
      axis, r [R*];
    * variable ``gas_density`` (or rho_gas, density) in kg m-3, optional ``tau``;
    * without a time dimension the snapshot is taken as constant in time.
    """
    if os.path.isdir(path):
        return open_pluto(path, run=run, density_unit_kg_m3=density_unit_kg_m3,
                          first_dump=first_dump)
    layout = "gas_density(time, z, rho) or (time, theta, r) in kg m-3, see docs/plotting.md"
    ds = open_netcdf(path, f"the MHD gas-density series: {layout}")
    name = next((n for n in DENSITY_NAMES if n in ds.variables), None)
    if name is None:
        raise DustflowInputError(path, f"no gas_density variable: snapshots needs the MHD series "
                                       f"as {layout} (this looks like {looks_like(ds)})")
    da = ds[name]
    units = str(da.attrs.get("units", "kg m-3")).replace("**", "").replace("^", "").strip()
    scale = {"kg m-3": 1.0, "kg/m3": 1.0, "kg m-3 ": 1.0, "g cm-3": 1e3, "g/cm3": 1e3}.get(units)
    if scale is None:
        raise DustflowInputError(path, f"{name} has units {units!r}; expected kg m-3")
    if {"z", "rho"} <= set(da.dims):
        grid = ("z", "rho")
        R, Zc = np.meshgrid(ds["rho"].values, ds["z"].values)
        X, Z = R, Zc
    elif {"theta", "r"} <= set(da.dims):
        grid = ("theta", "r")
        Rr, Th = np.meshgrid(ds["r"].values, ds["theta"].values)
        X, Z = Rr * np.sin(Th), Rr * np.cos(Th)
    else:
        raise DustflowInputError(path, f"{name} has dimensions {da.dims}; expected "
                                       f"(time, z, rho) or (time, theta, r)")
    has_time = "time" in da.dims
    order = (("time",) if has_time else ()) + grid
    extra = [d for d in da.dims if d not in order]
    if extra:
        raise DustflowInputError(path, f"{name} has unexpected dimensions {extra}")
    dens = np.asarray(da.transpose(*order).values, float) * scale
    tau = None
    if "tau" in ds.variables and set(ds["tau"].dims) == set(order):
        tau = np.asarray(ds["tau"].transpose(*order).values, float)
    if has_time:
        times = np.asarray(ds["time"].values, float)
        if times.size == 0:
            raise DustflowInputError(path, "the snapshot series has no snapshots (time = 0)")
        if times.size > 1 and np.any(np.diff(times) <= 0):
            raise DustflowInputError(path, "snapshot times must increase")
    else:
        times = np.zeros(1)
        dens = dens[None]
        tau = None if tau is None else tau[None]
    return MHDSeries(os.fspath(path), X, Z, times, dens, tau, cylindrical=grid == ("z", "rho"))
