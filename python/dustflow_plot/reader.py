"""The readers of dustflow's netCDF outputs, from the Python core (:mod:`dustflow.files`): the
plotting package depends on dustflow, never the reverse."""
from __future__ import annotations

from dustflow.files import (DENSITY_NAMES, FIELDS_VARIABLES, OBS_VARIABLES,  # noqa: F401
                            DustflowInputError, MHDSeries, Run, UsageError, cell_volume,
                            cells_from_grid, field_variable, open_fields, open_mhd,
                            open_trajectories)
from dustflow.files import __all__  # noqa: F401
