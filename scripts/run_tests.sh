#!/usr/bin/env bash
# Installs what is missing, builds dustflow and its tests, and runs the whole suite
# (unit, end-to-end, validation, Python, plotting, documentation) through CTest.
# On a clone with nothing beside it, only the tests that read the third-party PLUTO outputs of
# ../shared/fixtures/ skip, each naming what it needs; the last lines count them.
# With DUSTFLOW_REQUIRE_SHARED=1 an absent ../shared/fixtures/ fails those tests instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
status=0
ctest --test-dir build --output-on-failure -j "$(nproc)" || status=$?
/usr/bin/python3 scripts/skip_summary.py build/Testing/Temporary/LastTest.log || status=1
exit $status
