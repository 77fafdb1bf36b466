"""Opening a dustflow netCDF output: checks that the file exists and is netCDF,
reads it in full and closes it, and tells which dustflow output a file looks like."""
from __future__ import annotations

import contextlib
import os
import warnings

import xarray as xr

from .errors import DustflowInputError

# Called for a context held around every read of the netCDF library here. The package
# `dustflow` sets it to the engine's own lock (the library is not thread-safe, and the engine
# may be writing a file on another thread); without the engine nothing else uses the library.
LIBRARY_LOCK = contextlib.nullcontext

FIELDS_VARIABLES = ("D", "dust_density", "tau", "temperature", "mu", "stokes",
                    "beta_rho", "beta_z", "f_r", "f_theta")


def open_netcdf(path, expected):
    path = os.fspath(path)
    if not os.path.exists(path):
        raise DustflowInputError(path, f"no such file (expected {expected})")
    if os.path.isdir(path):
        raise DustflowInputError(path, f"is a directory (expected {expected})")
    with open(path, "rb") as fh:
        magic = fh.read(8)
    if not (magic.startswith(b"CDF") or magic.startswith(b"\x89HDF")):
        raise DustflowInputError(path, f"not a netCDF file (expected {expected})")
    try:
        # Read everything and close the file at once: lingering netCDF/HDF5 handles on the same
        # file (xarray's file cache, garbage-collected late) can crash libhdf5.
        with LIBRARY_LOCK(), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            with xr.open_dataset(path, decode_times=False, decode_timedelta=False,
                                 cache=False) as ds:
                ds = ds.load()
        ds.encoding["source"] = path
        return ds
    except Exception as exc:  # corrupt or truncated file
        raise DustflowInputError(path, f"cannot be read as netCDF ({exc.__class__.__name__}: "
                                       f"{exc}); expected {expected}") from None


def looks_like(ds):
    if "rowSize" in ds.variables or ds.attrs.get("featureType") == "trajectory":
        return "a dustflow trajectory file (dustflow run)"
    if set(ds.dims) >= {"z", "rho"} and any(v in ds.variables for v in FIELDS_VARIABLES):
        if "time" in ds.dims:
            return "a gas-density snapshot series (MHD)"
        return "a dustflow fields file (dustflow fields)"
    return "not a dustflow output"
