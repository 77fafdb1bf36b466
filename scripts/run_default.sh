#!/usr/bin/env bash
# Installs what is missing, builds dustflow, and runs the default scenario
# (inputs/herbig_ae_rim.toml) into outputs/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target dustflow
./build/dustflow run inputs/herbig_ae_rim.toml -o outputs/herbig_ae_rim.nc --force
if [ -x scripts/make_figures.sh ]; then
  # P3 Fig. 1: radial-only paths solid, with the field dashed, over the field's f_theta.
  FIELDS_SET='radiation.mode="field"' DUSTFLOW_BINARY="$PWD/build/dustflow" \
    bash scripts/make_figures.sh outputs/herbig_ae_rim.nc
fi
