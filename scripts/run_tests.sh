#!/usr/bin/env bash
# Installs what is missing, builds dustflow and its tests, and runs the whole suite
# (unit, end-to-end, validation, plotting) through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
# The full suite needs ../shared: a test whose shared data is absent fails here, not skips.
export DUSTFLOW_REQUIRE_SHARED=1
ctest --test-dir build --output-on-failure -j "$(nproc)"
