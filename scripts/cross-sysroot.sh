#!/usr/bin/env bash
# cross-sysroot.sh DIR [ARCH...]: unpacks the Debian 12 ARM libraries that stride-robot links
# (yaml-cpp, LCM with GLib, urdfdom's model parser with TinyXML and console_bridge, the
# header-only nlohmann-json and CLI11) into DIR/ARCH (armhf and armel by default), for
# `make cross` (cmake -DSTRIDE_BUILD_ROBOT=ON -DSTRIDE_SYSROOT=DIR/ARCH).
#
# Why unpack instead of `apt-get install pkg:armhf`: Debian 12's libyaml-cpp-dev, liblcm-dev
# and liblcm1 are not Multi-Arch: same, so apt would REMOVE the host's (amd64) copies to
# install the ARM ones. `apt-get download` + `dpkg-deb -x` touches no installed package; the
# only system change is `dpkg --add-architecture ARCH` (+ apt-get update), so apt knows the
# ARM package lists. About 2.7 MB of .debs per architecture. Does nothing when DIR/ARCH is
# already unpacked from this script's package list.
set -euo pipefail

[ $# -ge 1 ] || { echo "usage: cross-sysroot.sh DIR [ARCH...]" >&2; exit 2; }
dir=$1
shift
arches=("$@")
[ ${#arches[@]} -gt 0 ] || arches=(armhf armel)

# Per-architecture packages (the dependency closure of what stride-robot links, libc and
# libstdc++ aside: those come with crossbuild-essential-ARCH).
arch_packages=(
  libyaml-cpp-dev libyaml-cpp0.7
  liblcm-dev liblcm1
  libglib2.0-0 libffi8 libmount1 libblkid1 libpcre2-8-0 libselinux1 zlib1g
  liburdfdom-dev liburdfdom-model3.0 libconsole-bridge-dev libconsole-bridge1.0
  libtinyxml-dev libtinyxml2.6.2v5
)
# Architecture-independent headers.
all_packages=(liburdfdom-headers-dev nlohmann-json3-dev libcli11-dev)

stamp_text="$(printf '%s\n' "${arch_packages[@]}" "${all_packages[@]}")"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

need_update=0
for arch in "${arches[@]}"; do
  case $arch in armhf | armel) ;; *) echo "cross-sysroot.sh: unknown ARCH '$arch'" >&2; exit 2 ;; esac
  root="$dir/$arch"
  [ -f "$root/.stride-sysroot" ] && [ "$(cat "$root/.stride-sysroot")" = "$stamp_text" ] && continue
  if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
    echo "cross-sysroot.sh: dpkg --add-architecture $arch" >&2
    "${sudo_cmd[@]}" dpkg --add-architecture "$arch"
    need_update=1
  fi
  if [ $need_update -eq 0 ] && ! apt-cache show "liblcm1:$arch" >/dev/null 2>&1; then
    need_update=1
  fi
  if [ $need_update -eq 1 ]; then
    "${sudo_cmd[@]}" apt-get update -q
    need_update=0
  fi
  echo "cross-sysroot.sh: unpacking the $arch libraries into $root" >&2
  rm -rf "$root"
  mkdir -p "$root/debs"
  qualified=()
  for p in "${arch_packages[@]}"; do qualified+=("$p:$arch"); done
  (cd "$root/debs" && apt-get download -q "${qualified[@]}" "${all_packages[@]}" 2>&1 |
    grep -v -e '^Get:' -e 'unsandboxed as root' >&2 || true)
  count=0
  for deb in "$root"/debs/*.deb; do
    dpkg-deb -x "$deb" "$root"
    count=$((count + 1))
  done
  expected=$((${#arch_packages[@]} + ${#all_packages[@]}))
  if [ $count -ne $expected ]; then
    echo "cross-sysroot.sh: $arch: got $count of $expected packages (see apt-get's messages)" >&2
    exit 1
  fi
  rm -rf "$root/debs"
  printf '%s\n' "$stamp_text" >"$root/.stride-sysroot"
done
