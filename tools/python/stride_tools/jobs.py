"""What a Dask worker runs: the Stride binaries as subprocesses, each task in its own folder.

Standard library only, and shipped to the workers by value (dask_runner.py), so a worker needs
the binaries at the same path, not this package. A job never raises for a binary's failure: it
returns a result whose "ok" is false and whose "error" says why, so the client can report it and
retry it.
"""

import ctypes
import json
import os
import signal
import socket
import subprocess
import time

_PR_SET_PDEATHSIG = 1
EXIT_UNFINISHED = 3  # the binaries' exit code for a run that did not finish (docs/tools.md)


def _die_with_parent():
    """In the child: killed when the worker dies, so no simulation outlives its task."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):
        pass


def _last_line(text):
    lines = [line for line in text.strip().splitlines() if line.strip()]
    return lines[-1] if lines else ""


def run_binary(argv, out_dir, name, timeout_s):
    """Runs argv with stdout and stderr kept in OUT_DIR/NAME.stdout/.stderr; returns
    (summary dict or None, error text or None)."""
    os.makedirs(out_dir, exist_ok=True)
    try:
        run = subprocess.run(argv, cwd=out_dir, stdin=subprocess.DEVNULL,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             timeout=timeout_s, preexec_fn=_die_with_parent)
    except subprocess.TimeoutExpired:
        return None, f"{os.path.basename(argv[0])}: killed after the task timeout of {timeout_s} s"
    except OSError as e:
        return None, f"{argv[0]}: {e.strerror}"
    stdout = run.stdout.decode("utf-8", errors="replace")
    stderr = run.stderr.decode("utf-8", errors="replace")
    for suffix, text in (("stdout", stdout), ("stderr", stderr)):
        with open(os.path.join(out_dir, f"{name}.{suffix}"), "w", encoding="utf-8") as f:
            f.write(text)
    if run.returncode < 0:
        return None, (f"{os.path.basename(argv[0])}: killed by signal "
                      f"{signal.Signals(-run.returncode).name}")
    # Exit 3 (docs/tools.md): the run did not finish (a marathon short of the finish, a motion
    # that fell); its summary is a result like any other.
    if run.returncode not in (0, EXIT_UNFINISHED):
        why = _last_line(stderr) or "no message"
        return None, f"exit {run.returncode}: {why}"
    try:
        summary = json.loads(_last_line(stdout))
    except ValueError:
        return None, f"{os.path.basename(argv[0])}: stdout's last line is not a JSON object"
    if not isinstance(summary, dict):
        return None, f"{os.path.basename(argv[0])}: stdout's last line is not a JSON object"
    return summary, None


def _result(started, **fields):
    fields.setdefault("error", None)
    fields["wall_s"] = round(time.monotonic() - started, 3)
    fields["worker"] = socket.gethostname()
    return fields


def sweep_run(spec):
    """One stride-sim run of a sweep: spec has "argv", "out_dir", "timeout_s". The summary is
    the run's stdout, also kept as OUT_DIR/summary.json (marathon writes it there too)."""
    started = time.monotonic()
    summary, error = run_binary(spec["argv"], spec["out_dir"], "stride-sim", spec["timeout_s"])
    if summary is not None:
        with open(os.path.join(spec["out_dir"], "summary.json"), "w", encoding="utf-8") as f:
            json.dump(summary, f)
            f.write("\n")
    return _result(started, ok=summary is not None, summary=summary, error=error)


def tune_trial(spec):
    """One trial of a study: generate the library, then measure it.

    spec: "generate" (argv without --out), "measure" (a list of {"label", "argv"} whose argv
    holds the placeholder "{library}"), "out_dir", "timeout_s". A library that stride-gait
    refuses (exit 1: reach, a joint limit, the servo speed, the ZMP margin) is a result, not a
    failure: "refused" holds stride-gait's message and nothing is measured.
    """
    started = time.monotonic()
    out_dir = spec["out_dir"]
    library = os.path.join(out_dir, "lib.yaml")
    generated, error = run_binary(spec["generate"] + ["--out", library], out_dir, "stride-gait",
                                  spec["timeout_s"])
    if generated is None:
        if error.startswith("exit 1:"):
            return _result(started, ok=True, refused=error[len("exit 1: "):], measured=[])
        return _result(started, ok=False, error=f"stride-gait generate: {error}")
    measured = []
    for run in spec["measure"]:
        argv = [library if arg == "{library}" else arg for arg in run["argv"]]
        summary, error = run_binary(argv, out_dir, run["label"], spec["timeout_s"])
        if summary is None:
            return _result(started, ok=False, error=f"{run['label']}: {error}")
        measured.append({"label": run["label"], "summary": summary})
    return _result(started, ok=True, refused=None, generated=generated, measured=measured)
