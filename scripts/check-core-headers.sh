#!/usr/bin/env bash
# Fails when a public core header includes a host-only dependency or a heap-backed Eigen type.
# Usage: check-core-headers.sh INCLUDE_DIR
set -euo pipefail
dir=$1
bad=$(grep -rnE '#include *[<"](opencv2|ode/|lcm/|urdf|yaml-cpp|nlohmann|CLI/|vector>|string>|map>|memory>|functional>|Eigen/Dense|Eigen/Sparse)|Eigen::(MatrixX|VectorX|ArrayX|RowVectorX|Dynamic)|\b(MatrixX[dfi]|VectorX[dfi])\b' "$dir" || true)
if [ -n "$bad" ]; then
  echo "check-core-headers: core headers pull in host-only or heap-backed code:" >&2
  sed 's/^/  /' <<<"$bad" >&2
  exit 1
fi
count=$(find "$dir" -name '*.h' | wc -l)
echo "check-core-headers: $count headers, none includes OpenCV, ODE, LCM, urdfdom or dynamic Eigen"
