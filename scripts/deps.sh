#!/usr/bin/env bash
# Installs every Debian 12 package Stride needs; does nothing when all are present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3
  clang-format clang-tidy
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libopencv-dev libode-dev liburdfdom-dev liburdfdom-headers-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  crossbuild-essential-armel crossbuild-essential-armhf qemu-user
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deps.sh: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
