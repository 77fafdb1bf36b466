#!/usr/bin/python3
"""The P3 §2.3 outcome of the Herbig Ae rim grains, side by side for several radiation fields
(docs/radiation_field.md "Outcome"): the four rim grains and the Lagrangian cells of P3 Fig. 4.

  /usr/bin/python3 scripts/field_outcome.py grains LABEL=RUN.nc[:VARIANT] ...
  /usr/bin/python3 scripts/field_outcome.py cells  LABEL=RUN.nc[:VARIANT] ...

prints one markdown table: per grain its end (exit time, or radius and τ at the end), or per
cell run the V/V0 quartiles at 10, 30, 100 and 400 d and how many grains and cells left the
domain outward (a cell leaves when all four of its corner grains have).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from dustflow_plot.reader import open_trajectories  # noqa: E402

ESCAPED = "escaped_outward"


def parse(arg):
    label, _, rest = arg.partition("=")
    path, _, variant = rest.partition(":")
    return label, path, variant or None


def grain_rows(runs):
    out = ["| field | " + " | ".join(g for g in runs[0][1]) + " |",
           "|---|" + "---|" * len(runs[0][1])]
    for label, cells in runs:
        out.append(f"| {label} | " + " | ".join(cells.values()) + " |")
    return out


def grain_outcomes(path, variant):
    run = open_trajectories(path)
    cells = {}
    for g in run.grains:
        if variant is not None and g.attrs.get("variant_name") != variant:
            continue
        r = float(np.hypot(g.rho.values[-1], g.z.values[-1]))
        if g.attrs.get("status_name") == ESCAPED:
            cells[g.attrs["label"]] = f"exits at {float(g.time.values[-1]):.1f} d"
        else:
            cells[g.attrs["label"]] = f"r = {r:.1f} R*, τ = {float(g.tau.values[-1]):.1f}"
    return cells


def cell_summary(path, variant=None):
    run = open_trajectories(path)
    if variant:
        run = run.only_variant(variant)
    corners = np.asarray(run.cells["corners"].values, int)
    escaped = np.array([g.attrs.get("status_name") == ESCAPED for g in run.grains])
    ratio = np.asarray(run.cells["volume_ratio"].values, float)
    t = np.asarray(run.cells["cell_time"].values, float)
    row = []
    for day in (10, 30, 100, 400):
        k = int(np.argmin(np.abs(t - day)))
        v = ratio[:, k][np.isfinite(ratio[:, k])]
        row.append("—" if v.size == 0 else
                   f"{np.percentile(v, 25):.2g} / {np.median(v):.2g} / {np.percentile(v, 75):.2g} ({v.size})")
    n_cells_out = int(np.sum(np.all(escaped[corners], axis=1)))
    row.append(f"{int(escaped.sum())} of {escaped.size}")
    row.append(f"{n_cells_out} of {corners.shape[0]}")
    return row


def main(argv):
    if len(argv) < 3 or argv[1] not in ("grains", "cells"):
        print(__doc__, file=sys.stderr)
        return 2
    runs = [parse(a) for a in argv[2:]]
    if argv[1] == "grains":
        print("\n".join(grain_rows([(label, grain_outcomes(p, v)) for label, p, v in runs])))
        return 0
    print("| field | V/V0 at 10 d | 30 d | 100 d | 400 d | grains out | cells out |")
    print("|---|---|---|---|---|---|---|")
    for label, p, variant in runs:
        print(f"| {label} | " + " | ".join(cell_summary(p, variant)) + " |")
    print("\n(V/V0: 25th percentile / median / 75th percentile over the cells whose four corner "
          "grains are all still in the domain, and their number.)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
