#!/usr/bin/env bash
# Refactoring safety net: simulates every case of cases.txt (every problem file of problems/ and
# variants that switch on each component kind and option) with two touchdown executables and
# checks that timeseries.csv, summary.json and timeseries.units.json are bitwise the same (wall
# times, provenance and run ids aside).
#   scripts/safety_net/compare.sh BEFORE_BIN AFTER_BIN     e.g. a build of main and build/bin/touchdown
# Exit status 0: every case identical; 1: a case differs (its outputs are kept and named).
set -u
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
[ $# -eq 2 ] || { echo "usage: $0 BEFORE_BIN AFTER_BIN" >&2; exit 2; }
run() {  # BIN OUTDIR: one line per case: name, exit status, digests
  local bin=$1 out=$2; mkdir -p "$out"
  grep -v '^#' "$here/cases.txt" | while IFS='|' read -r name prob sets; do
    name=$(echo $name); prob=$(echo $prob)
    local args=(); for s in $sets; do args+=(--set "$(echo "$s" | sed 's/:/: /g; s/,/, /g')"); done
    local d="$out/$name"; rm -rf "$d"
    if "$bin" simulate "$root/$prob" -o "$d" "${args[@]}" > "$out/$name.log" 2>&1; then st=ok; else st="exit$?"; fi
    python3 - "$d" <<'PY'
import json, os, sys
d = sys.argv[1]
for f in ("summary.json", "timeseries.units.json"):
    p = os.path.join(d, f)
    if not os.path.exists(p): continue
    j = json.load(open(p))
    for k in [k for k in j if "wall" in k or k in ("provenance", "run_id")]: j.pop(k)
    json.dump(j, open(p + ".cmp", "w"), indent=1, sort_keys=True)
PY
    echo "$name $st $(md5sum < "$d/timeseries.csv" 2>/dev/null | cut -c1-12)" \
         "$(md5sum < "$d/summary.json.cmp" 2>/dev/null | cut -c1-12)" \
         "$(md5sum < "$d/timeseries.units.json.cmp" 2>/dev/null | cut -c1-12)"
  done
}
tmp=$(mktemp -d)
run "$1" "$tmp/before" > "$tmp/before.txt"
run "$2" "$tmp/after" > "$tmp/after.txt"
if diff "$tmp/before.txt" "$tmp/after.txt"; then
  echo "safety net: all $(wc -l < "$tmp/after.txt") cases bitwise identical"; rm -rf "$tmp"
else
  echo "safety net: cases differ (outputs in $tmp/before and $tmp/after)"; exit 1
fi
