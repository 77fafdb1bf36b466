#!/usr/bin/env bash
# The T Tau outcome figures of the README (P3 Figs. 7-13 style, docs/plotting.md
# "snapshots"): runs the seven inputs/ttau_*.toml cases on the synthetic wind for TTAU_DAYS
# (default 30) and draws grain positions with 7.4-d tails over the gas-density contours and the
# tau = 0.1 and tau = 1 surfaces, into docs/img/ttau_<case>.png.
#   scripts/ttau_figures.sh [CASE ...]  (all seven: about 4 minutes on 2 cores; the wind and the
#                                        Herbig Ae field are made first when outputs/ lacks them)
# CASE: inner_edge_norad inner_edge_stellar inner_edge_full current_sheet_05um_norad
# current_sheet_05um_rad current_sheet_01um_norad current_sheet_01um_rad.
# The dustflow binary: $DUSTFLOW_BINARY, else build/dustflow.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bin=${DUSTFLOW_BINARY:-$root/build/dustflow}
days=${TTAU_DAYS:-30}
plot=("/usr/bin/python3" "$root/python/dustflow-plot")
[ -x "$bin" ] || { echo "ttau_figures: no dustflow binary at $bin (build it, or set DUSTFLOW_BINARY)" >&2; exit 2; }
[ -f outputs/ttau_wind/grid.out ] || "$bin" make-wind inputs/ttau_inner_edge_norad.toml -o outputs/ttau_wind
[ -f outputs/radfield_herbig_ae.nc ] || "$bin" radfield inputs/herbig_ae_rim.toml -o outputs/radfield_herbig_ae.nc --threads 2 -q
mkdir -p outputs/ttau_figures docs/img
# Panel days: the start, then every 7.4 d (the Keplerian period at R_in^thick) up to TTAU_DAYS.
panels=$(/usr/bin/python3 -c "d=float('$days'); n=int(d//7.4); print(','.join(f'{7.4*k:g}' for k in range(n+1)))")
all_cases=(inner_edge_norad inner_edge_stellar inner_edge_full
           current_sheet_05um_norad current_sheet_05um_rad current_sheet_01um_norad current_sheet_01um_rad)
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=("${all_cases[@]}")
for case in "${cases[@]}"; do
  [ -f "inputs/ttau_$case.toml" ] || { echo "ttau_figures: no inputs/ttau_$case.toml (cases: ${all_cases[*]})" >&2; exit 2; }
done
for case in "${cases[@]}"; do
  out=outputs/ttau_figures/ttau_$case.nc
  "$bin" run "inputs/ttau_$case.toml" -o "$out" --force -q --threads 2 --set "integrator.t_end_days=$days"
  case $case in
    inner_edge_*) lim=(--xlim 3,10 --ylim 0,2) ;;
    *) lim=(--xlim 14,34 --ylim 0,18) ;;
  esac
  # The tau = 0.1 and tau = 1 surfaces from the fields file (t = 0; PLUTO series carry no tau).
  "$bin" fields "inputs/ttau_$case.toml" -o "${out%.nc}_fields.nc" --force >/dev/null
  "${plot[@]}" snapshots "$out" --fields "${out%.nc}_fields.nc" --days "$panels" --ncols 5 --density-map "${lim[@]}" \
    --dpi 80 -o "docs/img/ttau_$case.png" --force
  echo "ttau_figures: docs/img/ttau_$case.png"
done
