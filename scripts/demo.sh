#!/usr/bin/env bash
# `make demo`: modes and a 1 s drop of the 2.4 t turbo rotor from 6000 rpm into both BBs.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
bin="$build/bin/touchdown"
mkdir -p out/demo
"$bin" info problems/turbo_2400kg.yaml
"$bin" modes problems/turbo_2400kg.yaml --speed-rpm 0 6000 > out/demo/modes.txt
"$bin" modes problems/turbo_2400kg.yaml --speed-rpm 0 6000 --json > out/demo/modes.json
"$bin" simulate problems/turbo_2400kg.yaml -o out/demo
echo "demo outputs in out/demo/: timeseries.csv, summary.json, modes.txt, modes.json"
