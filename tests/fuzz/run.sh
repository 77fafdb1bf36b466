#!/usr/bin/env bash
# Builds the libFuzzer harnesses with Debian's clang (ASan + UBSan + coverage) in build-fuzz/
# and runs each for FUZZ_SECONDS (default 60) from the committed seed corpus
# tests/fuzz/corpus/<target>/ (copied to build-fuzz/corpus/<target>/, which grows).
# Crashes are written to build-fuzz/artifacts/<target>/; copy a reproducer into
# tests/fuzz/regressions/<target>/ and it becomes a unit test (tests/io/fuzz_regression_test.cpp).
# Usage: tests/fuzz/run.sh [target ...]     env: FUZZ_SECONDS, JOBS, BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_EACH=${FUZZ_SECONDS:-60}
JOBS=${JOBS:-$(nproc)}
BUILD=${BUILD_DIR:-build-fuzz}
command -v clang++ > /dev/null || { echo "run.sh: clang++ missing (apt-get install clang libclang-rt-14-dev)"; exit 2; }
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DDUSTFLOW_FUZZ=ON -DDUSTFLOW_BUILD_TESTS=OFF \
  -DDUSTFLOW_WITH_MPI=OFF > /dev/null
cmake --build "$BUILD" --target dustflow_fuzzers -j "$JOBS"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(config pluto_grid pluto_list pluto_dump lnk field_ascii field_netcdf
                                      toml_structure)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
# allocations that the system's HDF5 keeps (scripts/lsan.supp): not dustflow's leaks
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
summary=""
for t in "${targets[@]}"; do
  exe="$BUILD/tests/fuzz/fuzz_$t"
  work="$BUILD/corpus/$t"
  art="$BUILD/artifacts/$t/"
  mkdir -p "$work" "$art"
  cp -n tests/fuzz/corpus/"$t"/* "$work"/ 2> /dev/null || true
  log="$BUILD/fuzz_$t.log"
  echo "== fuzz_$t: ${SECONDS_EACH} s from $(ls tests/fuzz/corpus/"$t" | wc -l) seeds"
  set +e
  max_len=16384  # the longest input [bytes]: the netCDF seeds are larger
  asan=$ASAN_OPTIONS
  if [ "$t" = field_netcdf ]; then
    max_len=131072
    # libhdf5 1.10 frees an uninitialised pointer of a damaged link table while nc_open reads it
    # (valgrind sees it in the plain build too, which then refuses the file): ASan's fill of new
    # memory (0xbe) makes that a crash inside the library, so new memory is zeroed for this
    # harness. Reproducer: tests/fuzz/regressions/field_netcdf/hdf5_uninitialised_link_table.nc
    asan="$asan:malloc_fill_byte=0"
  fi
  ASAN_OPTIONS=$asan "$exe" "$work" -max_total_time="$SECONDS_EACH" -timeout=10 \
    -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$art" \
    > "$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || echo "?")
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || echo "?")
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*' || echo "?")
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*' || echo "?")
  units=$(ls "$work" | wc -l)
  verdict="ok"
  if [ "$rc" -ne 0 ]; then
    verdict="CRASH (rc $rc, see $log and $art)"
    status=1
    tail -40 "$log"
  fi
  summary+=$(printf '%-12s %10s execs %8s exec/s  cov %6s  ft %6s  corpus %5s  %s' \
    "$t" "$execs" "$rate" "$cov" "$ft" "$units" "$verdict")$'\n'
done
echo
echo "target            executions     rate     coverage (edges)  features  corpus  result"
printf '%s' "$summary"
exit $status
