"""stride-sweep on a 2-worker LocalCluster on loopback: the table, the summary, retries,
failures reported, an interrupted sweep keeping what it had, a rerun skipping finished runs."""

import csv
import json
import os
import signal
import socket
import subprocess

from conftest import REPO, last_json, run_in_process, run_tool, tool, wait_for
from stride_tools import sweep


def rows(out):
    with open(os.path.join(out, "results.jsonl")) as f:
        return [json.loads(line) for line in f]


def test_four_runs_table_summary_and_rerun(fakes, tmp_path):
    out = str(tmp_path / "sweep")
    args = ["marathon", "--tracks", "circle", "--seeds", "1-2", "--light-seeds", "0-1",
            "--workers", "2", "--bin", fakes.dir, "--out", out, "--", "--perception-ms", "80"]
    run = run_tool("stride-sweep", *args)
    assert run.returncode == 0, run.stderr
    report = last_json(run.stdout)
    assert (report["runs"], report["ran"], report["failed"]) == (4, 4, 0)
    got = rows(out)
    assert sorted((r["seed"], r["light_seed"]) for r in got) == [(1, 0), (1, 1), (2, 0), (2, 1)]
    for r in got:  # the inputs, the task, and every field of the summary
        assert r["status"] == "ok" and r["attempts"] == 1 and r["track"] == "circle"
        assert r["world"] == {"index": 0, "friction": 0.9} and "max_deviation_m" in r
        assert r["args"] == "--perception-ms 80"
        assert os.path.exists(os.path.join(r["out_dir"], "summary.json"))
    assert all("--perception-ms" in c["argv"] for c in fakes.logged())
    with open(os.path.join(out, "results.csv")) as f:
        table = list(csv.DictReader(f))
    assert len(table) == 4 and "world.friction" in table[0] and table[0]["track"] == "circle"
    summary = open(os.path.join(out, "summary.md")).read()
    assert "| circle --perception-ms 80 | 4 | 0 | 2 of 4 (50 %) |" in summary
    assert os.path.getsize(os.path.join(out, "summary.png")) > 1000

    again = run_tool("stride-sweep", *args)
    assert again.returncode == 0, again.stderr
    assert (last_json(again.stdout)["skipped"], last_json(again.stdout)["ran"]) == (4, 0)
    assert len(fakes.logged()) == 4


def test_paired_seeds_run_the_kth_physics_seed_with_the_kth_light_seed(fakes, tmp_path):
    out = str(tmp_path / "sweep")
    run = run_tool("stride-sweep", "marathon", "--tracks", "circle", "--seeds", "1-3",
                   "--light-seeds", "0,5,2", "--paired", "--workers", "2", "--bin", fakes.dir,
                   "--out", out)
    assert run.returncode == 0, run.stderr
    assert sorted((r["seed"], r["light_seed"]) for r in rows(out)) == [(1, 0), (2, 5), (3, 2)]
    argv = [c["argv"] for c in fakes.logged()]
    assert sorted((a[a.index("--seed") + 1], a[a.index("--light-seed") + 1]) for a in argv) == [
        ("1", "0"), ("2", "5"), ("3", "2")]


def test_failed_and_killed_runs_are_retried_once_and_reported(fakes, tmp_path):
    out = str(tmp_path / "sweep")
    run = run_tool("stride-sweep", "marathon", "--tracks", "circle,bad,kill,flaky",
                   "--workers", "2", "--bin", fakes.dir, "--out", out)
    assert run.returncode == 1
    by_track = {r["track"]: r for r in rows(out)}
    assert by_track["circle"]["status"] == "ok"
    assert by_track["flaky"]["status"] == "ok" and by_track["flaky"]["attempts"] == 2
    bad, kill = by_track["bad"], by_track["kill"]
    assert bad["status"] == "failed" and bad["attempts"] == 2
    assert "neither a built-in track" in bad["error"]
    assert kill["status"] == "failed" and "SIGKILL" in kill["error"]
    tracks = [c["argv"][c["argv"].index("--track") + 1] for c in fakes.logged()]
    assert sorted(tracks) == ["bad", "bad", "circle", "flaky", "flaky", "kill", "kill"]
    assert "bad" in run.stderr and "retrying" in run.stderr
    assert "2 of 4 runs failed twice" in run.stderr
    assert "## Failed runs" in open(os.path.join(out, "summary.md")).read()


def test_interrupted_sweep_keeps_its_results(fakes, tmp_path):
    out = str(tmp_path / "sweep")
    args = ["marathon", "--tracks", "circle,slow", "--seeds", "1-2", "--workers", "2",
            "--bin", fakes.dir, "--out", out]
    proc = subprocess.Popen([tool("stride-sweep"), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        wait_for(lambda: os.path.exists(os.path.join(out, "results.jsonl"))
                 and len(rows(out)) == 2
                 and sum("slow" in c["argv"] for c in fakes.logged()) == 2, 120,
                 "the quick runs and both slow ones")
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    assert "interrupted" in stderr
    assert sorted(r["track"] for r in rows(out)) == ["circle", "circle"]
    slow_pids = [c["pid"] for c in fakes.logged() if "slow" in c["argv"]]

    def gone(pid):
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        return False

    wait_for(lambda: all(gone(pid) for pid in slow_pids), 30, "the slow runs to be killed")
    rerun = run_tool("stride-sweep", *args[:2], "circle", *args[3:])
    assert rerun.returncode == 0, rerun.stderr
    assert (last_json(rerun.stdout)["skipped"], last_json(rerun.stdout)["ran"]) == (2, 0)


def test_bad_input_is_one_line(fakes, tmp_path, capsys):
    for args, message in (
            (["marathon", "--seeds", "3-1", "--bin", fakes.dir], "--seeds: '3-1'"),
            (["marathon", "--seeds", "1-3", "--light-seeds", "0-1", "--paired", "--bin",
              fakes.dir], "--paired: 3 seeds but 2 light seeds"),
            (["marathon", "--params", str(tmp_path / "none.yaml"), "--bin", fakes.dir],
             "none.yaml: not a file"),
            (["motion", "--bin", str(tmp_path)], "--bin:")):
        status, _, err = run_in_process(capsys, sweep, *args, "--out", str(tmp_path / "x"))
        assert status == 1 and err.count("\n") == 1 and message in err, err


def test_versions():
    version = os.environ.get("STRIDE_VERSION")
    for name in ("stride-sweep", "stride-tune"):
        run = run_tool(name, "--version")
        assert run.returncode == 0
        if version:
            assert run.stdout == f"{name} {version}\n"


def test_real_stride_sim_motion_sweep(tmp_path):
    """Four step_forward runs (the standing library's shortest walk) of the real stride-sim in
    four worlds on two workers."""
    bin_dir = os.environ.get("STRIDE_BIN")
    assert bin_dir, "STRIDE_BIN (the build's bin/) is set by ctest"
    out = str(tmp_path / "real")
    standing = os.path.join(REPO, "data", "motions", "hit2_standing.yaml")
    run = run_tool("stride-sweep", "motion", "--names", "step_forward", "--randomize", "0-3",
                   "--libraries", standing, "--workers", "2", "--bin", bin_dir, "--out", out,
                   timeout=280)
    assert run.returncode == 0, run.stderr
    got = rows(out)
    assert sorted(r["randomize"] for r in got) == [0, 1, 2, 3]
    for r in got:
        assert r["status"] == "ok" and r["name"] == "step_forward"
        assert r["world"]["index"] == r["randomize"] and r["completed"] == 1
        assert r["dx"] > 0.02 and not r["fell"]


def test_sweep_on_a_running_scheduler(fakes, tmp_path):
    """`dask scheduler` and `dask worker` as a lab starts them, on loopback; the workers know
    nothing of stride_tools."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ, PYTHONPATH="")
    scheduler = subprocess.Popen(["dask", "scheduler", "--host", "127.0.0.1", "--port",
                                  str(port), "--no-dashboard"], env=env, cwd=str(tmp_path),
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = subprocess.Popen(["dask", "worker", address, "--nworkers", "2", "--nthreads", "1",
                               "--no-dashboard"], env=env, cwd=str(tmp_path),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        out = str(tmp_path / "sweep")
        run = run_tool("stride-sweep", "marathon", "--seeds", "1-4", "--scheduler", address,
                       "--bin", fakes.dir, "--out", out)
        assert run.returncode == 0, run.stderr
        assert sorted(r["seed"] for r in rows(out)) == [1, 2, 3, 4]
        assert all(r["status"] == "ok" for r in rows(out))
    finally:
        for proc in (worker, scheduler):
            proc.terminate()
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
