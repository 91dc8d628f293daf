#!/usr/bin/env bash
# `make sim`: the marathon on the default track, then where its outputs are.
set -uo pipefail
out=build/sim-out
mkdir -p "$out"
build/bin/stride-sim marathon --track circle --out "$out"
status=$?
# 3: the run went to its end without finishing (docs/tools.md); its outputs are there as well.
if [ $status -eq 0 ] || [ $status -eq 3 ]; then
  echo "outputs: $out/summary.json $out/trajectory.png $out/telemetry.lcm"
fi
if [ $status -eq 3 ]; then
  echo "the robot did not finish (exit 3): see finished and end_mode in $out/summary.json"
fi
exit $status
