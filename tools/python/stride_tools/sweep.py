"""stride-sweep: a grid of stride-sim runs on Dask, one results table, a summary and plots.

    stride-sweep marathon --tracks circle,hurocup --seeds 1-10 --light-seeds 0-9 --out DIR
    stride-sweep marathon --tracks hurocup --seeds 1-10 --light-seeds 0-9 --paired -- --laps 15
    stride-sweep motion --names forward,forward_long --randomize 1-10 --out DIR

OUT/results.jsonl gets one line per run as it finishes (its inputs, then every field of its
summary), OUT/results.csv the same flattened; OUT/summary.md and OUT/*.png when all are done.
A rerun with the same --out skips the runs that finished (docs/sweeps.md).
"""

import hashlib
import itertools
import json
import os
import sys

from . import common, jobs

TOOL = "stride-sweep"

# The inputs of a run, in the table's first columns, before the summary's fields.
RESULT_FIELDS = ["run", "status", "attempts", "error", "task_wall_s", "worker", "out_dir"]


def parse_args(argv):
    parser = common.ArgumentParser(
        prog=TOOL, description="Run a grid of stride-sim runs on Dask; write one results table",
        epilog="Arguments after -- go to every stride-sim run. docs/sweeps.md")
    common.add_version(parser, TOOL)
    sub = parser.add_subparsers(dest="mode", metavar="MODE", required=True,
                                parser_class=common.ArgumentParser)

    def add_mode(mode, grid):
        return sub.add_parser(mode, help=f"stride-sim {mode} runs",
                              description=f"A grid of stride-sim {mode} runs: {grid}",
                              epilog=f"Arguments after -- go to every stride-sim {mode}. "
                                     f"docs/sweeps.md")

    marathon = add_mode("marathon", "tracks x seeds x light seeds x worlds x parameter files x "
                                    "libraries")
    marathon.add_argument("--tracks", default="circle", metavar="T[,T...]",
                          help="built-in tracks or track YAMLs (default circle)")
    marathon.add_argument("--seeds", default="1", metavar="LIST",
                          help="physics seeds: 1-10, 1,3,5 (default 1)")
    marathon.add_argument("--light-seeds", default="0", metavar="LIST",
                          help="light seeds (default 0)")
    marathon.add_argument("--paired", action="store_true",
                          help="pair the k-th seed with the k-th light seed instead of crossing "
                               "them: --seeds 1-3 --light-seeds 0-2 --paired runs (1,0) (2,1) "
                               "(3,2)")
    marathon.add_argument("--params", metavar="FILE[,FILE...]",
                          help="marathon parameter files (default stride-sim's)")
    marathon.add_argument("--max-seconds", type=float, metavar="S",
                          help="simulated time limit of each run (default stride-sim's)")
    motion = add_mode("motion", "motions x worlds x libraries")
    motion.add_argument("--names", default="forward", metavar="M[,M...]",
                        help="motion names (default forward)")
    motion.add_argument("--repeat", type=int, default=1, metavar="N",
                        help="repetitions in a row (default 1)")
    for p in (marathon, motion):
        p.add_argument("--randomize", default="0", metavar="LIST",
                       help="randomised worlds K (default 0: the nominal world)")
        p.add_argument("--libraries", metavar="FILE[,FILE...]",
                       help="motion libraries (default stride-sim's)")
        p.add_argument("--out", default="sweep-out", metavar="DIR",
                       help="output folder (default sweep-out); a rerun skips finished runs")
        p.add_argument("--bin", metavar="DIR",
                       help="folder of stride-sim (default: beside this tool, or build/bin)")
        p.add_argument("--task-timeout", type=float, default=7200.0, metavar="S",
                       help="wall-clock limit of one run, s (default 7200)")
        common.add_cluster_arguments(p)
    if "--" in argv:
        cut = argv.index("--")
        args, extra = parser.parse_args(argv[:cut]), argv[cut + 1:]
    else:
        args, extra = parser.parse_args(argv), []
    args.extra = extra
    return args


def _optional_files(flag, text):
    return [common.input_file(flag, path) for path in common.text_list(text)] if text else [None]


def _track_arg(track):
    """A track YAML's absolute path (runs start in their own folders); a built-in name as is."""
    return os.path.abspath(track) if os.path.isfile(track) else track


def _seed_pairs(args):
    """The (physics seed, light seed) pairs: every combination, or with --paired the k-th of
    each."""
    seeds = common.int_list("--seeds", args.seeds)
    lights = common.int_list("--light-seeds", args.light_seeds)
    if not args.paired:
        return list(itertools.product(seeds, lights))
    if len(seeds) != len(lights):
        raise common.BadInput(f"--paired: {len(seeds)} seeds but {len(lights)} light seeds")
    return list(zip(seeds, lights))


def plan_runs(args):
    """Every run of the grid: (key, inputs, argv tail after the binary)."""
    worlds = common.int_list("--randomize", args.randomize)
    libraries = _optional_files("--libraries", args.libraries)
    runs = []
    if args.mode == "marathon":
        tracks = common.text_list(args.tracks)
        if not tracks:
            raise common.BadInput("--tracks: no track given")
        grid = itertools.product(tracks, _seed_pairs(args), worlds,
                                 _optional_files("--params", args.params), libraries)
        for track, (seed, light), world, params, library in grid:
            inputs = {"mode": "marathon", "track": track, "seed": seed, "light_seed": light,
                      "randomize": world, "params": params, "library": library,
                      "max_seconds": args.max_seconds, "args": " ".join(args.extra)}
            tail = ["marathon", "--track", _track_arg(track), "--seed", str(seed),
                    "--light-seed", str(light), "--randomize", str(world), "--lcm-url", "memq://"]
            if params:
                tail += ["--params", params]
            if library:
                tail += ["--library", library]
            if args.max_seconds is not None:
                tail += ["--max-seconds", repr(args.max_seconds)]
            runs.append((inputs, tail))
    else:
        names = common.text_list(args.names)
        if not names:
            raise common.BadInput("--names: no motion given")
        if args.repeat < 1:
            raise common.BadInput("--repeat: must be >= 1")
        for name, world, library in itertools.product(names, worlds, libraries):
            inputs = {"mode": "motion", "name": name, "repeat": args.repeat, "randomize": world,
                      "library": library, "args": " ".join(args.extra)}
            tail = ["motion", "--name", name, "--repeat", str(args.repeat),
                    "--randomize", str(world)]
            if library:
                tail += ["--library", library]
            runs.append((inputs, tail))
    planned = []
    for inputs, tail in runs:
        tail = tail + args.extra
        planned.append((run_key(inputs, tail), inputs, tail))
    return planned


def run_key(inputs, tail):
    """A readable, unique name for a run's folder and row: its grid point and a hash of its
    command line."""
    if inputs["mode"] == "marathon":
        track = os.path.splitext(os.path.basename(inputs["track"]))[0]
        name = f"{track}-s{inputs['seed']}-l{inputs['light_seed']}-w{inputs['randomize']}"
    else:
        name = f"{inputs['name']}-w{inputs['randomize']}"
    digest = hashlib.sha1("\0".join(tail).encode()).hexdigest()[:8]
    return f"{name}-{digest}"


class Table:
    """OUT/results.jsonl, appended a line per finished run (flushed to disk at once), and
    OUT/results.csv rewritten whole after each."""

    def __init__(self, out_dir, write_csv):
        self.write_csv = write_csv
        self.jsonl = os.path.join(out_dir, "results.jsonl")
        self.csv = os.path.join(out_dir, "results.csv")
        self.rows = {}
        if os.path.exists(self.jsonl):
            with open(self.jsonl, encoding="utf-8") as f:
                for line in f:
                    try:
                        row = json.loads(line)
                    except ValueError:
                        continue  # a line cut by an interruption
                    self.rows[row["run"]] = row

    def finished(self, key):
        return self.rows.get(key, {}).get("status") == "ok"

    def add(self, row):
        self.rows[row["run"]] = row
        with open(self.jsonl, "a", encoding="utf-8") as f:
            f.write(json.dumps(row) + "\n")
            f.flush()
            os.fsync(f.fileno())
        self.write_csv(self.csv, list(self.rows.values()))


def main(argv):
    args = parse_args(argv)
    if args.workers is not None and args.workers < 1:
        raise common.BadInput("--workers: must be >= 1")
    bin_dir = os.path.abspath(args.bin) if args.bin else common.default_bin_dir()
    sim = common.binary(bin_dir, "stride-sim")
    planned = plan_runs(args)
    from . import dask_runner, report  # Dask and matplotlib: slow imports, after the checks
    out_dir = os.path.abspath(args.out)
    os.makedirs(os.path.join(out_dir, "runs"), exist_ok=True)
    table = Table(out_dir, report.write_csv)
    todo = [(key, inputs, tail) for key, inputs, tail in planned if not table.finished(key)]
    skipped = len(planned) - len(todo)
    progress = dask_runner.Progress(len(planned), done=skipped)
    failed = 0
    try:
        with dask_runner.open_client(args.workers, args.scheduler) as client:
            runner = dask_runner.Runner(client, TOOL)
            for key, inputs, tail in todo:
                spec = {"argv": [sim] + tail, "out_dir": os.path.join(out_dir, "runs", key),
                        "timeout_s": args.task_timeout}
                runner.submit(jobs.sweep_run, spec, (key, inputs, spec["out_dir"]))
            try:
                for (key, inputs, run_dir), result in runner.results(progress.note):
                    row = {"run": key, "status": "ok" if result["ok"] else "failed",
                           "attempts": result["attempts"], "error": result.get("error"),
                           "task_wall_s": result.get("wall_s"), "worker": result.get("worker"),
                           "out_dir": run_dir}
                    row.update(inputs)
                    row.update(result.get("summary") or {})
                    table.add(row)
                    failed += not result["ok"]
                    progress.finished(result["ok"])
            except KeyboardInterrupt:
                runner.cancel()
                raise
    finally:
        progress.close()
    keys = {key for key, _, _ in planned}
    rows = [row for key, row in table.rows.items() if key in keys]
    written = report.write_sweep_summary(out_dir, rows)
    common.print_json({"out": out_dir, "runs": len(planned), "ran": len(todo),
                       "skipped": skipped, "failed": failed,
                       "results_csv": table.csv, "results_jsonl": table.jsonl, **written})
    if failed:
        print(f"{TOOL}: {failed} of {len(planned)} runs failed twice (status 'failed' in "
              f"{table.csv}); a rerun with the same --out retries them", file=sys.stderr)
        return 1
    return 0

