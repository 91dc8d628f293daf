#!/usr/bin/env bash
# Installs every Debian 12 package Stride needs; does nothing when all are present.
#   deps.sh                        the host packages (make test, make sim)
#   deps.sh --cross-sysroot DIR    also the ARM libraries stride-robot links, unpacked into
#                                  DIR/armhf and DIR/armel (make cross; scripts/cross-sysroot.sh)
set -euo pipefail

cross_sysroot=""
if [ "${1:-}" = "--cross-sysroot" ]; then
  cross_sysroot=${2:?"deps.sh: --cross-sysroot needs a directory"}
fi

packages=(
  build-essential cmake ninja-build pkg-config git python3 python3-yaml
  clang-format clang-tidy clang libclang-rt-14-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libopencv-dev libode-dev liburdfdom-dev liburdfdom-headers-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev
  libmujoco-dev libqhull-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  python3-optuna python3-dask python3-distributed python3-pandas python3-matplotlib
  python3-tqdm python3-pytest python3-sklearn
  crossbuild-essential-armel crossbuild-essential-armhf qemu-user
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "deps.sh: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The ARM sysroot for the cross-built stride-robot (about 2.7 MB of .debs per architecture,
# unpacked, not installed: docs/robot.md). Idempotent.
if [ -n "$cross_sysroot" ]; then
  bash "$(dirname "$0")/cross-sysroot.sh" "$cross_sysroot" armhf armel
fi
