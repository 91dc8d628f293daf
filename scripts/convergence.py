#!/usr/bin/env python3
"""Measures how a walk's outcome depends on the physics solver and writes the table into
docs/simulator.md.

Each library motion of MOTIONS is played with `stride-sim motion --name M --repeat R` at every
solver setting of SETTINGS (step, QuickStep iterations, or the exact dWorldStep); each row
shows what its JSON summary says: the displacement per repeat (dx, dy, dtheta), the trunk's peak
tilt, the peak torque ratio, whether and when it fell, and the wall time and real-time factor.
A setting is converged for a motion when its refinement (half the step, twice the iterations;
for the exact solver half the step) changes the motion's main displacement component (dx for
walks, dy for side steps, dtheta for turns) by under 5 % and flips no fall; the cheapest setting
converged for every motion is the one to choose as WorldConfig's default.

Usage, from the repository root after `make sim` or `make host`:

    scripts/convergence.py [--sim build/bin/stride-sim] [--doc docs/simulator.md] [--jobs 1]
                           [--repeat 2] [--motions forward,turn_left] [--dry-run]

The table replaces what stands between the `convergence:begin` and `convergence:end` marker
comments of the document (--dry-run prints it instead). Python 3 standard library only; the
document states the command that wrote it: rerun it after a change to the servo, the gait or
the world.
"""

import argparse
import concurrent.futures
import json
import os
import shlex
import subprocess
import sys

from results import git_revision, write_between_markers  # scripts/results.py, beside this script

MOTIONS = ["forward", "forward_long", "turn_left", "left"]

# (step ms, solver, QuickStep iterations; None for the exact solver)
SETTINGS = [(step, "quickstep", it) for step in (1.0, 0.5, 0.25) for it in (15, 30, 60, 120)
            if not (step == 0.25 and it < 30)] + [
    (5.0, "exact", None), (2.5, "exact", None), (2.0, "exact", None), (1.25, "exact", None),
    (1.0, "exact", None), (0.5, "exact", None)]

BEGIN = "<!-- convergence:begin -->"
END = "<!-- convergence:end -->"
# Converged: the refinement moves the main displacement component under 5 %, the trunk's peak
# tilt under 0.5 deg and the peak torque ratio under 0.05, and flips no fall.
REL_TOLERANCE = 0.05
TILT_TOLERANCE_DEG = 0.5
TORQUE_TOLERANCE = 0.05


def setting_name(setting):
    step, solver, iterations = setting
    return f"{step:g} ms, exact" if solver == "exact" else f"{step:g} ms, {iterations} it"


def refinement(setting):
    step, solver, iterations = setting
    finer = (step / 2, solver, None if iterations is None else iterations * 2)
    return finer if finer in SETTINGS else None


def run_one(sim, motion, setting, repeat):
    step, solver, iterations = setting
    cmd = [sim, "motion", "--name", motion, "--repeat", str(repeat), "--step-ms", f"{step:g}",
           "--solver", solver]
    if iterations is not None:
        cmd += ["--iterations", str(iterations)]
    # The child's own CPU time (wait4), so the factor does not depend on the machine's load.
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as run:
        _, status, usage = os.wait4(run.pid, 0)
        out, err = run.stdout.read(), run.stderr.read()
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 3):  # 3: the motion fell (docs/tools.md), a result to compare
        raise SystemExit(f"convergence: {' '.join(cmd)} exited {code}: {err.strip()}")
    summary = json.loads(out.strip().splitlines()[-1])
    summary["cpu_s"] = usage.ru_utime + usage.ru_stime
    simulated_s = summary["realtime_factor"] * summary["wall_s"]
    summary["cpu_factor"] = simulated_s / max(summary["cpu_s"], 1e-9)
    return summary


def main_component(summary):
    """The displacement component a motion is for, by its nominal displacement."""
    nominal = summary["nominal"]
    # Compare metres with the turn's degrees as 0.1 m ~ 20 deg, the library's typical sizes.
    scores = {"dx": abs(nominal["dx"]), "dy": abs(nominal["dy"]),
              "dtheta_deg": abs(nominal["dtheta_deg"]) / 200.0}
    return max(scores, key=scores.get)


def change(coarse, fine):
    """From `coarse` to `fine`: the main component's relative change, the peak tilt's and the
    peak torque ratio's changes, a fall flip, and whether that is all within tolerance."""
    key = main_component(fine)
    scale = max(abs(fine[key]), 1e-3 if key != "dtheta_deg" else 0.5)
    rel = abs(coarse[key] - fine[key]) / scale
    tilt = abs(coarse["max_tilt_deg"] - fine["max_tilt_deg"])
    torque = abs(coarse["max_torque_ratio"] - fine["max_torque_ratio"])
    flip = coarse["fell"] != fine["fell"]
    ok = (rel < REL_TOLERANCE and tilt < TILT_TOLERANCE_DEG and torque < TORQUE_TOLERANCE and
          not flip)
    return rel, tilt, torque, flip, ok


def fmt_fell(s):
    return f"at {s['fell_at_s']:.1f} s" if s["fell"] else "no"


def table(results, motions):
    lines = []
    for motion in motions:
        lines.append(f"`{motion}` (main component: {main_component(results[(motion, SETTINGS[0])])})")
        lines.append("")
        lines.append("| setting | dx m | dy m | dtheta deg | peak tilt deg | peak torque ratio | "
                     "fell | CPU s | real-time factor | vs refined |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|")
        for setting in SETTINGS:
            s = results[(motion, setting)]
            finer = refinement(setting)
            if finer is None:
                versus = "-"
            else:
                rel, tilt, torque, flip, ok = change(s, results[(motion, finer)])
                versus = (f"{100 * rel:.1f} %, {tilt:.1f} deg, {torque:.2f}" +
                          (", fall flips" if flip else "") + (" (converged)" if ok else ""))
            lines.append(f"| {setting_name(setting)} | {s['dx']:.3f} | {s['dy']:.3f} | "
                         f"{s['dtheta_deg']:.1f} | {s['max_tilt_deg']:.1f} | "
                         f"{s['max_torque_ratio']:.2f} | {fmt_fell(s)} | {s['cpu_s']:.1f} | "
                         f"{s['cpu_factor']:.1f} | {versus} |")
        lines.append("")
    return "\n".join(lines)


def converged_settings(results, motions):
    """Settings converged for every motion, cheapest (total CPU time) first."""
    out = []
    for setting in SETTINGS:
        finer = refinement(setting)
        if finer is None:
            continue
        if all(change(results[(m, setting)], results[(m, finer)])[-1] for m in motions):
            out.append((sum(results[(m, setting)]["cpu_s"] for m in motions), setting))
    return [s for _, s in sorted(out)]


def main():
    repo_root = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sim", default="build/bin/stride-sim", help="the stride-sim to run")
    parser.add_argument("--doc", default="docs/simulator.md", help="the document to update")
    parser.add_argument("--jobs", type=int, default=1, help="simulations run at once")
    parser.add_argument("--repeat", type=int, default=2, help="repeats of each motion")
    parser.add_argument("--motions", default=",".join(MOTIONS), help="comma-separated names")
    parser.add_argument("--dry-run", action="store_true", help="print the table, write nothing")
    parser.add_argument("--raw", help="also write every run's summary to this JSON file")
    parser.add_argument("--from-raw", help="tabulate the summaries of a --raw file, run nothing")
    args = parser.parse_args()
    if not os.access(args.sim, os.X_OK):
        raise SystemExit(f"convergence: {args.sim}: not an executable (build it first)")
    motions = [m for m in args.motions.split(",") if m]
    if not motions:
        raise SystemExit("convergence: --motions: no motion named")
    if args.repeat < 1:
        raise SystemExit("convergence: --repeat: must be at least 1")

    jobs = [(m, s) for m in motions for s in SETTINGS]
    results = {}
    if args.from_raw:
        with open(args.from_raw, encoding="utf-8") as f:
            saved = {(r["motion"], tuple(r["setting"])): r["summary"] for r in json.load(f)}
        missing = [setting_name(s) + " " + m for m, s in jobs if (m, s) not in saved]
        if missing:
            raise SystemExit(f"convergence: {args.from_raw}: no run for {', '.join(missing)}")
        jobs = []
        results = {(m, s): saved[(m, s)] for m in motions for s in SETTINGS}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = [pool.submit(run_one, args.sim, m, s, args.repeat) for m, s in jobs]
        for (motion, setting), future in zip(jobs, futures):
            results[(motion, setting)] = future.result()
            s = results[(motion, setting)]
            print(f"convergence: {motion} {setting_name(setting)}: dx={s['dx']:.3f} "
                  f"dy={s['dy']:.3f} dtheta={s['dtheta_deg']:.1f} fell={s['fell']} "
                  f"cpu={s['cpu_s']:.1f}s", file=sys.stderr)

    if args.raw:
        with open(args.raw, "w", encoding="utf-8") as f:
            json.dump([{"motion": m, "setting": list(s), "summary": v}
                       for (m, s), v in results.items()], f)
    # A motion no setting converges (e.g. one decided by a self-collision) is named, and the
    # choice made over the others.
    never = [m for m in motions if not converged_settings(results, [m])]
    chosen = converged_settings(results, [m for m in motions if m not in never])
    verdict = (f"Cheapest setting converged for every motion"
               f"{' but ' + ', '.join(never) + ' (converged at no setting)' if never else ''}: "
               f"**{setting_name(chosen[0])}**." if chosen and len(never) < len(motions)
               else "No setting of the grid is converged.")
    command = " ".join(shlex.quote(a) for a in [
        "scripts/convergence.py", "--repeat", str(args.repeat), "--motions", ",".join(motions)])
    body = f"""{BEGIN}
Written by `{command}` (stride revision `{git_revision(repo_root)}`); rerun it, do not edit by
hand. Each row: `stride-sim motion --name M --repeat {args.repeat} --step-ms H --iterations N`
(or `--solver exact`), the displacement per repeat, the trunk's peak tilt from upright, the
peak torque ratio, the fall, and the process's CPU time on this machine with the real-time
factor it gives (simulated over CPU seconds, the settle included). "vs
refined": the changes at half the step and twice the iterations (the exact solver: half the
step) of the motion's main displacement component, of the peak tilt and of the peak torque
ratio; converged is under {100 * REL_TOLERANCE:.0f} %, {TILT_TOLERANCE_DEG} deg and {TORQUE_TOLERANCE}
with no fall flipped.

{table(results, motions)}
{verdict}
{END}"""
    if args.dry_run:
        print(body)
        return 0
    write_between_markers(args.doc, BEGIN, END, body, "convergence")
    print(f"convergence: wrote {args.doc}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
