#!/usr/bin/python3
"""The cost of `dustflow radfield` (docs/radiation.md, docs/performance.md): the grey and the
multi-band field of the shipped files, with their commands (docs/inputs.md) on a scratch output,
with `--threads 1` and `--threads 2`. Reported per run: wall and CPU time and peak memory of the
whole run (the child's rusage), and per stage (tau table, Λ operators, iteration, output field,
energy check) the wall and CPU time and the peak memory by the stage's end, from the
"stage cost:" line that radfield writes into the file's `radfield_summary`; also the
iterations and the energy check. One run each (the 6-band run with one thread takes minutes).

  BENCH_BUILD=build-bench /usr/bin/python3 bench/radfield_cost.py [>> BENCHMARKS.md]
  RADFIELD_THREADS="2" ... only --threads 2;  RADFIELD_CASES="grey" ... only the grey field;
  RADFIELD_CONFIG=tests/radiative_transfer/data/tiny_rim.toml ... a small grid (a check that the
  script runs end to end: its numbers are not results)
"""
import os
import re
import resource
import subprocess
import tempfile
import time

import netCDF4

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(os.environ.get("BENCH_BUILD", os.path.join(ROOT, "build-bench")), "dustflow")
CONFIG = os.environ.get("RADFIELD_CONFIG",
                        os.path.join(ROOT, "inputs", "herbig_ae_rim_nonradial.toml"))
CASES = [
    ("grey", "grey (`inputs/herbig_ae_rim_field.nc`)", []),
    ("bands", "6 bands, Henyey–Greenstein (`inputs/herbig_ae_rim_field_bands.nc`)",
     ['radfield.spectral="bands"', "radfield.n_bands=6", 'radfield.scattering="henyey_greenstein"',
      "radfield.energy_n_mu=32", "radfield.energy_n_phi=64"]),
]
STAGES = ["tau", "lambda", "iterate", "output", "energy"]


def run_once(sets, out, threads):
    """(wall s, CPU s, peak RSS MB) of one radfield run in a child process."""
    args = [BIN, "radfield", CONFIG, "-q", "--force", "-o", out, "--threads", str(threads)]
    for s in sets:
        args += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    subprocess.run(args, check=True)
    wall = time.time() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, after.ru_maxrss / 1024.0


def summary(path):
    """Iterations, energy balance error [%] and {stage: (wall s, CPU s, peak MB)}."""
    with netCDF4.Dataset(path) as ds:
        text = ds.getncattr("radfield_summary")
    it = re.search(r"(\d+) iterations", text)
    en = re.search(r"balance error ([-+0-9.e]+) %", text)
    stages = {}
    line = re.search(r"stage cost: (.*)", text)
    for part in (line.group(1).split("; ") if line else []):
        m = re.match(r"(\w+) ([-0-9.e+]+) s wall, ([-0-9.e+]+) s CPU, ([-0-9.e+]+) MB peak", part)
        if m:
            stages[m.group(1)] = tuple(float(m.group(k)) for k in (2, 3, 4))
    return (it.group(1) if it else "?", float(en.group(1)) if en else float("nan"), stages)


def stage_cell(stages, name):
    """'wall / CPU s, peak MB' of one stage ('—' when the run did not report it)."""
    if name not in stages:
        return "—"
    wall, cpu, peak = stages[name]
    return f"{wall:.1f} / {cpu:.1f} s, {peak:.0f} MB"


def main():
    threads = [int(t) for t in os.environ.get("RADFIELD_THREADS", "1 2").split()]
    wanted = os.environ.get("RADFIELD_CASES", "grey bands").split()
    load = os.getloadavg()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for key, name, sets in CASES:
            if key not in wanted:
                continue
            for n in threads:
                out = os.path.join(tmp, f"{key}_{n}.nc")
                wall, cpu, rss = run_once(sets, out, n)
                rows.append((name, n, wall, cpu, rss) + summary(out))
    print("\n## Radiation-pressure field: `dustflow radfield` cost\n")
    print("`bench/radfield_cost.py`: the shipped fields' commands (default grids: source 91 × 52, "
          "output 93 × 62, 256 directions), one run each; load average at the start "
          f"{load[0]:.2f}. Peak memory of a run is the largest child's.\n")
    print("| field | threads | wall [s] | CPU [s] | peak RSS [MB] | iterations | energy check |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, n, wall, cpu, rss, it, en, _ in rows:
        print(f"| {name} | {n} | {wall:.0f} | {cpu:.0f} | {rss:.0f} | {it} | {en:+.2f} % |")
    print("\nPer stage (wall / CPU time, peak memory by the stage's end; `tau` includes the "
          "source nodes and the band optics):\n")
    print("| field | threads | " + " | ".join(STAGES) + " |")
    print("|---|---:|" + "---|" * len(STAGES))
    for name, n, _, _, _, _, _, stages in rows:
        print(f"| {name} | {n} | " + " | ".join(stage_cell(stages, s) for s in STAGES) + " |")
    by = {(r[0], r[1]): r for r in rows}
    for n in threads:
        grey = by.get((CASES[0][1], n))
        bands = by.get((CASES[1][1], n))
        if grey and bands:
            print(f"\nBands / grey with --threads {n}: {bands[2] / grey[2]:.1f}× wall, "
                  f"{bands[3] / grey[3]:.1f}× CPU.")


if __name__ == "__main__":
    main()
