#!/usr/bin/env bash
# Draws the default figure of a dustflow run next to its netCDF file (docs/plotting.md):
#   scripts/make_figures.sh RUN.nc [OUT.png [extra dustflow-plot paths options...]]
# writes RUN_paths.png (P3 Fig. 1 style: rho-z paths over the radiation-pressure map, tau = 0.1
# and tau = 1 contours, inset on the rim). The fields file RUN_fields.nc is computed with
# `dustflow fields` from the configuration stored in RUN.nc when it is missing or older than
# RUN.nc, with the --set overrides in $FIELDS_SET (e.g. FIELDS_SET='radiation.mode="field"' to
# colour by the non-radial field of a run whose variants switch it on). The dustflow binary:
# $DUSTFLOW_BINARY, else build/dustflow, else dustflow on PATH.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ $# -lt 1 ]; then
  echo "usage: scripts/make_figures.sh RUN.nc [OUT.png [dustflow-plot paths options...]]" >&2
  exit 2
fi
run=$1; shift
out=${1:-${run%.nc}_paths.png}; [ $# -gt 0 ] && shift
fields=${run%.nc}_fields.nc
plot=("/usr/bin/python3" "$root/python/dustflow-plot")

if [ ! -f "$fields" ] || [ "$run" -nt "$fields" ]; then
  bin=${DUSTFLOW_BINARY:-}
  if [ -z "$bin" ]; then
    if [ -x "$root/build/dustflow" ]; then bin=$root/build/dustflow; else bin=$(command -v dustflow || true); fi
  fi
  if [ -z "$bin" ] || [ ! -x "$bin" ]; then
    echo "make_figures: cannot find the dustflow binary (set DUSTFLOW_BINARY or build build/dustflow)" >&2
    exit 2
  fi
  cfg=$(mktemp --suffix=.toml)
  trap 'rm -f "$cfg"' EXIT
  "${plot[@]}" info "$run" --config > "$cfg"   # exits 2 with a message if RUN is not a dustflow run
  sets=()
  [ -n "${FIELDS_SET:-}" ] && sets=(--set "$FIELDS_SET")
  "$bin" fields "$cfg" -o "$fields" --force "${sets[@]}"
fi
"${plot[@]}" paths "$run" --fields "$fields" --inset auto -o "$out" --force "$@"
