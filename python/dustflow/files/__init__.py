"""dustflow.files: the readers of dustflow's netCDF outputs (one module each; this module re-exports them).

``open_trajectories(path)`` (trajectories.py) turns the CF-1.8 contiguous ragged array
written by ``dustflow run`` into one xarray Dataset per grain, together with the root-event
table and (when present) the Lagrangian cell table.  ``open_fields(path)`` (fields.py) reads
the (z, rho) grid written by ``dustflow fields``; ``open_mhd(path)`` (mhd.py, with pluto.py
and mhd_series.py) reads a gas-density snapshot series in the layout documented in
docs/plotting.md.

Every problem with an input file raises :class:`DustflowInputError` (errors.py), whose
message names the file and says what was expected.

Units: lengths in stellar radii R*, times in days, velocities in km/s, gas
densities in kg m-3.
"""
from __future__ import annotations

from .errors import DustflowInputError, UsageError
from .fields import field_variable, open_fields
from .mhd import DENSITY_NAMES, open_mhd
from .mhd_series import MHDSeries
from .netcdf_file import FIELDS_VARIABLES
from .trajectories import OBS_VARIABLES, Run, cell_volume, cells_from_grid, open_trajectories

__all__ = [
    "DustflowInputError", "Run", "open_trajectories", "open_fields",
    "field_variable", "MHDSeries", "open_mhd", "cells_from_grid", "UsageError",
    "cell_volume", "OBS_VARIABLES", "FIELDS_VARIABLES", "DENSITY_NAMES",
]
