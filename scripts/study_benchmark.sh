#!/usr/bin/env bash
# Throughput of the study engine on the turbo rotor (docs/performance.md, "Design studies"):
# a sweep of 8 ABB radii x 1 member with a short record, on 1 and 2 threads, and the same with a
# record that ends at the drop (0.05 s: almost no integration), whose time per simulation is the
# set-up (problem load with overrides, assembly, modes, reduction) plus the engine's own work.
#     scripts/study_benchmark.sh [build/bin/touchdown] [duration_s]
set -euo pipefail
bin=${1:-build/bin/touchdown}
duration=${2:-0.25}
src=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
study() {  # $1 = duration
  cat > "$tmp/study_$1.yaml" <<YAML
problem: $src/problems/turbo_2400kg.yaml
scenarios:
  distributed: {axial_backup_bearings.ABB.ring_model: distributed, simulation.duration: $1}
sweep: {axial_backup_bearings.ABB.radius: {from: 0.08, to: 0.14, steps: 8}}
metrics: [vval_max, steps]
YAML
  echo "$tmp/study_$1.yaml"
}
run() {  # $1 = study, $2 = threads, $3 = label
  local out="$tmp/out_$3_$2"
  /usr/bin/time -f "%e %U" -o "$tmp/time" "$bin" sweep "$1" -q --threads "$2" -o "$out" > /dev/null
  read -r wall user < "$tmp/time"
  local steps
  steps=$(awk -F, 'NR > 1 {s += $4} END {print s}' "$out/sweep.csv")
  awk -v w="$wall" -v u="$user" -v t="$2" -v l="$3" -v s="$steps" 'BEGIN {
    printf "%-9s threads %d: 8 simulations, wall %.2f s (%.3f sim/s), CPU %.2f s (%.3f s/sim), %d steps\n",
           l, t, w, 8 / w, u, u / 8, s }'
}
short=$(study "$duration")
setup=$(study 0.0501)
run "$short" 1 "record"
run "$short" 2 "record"
run "$setup" 1 "set-up"
