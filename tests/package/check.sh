#!/usr/bin/env bash
# ctest: install the build tree into a temporary prefix, build tests/package against it, run it;
# then compile and run every C++ example of README.md and docs/ against the same package.
set -euo pipefail
build=$1; src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
# Documentation snippets are fragments: their #include lines go first, the rest into main().
mkdir -p "$tmp/snippets"
python3 "$src/tests/docs/doc_examples.py" "$src" --extract-cpp "$tmp/raw" > /dev/null
for f in "$tmp"/raw/*.cc; do
  [ -e "$f" ] || continue
  out="$tmp/snippets/$(basename "$f")"
  if grep -q 'int main' "$f"; then cp "$f" "$out"; else
    { grep -E '^\s*#include' "$f" || true; echo '#include <iostream>'; echo 'int main() {';
      grep -vE '^\s*#include' "$f"; echo 'return 0; }'; } > "$out"
  fi
done
cmake -S "$src/tests/package" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DSNIPPET_DIR="$tmp/snippets" > "$tmp/configure.log"
if ! cmake --build "$tmp/consumer" > "$tmp/build.log" 2>&1; then cat "$tmp/build.log"; exit 1; fi
"$tmp/consumer/consumer" "$src/problems/two_disk.yaml"
# The snippets run where the docs say (paths relative to the repository's top level), in a
# scratch mirror of it, so that what they write (out/...) stays out of the source tree.
mkdir -p "$tmp/run"
for entry in "$src"/*; do
  case "$(basename "$entry")" in build*|out) ;; *) ln -s "$entry" "$tmp/run/" ;; esac
done
for f in "$tmp"/snippets/*.cc; do
  [ -e "$f" ] || continue
  exe="$tmp/consumer/$(basename "$f" .cc)"
  echo "running $(head -1 "$tmp/raw/$(basename "$f")" | sed 's|^// ||')"
  (cd "$tmp/run" && "$exe" > "$tmp/snippet.log") || { cat "$tmp/snippet.log"; exit 1; }
done
