#!/usr/bin/python3
"""The cost of `dustflow radfield` (docs/radiation.md): the grey and the
multi-band field of the shipped files, with their commands (docs/inputs.md) but `--threads 2`
and a scratch output. Reported: wall and CPU time, peak memory, iterations and the energy
check, and the band / grey ratios. One run each (minutes).

  BENCH_BUILD=build-bench /usr/bin/python3 bench/radfield_cost.py [>> BENCHMARKS.md]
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
CONFIG = os.path.join(ROOT, "inputs", "herbig_ae_rim_nonradial.toml")
CASES = [
    ("grey (`inputs/herbig_ae_rim_field.nc`)", []),
    ("6 bands, Henyey–Greenstein (`inputs/herbig_ae_rim_field_bands.nc`)",
     ['radfield.spectral="bands"', "radfield.n_bands=6", 'radfield.scattering="henyey_greenstein"',
      "radfield.energy_n_mu=32", "radfield.energy_n_phi=64"]),
]


def run_once(sets, out):
    """(wall s, CPU s, peak RSS MB) of one radfield run in a child process."""
    args = [BIN, "radfield", CONFIG, "-q", "--force", "-o", out, "--threads", "2"]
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
    """Iterations, energy balance error [%] and the phase times from the file's summary."""
    with netCDF4.Dataset(path) as ds:
        text = ds.getncattr("radfield_summary")
    it = re.search(r"(\d+) iterations", text)
    en = re.search(r"balance error ([-+0-9.e]+) %", text)
    times = re.search(r"time: (.*) on", text)
    return (it.group(1) if it else "?", float(en.group(1)) if en else float("nan"),
            times.group(1) if times else "")


def main():
    load = os.getloadavg()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, sets in CASES:
            out = os.path.join(tmp, "field.nc")
            wall, cpu, rss = run_once(sets, out)
            rows.append((name, wall, cpu, rss) + summary(out))
    print("\n## Radiation-pressure field: `dustflow radfield` cost\n")
    print("`bench/radfield_cost.py`: the shipped fields' commands (default grids: source 91 × 52, "
          "output 93 × 62, 256 directions) with `--threads 2`, one run each; load average at the "
          f"start {load[0]:.2f}. Peak memory is the largest child's.\n")
    print("| field | wall [s] | CPU [s] | peak RSS [MB] | iterations | energy check | phases |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for name, wall, cpu, rss, it, en, times in rows:
        print(f"| {name} | {wall:.0f} | {cpu:.0f} | {rss:.0f} | {it} | {en:+.2f} % | {times} |")
    (_, w0, c0, _, _, _, _), (_, w1, c1, _, _, _, _) = rows
    print(f"\nBands / grey: {w1 / w0:.1f}× wall, {c1 / c0:.1f}× CPU.")


if __name__ == "__main__":
    main()
