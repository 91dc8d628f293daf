"""stride-tune: an Optuna study over the gait generator's parameters, its trials on Dask.

Each trial generates a motion library (stride-gait generate, with --chained the chained one)
and measures it: stride-sim motion in randomised worlds, optionally a short stride-sim
marathon. Objectives: the walking speed (maximised) and the motion's energy (minimised);
constraints: no fall, peak torque under --torque-limit of the available torque, a library
stride-gait accepts. The study lives in Optuna's storage (SQLite by default), so a rerun of the
same command resumes it (docs/sweeps.md).
"""

import math
import os
import re
import subprocess
import sys
import time
import warnings

import optuna
import yaml

from . import common, dask_runner, jobs, tune_report

TOOL = "stride-tune"
DEFAULT_SPACE = os.path.join(common.PACKAGE_DIR, "gait_space.yaml")
DEFAULT_CHAINED_SPACE = os.path.join(common.PACKAGE_DIR, "gait_space_chained.yaml")
METRICS = ("speed_m_s", "energy")  # the study's objective values, in order


def parse_args(argv):
    p = common.ArgumentParser(
        prog=TOOL, description="Tune the gait generator's parameters with Optuna on Dask: "
                               "fastest walk, least energy, no fall",
        epilog="A rerun with the same --storage and --study-name resumes the study. "
               "docs/sweeps.md")
    common.add_version(p, TOOL)
    p.add_argument("--space", metavar="FILE",
                   help="search space YAML (default: stride_tools/gait_space.yaml, with "
                        "--chained gait_space_chained.yaml)")
    p.add_argument("--chained", action="store_true",
                   help="trials generate the chained library (stride-gait generate --chained); "
                        "a walk is measured as stride-sim motion plays it: walk_start, the "
                        "motion --repeat times, walk_stop, timing the motion alone")
    p.add_argument("--trials", type=int, default=50, metavar="N",
                   help="finished trials the study holds at the end, earlier runs' included "
                        "(default 50)")
    p.add_argument("--timeout", type=float, metavar="S",
                   help="start no trial after S seconds of this run (running ones finish)")
    p.add_argument("--seed", type=int, default=0, help="sampler seed (default 0)")
    p.add_argument("--sampler", choices=("tpe", "nsga2", "random"), default="tpe",
                   help="tpe: multi-objective TPE (default); nsga2; random")
    p.add_argument("--out", default="tune-out", metavar="DIR",
                   help="output folder: trials/, trials.csv, PNGs, study.db (default tune-out)")
    p.add_argument("--storage", metavar="URL",
                   help="Optuna storage URL or SQLite file (default OUT/study.db)")
    p.add_argument("--study-name", default="gait", help="study name (default gait)")
    p.add_argument("--motion", default="forward", metavar="NAME",
                   help="motion measured (default forward)")
    p.add_argument("--guards", metavar="NAMES",
                   help="motions also measured in each world, whose falls and torque count as "
                        "constraints but not in the objectives (default: the library's turns, "
                        "turn_left,turn_right, with --chained turn_left_walk,turn_right_walk,"
                        "walk_start (start and stop pairs); "
                        "'' for none)")
    p.add_argument("--guard-repeat", type=int, default=5, metavar="N",
                   help="repetitions of each guard in each world (default 5: a quarter turn of "
                        "the library's 20 deg turns, as a gap's corner chains them)")
    p.add_argument("--worlds", default="1-5", metavar="LIST",
                   help="randomised worlds K of each trial (default 1-5)")
    p.add_argument("--repeat", type=int, default=1, metavar="N",
                   help="repetitions of the motion in each world (default 1)")
    p.add_argument("--marathon", metavar="TRACK",
                   help="also walk a marathon on TRACK in each trial (its falls count)")
    p.add_argument("--marathon-seconds", type=float, default=30.0, metavar="S",
                   help="simulated time limit of that marathon (default 30)")
    p.add_argument("--torque-limit", type=float, default=0.9, metavar="R",
                   help="largest max_torque_ratio allowed (default 0.9)")
    p.add_argument("--robot", metavar="URDF", help="robot (default data/robots/hit2.urdf)")
    p.add_argument("--library-out", metavar="FILE",
                   help="where the best library goes (default OUT/best.yaml)")
    p.add_argument("--write-library", action="store_true",
                   help="allow writing over a shipped library in data/motions (the default "
                        "--library-out then: hit2_standing.yaml, with --chained hit2.yaml, the "
                        "kind of library a trial generates)")
    p.add_argument("--bin", metavar="DIR",
                   help="folder of stride-sim and stride-gait (default: beside this tool, "
                        "or build/bin)")
    p.add_argument("--task-timeout", type=float, default=1800.0, metavar="S",
                   help="wall-clock limit of one binary's run, s (default 1800)")
    common.add_cluster_arguments(p)
    return p.parse_args(argv)


def generator_ranges(gait):
    """The numeric flags of stride-gait generate and their ranges, from its --help."""
    text = subprocess.run([gait, "generate", "--help"], stdout=subprocess.PIPE, check=True,
                          timeout=60).stdout.decode()
    ranges = {}
    for flag, kind, low, high in re.findall(
            r"--([a-z][a-z0-9-]*) (FLOAT|UINT|INT):\S+ in \[(\S+) - ([^\]]+)\]", text):
        ranges[flag] = ("int" if kind != "FLOAT" else "float", float(low), float(high))
    return ranges


def load_space(path, ranges):
    """The space file, checked against the generator's flags: {flag: spec}, {flag: value}."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise common.BadInput(f"--space: {path}: {e.strerror}") from None
    except yaml.YAMLError as e:
        raise common.BadInput(f"{path}: not valid YAML: {str(e).splitlines()[0]}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("parameters"), dict):
        raise common.BadInput(f"{path}: expected a map with a 'parameters' map")
    unknown = set(doc) - {"parameters", "fixed"}
    if unknown:
        raise common.BadInput(f"{path}: unknown key '{sorted(unknown)[0]}'")
    space = {}
    for flag, spec in doc["parameters"].items():
        where = f"{path}: parameters.{flag}"
        if flag not in ranges:
            raise common.BadInput(f"{where}: not a numeric flag of stride-gait generate")
        kind, flag_low, flag_high = ranges[flag]
        if not isinstance(spec, dict) or set(spec) - {"low", "high", "log", "type"}:
            raise common.BadInput(f"{where}: expected {{low, high[, log, type]}}")
        low, high = spec.get("low"), spec.get("high")
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in (low, high)):
            raise common.BadInput(f"{where}: low and high must be numbers")
        if not flag_low <= low < high <= flag_high:
            raise common.BadInput(f"{where}: [{low}, {high}] must be an interval inside "
                                  f"stride-gait's [{flag_low:g}, {flag_high:g}]")
        if spec.get("type", kind) != kind:
            raise common.BadInput(f"{where}: --{flag} takes a {kind}")
        log = spec.get("log", False)
        if not isinstance(log, bool) or (log and low <= 0):
            raise common.BadInput(f"{where}: log must be true or false, and low > 0 with log")
        space[flag] = {"low": low, "high": high, "log": log, "type": kind}
    fixed = doc.get("fixed") or {}
    if not isinstance(fixed, dict):
        raise common.BadInput(f"{path}: fixed: expected a map of flag: value")
    for flag, value in fixed.items():
        if flag in space:
            raise common.BadInput(f"{path}: fixed.{flag}: also a searched parameter")
        if flag not in ranges or not isinstance(value, (int, float)):
            raise common.BadInput(f"{path}: fixed.{flag}: not a numeric flag of stride-gait "
                                  f"generate with a number")
    return space, fixed


def constraints(trial):
    """<= 0 when feasible: the library was generated, no fall, torque under the limit."""
    return trial.user_attrs.get("constraints", [1.0, 1.0, 1.0])


def make_sampler(name, seed):
    if name == "nsga2":
        return optuna.samplers.NSGAIISampler(seed=seed, constraints_func=constraints)
    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    return optuna.samplers.TPESampler(seed=seed, constraints_func=constraints,
                                      constant_liar=True, n_startup_trials=10)


def storage_url(args, out_dir):
    if not args.storage:
        return "sqlite:///" + os.path.join(out_dir, "study.db")
    return args.storage if "://" in args.storage else "sqlite:///" + os.path.abspath(args.storage)


def open_study(args, out_dir, settings):
    """The study, created or loaded; one whose settings differ is refused. Trials left running
    by an interrupted run are failed (user attr 'interrupted') and queued again."""
    url = storage_url(args, out_dir)
    try:
        study = optuna.create_study(storage=url, study_name=args.study_name,
                                    directions=["maximize", "minimize"],
                                    sampler=make_sampler(args.sampler, args.seed),
                                    load_if_exists=True)
    except (ValueError, optuna.exceptions.OptunaError) as e:
        raise common.BadInput(f"--storage: {url}: {e}") from None
    if len(study.directions) != 2:
        raise common.BadInput(f"--study-name: '{args.study_name}' in {url} is not a "
                              f"speed/energy study")
    old = study.user_attrs.get("settings")
    if old is None:
        study.set_user_attr("settings", settings)
    elif old != settings:
        changed = sorted(k for k in set(old) | set(settings) if old.get(k) != settings.get(k))
        raise common.BadInput(f"--study-name: '{args.study_name}' in {url} was run with other "
                              f"settings ({', '.join(changed)}); use another --study-name")
    for trial in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
        optuna.trial.Trial(study, trial._trial_id).set_user_attr("interrupted", True)
        study.tell(trial.number, state=optuna.trial.TrialState.FAIL)
        study.enqueue_trial(trial.params, user_attrs={"requeued_from": trial.number})
    return study, url


def finished_count(study):
    """Trials that count towards --trials: complete ones and ones that failed twice (not those
    an interruption cut)."""
    states = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.FAIL)
    return sum(1 for t in study.get_trials(deepcopy=False, states=states)
               if not t.user_attrs.get("interrupted"))


def suggest(trial, space):
    params = {}
    for flag, spec in space.items():
        if spec["type"] == "int":
            params[flag] = trial.suggest_int(flag, int(spec["low"]), int(spec["high"]),
                                             log=spec["log"])
        else:
            params[flag] = trial.suggest_float(flag, spec["low"], spec["high"], log=spec["log"])
    return params


def generate_argv(gait, robot, fixed, params, chained):
    argv = [gait, "generate", "--robot", robot]
    for flag, value in {**fixed, **params}.items():
        argv += [f"--{flag}", repr(value)]
    return argv + (["--chained"] if chained else [])


def guard_names(args):
    """The --guards motions: the library's turns unless named ('' for none), and for a chained
    library its start and stop, which the marathon walks around every standing motion."""
    if args.guards is None:
        return (["turn_left_walk", "turn_right_walk", "walk_start"] if args.chained
                else ["turn_left", "turn_right"])
    names = [n.strip() for n in args.guards.split(",") if n.strip()]
    if args.motion in names:
        raise common.BadInput(f"--guards: '{args.motion}' is the measured --motion")
    return names


def measure_runs(args, sim, worlds, trial_dir, guards):
    def motion(label, name, k, repeat):
        return {"label": label,
                "argv": [sim, "motion", "--library", "{library}", "--name", name,
                         "--randomize", str(k), "--repeat", str(repeat)]}
    runs = [motion(f"motion-w{k}", args.motion, k, args.repeat) for k in worlds]
    runs += [motion(f"guard-{name}-w{k}", name, k, args.guard_repeat)
             for name in guards for k in worlds]
    if args.marathon:
        track = os.path.abspath(args.marathon) if os.path.isfile(args.marathon) else args.marathon
        runs.append({"label": "marathon",
                     "argv": [sim, "marathon", "--library", "{library}", "--track", track,
                              "--max-seconds", repr(args.marathon_seconds),
                              "--out", os.path.join(trial_dir, "marathon"),
                              "--lcm-url", "memq://"]})
    return runs


def score(result, torque_limit):
    """The trial's objective values and user attrs from its task's result."""
    if result.get("refused"):
        return [0.0, 0.0], {"refused": result["refused"], "constraints": [1.0, 0.0, 0.0]}
    motions = [m["summary"] for m in result["measured"] if m["label"].startswith("motion")]
    guards = [m["summary"] for m in result["measured"] if m["label"].startswith("guard")]
    marathon = [m["summary"] for m in result["measured"] if m["label"] == "marathon"]
    speeds = [s["dx"] / s["duration_s"] if s.get("duration_s") else 0.0 for s in motions]
    energies = [s["energy"] for s in motions]
    guard_falls = sum(1 for s in guards if s.get("fell"))
    falls = (sum(1 for s in motions if s.get("fell")) + guard_falls +
             sum(s.get("falls", 0) for s in marathon))
    guard_torque = max((s.get("max_torque_ratio", 0.0) for s in guards), default=0.0)
    torque = max([s.get("max_torque_ratio", 0.0) for s in motions] + [guard_torque])
    attrs = {"refused": None, "falls": falls, "max_torque_ratio": torque,
             "guard_falls": guard_falls, "guard_max_torque_ratio": guard_torque,
             "speeds_m_s": speeds, "energies": energies,
             "min_speed_m_s": min(speeds), "nominal_forward_speed_m_s":
                 result["generated"].get("forward_speed_m_s"),
             "constraints": [0.0, float(falls), torque - torque_limit]}
    if marathon:
        m = marathon[0]
        attrs.update({"marathon_distance_m": m.get("distance_m"),
                      "marathon_time_s": m.get("time_s"), "marathon_falls": m.get("falls"),
                      "marathon_finished": m.get("finished")})
    return [sum(speeds) / len(speeds), sum(energies) / len(energies)], attrs


def library_target(args, out_dir):
    shipped_dir = os.path.join(common.data_dir(), "motions")
    shipped = os.path.join(shipped_dir, "hit2.yaml" if args.chained else "hit2_standing.yaml")
    target = args.library_out or (shipped if args.write_library
                                  else os.path.join(out_dir, "best.yaml"))
    in_shipped_dir = (os.path.realpath(os.path.dirname(os.path.abspath(target))) ==
                      os.path.realpath(shipped_dir))
    if in_shipped_dir and not args.write_library:
        raise common.BadInput(f"--library-out: {target} is a shipped library; add "
                              f"--write-library to replace it")
    return os.path.abspath(target)


def write_best_library(gait, robot, fixed, chained, best, target):
    """Generates the best trial's library again, here, at TARGET (stride-gait writes it
    through a temporary file)."""
    argv = generate_argv(gait, robot, fixed, best.params, chained) + ["--out", target]
    run = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
    if run.returncode != 0:
        raise common.BadInput(f"--library-out: {target}: stride-gait generate exited "
                              f"{run.returncode}: {run.stderr.decode().strip()}")


def main(argv):
    args = parse_args(argv)
    for flag, value, low in (("--trials", args.trials, 1), ("--repeat", args.repeat, 1),
                             ("--guard-repeat", args.guard_repeat, 1),
                             ("--workers", args.workers, 1)):
        if value is not None and value < low:
            raise common.BadInput(f"{flag}: must be >= {low}")
    if not args.torque_limit > 0:
        raise common.BadInput("--torque-limit: must be > 0")
    bin_dir = os.path.abspath(args.bin) if args.bin else common.default_bin_dir()
    sim, gait = common.binary(bin_dir, "stride-sim"), common.binary(bin_dir, "stride-gait")
    robot = common.input_file("--robot", args.robot or os.path.join(common.data_dir(), "robots",
                                                                    "hit2.urdf"))
    space_path = args.space or (DEFAULT_CHAINED_SPACE if args.chained else DEFAULT_SPACE)
    space, fixed = load_space(space_path, generator_ranges(gait))
    worlds = common.int_list("--worlds", args.worlds)
    guards = guard_names(args)
    out_dir = os.path.abspath(args.out)
    target = library_target(args, out_dir)
    os.makedirs(os.path.join(out_dir, "trials"), exist_ok=True)

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    settings = {"space": space, "fixed": fixed, "motion": args.motion, "worlds": worlds,
                "repeat": args.repeat, "marathon": args.marathon,
                "marathon_seconds": args.marathon_seconds, "torque_limit": args.torque_limit,
                "robot": robot}
    if args.chained:  # only then, so that the standing studies stored before it still resume
        settings["chained"] = True
    if guards:  # likewise: studies stored before the guards resume with --guards ''
        settings["guards"] = guards
        # likewise: studies stored before it walked the guards --repeat times, and resume with
        # --guard-repeat equal to their --repeat
        if args.guard_repeat != args.repeat:
            settings["guard_repeat"] = args.guard_repeat
    study, url = open_study(args, out_dir, settings)
    started = time.monotonic()
    done = finished_count(study)
    progress = dask_runner.Progress(args.trials, done=min(done, args.trials), desc="trials")
    try:
        with dask_runner.open_client(args.workers, args.scheduler) as client:
            runner = dask_runner.Runner(client, TOOL)
            width = dask_runner.slots(client)

            def fill():
                while (len(runner) < width and done + len(runner) < args.trials
                       and (args.timeout is None or time.monotonic() - started < args.timeout)):
                    trial = study.ask()
                    params = suggest(trial, space)
                    trial_dir = os.path.join(out_dir, "trials", f"{trial.number:05d}")
                    spec = {"generate": generate_argv(gait, robot, fixed, params, args.chained),
                            "measure": measure_runs(args, sim, worlds, trial_dir, guards),
                            "out_dir": trial_dir, "timeout_s": args.task_timeout}
                    runner.submit(jobs.tune_trial, spec, trial)

            fill()
            try:
                for trial, result in runner.results(progress.note):
                    if result["ok"]:
                        values, attrs = score(result, args.torque_limit)
                        for key, value in attrs.items():
                            trial.set_user_attr(key, value)
                        trial.set_user_attr("task_wall_s", result.get("wall_s"))
                        trial.set_user_attr("worker", result.get("worker"))
                        study.tell(trial, values)
                    else:
                        trial.set_user_attr("error", result["error"])
                        study.tell(trial, state=optuna.trial.TrialState.FAIL)
                    done += 1
                    progress.finished(result["ok"])
                    fill()
            except KeyboardInterrupt:
                runner.cancel()
                raise
    finally:
        progress.close()

    written = tune_report.write(study, out_dir, args.seed)
    best = tune_report.fastest_feasible(study)
    if best is not None:
        write_best_library(gait, robot, fixed, args.chained, best, target)
    complete = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    common.print_json({
        "study": args.study_name, "storage": url, "trials": len(study.trials),
        "complete": len(complete),
        "feasible": sum(1 for t in complete if tune_report.feasible(t)),
        "refused": sum(1 for t in complete if t.user_attrs.get("refused")),
        "failed": sum(1 for t in study.trials if t.state == optuna.trial.TrialState.FAIL
                      and not t.user_attrs.get("interrupted")),
        "wall_s": round(time.monotonic() - started, 1),
        "best": None if best is None else {
            "number": best.number, "params": best.params,
            **dict(zip(METRICS, best.values)),
            "falls": best.user_attrs.get("falls"),
            "max_torque_ratio": best.user_attrs.get("max_torque_ratio")},
        "library": target if best is not None else None, **written})
    if best is None:
        print(f"{TOOL}: no feasible trial yet: no library written", file=sys.stderr)
    return 0

