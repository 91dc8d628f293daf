#!/usr/bin/env python3
"""stride_robot_cross_smoke.py QEMU TRIPLE SYSROOT BIN SOURCE_DIR: the cross-built stride-robot
under qemu-arm with the ARM sysroot's libraries (make cross). With a pseudo-terminal standing in
for the C3024 board (nothing answers on it), the binary loads every config the real run loads
(yaml-cpp, urdfdom, the colour table, the marathon loop's set-up), opens LCM when built with it,
and stops with its one-line error: the streaming link's first command gets no answer."""
import os
import pty
import subprocess
import sys

qemu, triple, sysroot, binary, source = sys.argv[1:6]
libs = f"{sysroot}/usr/lib/{triple}:{sysroot}/lib/{triple}"
master, slave = pty.openpty()
tty = os.ttyname(slave)
failed = False


def expect(status, text, *args):
    global failed
    run = subprocess.run([qemu, "-L", f"/usr/{triple}", "-E", f"LD_LIBRARY_PATH={libs}",
                          "-E", "LCM_DEFAULT_URL=memq://", binary, *args],
                         cwd=source, capture_output=True, text=True, timeout=60)
    err = run.stderr
    ok = run.returncode == status and err.count("\n") == 1 and text in err
    print(("ok" if ok else "FAIL") + f": stride-robot {' '.join(args)} -> {run.returncode}: "
          f"{err.strip()}" + ("" if ok else f" (wanted {status}, '{text}')"))
    failed = failed or not ok


expect(1, "does not answer on the streaming link", "--device", tty, "--link", "streaming",
       "--motion", "forward", "--stand-s", "0")
expect(1, "--motion: 'moonwalk' is not in", "--device", tty, "--motion", "moonwalk")
expect(1, "reads PPM frames only", "--images", "tests/data/robot/circle", "--device", tty)
expect(1, "/dev/stride-no-tty: cannot open serial port", "--motion", "forward",
       "--device", "/dev/stride-no-tty")
expect(1, "--camera: /dev/stride-no-video", "--camera", "/dev/stride-no-video")
expect(2, "--rate-hz", "--rate-hz", "0", "--motion", "forward")
sys.exit(1 if failed else 0)
