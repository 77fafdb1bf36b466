#!/usr/bin/python3
"""Compares two radiation-field files of `dustflow radfield` (docs/radiation.md) node by node:
the largest relative difference of f_r, f_theta, the temperature and tau (and of the band diffuse
fluxes when both files have them), |a - b| / max(|b|, floor), and whether they are bitwise equal.
The files must have the same output grid; their variables may be stored (r, theta) or (theta, r).

  /usr/bin/python3 bench/compare_fields.py NEW.nc REFERENCE.nc [--tol 1e-4] [--floor 1e-12]

Exit status 0 when every compared variable agrees within --tol, 1 otherwise.
"""
import argparse
import sys

import netCDF4
import numpy as np

VARIABLES = ["f_r", "f_theta", "temperature", "tau", "f_r_diff_band", "f_theta_diff_band"]


def compare(new_path, ref_path, floor):
    """[(variable, max relative difference, node of the maximum, bitwise equal)]."""
    rows = []
    with netCDF4.Dataset(new_path) as a, netCDF4.Dataset(ref_path) as b:
        for r_name in ("r", "theta"):
            same_units = getattr(a[r_name], "units", "") == getattr(b[r_name], "units", "")
            if not (same_units and np.array_equal(a[r_name][:], b[r_name][:])):
                raise SystemExit(f"{r_name}: the two files have different output grids")
        for name in VARIABLES:
            if name not in a.variables or name not in b.variables:
                continue
            # The same variable may be stored (r, theta) or (theta, r): align by dimension name.
            order = [a[name].dimensions.index(d) for d in b[name].dimensions]
            x = np.transpose(np.asarray(a[name][:], dtype=float), order)
            y = np.asarray(b[name][:], dtype=float)
            rel = np.abs(x - y) / np.maximum(np.abs(y), floor)
            k = np.unravel_index(int(np.argmax(rel)), rel.shape)
            rows.append((name, float(rel[k]), k, bool(np.array_equal(x, y))))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("new")
    ap.add_argument("reference")
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--floor", type=float, default=1e-12,
                    help="denominator floor for values near zero")
    args = ap.parse_args()
    ok = True
    for name, rel, k, same in compare(args.new, args.reference, args.floor):
        print(f"{name:18s} max rel diff {rel:.3e} at {k}{'  (bitwise equal)' if same else ''}")
        ok = ok and rel <= args.tol
    print("agree within" if ok else "DIFFER beyond", f"{args.tol:g}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
