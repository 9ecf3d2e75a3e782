#!/usr/bin/env bash
# ctest: every tracked C++ file follows .clang-format (run `clang-format -i` on the ones listed).
set -euo pipefail
cd "$1"
files=$(git ls-files '*.cc' '*.h' 2>/dev/null || find sim cli tests bench -name '*.cc' -o -name '*.h')
bad=$(clang-format --dry-run $files 2>&1 | grep -o '^[^:]*:[0-9]*:[0-9]*: warning' | cut -d: -f1 | sort -u || true)
if [ -n "$bad" ]; then echo "not clang-formatted:"; echo "$bad"; exit 1; fi
echo "clang-format: $(echo $files | wc -w) files clean"
