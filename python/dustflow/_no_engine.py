"""Stands in for the compiled engine (dustflow._native) where it is not built, e.g. next to the
plotting package of a plot-only install: reading output files works; every command of the
engine raises ImportError saying why."""
version = "unknown (the engine dustflow._native is not built)"
reason = ""


class InputError(ValueError):
    """The engine's input error (never raised without the engine)."""


def quiet_hdf5():
    """Nothing to quiet without the engine."""


def netcdf_acquire():
    """No engine shares the netCDF library."""


def netcdf_release():
    """No engine shares the netCDF library."""


def __getattr__(name):
    raise ImportError(f"dustflow.{name} needs the compiled engine dustflow._native, which is not "
                      f"built or not installed here ({reason}); build the Python package "
                      "(docs/python.md)")
