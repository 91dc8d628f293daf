#!/usr/bin/env python3
"""Runs the reference runs with stride-sim and writes docs/results.md from them.

The runs: every motion of the library repeated in the nominal world and in the randomised worlds
1-N (`stride-sim motion --randomize K`), the paper's circle (`--track circle`, physics seed 1) on
light seeds 0-9 in the nominal world and in each randomised world K, and one hurocup lap
(`--track hurocup`) for the (physics seed, light seed) pairs (1, 0), (2, 1), (3, 2). Marathon runs
are `stride-sim marathon ... --lcm-url memq://` (no telemetry log) into a scratch directory; the
tables hold what the JSON summaries say (docs/formats.md).

Usage, from the repository root after `make sim` or `make host`:

    scripts/results.py [--sim build/bin/stride-sim] [--out docs/results.md] [--jobs 1]
                       [--worlds 10] [--repeat 20] [--library data/motions/hit2.yaml]
                       [--skip-motions]

--jobs runs that many simulations at once (the real-time factors then drop). --skip-motions runs
the marathon runs alone and keeps the motions section of --out, which names the command and
revision that measured it (for a change to the decision, which moves no motion). Python 3
standard library only. The document states the command that wrote it; rerun it after a change to the
gait, the decision or the simulator and commit the new docs/results.md.
"""

import argparse
import concurrent.futures
import json
import math
import os
import re
import shlex
import statistics
import subprocess
import sys
import tempfile

CIRCLE_MAX_S = 300
LAP_MAX_S = 900

LIGHT_SEEDS = range(10)
LAP_SEEDS = [(1, 0), (2, 1), (3, 2)]
# A motion meets its target in a world when it does not fall, its displacement (the step in the
# plane, and the turn) is within this fraction of the one the planner plans with (the library's,
# measured in the nominal world: world 0 of this run), and its torque stays under this share of
# what the servo has at its speed.
DISPLACEMENT_TOLERANCE = 0.10
TORQUE_RATIO_LIMIT = 0.9
# Parts smaller than these are not compared as ratios (a spot turn's step is noise).
MIN_STEP_M = 0.01
MIN_TURN_DEG = 2.0
# Each component alone, for the table's component column (a sidestep's dx is noise).
MIN_COMPONENT = {"dx": MIN_STEP_M, "dy": MIN_STEP_M, "dtheta_deg": MIN_TURN_DEG}

COLUMNS = ["finished", "time_s", "distance_m", "max_deviation_m", "falls", "energy",
           "realtime_factor"]


# Exit 3: the run did not finish (docs/tools.md); its summary says how far it got.
DONE_OR_UNFINISHED = (0, 3)


def run_json(cmd):
    run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if run.returncode not in DONE_OR_UNFINISHED or not run.stdout.strip():
        raise SystemExit(f"results: {' '.join(cmd)} exited {run.returncode}: "
                         f"{run.stderr.strip()}")
    return json.loads(run.stdout.strip().splitlines()[-1])


def run_marathon(sim, scratch, library, track, seed, light, max_s, world):
    out_dir = os.path.join(scratch, f"{track}-{seed}-{light}-{world}")
    return run_json([sim, "marathon", "--track", track, "--seed", str(seed), "--light-seed",
                     str(light), "--max-seconds", str(max_s), "--randomize", str(world),
                     "--library", library, "--out", out_dir, "--lcm-url", "memq://"])


def run_motion(sim, library, name, repeat, world):
    # A fall is a result, not an error (exit 3): the summary still comes.
    return run_json([sim, "motion", "--name", name, "--repeat", str(repeat), "--library",
                     library, "--randomize", str(world)])


def library_motions(library):
    with open(library, encoding="utf-8") as f:
        return re.findall(r"^  - name: (\S+)\s*$", f.read(), flags=re.MULTILINE)


def displacement_error(summary, reference):
    """Relative miss of `reference`'s step in the plane (as a vector) or of its turn, whichever
    is larger, counting only the parts that matter (0 if none does)."""
    errors = []
    step = math.hypot(reference["dx"], reference["dy"])
    if step >= MIN_STEP_M:
        errors.append(math.hypot(summary["dx"] - reference["dx"],
                                 summary["dy"] - reference["dy"]) / step)
    if abs(reference["dtheta_deg"]) >= MIN_TURN_DEG:
        errors.append(abs(summary["dtheta_deg"] - reference["dtheta_deg"]) /
                      abs(reference["dtheta_deg"]))
    return max(errors, default=0.0)


def component_error(summary, reference):
    """Largest relative miss of one component of `reference` that matters (0 if none does)."""
    errors = [abs(summary[k] - reference[k]) / abs(reference[k])
              for k in MIN_COMPONENT if abs(reference[k]) >= MIN_COMPONENT[k]]
    return max(errors, default=0.0)


def meets_target(summary, measured):
    return (not summary["fell"] and
            displacement_error(summary, measured) <= DISPLACEMENT_TOLERANCE and
            summary["max_torque_ratio"] < TORQUE_RATIO_LIMIT)


def motion_table(names, results, worlds):
    lines = ["| motion | planned dx, dy, dtheta | world 0: dx, dy, dtheta | world 0: error "
             "against the plan, torque | worlds 1-{0}: falls | worlds 1-{0}: worst error "
             "against world 0, torque | worlds 1-{0}: worst component against world 0 | "
             "target met |".format(worlds),
             "|---|---|---|---|---|---|---|---|"]
    met_all = 0
    for name in names:
        nominal, randomised = results[(name, 0)], [results[(name, k)] for k in
                                                   range(1, worlds + 1)]
        everything = [nominal] + randomised
        met = sum(meets_target(s, nominal) for s in everything)
        met_all += met == len(everything)
        n = nominal["nominal"]
        falls = sum(s["fell"] for s in randomised)
        worst_error = max((displacement_error(s, nominal) for s in randomised if not s["fell"]),
                          default=float("nan"))
        worst_component = max((component_error(s, nominal) for s in randomised if not s["fell"]),
                              default=float("nan"))
        worst_torque = max(s["max_torque_ratio"] for s in randomised)
        fell0 = " (fell)" if nominal["fell"] else ""
        lines.append(
            f"| {name} | {n['dx']:.3f}, {n['dy']:.3f}, {n['dtheta_deg']:.1f} | "
            f"{nominal['dx']:.3f}, {nominal['dy']:.3f}, {nominal['dtheta_deg']:.1f}{fell0} | "
            f"{100 * displacement_error(nominal, n):.0f} %, {nominal['max_torque_ratio']:.2f} | "
            f"{falls} | {100 * worst_error:.0f} %, {worst_torque:.2f} | "
            f"{100 * worst_component:.0f} % | {met} of {len(everything)} |")
    lines.append("")
    lines.append(f"{met_all} of {len(names)} motions meet the target in every world.")
    return "\n".join(lines)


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


def write_atomically(path, text):
    """Writes `text` to `path` through a temporary file beside it, so no reader sees half."""
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def write_between_markers(path, begin, end, body, tool, append_missing=False):
    """Replaces the text from the `begin` line to the `end` line of `path` with `body` (which
    holds both markers), atomically; with `append_missing`, a file holding neither gets them at
    its end. Exits with one line naming `tool` when the markers are not one pair in order."""
    with open(path, encoding="utf-8") as f:
        doc = f.read()
    if append_missing and doc.count(begin) == 0 and doc.count(end) == 0:
        doc = doc.rstrip("\n") + "\n\n" + begin + "\n" + end + "\n"
    if doc.count(begin) != 1 or doc.count(end) != 1 or doc.index(begin) > doc.index(end):
        raise SystemExit(f"{tool}: {path}: needs one '{begin}' line before one '{end}'")
    write_atomically(path, doc[:doc.index(begin)] + body + doc[doc.index(end) + len(end):])


def sections(doc):
    """The `## ` sections of `doc`, each from its heading's text (without the `## `) on."""
    return doc.split("\n## ")[1:]


def section_name(section):
    """A section is named by its heading up to a colon: a heading's tail may hold a count."""
    return section.splitlines()[0].split(":")[0]


def with_other_sections(doc, path):
    """`doc` followed by the sections of the present `path` that `doc` lacks (other scripts'
    tables, e.g. tests/bench-arm/run.py's "## ARM cost"), so a rerun keeps them."""
    try:
        old = open(path, encoding="utf-8").read()
    except OSError:
        return doc
    names = {section_name(line[3:]) for line in doc.splitlines() if line.startswith("## ")}
    kept = [part for part in sections(old) if section_name(part) not in names]
    return doc.rstrip("\n") + "".join("\n\n## " + part.rstrip("\n") for part in kept) + "\n"


def measured_by(command, revision):
    return f"Measured by `{command}` at stride revision `{revision}`."


def kept_motions_section(path):
    """The motions section of the document at `path`, starting with the line that names the
    command and revision that measured it (taken from the document's header when the section
    has none). Exits with one line when there is no such section."""
    try:
        old = open(path, encoding="utf-8").read()
    except OSError as e:
        raise SystemExit(f"results: --skip-motions: {path}: {e.strerror}")
    section = next((part for part in sections(old) if section_name(part) == "motions"), None)
    if section is None:
        raise SystemExit(f"results: --skip-motions: {path} has no motions section to keep")
    if "\nMeasured by `" not in section:
        header = re.search(r"^Written by `([^`]*)` \(stride revision `([^`]*)`\)", old,
                           flags=re.MULTILINE)
        if header is None:
            raise SystemExit(f"results: --skip-motions: {path} does not say what measured its "
                             "motions")
        heading, _, body = section.partition("\n")
        section = f"{heading}\n\n{measured_by(header[1], header[2])}\n{body}"
    return "## " + section.rstrip("\n")


def motions_section(args, names, motions, command, revision):
    return f"""## motions: every library motion, {args.repeat} repeats, in every world

{measured_by(command, revision)}

Each cell comes from

    {args.sim} motion --name NAME --repeat {args.repeat} --library {args.library} --randomize K

(`dx`, `dy` in m and `dtheta` in degrees per repeat, `docs/formats.md`). An error is the
relative miss of the step in the plane, the vector (dx, dy), or of the turn, whichever is
larger, counting a part only when it matters (a step of at least {MIN_STEP_M} m, a turn of at
least {MIN_TURN_DEG:g} deg): in world 0 against the walking pattern's plan (how well the
generator predicts the robot), in worlds 1-{args.worlds} against world 0's measurement, which
the library records and the planner plans with. Torque is the peak share of the torque the
servo has at its present speed. A motion meets the target in a world when it does not fall,
misses world 0's measurement by at most {DISPLACEMENT_TOLERANCE:.0%} and stays under
{TORQUE_RATIO_LIMIT} of the torque. The component column is the largest relative miss of dx,
dy or dtheta alone (each when it matters), for a reader who plans with one of them.

{motion_table(names, motions, args.worlds)}"""


def git_revision(repo_root):
    try:
        return subprocess.run(["git", "-C", repo_root, "describe", "--always", "--dirty"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def world_cells(summary):
    """The drawn values of a randomised world, as `key value` pairs in the summary's order."""
    world = summary.get("world", {})
    return ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}"
                     for k, v in world.items() if not isinstance(v, (dict, list)))


def randomised_circle_table(results, worlds):
    """One row per randomised world K: its circles over light seeds 0-9, and K's drawn values."""
    lines = ["| world | finished | time_s median | time_s min-max | max_deviation_m median "
             "| max_deviation_m max | falls | drawn values |",
             "|---|---|---|---|---|---|---|---|"]
    finished_runs = 0
    for world in range(1, worlds + 1):
        runs = [results[(world, light)] for light in LIGHT_SEEDS]
        finished = [s for s in runs if s["finished"]]
        finished_runs += len(finished)
        times = [s["time_s"] for s in finished]
        deviations = [s["max_deviation_m"] for s in runs]
        time_cells = (f"{statistics.median(times):.1f} | {min(times):.1f}-{max(times):.1f}"
                      if times else "- | -")
        lines.append(f"| {world} | {len(finished)} of {len(runs)} | {time_cells} "
                     f"| {statistics.median(deviations):.3f} | {max(deviations):.3f} "
                     f"| {sum(s['falls'] for s in runs)} | {world_cells(runs[0])} |")
    lines.append("")
    lines.append(f"Finished {finished_runs} of {worlds * len(LIGHT_SEEDS)}; the times are over "
                 "the finished runs.")
    return "\n".join(lines)


def main():
    repo_root = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sim", default="build/bin/stride-sim", help="the stride-sim to run")
    parser.add_argument("--out", default="docs/results.md", help="the document to write")
    parser.add_argument("--jobs", type=int, default=1, help="simulations run at once")
    parser.add_argument("--worlds", type=int, default=10, help="randomised worlds 1..N")
    parser.add_argument("--repeat", type=int, default=20, help="repeats of each motion")
    parser.add_argument("--library", default="data/motions/hit2.yaml", help="motion library")
    parser.add_argument("--skip-motions", action="store_true",
                        help="run the marathon runs alone; keep --out's motions section")
    args = parser.parse_args()
    if not os.access(args.sim, os.X_OK):
        raise SystemExit(f"results: {args.sim}: not an executable (build it first)")
    if args.worlds < 0 or args.repeat < 1:
        raise SystemExit("results: --worlds must be >= 0 and --repeat >= 1")
    names = [] if args.skip_motions else library_motions(args.library)
    if not (args.skip_motions or names):
        raise SystemExit(f"results: {args.library}: no motions found")

    worlds = range(args.worlds + 1)
    kept_motions = kept_motions_section(args.out) if args.skip_motions else None
    command = " ".join(shlex.quote(a) for a in ["scripts/results.py", *sys.argv[1:]])
    revision = git_revision(repo_root)
    with tempfile.TemporaryDirectory(prefix="stride-results-") as scratch:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            jobs = {}
            for name in names:
                for world in worlds:
                    jobs[("motion", name, world)] = pool.submit(
                        run_motion, args.sim, args.library, name, args.repeat, world)
            for light in LIGHT_SEEDS:
                jobs[("circle", 0, light)] = pool.submit(
                    run_marathon, args.sim, scratch, args.library, "circle", 1, light,
                    CIRCLE_MAX_S, 0)
            for world in worlds[1:]:
                for light in LIGHT_SEEDS:
                    jobs[("circle", world, light)] = pool.submit(
                        run_marathon, args.sim, scratch, args.library, "circle", 1, light,
                        CIRCLE_MAX_S, world)
            for seed, light in LAP_SEEDS:
                jobs[("hurocup", seed, light)] = pool.submit(
                    run_marathon, args.sim, scratch, args.library, "hurocup", seed, light,
                    LAP_MAX_S, 0)
            done = {}
            for key, future in jobs.items():
                done[key] = future.result()
                print(f"results: {' '.join(map(str, key))}: done", file=sys.stderr)

    circle = [(str(light), done[("circle", 0, light)]) for light in LIGHT_SEEDS]
    randomised = {(world, light): done[("circle", world, light)]
                  for world in worlds[1:] for light in LIGHT_SEEDS}
    lap = [(f"{seed}, {light}", done[("hurocup", seed, light)]) for seed, light in LAP_SEEDS]
    if kept_motions is None:
        motions = {(name, world): done[("motion", name, world)]
                   for name in names for world in worlds}
        kept_motions = motions_section(args, names, motions, command, revision)
    doc = f"""# Results

Written by `{command}` (stride revision `{revision}`); do not edit by hand, rerun it. The
motions section names the run that measured it. World 0 is the nominal world; worlds
1-{args.worlds} are drawn by `--randomize K` (`docs/simulator.md`).

{kept_motions}

## marathon runs

Each row below is one run of

    {args.sim} marathon --track TRACK --seed S --light-seed L --max-seconds N --randomize K --library {args.library} --out DIR --lcm-url memq://

and shows its JSON summary (`docs/formats.md`): `time_s` is simulated time at the finish (or at
the time limit), `distance_m` the progress along the centre line, `max_deviation_m` the largest
distance of the centre of gravity from it (the track is left beyond 0.50 m), `energy` the run's
`E = P_av + D_av + P_L` (`docs/method.md` §7), `realtime_factor` simulated over wall time on
this machine (it depends on the machine and its load). The mean time is over the finished runs.

## circle: the paper's 6.2 m circle

Physics seed 1, light seeds 0-9, nominal world, at most {CIRCLE_MAX_S} s each. The paper's
HIT-2 took 62 s.

{table(circle, "light seed")}

## circle in the randomised worlds

World K walks the circle in light seeds 0-9, physics seed 1, at most {CIRCLE_MAX_S} s each.

{randomised_circle_table(randomised, args.worlds)}

## hurocup: one lap of the marathon course

One lap (421.95 m / 15) of the built-in course within the marathon laws, with its three gaps
and arrow markers (`docs/formats.md`), nominal world, at most {LAP_MAX_S} s each.

{table(lap, "physics, light seed")}
"""
    write_atomically(args.out, with_other_sections(doc, args.out))
    print(f"results: wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
