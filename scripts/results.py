#!/usr/bin/env python3
"""Runs the reference marathon runs with stride-sim and writes docs/results.md from them.

The runs: the paper's circle (`--track circle`, physics seed 1) on light seeds 0-9, and one
hurocup lap (`--track hurocup`) for the (physics seed, light seed) pairs (1, 0), (2, 1), (3, 2).
Each run is `stride-sim marathon ... --lcm-url memq://` (no telemetry log) into a scratch
directory; the table holds what its JSON summary says (docs/formats.md).

Usage, from the repository root after `make sim` or `make host`:

    scripts/results.py [--sim build/bin/stride-sim] [--out docs/results.md] [--jobs 1]

--jobs runs that many simulations at once (the real-time factors then drop). Python 3 standard
library only. The document states the command that wrote it; rerun it after a change to the
gait, the decision or the simulator and commit the new docs/results.md.
"""

import argparse
import concurrent.futures
import json
import os
import shlex
import subprocess
import sys
import tempfile

CIRCLE_MAX_S = 300
LAP_MAX_S = 900

# (track, physics seed, light seed, time limit of the run in simulated seconds)
RUNS = [("circle", 1, light, CIRCLE_MAX_S) for light in range(10)] + [
    ("hurocup", physics, light, LAP_MAX_S) for physics, light in [(1, 0), (2, 1), (3, 2)]
]

COLUMNS = ["finished", "time_s", "distance_m", "max_deviation_m", "falls", "energy",
           "realtime_factor"]


def run_one(sim, scratch, track, seed, light, max_s):
    out_dir = os.path.join(scratch, f"{track}-{seed}-{light}")
    cmd = [sim, "marathon", "--track", track, "--seed", str(seed), "--light-seed", str(light),
           "--max-seconds", str(max_s), "--out", out_dir, "--lcm-url", "memq://"]
    run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        raise SystemExit(f"results: {' '.join(cmd)} exited {run.returncode}: "
                         f"{run.stderr.strip()}")
    return json.loads(run.stdout.strip().splitlines()[-1])


def cell(key, value):
    if key == "finished":
        return "yes" if value else "no"
    if key == "falls":
        return str(value)
    if key in ("time_s", "realtime_factor"):
        return f"{value:.1f}"
    if key == "energy":
        return f"{value:.2f}"
    return f"{value:.3f}" if key == "max_deviation_m" else f"{value:.2f}"


def table(rows, seed_header):
    lines = ["| " + " | ".join([seed_header] + COLUMNS) + " |",
             "|" + "---|" * (len(COLUMNS) + 1)]
    for seed_text, summary in rows:
        lines.append("| " + " | ".join([seed_text] + [cell(k, summary[k]) for k in COLUMNS]) +
                     " |")
    finished = [s for _, s in rows if s["finished"]]
    mean = (f"{sum(s['time_s'] for s in finished) / len(finished):.1f} s" if finished
            else "none finished")
    lines.append("")
    lines.append(f"Finished {len(finished)} of {len(rows)}; mean time of the finished runs: "
                 f"{mean}.")
    return "\n".join(lines)


def git_revision(repo_root):
    try:
        return subprocess.run(["git", "-C", repo_root, "describe", "--always", "--dirty"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main():
    repo_root = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sim", default="build/bin/stride-sim", help="the stride-sim to run")
    parser.add_argument("--out", default="docs/results.md", help="the document to write")
    parser.add_argument("--jobs", type=int, default=1, help="simulations run at once")
    args = parser.parse_args()
    if not os.access(args.sim, os.X_OK):
        raise SystemExit(f"results: {args.sim}: not an executable (build it first)")

    with tempfile.TemporaryDirectory(prefix="stride-results-") as scratch:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            futures = [pool.submit(run_one, args.sim, scratch, *r) for r in RUNS]
            summaries = []
            for run, future in zip(RUNS, futures):
                summaries.append(future.result())
                print(f"results: {run[0]} seed {run[1]} light {run[2]}: "
                      f"finished={summaries[-1]['finished']} "
                      f"time_s={summaries[-1]['time_s']:.1f}", file=sys.stderr)

    circle = [(str(light), s) for (t, _, light, _), s in zip(RUNS, summaries) if t == "circle"]
    lap = [(f"{seed}, {light}", s) for (t, seed, light, _), s in zip(RUNS, summaries)
           if t == "hurocup"]
    command = " ".join(shlex.quote(a) for a in ["scripts/results.py", *sys.argv[1:]])
    doc = f"""# Results

Written by `{command}` (stride revision `{git_revision(repo_root)}`); do not edit by hand, rerun
it. Each row is one run of

    {args.sim} marathon --track TRACK --seed S --light-seed K --max-seconds N --out DIR --lcm-url memq://

and shows its JSON summary (`docs/formats.md`): `time_s` is simulated time at the finish (or at
the time limit), `distance_m` the progress along the centre line, `max_deviation_m` the largest
distance of the centre of gravity from it (the track is left beyond 0.50 m), `energy` the run's
`E = P_av + D_av + P_L` (`docs/method.md` §7), `realtime_factor` simulated over wall time on
this machine (it depends on the machine and its load). The mean time is over the finished runs.

## circle: the paper's 6.2 m circle

Physics seed 1, light seeds 0-9, at most {CIRCLE_MAX_S} s each. The paper's HIT-2 took 62 s.

{table(circle, "light seed")}

## hurocup: one lap of the marathon course

One lap (421.95 m / 15) of the built-in course within the marathon laws, with its three gaps
and arrow markers (`docs/formats.md`), at most {LAP_MAX_S} s each.

{table(lap, "physics, light seed")}
"""
    tmp = args.out + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(doc)
    os.replace(tmp, args.out)
    print(f"results: wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
