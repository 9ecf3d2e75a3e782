#!/usr/bin/env bash
# `make demo`: modes and a 1 s drop of the 2.4 t turbo rotor from 6000 rpm into both BBs, then
# the HTML report of both (out/demo/report.html).
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
bin="$build/bin/touchdown"
mkdir -p out/demo
"$bin" info problems/turbo_2400kg.yaml
# modes.json: the --json content plus a Campbell grid (for the report's Campbell diagram)
"$bin" modes problems/turbo_2400kg.yaml --speed-rpm 0 6000 -o out/demo > out/demo/modes.txt
"$bin" simulate problems/turbo_2400kg.yaml -o out/demo
echo "demo outputs in out/demo/: timeseries.csv, summary.json, model.json, modes.txt, modes.json"
report=$("$bin" report out/demo)
echo "report: $report  (file://$(realpath "$report"))"
