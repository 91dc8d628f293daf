#!/usr/bin/env python3
"""Plays every library motion in ODE and in MuJoCo and writes the two-engine table into
docs/results.md.

Each motion is played with `stride-sim compare --name M --repeat R` (the nominal world; both
engines in one process, one after the other); each row shows what its JSON says per engine
(the fall, the displacement per repeat, the heading change, the trunk's peak tilt, the peak
torque ratio, the peak foot force) and the differences, MuJoCo's minus ODE's. The engines agree
on a motion when neither falls, the displacement per repeat differs by at most 15 % of ODE's
(compared from 1 cm on) and the heading by at most 3 deg (stride-sim compare's "agree").

Usage, from the repository root after `make sim` or `make host`:

    scripts/compare-engines.py [--sim build/bin/stride-sim] [--doc docs/results.md] [--jobs 1]
                               [--repeat 10] [--motions forward,turn_left] [--dry-run]

The table replaces what stands between the `engines:begin` and `engines:end` marker comments
of the document, appended when it has none (--dry-run prints it instead). Python 3 standard
library only; the document states the command that wrote it.
"""

import argparse
import concurrent.futures
import json
import os
import shlex
import subprocess
import sys

from results import git_revision, library_motions, write_between_markers  # beside this script

BEGIN = "<!-- engines:begin -->"
END = "<!-- engines:end -->"


def run_compare(sim, library, name, repeat):
    cmd = [sim, "compare", "--name", name, "--repeat", str(repeat), "--library", library]
    run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0 or not run.stdout.strip():
        raise SystemExit(f"compare-engines: {' '.join(cmd)} exited {run.returncode}: "
                         f"{run.stderr.strip()}")
    return json.loads(run.stdout.strip().splitlines()[-1])


def fall(engine):
    return f"at {engine['fell_at_s']:.1f} s" if engine["fell"] else "no"


def engine_cells(engine):
    return [fall(engine), f"{engine['dx']:.3f}, {engine['dy']:.3f}", f"{engine['dtheta_deg']:.1f}",
            f"{engine['max_tilt_deg']:.1f}", f"{engine['max_torque_ratio']:.2f}",
            f"{engine['max_foot_force_n']:.0f}"]


def table(results, names):
    header = ["motion", "engine", "fell", "dx, dy m", "dtheta deg", "peak tilt deg",
              "peak torque ratio", "peak foot force N"]
    lines = ["| " + " | ".join(header) + " | difference | agree |",
             "|" + "---|" * (len(header) + 2)]
    for name in names:
        c = results[name]
        d = c["difference"]
        share = "-" if d["displacement"] is None else f"{100 * d['displacement']:.0f} %"
        diff = (f"displacement {d['displacement_m']:.3f} m ({share}), dtheta {d['dtheta_deg']:+.1f}"
                f" deg, tilt {d['max_tilt_deg']:+.1f} deg, torque {d['max_torque_ratio']:+.2f}, "
                f"foot {d['max_foot_force_n']:+.0f} N")
        lines.append("| " + " | ".join([name, "ODE"] + engine_cells(c["ode"])) +
                     f" | {diff} | {'yes' if c['agree'] else '**no**'} |")
        lines.append("| " + " | ".join(["", "MuJoCo"] + engine_cells(c["mujoco"])) + " | | |")
    agree = sum(1 for name in names if results[name]["agree"])
    return "\n".join(lines) + f"\n\nThe engines agree on {agree} of {len(names)} motions."


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="build/bin/stride-sim", help="the stride-sim binary")
    parser.add_argument("--doc", default="docs/results.md", help="the document to write into")
    parser.add_argument("--library", default="data/motions/hit2_standing.yaml", help="motion library")
    parser.add_argument("--jobs", type=int, default=1, help="runs at once")
    parser.add_argument("--repeat", type=int, default=10, help="repetitions of each motion")
    parser.add_argument("--motions", default="", help="comma-separated (default: the library's)")
    parser.add_argument("--dry-run", action="store_true", help="print the table, write nothing")
    args = parser.parse_args()
    names = args.motions.split(",") if args.motions else library_motions(args.library)
    if not names:
        raise SystemExit(f"compare-engines: {args.library}: no motions found")
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {name: pool.submit(run_compare, args.sim, args.library, name, args.repeat)
                   for name in names}
        results = {name: f.result() for name, f in futures.items()}
    repo_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    command = " ".join(["scripts/compare-engines.py"] + [shlex.quote(a) for a in sys.argv[1:]])
    body = f"""{BEGIN}
## motions in two engines: ODE and MuJoCo

Written by `{command}` (stride revision `{git_revision(repo_root)}`); rerun it, do not edit by
hand. Each motion:

    {args.sim} compare --name NAME --repeat {args.repeat} --library {args.library}

per engine the fall, the displacement (dx, dy in the start frame) and heading change per
repeat, the trunk's peak tilt from upright, the peak torque ratio and the peak vertical foot
force; the difference is MuJoCo's minus ODE's (displacement: the distance between the two
displacements, and its share of ODE's from 1 cm on). Agree: neither falls, the displacement
within 15 %, the heading within 3 deg. The MuJoCo world: `docs/simulator.md` "MuJoCo".

{table(results, names)}
{END}"""
    if args.dry_run:
        print(body)
        return 0
    write_between_markers(args.doc, BEGIN, END, body, "compare-engines", append_missing=True)
    print(f"compare-engines: wrote {args.doc}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
