#!/usr/bin/env bash
# The one benchmark command (docs/performance.md): builds dustflow and the benchmark tools in
# build-bench/ (Release, -j1), runs problems A-C, the KLU batch study, the micro-benchmarks and
# the scaling series and the radfield cost, and writes outputs/bench/BENCHMARKS.md. About 25 minutes plus
# the build on 2 cores when the radfield cost ran each field once with 2 threads; it now runs the
# grey and the 6-band field with 1 and 2 threads each (the 6-band field on one thread takes minutes).
#   BENCH_REPEATS=5 (runs per timing)  BENCH_SCALING_MAX=100000 (largest ensemble)
#   BENCH_BUILD=build-bench  BENCH_JOBS=1
#   BENCH_QUICK=1: a short end-to-end check of the script (1 run per timing, fewer grains and
#   stiffness points); its numbers are not results.
#   bash bench/run.sh integrators: the integrator study alone (CVODE as shipped, with BDF
#   stability-limit detection, ARK-IMEX, DIRK against rosenbrock4, msbdf, bsimp on A-D; about
#   15 minutes), written to outputs/bench/integrators.md (docs/performance.md).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BENCH_BUILD:-$ROOT/build-bench}"
bash "$ROOT/scripts/setup.sh"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
make -C "$BUILD" -j"${BENCH_JOBS:-1}" dustflow dustflow_bench dustflow_micro_bench >/dev/null
if [ "${1:-}" = integrators ]; then
  BENCH_BUILD="$BUILD" BENCH_ONLY=integrators exec /usr/bin/python3 "$ROOT/bench/run_bench.py"
fi
BENCH_BUILD="$BUILD" /usr/bin/python3 "$ROOT/bench/run_bench.py"
# The per-grain multi-band force against the grey field (appended to the same report).
BENCH_BUILD="$BUILD" /usr/bin/python3 "$ROOT/bench/field_cost.py" >> "$ROOT/outputs/bench/BENCHMARKS.md"
# The cost of `dustflow radfield`, grey and multi-band, with 1 and 2 threads, per stage
# (appended); BENCH_QUICK=1 runs it on the small grid of the answer-unchanged tests.
if [ "${BENCH_QUICK:-0}" != "0" ]; then
  export RADFIELD_CONFIG="$ROOT/tests/radiative_transfer/data/tiny_rim.toml"
fi
BENCH_BUILD="$BUILD" /usr/bin/python3 "$ROOT/bench/radfield_cost.py" >> "$ROOT/outputs/bench/BENCHMARKS.md"
