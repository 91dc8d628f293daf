#!/usr/bin/env bash
# `make sim`: the marathon on the default track, then where its outputs are.
set -uo pipefail
out=build/sim-out
mkdir -p "$out"
build/bin/stride-sim marathon --track circle --out "$out"
status=$?
if [ $status -eq 0 ]; then
  echo "outputs: $out/summary.json $out/trajectory.png $out/telemetry.lcm"
fi
exit $status
