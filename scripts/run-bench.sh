#!/usr/bin/env bash
# `make bench`: every benchmark in build/bench, full length, results in build/bench-results/.
set -euo pipefail
mkdir -p build/bench-results
shopt -s nullglob
for bench in build/bench/*; do
  [ -x "$bench" ] || continue
  name=$(basename "$bench")
  echo "== $name"
  "$bench" --benchmark_out="build/bench-results/$name.json" --benchmark_out_format=json
done
