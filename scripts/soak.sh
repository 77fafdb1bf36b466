#!/usr/bin/env bash
# Long soak (docs/reliability.md): 10 002 grains in six variants with every grain status
# (scripts/soak.toml.in), then checks that the status counts of the file and of the summary
# add up to the number of grains, and measures memory:
#   * peak RSS of the 10^4-grain run against a 10^3-grain run (/usr/bin/time): bounded by the
#     workers and the assembly batch, not by the number of grains;
#   * valgrind memcheck on a 240-grain run: no definite or indirect leaks, no errors;
#   * optionally heaptrack (SOAK_HEAPTRACK=1) on the 10^3-grain run.
# Usage: scripts/soak.sh [BUILD_DIR]      (default build; env SOAK_THREADS, SOAK_VALGRIND=0)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
BIN="$BUILD/dustflow"
[ -x "$BIN" ] || { echo "soak: $BIN missing (cmake --build $BUILD)"; exit 2; }
THREADS=${SOAK_THREADS:-2}
WORK=$(mktemp -d /tmp/dustflow_soak.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
config() {  # config N_MIX N_KEP > file
  sed -e "s/@N_MIX@/$1/" -e "s/@N_KEP@/$2/" scripts/soak.toml.in
}
check_counts() {  # check_counts file.nc summary.log expected_total
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import sys, re, collections
import netCDF4
nc = netCDF4.Dataset(sys.argv[1])
status = nc["status"][:].tolist()
names = nc["status"].flag_meanings.split()
total = int(sys.argv[3])
count = collections.Counter(status)
summary = open(sys.argv[2]).read()
m = re.search(r"dustflow: (\d+) grains", summary)
assert m and int(m.group(1)) == total, f"summary total {m and m.group(1)} != {total}"
assert len(status) == total == sum(count.values()), (len(status), total)
assert sum(nc["rowSize"][:]) == nc.dimensions["obs"].size
for k, name in enumerate(names):
    printed = re.search(rf"^  {name}: (\d+)$", summary, re.M)
    n = count.get(k, 0)
    assert (int(printed.group(1)) if printed else 0) == n, f"{name}: file {n}, summary {printed and printed.group(1)}"
missing = [names[k] for k in range(7) if count.get(k, 0) == 0]
assert not missing, f"statuses that never occurred: {missing}"
print("counts OK:", total, "grains =", " + ".join(f"{count.get(k, 0)} {names[k]}" for k in range(len(names))))
PY
}
rss_run() {  # rss_run N_MIX N_KEP label -> prints wall time and peak RSS
  config "$1" "$2" > "$WORK/$3.toml"
  /usr/bin/time -f "%e %M" -o "$WORK/$3.time" "$BIN" run "$WORK/$3.toml" -o "$WORK/$3.nc" \
    --threads "$THREADS" 2> "$WORK/$3.log" || { cat "$WORK/$3.log"; exit 1; }
  grep -v '^dustflow: [0-9]*/[0-9]* grains done' "$WORK/$3.log" | grep -v '^    ' || true
  check_counts "$WORK/$3.nc" "$WORK/$3.log" $(( 6 * (3 * $1 + $2) ))
  read -r secs rss < "$WORK/$3.time"
  echo "$3: $(( 6 * (3 * $1 + $2) )) grains in $secs s, peak RSS $(( rss / 1024 )) MB, file $(du -k "$WORK/$3.nc" | cut -f1) kB"
  echo "$rss" > "$WORK/$3.rss"
}
echo "== soak: 10^3 grains"
rss_run 50 17 small
echo "== soak: 10^4 grains"
rss_run 500 167 large
small=$(cat "$WORK/small.rss") large=$(cat "$WORK/large.rss")
echo "peak RSS: 10^3 grains $((small / 1024)) MB, 10^4 grains $((large / 1024)) MB"
# Bounded memory: the only per-grain memory is the grain list (start states, ~2 kB per grain
# over six variants); ten times the grains may not cost more than 50 % more peak RSS.
echo "per-grain growth: $(( (large - small) * 1024 / 9000 )) bytes per grain"
if [ $(( large * 10 )) -gt $(( small * 15 )) ]; then
  echo "soak: FAIL: peak RSS grows with the number of grains"; exit 1
fi
if [ "${SOAK_VALGRIND:-1}" = 1 ] && command -v valgrind > /dev/null; then
  echo "== valgrind memcheck: 240 grains"
  config 12 4 > "$WORK/vg.toml"
  valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --show-leak-kinds=definite,indirect "$BIN" run "$WORK/vg.toml" -o "$WORK/vg.nc" -q \
    --threads 2 > "$WORK/vg.log" 2>&1 || { tail -40 "$WORK/vg.log"; echo "soak: FAIL: valgrind"; exit 1; }
  grep -E "ERROR SUMMARY|definitely lost|indirectly lost|total heap usage" "$WORK/vg.log" | sed 's/^==[0-9]*== */  /'
fi
if [ "${SOAK_HEAPTRACK:-0}" = 1 ] && command -v heaptrack > /dev/null; then
  echo "== heaptrack: 10^3 grains"
  heaptrack -o "$WORK/ht" "$BIN" run "$WORK/small.toml" -o "$WORK/ht.nc" -q --threads "$THREADS" > /dev/null 2>&1
  heaptrack_print "$WORK"/ht*.zst 2> /dev/null | grep -E "^(peak heap memory|peak RSS|total memory leaked)" || true
fi
echo "soak: OK"
