"""dustflow-plot: figures and animations of dustflow runs.

    dustflow-plot paths RUN.nc [RUN2.nc ...] [--fields F.nc] [--field f_theta] [--inset]
    dustflow-plot paths3d RUN.nc [--fields F.nc] [--elev 22 --azim -60]
    dustflow-plot timeline RUN.nc [--every 50 | --at 0,10,100] [--inset]
    dustflow-plot cells RUN.nc --days 0,50,100,200 [--grid N_RHO N_Z]
    dustflow-plot snapshots RUN.nc --days 0,10,20 [--mhd PLUTO_DIR|SERIES.nc] [--tail 7.4]
    dustflow-plot animate {paths,timeline,cells,snapshots} RUN.nc ... [--cadence DAYS] [--fps 10]
    dustflow-plot fates RUN.nc [--level 1000] [--summary] [-o PNG]   (CSV table to stdout)
    dustflow-plot info RUN.nc [--config]

Exit status: 0 on success, 2 on bad input (with a one-line message naming the
file and what was expected), 1 when standard output cannot be written or on a runtime
failure (one line).  See docs/plotting.md.
"""
from __future__ import annotations

import argparse
import math
import os
import stat
import sys

from .reader import (DustflowInputError, UsageError, cells_from_grid, open_fields, open_mhd,
                     open_trajectories)

PROG = "dustflow-plot"


# ------------------------------------------------------------ arg types
def _floats(n=None, name="value"):
    def parse(text):
        try:
            vals = [float(v) for v in text.replace(",", " ").split()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}")
        if n is not None and len(vals) != n:
            raise argparse.ArgumentTypeError(f"expected {n} comma-separated numbers, got {text!r}")
        if not vals:
            raise argparse.ArgumentTypeError("expected at least one number")
        if not all(math.isfinite(v) for v in vals):
            raise argparse.ArgumentTypeError(f"expected finite numbers, got {text!r}")
        return vals
    return parse


# A figure of at most MAX_PIXELS on a side (matplotlib's own limit is 2^16), from at most
# MAX_SIZE_INCH and MAX_DPI.
MAX_PIXELS, MAX_SIZE_INCH, MAX_DPI = 32768, 100.0, 3000.0


def _figure_size(text):
    w, h = _floats(2)(text)
    if not (0 < w <= MAX_SIZE_INCH and 0 < h <= MAX_SIZE_INCH):
        raise argparse.ArgumentTypeError(f"expected W,H from 0 to {MAX_SIZE_INCH:g} inch, "
                                         f"got {text!r}")
    return [w, h]


def _dpi(text):
    v = _positive(text)
    if v > MAX_DPI:
        raise argparse.ArgumentTypeError(f"expected a resolution from 0 to {MAX_DPI:g} dots per "
                                         f"inch, got {text!r}")
    return v


def _check_pixels(size, dpi):
    """A UsageError when a figure of `size` [inch] at `dpi` exceeds MAX_PIXELS on a side."""
    w, h = (round(x * dpi) for x in size)
    if max(w, h) > MAX_PIXELS:
        raise UsageError(f"--size and --dpi give a {w} x {h} pixel figure; expected at most "
                         f"{MAX_PIXELS} pixels on a side (lower --dpi or --size)")


def _range(text):
    a, b = _floats(2)(text)
    if not a < b:
        raise argparse.ArgumentTypeError(f"expected MIN,MAX with MIN < MAX, got {text!r}")
    return (a, b)


def _box(text):
    if text == "auto":
        return "auto"
    v = _floats(4)(text)
    if not (v[0] < v[1] and v[2] < v[3]):
        raise argparse.ArgumentTypeError("expected RHO_MIN,RHO_MAX,Z_MIN,Z_MAX with min < max")
    return ((v[0], v[1]), (v[2], v[3]))


def _positive(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}")
    if not (v > 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return v


def _cmap(text):
    import matplotlib
    try:
        matplotlib.colormaps[text]
    except KeyError:
        raise argparse.ArgumentTypeError(f"unknown matplotlib colour map {text!r} (try cividis, "
                                         "viridis, gray, Greys)")
    return text


def _count(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}")
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive whole number, got {text!r}")
    return v


def _patterns(text):
    return [p for p in text.split(",") if p]


# -------------------------------------------------------------- options
def _common(p, runs="one"):
    if runs == "many":
        p.add_argument("runs", nargs="+", metavar="RUN.nc",
                       help="trajectory files (dustflow run); the first is drawn solid, the "
                            "next dashed, dotted, dash-dot")
    else:
        p.add_argument("runs", nargs=1, metavar="RUN.nc", help="trajectory file (dustflow run)")
    p.add_argument("-o", "--output", help="output file (default: next to the first run, "
                                          "RUN_<view>.png, or .mp4 for animate)")
    p.add_argument("--force", action="store_true",
                   help="overwrite an existing output file (never a device, FIFO or socket, "
                        "nor an input of the command)")
    p.add_argument("--fields", metavar="F.nc",
                   help="fields file (dustflow fields); default RUN_fields.nc if it exists")
    p.add_argument("--grains", type=_patterns, metavar="LABELS",
                   help="comma-separated labels or shell patterns of the grains to draw")
    p.add_argument("--xlim", type=_range, metavar="MIN,MAX", help="rho range [R*]")
    p.add_argument("--ylim", type=_range, metavar="MIN,MAX", help="z range [R*]")
    p.add_argument("--size", type=_figure_size, metavar="W,H", help="figure size [inch]")
    p.add_argument("--dpi", type=_dpi, default=100.0, help="resolution [dots per inch] "
                                                           "(default 100)")
    p.add_argument("--title", help="title (default: the run's title attribute)")
    p.add_argument("--variant", metavar="NAME",
                   help="draw only this [[variants]] entry of the run(s): its grains and cells")


def _add_paths(p):
    _common(p, "many")
    p.add_argument("--field", default="auto",
                   help="fields variable for the colour map (default: f_theta, or beta_rho when "
                        "f_theta is zero everywhere; 'none' for no map)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--log", dest="log", action="store_true", default=None, help="log colour scale")
    g.add_argument("--linear", dest="log", action="store_false", help="linear colour scale")
    p.add_argument("--cmap", type=_cmap, default="cividis",
                   help="matplotlib colour map (default cividis)")
    p.add_argument("--inset", nargs="?", const="auto", type=_box, metavar="BOX",
                   help="inset zoom on the rim: 'auto' (around the start points) or "
                        "RHO_MIN,RHO_MAX,Z_MIN,Z_MAX")
    p.add_argument("--run-labels", type=lambda s: s.split(","), metavar="A,B",
                   help="legend labels of the runs (default: their titles)")
    p.add_argument("--label-grains", action="store_true", help="write each grain's label")


def _add_timeline(p):
    _common(p, "one")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--every", type=_positive, metavar="DAYS", help="a labelled dot every DAYS")
    g.add_argument("--at", type=_floats(), metavar="T1,T2,...", help="labelled dots at these days")
    p.add_argument("--field", default="none",
                   help="fields variable for a colour map (default none)")
    p.add_argument("--cmap", type=_cmap, default="cividis", help="matplotlib colour map")
    p.add_argument("--inset", nargs="?", const="auto", type=_box, metavar="BOX",
                   help="inset zoom: 'auto' or RHO_MIN,RHO_MAX,Z_MIN,Z_MAX")


def _add_paths3d(p):
    _common(p, "many")
    p.add_argument("--elev", type=float, default=22.0, help="view elevation [deg] (default 22)")
    p.add_argument("--azim", type=float, default=-60.0, help="view azimuth [deg] (default -60)")
    p.add_argument("--no-surface", action="store_true", help="do not draw the tau = 1 surface")
    p.add_argument("--surface-phi", type=_range, metavar="PHI0,PHI1",
                   help="azimuth range of the tau = 1 surface [deg] (default: the half behind "
                        "the paths; 0,360 for the full ring)")
    p.add_argument("--z-scale", type=_positive, default=0.45,
                   help="height of the box relative to its width (default 0.45)")
    p.add_argument("--run-labels", type=lambda s: s.split(","), metavar="A,B")


def _add_cells(p, animated=False):
    _common(p, "one")
    if not animated:
        p.add_argument("--days", type=_floats(), required=True, metavar="T1,T2,...",
                       help="snapshot days, one panel each")
        p.add_argument("--ncols", type=_count, help="panels per row (default up to 3)")
    p.add_argument("--grid", type=_count, nargs=2, metavar=("N_RHO", "N_Z"),
                   help="build cells from grains listed as an N_RHO x N_Z grid (rho fastest) "
                        "when the file has no cell table")
    p.add_argument("--vmin", type=_positive,
                   help="V/V0 drawn black (default 1; smaller values, compressed cells, stay "
                        "black: give e.g. 0.1 to shade them)")
    p.add_argument("--vmax", type=_positive, help="V/V0 at the lightest grey (default: max)")
    p.add_argument("--inset", nargs="?", const="auto", type=_box, metavar="BOX")


def _add_snapshots(p, animated=False):
    _common(p, "one")
    p.add_argument("--mhd", metavar="SERIES",
                   help="gas-density series: a PLUTO output folder (default: the run's [mhd] "
                        "directory) or a netCDF file (layouts in docs/plotting.md)")
    p.add_argument("--density-unit", type=_positive, metavar="KG_M3",
                   help="PLUTO code density unit rho0 (default: DIR/dustflow_wind.toml or the "
                        "run's [mhd] density_unit_kg_m3)")
    p.add_argument("--first-dump", type=int, metavar="N",
                   help="PLUTO dump taken as t = 0 (default: the run's [mhd] first_dump)")
    if not animated:
        p.add_argument("--days", type=_floats(), required=True, metavar="T1,T2,...",
                       help="snapshot days, one panel each")
        p.add_argument("--ncols", type=_count, help="panels per row (default up to 3)")
    p.add_argument("--tail", type=float, default=7.4, metavar="DAYS",
                   help="length of the grey tails (default 7.4 d)")
    p.add_argument("--density-map", action="store_true",
                   help="colour map of log10 gas density under the contours")
    p.add_argument("--levels", type=_floats(), metavar="L1,L2,...",
                   help="log10 gas-density contour levels [kg m-3] (default: integers)")
    p.add_argument("--cmap", type=_cmap, default="cividis", help="matplotlib colour map")


def _add_animation(p):
    p.add_argument("--cadence", type=_positive, metavar="DAYS",
                   help="a frame every DAYS (default: one frame per output time)")
    p.add_argument("--t-start", type=float, metavar="DAYS")
    p.add_argument("--t-end", type=float, metavar="DAYS")
    p.add_argument("--fps", type=_positive, default=10.0, help="frames per second (default 10)")


def build_parser():
    ap = argparse.ArgumentParser(prog=PROG, description="Figures and animations of dustflow runs "
                                 "(P3 Figs. 1-4, 7-13). See docs/plotting.md.")
    sub = ap.add_subparsers(dest="view", metavar="VIEW")
    sub.required = True
    _add_paths(sub.add_parser("paths", help="rho-z paths over a field colour map (P3 Fig. 1)"))
    _add_paths3d(sub.add_parser("paths3d", help="3-D paths with the tau = 1 surface (P3 Fig. 2)"))
    _add_timeline(sub.add_parser("timeline", help="paths with dots labelled in days (P3 Fig. 3)"))
    _add_cells(sub.add_parser("cells", help="Lagrangian cells by V/V0 at chosen days (P3 Fig. 4)"))
    _add_snapshots(sub.add_parser("snapshots", help="grains over gas-density contours "
                                                     "(P3 Figs. 7-13)"))
    an = sub.add_parser("animate", help="an mp4 of a 2-D view")
    asub = an.add_subparsers(dest="animated", metavar="VIEW")
    asub.required = True
    for name, add, kw in (("paths", _add_paths, {}), ("timeline", _add_timeline, {}),
                          ("cells", _add_cells, {"animated": True}),
                          ("snapshots", _add_snapshots, {"animated": True})):
        sp = asub.add_parser(name, help=f"animate {name}")
        add(sp, **kw)
        _add_animation(sp)
    fates = sub.add_parser("fates", help="fate maps over grain radius x start tau per variant; "
                                         "CSV table to stdout")
    _common(fates, "one")
    fates.add_argument("--level", type=_positive, default=1000.0, metavar="K",
                       help="temperature level of the residence map (default 1000 K; one of "
                            "the run's analysis.temperature_levels_k)")
    fates.add_argument("--summary", action="store_true",
                       help="print one CSV row per variant instead (the surface layer's escape "
                            "radii and fraction, the median time above --level)")
    fates.add_argument("--layer-tau", type=_positive, default=1.0, metavar="TAU",
                       help="the surface layer for --summary: start tau <= TAU (default 1)")
    info = sub.add_parser("info", help="summary of a run (grains, status, events, cells)")
    info.add_argument("runs", nargs=1, metavar="RUN.nc")
    info.add_argument("--config", action="store_true",
                      help="print the effective configuration stored in the file")
    return ap


# ------------------------------------------------------------------ run
def _note(msg):
    print(f"{PROG}: note: {msg}", file=sys.stderr)


def _default_output(run_path, view, ext):
    stem = os.path.splitext(run_path)[0]
    return f"{stem}_{view}.{ext}"


def _check_output(out, args):
    """Before any drawing: refuse a folder, a device, FIFO or socket, an input of the command
    (even with --force), and an existing file without --force. Returns out."""
    if os.path.isdir(out):
        raise DustflowInputError(out, "is a directory; expected an output file name")
    if not os.path.exists(out):
        return out
    if not stat.S_ISREG(os.stat(out).st_mode):
        raise DustflowInputError(out, "is not a regular file (a device, FIFO or socket); "
                                      "expected an output file name (never replaced, even "
                                      "with --force)")
    inputs = list(args.runs) + [p for p in (getattr(args, "fields", None),
                                            getattr(args, "mhd", None)) if p]
    for path in inputs:
        if os.path.exists(path) and os.path.samefile(out, path):
            raise DustflowInputError(out, f"is an input of this command ({path}); choose "
                                          "another output file")
    if not args.force:
        raise DustflowInputError(out, "the output file exists; use --force to overwrite it")
    return out


def _load_fields(args, view):
    path = args.fields
    if path is None:
        cand = os.path.splitext(args.runs[0])[0] + "_fields.nc"
        if os.path.exists(cand):
            path = cand
        elif view == "snapshots":
            return None, None      # the tau surfaces come from the run's environment
        else:
            _note(f"no fields file ({cand} not found; make one with `dustflow fields CONFIG -o "
                  f"{cand}` or pass --fields): {view} drawn without the field map and tau contours")
            return None, None
    return open_fields(path), path


def _load_mhd(args, run):
    from dustflow.files.pluto import mhd_folder_of_run
    path = args.mhd
    if path is None:
        path = mhd_folder_of_run(run)
        if path is None:
            raise DustflowInputError(run.path, "snapshots needs the MHD series: the run "
                                               "names no [mhd] folder; pass --mhd PLUTO_DIR or "
                                               "--mhd SERIES.nc (layouts in docs/plotting.md)")
        _note(f"gas density from the run's [mhd] folder {path}")
    mhd = open_mhd(path, run=run, density_unit_kg_m3=args.density_unit,
                   first_dump=args.first_dump)
    for n in mhd.notes:
        _note(n)
    return mhd


def _dustflow_binary():
    """$DUSTFLOW_BINARY (set by `dustflow plot`), else `dustflow` on PATH, else the
    source tree's build/dustflow; None when there is none."""
    import shutil
    env = os.environ.get("DUSTFLOW_BINARY")
    if env and os.access(env, os.X_OK):
        return env
    found = shutil.which("dustflow")
    if found:
        return found
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    cand = os.path.join(here, "build", "dustflow")
    return cand if os.access(cand, os.X_OK) else None


def _toml_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _environment_fields(run, args, mhd_path, n_rho=161, n_z=121):
    """The environment of the run (its stored configuration) on a (rho, z) grid over
    the snapshot limits [R*], written by `dustflow fields`: the tau = 0.1 and 1 surfaces
    of the T Tau snapshots, whose PLUTO series carry no tau (the wind read from mhd_path,
    the series the figure draws, when it is a PLUTO folder).  None (with a note) when
    the run stores no configuration or no dustflow binary is found."""
    import subprocess
    import tempfile
    import numpy as np
    cfg = run.attrs.get("dustflow_config")
    binary = _dustflow_binary()
    if not cfg or binary is None:
        _note(f"{run.path}: snapshots drawn without the tau surfaces (no stored configuration "
              "or no dustflow binary; pass --fields F.nc from `dustflow fields`)")
        return None
    rho = np.concatenate([g.rho.values for g in run])
    z = np.concatenate([g.z.values for g in run])
    (r0, r1) = args.xlim or (0.8 * np.nanmin(rho), 1.2 * np.nanmax(rho))
    (z0, z1) = args.ylim or (0.0, 1.3 * max(np.nanmax(z), 1e-3))
    grid = {"rho_min_rstar": r0, "rho_max_rstar": r1, "z_min_rstar": z0, "z_max_rstar": z1,
            "n_rho": n_rho, "n_z": n_z}
    tmp = tempfile.mkdtemp(prefix="dustflow_plot_env_")
    cfg_path, out = os.path.join(tmp, "run.toml"), os.path.join(tmp, "fields.nc")
    with open(cfg_path, "w") as fh:
        fh.write(cfg)
    cmd = [binary, "fields", cfg_path, "-o", out]
    for k, v in grid.items():
        cmd += ["--set", f"fields.{k}={v:g}" if isinstance(v, float) else f"fields.{k}={v}"]
    if mhd_path and os.path.isdir(mhd_path):
        cmd += ["--set", f"mhd.directory={_toml_string(os.path.abspath(mhd_path))}"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        _note(f"{run.path}: snapshots drawn without the tau surfaces (`dustflow fields` on the "
              f"stored configuration failed: {r.stderr.strip().splitlines()[-1:]})")
        return None
    _note(f"tau surfaces from the run's environment (`dustflow fields` on its stored "
          f"configuration, rho {r0:.3g}-{r1:.3g}, z {z0:.3g}-{z1:.3g} R*)")
    fields = open_fields(out)
    fields.load()
    import shutil
    shutil.rmtree(tmp, True)
    return fields


def _size(args, default):
    size = tuple(args.size) if args.size else default
    if size is not None:
        _check_pixels(size, args.dpi)
    return size


def _open_runs(args):
    """The runs of the command, restricted to --variant when given."""
    runs = [open_trajectories(p) for p in args.runs]
    variant = getattr(args, "variant", None)
    return [r.only_variant(variant) for r in runs] if variant else runs


def make_figure(view, args, t=None, extent_days=None):
    runs = _open_runs(args)                            # check the inputs before importing
    fields, fpath = _load_fields(args, view)           # matplotlib (fast bad-input errors)
    mhd = _load_mhd(args, runs[0]) if view == "snapshots" else None
    if mhd is not None and mhd.tau is None and fields is None:
        fields = _environment_fields(runs[0], args, mhd.path)
    from . import views as V
    if view == "paths":
        return V.paths_figure(runs, fields=fields, field=args.field, log=args.log, cmap=args.cmap,
                              inset=args.inset, xlim=args.xlim, ylim=args.ylim, grains=args.grains,
                              run_labels=args.run_labels, label_grains=args.label_grains,
                              title=args.title, size=_size(args, (6.4, 4.8)), dpi=args.dpi, t=t,
                              fields_path=fpath, notes=_note)
    if view == "timeline":
        return V.timeline_figure(runs, every=args.every, at=args.at, fields=fields,
                                 field=args.field, cmap=args.cmap, inset=args.inset,
                                 xlim=args.xlim, ylim=args.ylim, grains=args.grains,
                                 title=args.title, size=_size(args, (6.4, 4.8)), dpi=args.dpi,
                                 t=t, fields_path=fpath)
    if view == "paths3d":
        return V.paths3d_figure(runs, fields=fields, grains=args.grains, elev=args.elev,
                                azim=args.azim, surface=not args.no_surface,
                                surface_phi=args.surface_phi, title=args.title,
                                size=_size(args, (6.4, 5.2)), dpi=args.dpi,
                                run_labels=args.run_labels, z_scale=args.z_scale)
    run = runs[0]
    if view == "cells":
        if len(run.variants) > 1:
            raise DustflowInputError(run.path, f"holds the cells of {len(run.variants)} variants "
                                               f"({', '.join(run.variants)}); draw one with "
                                               "--variant NAME")
        if run.cells is None and args.grid:
            cells_from_grid(run, *args.grid)
        days = [t] if t is not None else args.days
        return V.cells_figure(run, days, fields=fields, inset=args.inset, xlim=args.xlim,
                              ylim=args.ylim, vmin=args.vmin, vmax=args.vmax,
                              ncols=getattr(args, "ncols", None),
                              size=args.size and tuple(args.size) or
                              (None if t is None else (6.4, 4.8)),
                              dpi=args.dpi, title=args.title, extent_days=extent_days)
    if view == "snapshots":
        days = [t] if t is not None else args.days
        return V.snapshots_figure(run, mhd, days, tail=args.tail, fields=fields,
                                  grains=args.grains, density_map=args.density_map,
                                  levels=args.levels, xlim=args.xlim, ylim=args.ylim,
                                  ncols=getattr(args, "ncols", None),
                                  size=args.size and tuple(args.size) or
                                  (None if t is None else (5.6, 4.4)),
                                  dpi=args.dpi, cmap=args.cmap, title=args.title)
    raise ValueError(view)


def _info(args):
    run = open_trajectories(args.runs[0])
    if args.config:
        cfg = run.attrs.get("dustflow_config")
        if not cfg:
            raise DustflowInputError(run.path, "has no dustflow_config attribute (expected the "
                                               "effective configuration written by dustflow run)")
        sys.stdout.write(cfg if cfg.endswith("\n") else cfg + "\n")
        return 0
    print(f"{run.path}: {run.title}")
    print(f"  {len(run)} grains, t_max = {run.t_max:g} d, "
          f"{run.events.sizes.get('event', 0)} events, "
          f"{'no cell table' if run.cells is None else str(run.cells.sizes['cell']) + ' cells'}")
    for g in run:
        a = g.attrs
        print(f"  {a['label']:<20} {a.get('status_name', '?'):<22} {g.sizes['time']:>7} obs  "
              f"t = {float(g.time.values[-1]) if g.sizes['time'] else float('nan'):g} d  "
              f"(rho, z) {float(g.rho.values[0]):.3f}, {float(g.z.values[0]):.3f} -> "
              f"{float(g.rho.values[-1]):.3f}, {float(g.z.values[-1]):.3f} R*")
    return 0


def _fates(args):
    from . import fates as F
    out = _check_output(args.output or _default_output(args.runs[0], "fates", "png"), args)
    run = open_trajectories(args.runs[0])
    rows = F.fates_table(run, args.level)
    F.write_csv(F.fates_summary(run, args.level, args.layer_tau) if args.summary else rows,
                sys.stdout)
    fig = F.fates_figure(run, rows, args.level, size=_size(args, None), dpi=args.dpi,
                         title=args.title)
    from .common import save_figure
    import matplotlib.pyplot as plt
    save_figure(fig, out)
    plt.close(fig)
    print(f"{PROG}: fates -> {out}", file=sys.stderr)
    return 0


def main(argv=None):
    try:
        args = build_parser().parse_args(argv)
        sys.stdout.flush()
    except SystemExit as e:            # --help, or a usage error: argparse's text is an output
        try:
            sys.stdout.flush()
        except OSError as failed:
            raise SystemExit(_stdout_failed(failed.strerror or str(failed))) from e
        raise
    except OSError as failed:          # --help onto a full disk or a closed pipe
        return _stdout_failed(failed.strerror or str(failed))
    try:
        status = _dispatch(args)
        sys.stdout.flush()             # the CSV table or info text is an output too
        return status
    except BrokenPipeError:            # e.g. `dustflow-plot info RUN.nc | head -c 0`
        return _stdout_failed("Broken pipe")
    except DustflowInputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except UsageError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001
        return _failure(e)


def _dispatch(args):
    """Draws or prints what `args` ask for; the exit status."""
    if args.view == "info":
        return _info(args)
    if args.view == "fates":
        return _fates(args)
    if args.view == "animate":
        from .animate import ToolMissing, even_size, frame_times, write_mp4  # noqa: F401
        view = args.animated
        out = _check_output(args.output or _default_output(args.runs[0], view, "mp4"), args)
        runs = _open_runs(args)
        times = frame_times(runs, args.cadence, args.t_start, args.t_end)
        default = {"paths": (6.4, 4.8), "timeline": (6.4, 4.8), "cells": (6.4, 4.8),
                   "snapshots": (5.6, 4.4)}[view]
        args.size = even_size(tuple(args.size) if args.size else default, args.dpi)
        sub = times if len(times) <= 60 else times[:: max(1, len(times) // 60)]
        fig = make_figure(view, args, t=float(times[0]), extent_days=list(sub) + [times[-1]])
        write_mp4(fig, times, out, fps=args.fps)
        import matplotlib.pyplot as plt
        plt.close(fig)
        print(f"{PROG}: {view} animation, {len(times)} frames -> {out}", file=sys.stderr)
        return 0
    out = _check_output(args.output or _default_output(args.runs[0], args.view, "png"), args)
    fig = make_figure(args.view, args)
    from .common import save_figure
    import matplotlib.pyplot as plt
    save_figure(fig, out)
    plt.close(fig)
    print(f"{PROG}: {args.view} -> {out}", file=sys.stderr)
    return 0


def _stdout_failed(reason):
    """Standard output is an output: a write to it that failed is exit 1 with a message."""
    os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # nothing more to flush
    print(f"{PROG}: error: cannot write to standard output: {reason}", file=sys.stderr)
    return 1


def _failure(e):
    """Exit status and message of an unexpected exception: an input or output file that
    cannot be used (exit 2, naming it), a full standard output (exit 1), or a runtime failure
    (exit 1, one line; DUSTFLOW_PLOT_TRACEBACK=1 shows the traceback)."""
    from .animate import ToolMissing
    if isinstance(e, ToolMissing):
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    if isinstance(e, OSError) and getattr(e, "filename", None):
        print(f"{PROG}: error: {e.filename}: {e.strerror or e}", file=sys.stderr)
        return 2
    if isinstance(e, OSError):
        return _stdout_failed(e.strerror or str(e))
    if os.environ.get("DUSTFLOW_PLOT_TRACEBACK") == "1":
        raise e
    print(f"{PROG}: runtime failure: {type(e).__name__}: {e}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
