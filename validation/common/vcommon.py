"""Shared helpers of the dustflow validation suite (docs/validation.md).

Every case's analysis.py runs dustflow on its TOML input(s), reads the CF DSG ragged-array
output with dustflow_plot's reader (python/dustflow_plot, open_trajectories), converts it back
to the scaled units of docs/model.md §1 using the file's own global attributes
(time_unit_s = t0, velocity_unit_m_s = R*/t0), compares with the analytic expectation and writes outputs/validation/<case>.json plus a PNG. The report
outputs/validation/REPORT.md is rebuilt from all present JSON files after every case.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time
import tomllib
import traceback

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# the dustflow_plot reader of the repository's python/ folder
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dustflow_plot.reader import DustflowInputError, open_trajectories  # noqa: E402

DAY_S = 86400.0  # s per day: the files' times are in days


# --- command line and running dustflow -------------------------------------------------------

def parse_args():
    p = argparse.ArgumentParser(description="dustflow validation case")
    p.add_argument("--dustflow", required=True, help="path to the dustflow binary")
    p.add_argument("--case-dir", required=True, help="the case's source folder")
    p.add_argument("--out-dir", required=True, help="outputs/validation")
    a = p.parse_args()
    a.case = os.path.basename(os.path.normpath(a.case_dir))
    a.run_dir = os.path.join(a.out_dir, a.case)
    os.makedirs(a.run_dir, exist_ok=True)
    return a


def run_dustflow(args, toml_path, name, sets=(), threads=1):
    """Runs `dustflow run toml -o <run_dir>/<name>.nc --set ...`; returns the output path."""
    out = os.path.join(args.run_dir, name + ".nc")
    if os.path.exists(out):
        os.remove(out)  # dustflow refuses to overwrite an existing output without --force
    cmd = [args.dustflow, "run", toml_path, "-o", out, "-q", "--threads", str(threads)]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError("dustflow failed (exit %d): %s\n%s" % (proc.returncode, " ".join(cmd),
                                                                   proc.stderr))
    return out


def case_toml(args, name="input.toml"):
    return os.path.join(args.case_dir, name)


def load_toml(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


# --- reading the trajectory file -------------------------------------------------------------

# the per-trajectory counters and start values copied onto each Trajectory (when in the file)
PER_TRAJECTORY = ["status", "n_steps", "n_rhs_evals", "n_jac_evals", "n_method_switches",
                  "n_bdf_steps", "n_error_test_failures", "beta0", "rho0", "z0", "end_time"]
# the event variables (dustflow_plot's names, without the event_ prefix) and their keys here
EVENT_KEYS = {"trajectory": "traj", "time": "t", "kind": "kind", "direction": "direction",
              "tau_level": "tau_level", "rho": "rho", "z": "z"}


class Trajectory:
    """One grain, in scaled units (R*, t0, R*/t0, rad/t0)."""


def file_unit(run, name):
    """The global attribute ``name`` of a dustflow trajectory file (a unit in SI)."""
    if name not in run.attrs:
        raise DustflowInputError(run.path, "no global attribute %s (expected the unit that "
                                           "`dustflow run` writes, docs/model.md §1)" % name)
    return float(run.attrs[name])


class Run:
    """A dustflow trajectory file, read by dustflow_plot's open_trajectories (days, km/s,
    rad/d) and converted back to scaled units with the file's own global attributes
    time_unit_s = t0 [s], velocity_unit_m_s = R*/t0 [m/s] and stellar_radius_m = R* [m]."""

    def __init__(self, path):
        self.path = path
        run = open_trajectories(path)
        self.t0 = file_unit(run, "time_unit_s")
        self.vunit = file_unit(run, "velocity_unit_m_s")
        self.rstar_m = file_unit(run, "stellar_radius_m")
        self.config = tomllib.loads(run.attrs["dustflow_config"])
        self.trajectories = [self._scaled(g, run.events) for g in run.grains]

    def _scaled(self, g, events):
        """One grain of the reader (dimension time [d]) as a Trajectory in scaled units."""
        kms = 1000.0 / self.vunit           # km/s -> R*/t0
        tr = Trajectory()
        tr.index = int(g.attrs["index"])
        tr.label = str(g.attrs["label"])
        tr.t = np.asarray(g.time.values * DAY_S / self.t0, dtype=float)
        for k in ("rho", "phi", "z", "tau", "stokes", "method"):
            setattr(tr, k, np.asarray(g[k].values, dtype=float))
        tr.v_rho = np.asarray(g.v_rho.values * kms, dtype=float)
        tr.omega = np.asarray(g.omega.values * self.t0 / DAY_S, dtype=float)   # rad/d -> rad/t0
        tr.v_z = np.asarray(g.v_z.values * kms, dtype=float)
        for k in PER_TRAJECTORY:
            if k in g.attrs:
                setattr(tr, k, g.attrs[k])
        tr.status_name = g.attrs["status_name"]
        if "end_time" in g.attrs:
            tr.end_time = tr.end_time * DAY_S / self.t0
        tr.events = {}
        if events.sizes.get("event", 0):
            m = events["trajectory"].values == tr.index
            tr.events = {key: np.asarray(events[name].values[m]) for name, key in EVENT_KEYS.items()}
            tr.events["t"] = tr.events["t"] * DAY_S / self.t0
        return tr

    def by_label(self, label):
        for tr in self.trajectories:
            if tr.label == label:
                return tr
        raise KeyError(label)


def days(t0_s, t_scaled):
    return t_scaled * t0_s / DAY_S


_TIME_UNITS = {}


def time_unit_s(args, toml_path):
    """t0 = R*/sqrt(GM*/R*) [s] of the runs of toml_path: the time_unit_s global attribute of
    a file dustflow writes for it (a run of 1e-6 d, once per input), so that t_end and the
    cadence in t0 can be given in days with dustflow's own constants."""
    key = os.path.abspath(toml_path)
    if key not in _TIME_UNITS:
        folder = os.path.basename(os.path.dirname(key))
        name = "units_%s_%s" % (folder, os.path.splitext(os.path.basename(key))[0])
        out = run_dustflow(args, toml_path, name, ["integrator.t_end_days=1e-6",
                                                   "output.cadence_days=1e-6"])
        _TIME_UNITS[key] = file_unit(open_trajectories(out), "time_unit_s")
    return _TIME_UNITS[key]


# --- results and the report ------------------------------------------------------------------

def fmt(x, digits=3):
    if isinstance(x, str):
        return x
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return str(x)
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if x == 0:
        return "0"
    a = abs(x)
    if 1e-3 <= a < 1e5:
        return ("%." + str(digits) + "g") % x
    return ("%." + str(max(digits - 1, 1)) + "e") % x


def cell(c):
    if isinstance(c, (bool, np.bool_)):
        return "yes" if c else "**NO**"
    return fmt(c, 4)


class Case:
    """Collects one case's result; `finish()` writes the JSON, the report, and exits."""

    def __init__(self, args, number, title):
        self.args = args
        self.number = number
        self.title = title
        self.started = time.time()
        self.json_path = os.path.join(args.out_dir, args.case + ".json")
        if os.path.exists(self.json_path):
            os.remove(self.json_path)  # never report a stale result
        self.result = {"case": args.case, "number": number, "title": title, "pass": False,
                       "notes": [], "details": []}

    def set_row(self, quantity, expected, obtained, error, tolerance, passed):
        self.result.update(quantity=quantity, expected=fmt(expected, 6), obtained=fmt(obtained, 6),
                           error=fmt(error), tolerance=fmt(tolerance), **{"pass": bool(passed)})

    def note(self, text):
        self.result["notes"].append(text)

    def table(self, title, columns, rows):
        self.result["details"].append({"title": title, "columns": columns,
                                       "rows": [[cell(c) for c in r] for r in rows]})

    def plot_path(self):
        self.result["plot"] = self.args.case + ".png"
        return os.path.join(self.args.out_dir, self.args.case + ".png")

    def finish(self):
        self.result["runtime_s"] = round(time.time() - self.started, 2)
        write_json(self.json_path, self.result)
        build_report(self.args.out_dir)
        print("%s: %s  (%s)" % (self.args.case, "PASS" if self.result["pass"] else "FAIL",
                                self.result.get("obtained", "")))
        sys.exit(0 if self.result["pass"] else 1)

    def fail_with(self, exc):
        self.result["pass"] = False
        self.result.update(quantity=self.result.get("quantity", "(not reached)"),
                           expected=self.result.get("expected", "-"),
                           obtained="error: " + str(exc).splitlines()[0][:120],
                           error="-", tolerance=self.result.get("tolerance", "-"))
        self.note("The case raised an exception:\n\n```\n" + traceback.format_exc() + "```")
        self.finish()


def run_case(args, number, title, body):
    case = Case(args, number, title)
    try:
        body(case)
    except SystemExit:
        raise
    except Exception as exc:  # noqa: BLE001  -- reported as a failed case
        case.fail_with(exc)
    case.finish()


def write_json(path, obj):
    tmp = path + ".tmp-%d" % os.getpid()
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1)
    os.replace(tmp, path)


def esc(c):
    """A markdown table cell: pipes escaped."""
    return str(c).replace("|", "\\|")


def build_report(out_dir):
    """REPORT.md from every <case>.json in out_dir (one summary row per case, then details)."""
    results = []
    for name in sorted(os.listdir(out_dir)):
        if name.endswith(".json"):
            try:
                with open(os.path.join(out_dir, name)) as f:
                    results.append(json.load(f))
            except (OSError, json.JSONDecodeError):
                continue
    results.sort(key=lambda r: (r.get("number", 99), r.get("case", "")))
    n_pass = sum(1 for r in results if r.get("pass"))
    lines = ["# dustflow validation report", "",
             "Generated by the validation suite (`ctest -L validation`, docs/validation.md) on %s."
             % time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
             "%d of %d cases pass. Tolerances are stated as multiples of the integrator's rtol "
             "where the expectation is exact, or as the physical accuracy of the analytic "
             "approximation where it is not." % (n_pass, len(results)), "",
             "| # | case | quantity | expected | obtained | error | tolerance | pass |",
             "|---|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append("| " + " | ".join(esc(c) for c in (
            r.get("number"), r.get("title", r.get("case")), r.get("quantity", ""),
            r.get("expected", ""), r.get("obtained", ""), r.get("error", ""),
            r.get("tolerance", ""), "yes" if r.get("pass") else "**NO**")) + " |")
    lines.append("")
    for r in results:
        lines += ["## %s. %s" % (r.get("number"), r.get("title")), "",
                  "Case folder `validation/%s`; runtime %s s." % (r.get("case"), r.get("runtime_s")),
                  ""]
        for n in r.get("notes", []):
            lines += [n, ""]
        for d in r.get("details", []):
            lines += ["**%s**" % d["title"], "",
                      "| " + " | ".join(esc(c) for c in d["columns"]) + " |",
                      "|" + "---|" * len(d["columns"])]
            for row in d["rows"]:
                lines.append("| " + " | ".join(esc(c) for c in row) + " |")
            lines.append("")
        if r.get("plot"):
            lines += ["![%s](%s)" % (r.get("case"), r["plot"]), ""]
    tmp = os.path.join(out_dir, "REPORT.md.tmp-%d" % os.getpid())
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, os.path.join(out_dir, "REPORT.md"))


def error_panel(ax, curves, tolerance, tolerance_label, xlabel, ylabel, title, floor=1e-18):
    """The error plot of a case: each curve (x, error, plot keywords; "fmt" a format string)
    on a log axis, errors below ``floor`` (exact zeros too) drawn at it, the tolerance as a
    red dashed line, and the legend. Errors and tolerance in the same (relative) unit."""
    for x, err, kw in curves:
        fmt = (kw["fmt"],) if "fmt" in kw else ()
        ax.semilogy(x, np.maximum(err, floor), *fmt, **{k: v for k, v in kw.items() if k != "fmt"})
    ax.axhline(tolerance, color="r", ls="--", lw=0.8, label=tolerance_label)
    ax.set(xlabel=xlabel, ylabel=ylabel, title=title)
    ax.legend(fontsize=7)


def slope_loglog(x, y):
    """Least-squares slope of log10 y against log10 x."""
    lx, ly = np.log10(np.asarray(x, float)), np.log10(np.asarray(y, float))
    return float(np.polyfit(lx, ly, 1)[0])
