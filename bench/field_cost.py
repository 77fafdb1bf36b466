#!/usr/bin/python3
"""The cost of the per-grain multi-band force (docs/performance.md): the P3 Fig. 4 cell run
(inputs/herbig_ae_outflow_field.toml, 162 grains, 700 d, one thread) with the grey field file and
with the multi-band file weighted by the grains' band efficiencies (band-attenuated starlight
on), in the same run. Reported: CPU seconds of the whole run (best of BENCH_REPEATS), the
steps and right-hand-side evaluations the runs took, and CPU time per step and per RHS.

  BENCH_BUILD=build-bench /usr/bin/python3 bench/field_cost.py [>> BENCHMARKS.md]
"""
import os
import resource
import subprocess
import sys
import tempfile

import netCDF4

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(os.environ.get("BENCH_BUILD", os.path.join(ROOT, "build-bench")), "dustflow")
REPEATS = int(os.environ.get("BENCH_REPEATS", "3"))
CASES = [
    ("grey field file (one f for every grain)",
     ['radiation.field_file="herbig_ae_rim_field.nc"', 'grain.q_bands="grey"']),
    ("multi-band file, per-grain weights, band starlight",
     ['radiation.field_file="herbig_ae_rim_field_bands.nc"', 'grain.q_bands="medium"']),
]


def run_once(sets, out):
    args = [BIN, "run", os.path.join(ROOT, "inputs", "herbig_ae_outflow_field.toml"), "-q",
            "--force", "-o", out, "--threads", "1"]
    for s in sets:
        args += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(args, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def counters(path):
    with netCDF4.Dataset(path) as ds:
        return int(ds["n_steps"][:].sum()), int(ds["n_rhs_evals"][:].sum())


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, sets in CASES:
            out = os.path.join(tmp, "cells.nc")
            cpu = min(run_once(sets, out) for _ in range(REPEATS))
            steps, rhs = counters(out)
            rows.append((name, cpu, steps, rhs))
    print("\n## Per-grain multi-band force: cost\n")
    print("`bench/field_cost.py`: `inputs/herbig_ae_outflow_field.toml` (162 grains, 700 d, 1 thread), "
          f"best of {REPEATS} runs; CPU time of the whole run (τ grid included).\n")
    print("| field | CPU [s] | steps | RHS evaluations | CPU per step [µs] | CPU per RHS [µs] |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, cpu, steps, rhs in rows:
        print(f"| {name} | {cpu:.2f} | {steps} | {rhs} | {1e6 * cpu / steps:.2f} | {1e6 * cpu / rhs:.2f} |")
    (_, c0, s0, _), (_, c1, s1, _) = rows
    print(f"\nRatio multi-band / grey: {c1 / c0:.2f}× per run, {(c1 / s1) / (c0 / s0):.2f}× per step "
          "(the runs take different paths, so the per-step ratio is the cost of the force itself).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
