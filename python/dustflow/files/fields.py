"""The fields files of ``dustflow fields``: the (z, rho) grid [R*] of the environment."""
from __future__ import annotations

from .errors import DustflowInputError
from .netcdf_file import looks_like, open_netcdf


def open_fields(path):
    """Open a dustflow fields file (``dustflow fields``): an xarray Dataset on
    (z, rho) [R*] with D, dust_density, tau, temperature, mu, stokes, beta_rho,
    beta_z, f_r, f_theta (NaN outside the computational domain)."""
    expected = "a dustflow fields file written by `dustflow fields`"
    ds = open_netcdf(path, expected)
    if not ({"z", "rho"} <= set(ds.dims)) or "z" not in ds.variables or "rho" not in ds.variables:
        what = looks_like(ds)
        hint = f"; it looks like {what}" if "fields" not in what else ""
        raise DustflowInputError(path, f"not a dustflow fields file (expected dimensions (z, rho) "
                                       f"with coordinates z, rho and variables such as tau){hint}")
    return ds


def field_variable(ds, name, path=None):
    """``ds[name]`` as a (z, rho) DataArray, or a DustflowInputError listing
    the variables available."""
    path = path or ds.encoding.get("source", "fields file")
    grid = [v for v in ds.data_vars if set(ds[v].dims) == {"z", "rho"}]
    if name not in ds.variables or set(ds[name].dims) != {"z", "rho"}:
        raise DustflowInputError(path, f"no (z, rho) variable {name!r} "
                                       f"(available: {', '.join(grid) or 'none'})")
    return ds[name].transpose("z", "rho")
