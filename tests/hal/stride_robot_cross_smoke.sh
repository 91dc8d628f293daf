#!/usr/bin/env bash
# stride_robot_cross_smoke.sh QEMU TRIPLE SYSROOT BIN SOURCE_DIR: the cross-built stride-robot
# under qemu-arm with the ARM sysroot's libraries (make cross). It loads every config the real
# run loads (yaml-cpp, urdfdom, the colour table, the marathon loop's set-up), opens LCM when
# built with it, and stops at the first device it cannot have here, with its one-line error.
set -uo pipefail
qemu=$1 triple=$2 sysroot=$3 bin=$4 src=$5
cd "$src" || exit 1
libs="$sysroot/usr/lib/$triple:$sysroot/lib/$triple"
fail=0

# expect STATUS TEXT ARGS...: exit status STATUS and stderr one line containing TEXT.
expect() {
  local want_status=$1 want_text=$2
  shift 2
  local err status
  err=$("$qemu" -L "/usr/$triple" -E "LD_LIBRARY_PATH=$libs" -E LCM_DEFAULT_URL=memq:// \
    "$bin" "$@" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne "$want_status" ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] ||
     [[ "$err" != *"$want_text"* ]]; then
    echo "FAIL: stride-robot $* -> status $status, stderr: $err (wanted $want_status, '$want_text')"
    fail=1
  else
    echo "ok: stride-robot $* -> $err"
  fi
}

expect 1 "reads PPM frames only" --images tests/data/robot/circle --device /dev/stride-no-tty
expect 1 "/dev/stride-no-tty: cannot open serial port" --motion forward --device /dev/stride-no-tty
expect 1 "--camera: /dev/stride-no-video" --camera /dev/stride-no-video --device /dev/stride-no-tty
expect 1 "--motion: 'moonwalk' is not in" --motion moonwalk
expect 2 "--rate-hz" --rate-hz 0 --motion forward
exit $fail
