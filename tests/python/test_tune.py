"""stride-tune with the fake binaries: a study of 3 trials on a tiny space, resuming after an
interruption, the shipped library protected, a bad space refused, a study of chained libraries."""

import csv
import os
import signal
import subprocess

import optuna
import pytest

from conftest import REPO, last_json, run_in_process, run_tool, tool, wait_for
from stride_tools import common, tune

SPACE = """\
parameters:
  step-length: {low: 0.05, high: 0.09}
  step-time: {low: 0.3, high: 0.5}
fixed:
  forward-steps: 6
"""


def space_file(tmp_path, text=SPACE):
    path = tmp_path / "space.yaml"
    path.write_text(text)
    return str(path)


def study_args(fakes, tmp_path, trials, workers):
    return ["--space", space_file(tmp_path), "--trials", str(trials), "--worlds", "1-2",
            "--seed", "3", "--workers", str(workers), "--bin", fakes.dir,
            "--out", str(tmp_path / "tune"), "--robot", os.path.join(REPO, "data", "robots",
                                                                    "hit2.urdf")]


def test_three_trials(fakes, tmp_path):
    run = run_tool("stride-tune", *study_args(fakes, tmp_path, 3, 2), "--marathon", "circle",
                   "--marathon-seconds", "5")
    assert run.returncode == 0, run.stderr
    report = last_json(run.stdout)
    assert report["complete"] == 3 and report["failed"] == 0
    out = tmp_path / "tune"
    with open(out / "trials.csv") as f:
        table = list(csv.DictReader(f))
    assert len(table) == 3 and {"speed_m_s", "energy", "params_step-length",
                                "user_attrs_falls", "feasible"} <= set(table[0])
    for name in ("history.png", "pareto.png"):
        assert os.path.getsize(out / name) > 1000
    generated = [c for c in fakes.logged() if c["argv"][0] == "generate"]
    named = [c["argv"][c["argv"].index("--name") + 1] for c in fakes.logged()
             if c["argv"][0] == "motion"]
    motions = [n for n in named if n == "forward"]
    assert len(motions) == 2 * (len(generated) - (report["best"] is not None)) - \
        2 * report["refused"]
    # The standing library's turns are measured in each world beside the walk (the guards).
    assert named.count("turn_left") == named.count("turn_right") == len(motions)
    assert all("--forward-steps" in c["argv"] for c in generated)
    marathons = [c["argv"] for c in fakes.logged() if c["argv"][0] == "marathon"]
    assert len(marathons) == len(motions) // 2
    assert all(a[a.index("--max-seconds") + 1] == "5.0" for a in marathons)
    measured = [r for r in table if not r["user_attrs_refused"]]
    assert all(r["user_attrs_marathon_distance_m"] == "10.0" for r in measured)
    if report["best"]:  # the fastest feasible trial's library, generated again
        best = report["best"]
        assert os.path.exists(report["library"]) and report["library"].endswith("best.yaml")
        assert best["falls"] == 0 and best["max_torque_ratio"] <= 0.9
        assert round(best["speed_m_s"], 4) == max(p["speed_m_s"] for p in report["pareto_front"])


def test_resume_after_interruption(slow_fakes, tmp_path):
    args = study_args(slow_fakes, tmp_path, 3, 1)
    proc = subprocess.Popen([tool("stride-tune"), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        wait_for(lambda: sum(c["argv"][0] == "generate" for c in slow_fakes.logged()) >= 2,
                 120, "the second trial to start")
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    storage = "sqlite:///" + str(tmp_path / "tune" / "study.db")
    study = optuna.load_study(study_name="gait", storage=storage)
    states = [t.state for t in study.trials]
    assert states.count(optuna.trial.TrialState.RUNNING) == 1
    cut = next(t for t in study.trials if t.state == optuna.trial.TrialState.RUNNING)

    run = run_tool("stride-tune", *args)
    assert run.returncode == 0, run.stderr
    study = optuna.load_study(study_name="gait", storage=storage)
    interrupted = study.trials[cut.number]
    assert interrupted.state == optuna.trial.TrialState.FAIL
    assert interrupted.user_attrs["interrupted"]
    again = [t for t in study.trials if t.user_attrs.get("requeued_from") == cut.number]
    assert len(again) == 1 and again[0].params == cut.params
    assert again[0].state == optuna.trial.TrialState.COMPLETE
    assert last_json(run.stdout)["complete"] == 3

    changed = run_tool("stride-tune", *args, "--worlds", "1")
    assert changed.returncode == 1 and "other settings (worlds)" in changed.stderr


def test_shipped_library_needs_write_library(fakes, tmp_path, capsys):
    for name in ("hit2.yaml", "hit2_standing.yaml"):
        shipped = os.path.join(REPO, "data", "motions", name)
        status, _, err = run_in_process(capsys, tune, *study_args(fakes, tmp_path, 1, 1),
                                        "--library-out", shipped)
        assert status == 1 and "--write-library" in err, name
        assert not fakes.logged()


def test_bad_space_is_one_line(fakes, tmp_path, capsys):
    for text, message in (
            ("parameters:\n  step-length: {low: 0.05, high: 0.2}\n",
             "parameters.step-length: [0.05, 0.2] must be an interval inside stride-gait's "
             "[0.001, 0.12]"),
            ("parameters:\n  wings: {low: 1, high: 2}\n",
             "parameters.wings: not a numeric flag of stride-gait generate"),
            ("parameters: [1\n", "not valid YAML")):
        path = space_file(tmp_path, text)
        status, _, err = run_in_process(capsys, tune, "--space", path, "--bin", fakes.dir,
                                        "--out", str(tmp_path / "t"))
        assert status == 1 and err.count("\n") == 1 and message in err and path in err, err


def test_chained_study(fakes, tmp_path):
    args = study_args(fakes, tmp_path, 2, 1)
    run = run_tool("stride-tune", *args, "--chained", "--repeat", "2")
    assert run.returncode == 0, run.stderr
    report = last_json(run.stdout)
    assert report["complete"] == 2
    generated = [c["argv"] for c in fakes.logged() if c["argv"][0] == "generate"]
    assert generated and all("--chained" in a and "--forward-steps" in a for a in generated)
    motions = [c["argv"] for c in fakes.logged() if c["argv"][0] == "motion"]
    named = [a[a.index("--name") + 1] for a in motions]
    assert set(named) == {"forward", "turn_left_walk", "turn_right_walk", "walk_start"}
    assert named.count("forward") == named.count("turn_left_walk")
    # The walk repeats --repeat times, each guard --guard-repeat's default 5.
    repeats = {(n, a[a.index("--repeat") + 1]) for n, a in zip(named, motions)}
    assert repeats == {("forward", "2"), ("turn_left_walk", "5"), ("turn_right_walk", "5"),
                       ("walk_start", "5")}
    standing = run_tool("stride-tune", *args, "--repeat", "2")
    assert standing.returncode == 1 and "other settings (chained, guards)" in standing.stderr
    shorter = run_tool("stride-tune", *args, "--chained", "--repeat", "2", "--guard-repeat", "2")
    assert shorter.returncode == 1 and "other settings (guard_repeat)" in shorter.stderr


def test_a_study_whose_guards_walk_as_often_as_the_motion_resumes(fakes, tmp_path):
    args = study_args(fakes, tmp_path, 1, 1)
    first = run_tool("stride-tune", *args, "--guard-repeat", "1")
    assert first.returncode == 0, first.stderr
    storage = "sqlite:///" + str(tmp_path / "tune" / "study.db")
    settings = optuna.load_study(study_name="gait", storage=storage).user_attrs["settings"]
    assert "guard_repeat" not in settings and settings["repeat"] == 1
    again = run_tool("stride-tune", *study_args(fakes, tmp_path, 2, 1), "--guard-repeat", "1")
    assert again.returncode == 0, again.stderr
    assert last_json(again.stdout)["complete"] == 2


def test_a_guard_constrains_but_does_not_score():
    def measured(label, dx, fell, torque):
        return {"label": label, "summary": {"dx": dx, "duration_s": 4.0, "energy": 6.0,
                                            "fell": fell, "max_torque_ratio": torque}}
    result = {"generated": {"forward_speed_m_s": 0.2},
              "measured": [measured("motion-w1", 0.8, False, 0.5),
                           measured("guard-turn_left_walk-w1", 0.1, True, 0.95)]}
    values, attrs = tune.score(result, 0.9)
    assert values == [0.2, 6.0]  # the walk's speed and energy alone
    assert (attrs["falls"], attrs["guard_falls"]) == (1, 1)
    assert attrs["constraints"][1] == 1.0 and attrs["constraints"][2] > 0.0


def test_guards_default_to_the_librarys_turns_and_can_be_none():
    args = tune.parse_args(["--chained"])
    assert tune.guard_names(args) == ["turn_left_walk", "turn_right_walk", "walk_start"]
    assert tune.guard_names(tune.parse_args([])) == ["turn_left", "turn_right"]
    assert tune.guard_names(tune.parse_args(["--guards", ""])) == []
    assert tune.guard_names(tune.parse_args(["--guards", "left, right"])) == ["left", "right"]
    with pytest.raises(common.BadInput, match="'forward' is the measured --motion"):
        tune.guard_names(tune.parse_args(["--guards", "turn_left,forward"]))


def test_library_target_follows_the_kind(tmp_path):
    shipped = os.path.join(REPO, "data", "motions")
    for flags, name in ((["--chained", "--write-library"], os.path.join(shipped, "hit2.yaml")),
                        (["--write-library"], os.path.join(shipped, "hit2_standing.yaml")),
                        (["--chained"], str(tmp_path / "best.yaml"))):
        target = tune.library_target(tune.parse_args(flags), str(tmp_path))
        assert os.path.realpath(target) == os.path.realpath(name), flags


def test_shipped_spaces_load():
    ranges = {}
    for path in (tune.DEFAULT_SPACE, tune.DEFAULT_CHAINED_SPACE):
        with open(path) as f:
            flags = [line.split(":")[0].strip() for line in f if line.startswith("  ")]
        ranges.update({flag: ("float", 0.0, 10.0) for flag in flags})
    standing, _ = tune.load_space(tune.DEFAULT_SPACE, ranges)
    chained, fixed = tune.load_space(tune.DEFAULT_CHAINED_SPACE, ranges)
    assert set(standing) <= set(chained) and fixed["curve-radius"] == 0.8
