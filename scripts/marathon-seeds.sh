#!/usr/bin/env bash
# The marathon on a track for light seeds 0-9: one row per seed.
# Usage: scripts/marathon-seeds.sh [TRACK] [MAX_SECONDS]   (after `make sim` or `make test`;
#        STRIDE_SIM=path/to/stride-sim to use another build, extra flags in STRIDE_SIM_FLAGS)
set -euo pipefail
track=${1:-circle}
max_seconds=${2:-300}
sim=${STRIDE_SIM:-build/bin/stride-sim}
out=${STRIDE_SEEDS_OUT:-build/marathon-seeds}
mkdir -p "$out"
printf '%-8s %-5s %-8s %-8s %-8s %-8s %-6s %-7s %-6s\n' track seed finished time_s dist_m max_dev falls energy rtf
for seed in 0 1 2 3 4 5 6 7 8 9; do
  # shellcheck disable=SC2086
  "$sim" marathon --track "$track" --light-seed "$seed" --max-seconds "$max_seconds" \
    --out "$out/$track-$seed" --lcm-url memq:// ${STRIDE_SIM_FLAGS:-} 2>/dev/null |
    python3 -c "import json,sys; d=json.loads(sys.stdin.read()); print('%-8s %-5s %-8s %-8.1f %-8.2f %-8.3f %-6d %-7.2f %-6.1f' % ('$track', '$seed', d['finished'], d['time_s'], d['distance_m'], d['max_deviation_m'], d['falls'], d['energy'], d['realtime_factor']))"
done
