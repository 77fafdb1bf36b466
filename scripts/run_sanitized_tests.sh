#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (docs/reliability.md):
# builds build-asan/ with -DDUSTFLOW_SANITIZE=ON (CMake preset "asan") and runs CTest there.
# Any sanitizer report fails the test that triggered it (halt_on_error; the dustflow binary
# run by the end-to-end and validation tests is sanitized too).
#   scripts/run_sanitized_tests.sh                 unit + validation (the default)
#   SANITIZE_LABELS=unit scripts/run_sanitized_tests.sh      unit tests only
#   SANITIZE_LABELS=all  scripts/run_sanitized_tests.sh      also the plotting tests
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD=${SANITIZE_BUILD_DIR:-build-asan}
JOBS=${JOBS:-$(nproc)}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDUSTFLOW_SANITIZE=ON > /dev/null
cmake --build "$BUILD" -j "$JOBS"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
labels=${SANITIZE_LABELS:-unit|validation}
select=(-L "$labels")
[ "$labels" = all ] && select=()
start=$(date +%s)
# OpenMPI's plugins leak and are dlclose'd before LeakSanitizer runs (unsymbolisable
# "<unknown module>" stacks): the MPI test runs with ASan + UBSan but without the leak check.
mpi_test='EnsembleRun.OneAndTwoMpiRanksGiveIdenticalFiles'
status=0
ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS" --timeout 900 "${select[@]}" -E "$mpi_test" || status=1
if [ "$labels" != validation ]; then
  ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --test-dir "$BUILD" --output-on-failure \
    --timeout 900 -R "$mpi_test" || status=1
fi
echo "sanitized tests ($labels): $(( $(date +%s) - start )) s"
exit $status
