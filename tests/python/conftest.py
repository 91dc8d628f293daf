"""Fixtures: the tools' paths, and fake stride-sim / stride-gait binaries that stand in for the
real ones, so the orchestration is tested in seconds. The fakes log every call (one JSON line:
argv and pid) to FAKE_DIR/calls.log."""

import json
import os
import subprocess
import sys
import textwrap
import time

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
TOOLS = os.path.join(REPO, "tools")
sys.path.insert(0, os.path.join(TOOLS, "python"))
PYTHON = "/usr/bin/python3" if os.access("/usr/bin/python3", os.X_OK) else sys.executable

FAKE_SIM = r'''
import json, os, signal, sys, time
CALLS = {calls!r}
MOTION_SECONDS = {motion_seconds!r}
argv = sys.argv[1:]
with open(CALLS, "a") as f:
    f.write(json.dumps({{"argv": argv, "pid": os.getpid()}}) + "\n")
def arg(flag, default=None):
    return argv[argv.index(flag) + 1] if flag in argv else default
if argv[0] == "marathon":
    track = arg("--track")
    if track == "bad":
        sys.exit("stride-sim: --track: 'bad' is neither a built-in track nor a file")
    if track == "kill":
        os.kill(os.getpid(), signal.SIGKILL)
    if track == "flaky":
        marker = CALLS + ".flaky"
        if not os.path.exists(marker):
            open(marker, "w").close()
            sys.exit("stride-sim: flaky: failed the first time")
    if track == "slow":
        time.sleep(120)
    seed = int(arg("--seed", 1))
    summary = {{"finished": seed % 2 == 0, "time_s": 40.0 + seed, "distance_m": 10.0,
               "max_deviation_m": 0.01 * seed, "left_track": False, "falls": int(seed % 3 == 0),
               "energy": 9.0, "realtime_factor": 5.0,
               "world": {{"index": int(arg("--randomize", 0)), "friction": 0.9}},
               "track_warnings": []}}
    time.sleep(0.2)
else:
    library = json.load(open(arg("--library")))
    step, period = library["step-length"], library["step-time"]
    time.sleep(MOTION_SECONDS)
    summary = {{"name": arg("--name"), "repeat": 1, "completed": 1, "dx": 8 * step,
               "duration_s": 8 * period + 0.6, "energy": 5 + 40 * step,
               "fell": step > 0.09, "max_torque_ratio": 0.5 + step,
               "world": {{"index": int(arg("--randomize", 0))}}}}
print(json.dumps(summary))
# As the real one: exit 3 for a run that did not finish (docs/tools.md).
sys.exit(3 if summary.get("finished") is False or summary.get("fell") else 0)
'''

FAKE_GAIT = r'''
import json, os, sys
CALLS = {calls!r}
argv = sys.argv[1:]
if argv[:2] == ["generate", "--help"]:
    print("Options:\n  --step-length FLOAT:FLOAT in [0.001 - 0.12]\n"
          "                              forward/curve step length, m\n"
          "  --step-time FLOAT:FLOAT in [0.2 - 1.5]\n                              one step, s\n"
          "  --forward-steps UINT:UINT in [2 - 16]\n")
    sys.exit(0)
with open(CALLS, "a") as f:
    f.write(json.dumps({{"argv": argv, "pid": os.getpid()}}) + "\n")
options = [a for a in argv[1:] if a != "--chained"]  # the one flag without a value
params = {{options[i][2:]: float(options[i + 1]) for i in range(0, len(options), 2)
          if options[i] not in ("--robot", "--out")}}
if params.get("step-length", 0) > 0.095:
    sys.exit("stride-gait: motion 'forward': out_of_range (reach); use smaller steps")
out = argv[argv.index("--out") + 1]
with open(out, "w") as f:
    json.dump(params, f)
print(json.dumps({{"out": out, "forward_speed_m_s": params.get("step-length", 0.075) / 0.4}}))
'''


class Fakes:
    def __init__(self, root, motion_seconds):
        self.dir = os.path.join(root, "fake-bin")
        os.makedirs(self.dir)
        self.calls = os.path.join(self.dir, "calls.log")
        for name, source in (("stride-sim", FAKE_SIM), ("stride-gait", FAKE_GAIT)):
            path = os.path.join(self.dir, name)
            with open(path, "w") as f:
                f.write(f"#!{PYTHON}\n" + textwrap.dedent(
                    source.format(calls=self.calls, motion_seconds=motion_seconds)))
            os.chmod(path, 0o755)

    def logged(self):
        if not os.path.exists(self.calls):
            return []
        with open(self.calls) as f:
            return [json.loads(line) for line in f]


@pytest.fixture
def fakes(tmp_path):
    return Fakes(str(tmp_path), motion_seconds=0.1)


@pytest.fixture
def slow_fakes(tmp_path):
    return Fakes(str(tmp_path), motion_seconds=0.8)


def tool(name):
    return os.path.join(TOOLS, name)


def run_tool(name, *args, timeout=240, cwd=None):
    return subprocess.run([tool(name), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, timeout=timeout, cwd=cwd)


def run_in_process(capsys, module, *args):
    """The tool's main in this process (no launch, no imports again): (status, stdout, stderr)."""
    from stride_tools import common

    status = common.run_main(module.TOOL, module.main, list(args))
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def last_json(stdout):
    return json.loads(stdout.strip().splitlines()[-1])


def wait_for(predicate, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.2)
    raise AssertionError(f"timed out waiting for {what}")
