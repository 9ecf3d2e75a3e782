#!/usr/bin/env bash
# ctest: TOUCHDOWN_BUILD_REPORT=OFF configures the whole tree and builds the simulation library
# without Node.js or npm. node and npm are replaced by a program that fails loudly, so any use
# of them at configure or build time fails the test; with the report ON the same configuration
# must have the report targets (the control: it shows the check can see them).
# Usage: report_off_check.sh SOURCE_DIR WORK_DIR (WORK_DIR is emptied; a fixed directory keeps
# ccache hits across runs).
set -euo pipefail
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
poison=$work/no-node
printf '#!/bin/sh\necho "node/npm called with the report off: $0 $*" >&2\nexit 97\n' > "$poison"
chmod +x "$poison"
args=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DTOUCHDOWN_BUILD_BENCH=OFF
      -DTOUCHDOWN_NPM="$poison" -DTOUCHDOWN_NODE="$poison")
if command -v ccache > /dev/null; then args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
export CCACHE_BASEDIR=$src

cmake -S "$src" -B "$work/on" "${args[@]}" -DTOUCHDOWN_BUILD_REPORT=ON > "$work/on.log"
cmake --build "$work/on" --target help > "$work/on.targets"
grep -q '^touchdown_report:' "$work/on.targets" ||
  { echo "control: no touchdown_report target with the report ON"; exit 1; }

cmake -S "$src" -B "$work/off" "${args[@]}" -DTOUCHDOWN_BUILD_REPORT=OFF > "$work/off.log" 2>&1
# CMake lists the variables nothing read: with the report off, nothing looked for node or npm.
grep -A4 'Manually-specified variables were not used' "$work/off.log" | grep -q TOUCHDOWN_NPM ||
  { echo "TOUCHDOWN_NPM was read with TOUCHDOWN_BUILD_REPORT=OFF"; cat "$work/off.log"; exit 1; }
cmake --build "$work/off" --target help > "$work/off.targets"
if grep -E '^(touchdown_report|touchdown_plotly|report_)' "$work/off.targets"; then
  echo "report targets configured with TOUCHDOWN_BUILD_REPORT=OFF"; exit 1
fi
if grep -q "$poison" "$work/off/build.ninja"; then
  echo "build.ninja runs node or npm with TOUCHDOWN_BUILD_REPORT=OFF"; exit 1
fi
cmake --build "$work/off" --target touchdown_sim > "$work/off.build.log"
test -f "$work/off/sim/libtouchdown_sim.a"
echo "TOUCHDOWN_BUILD_REPORT=OFF: configured without report targets, touchdown_sim built"
rm -rf "$work"
