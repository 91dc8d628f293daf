"""scripts/results.py keeps the sections other scripts write into docs/results.md."""

import os
import sys

import pytest

from conftest import REPO

sys.path.insert(0, os.path.join(REPO, "scripts"))
import results  # noqa: E402


def test_a_rerun_replaces_its_own_sections_and_keeps_the_others(tmp_path):
    old = tmp_path / "results.md"
    old.write_text("# Results\n\nold intro\n\n"
                   "## motions: every library motion, 10 repeats, in every world\n\nold motions\n\n"
                   "## ARM cost\n\narm table\n\n"
                   "## motions in two engines: ODE and MuJoCo\n\nengines table\n")
    new = ("# Results\n\nnew intro\n\n"
           "## motions: every library motion, 20 repeats, in every world\n\nnew motions\n")
    doc = results.with_other_sections(new, str(old))
    headings = [line for line in doc.splitlines() if line.startswith("## ")]
    assert headings == ["## motions: every library motion, 20 repeats, in every world",
                        "## ARM cost", "## motions in two engines: ODE and MuJoCo"]
    assert "old motions" not in doc and "arm table" in doc and "engines table" in doc


def test_a_first_run_writes_only_its_own_sections(tmp_path):
    doc = results.with_other_sections("# Results\n\n## circle\n\nrows\n",
                                      str(tmp_path / "absent.md"))
    assert doc == "# Results\n\n## circle\n\nrows\n"


OLD_DOC = ("# Results\n\nWritten by `scripts/results.py --repeat 20` (stride revision `abc1234`); "
           "do not edit by hand.\n\n"
           "## motions: every library motion, 20 repeats, in every world\n\nEach cell\n\n"
           "| table |\n\n## marathon runs\n\nold runs\n")


def test_skipped_motions_keep_their_section_naming_what_measured_it(tmp_path):
    old = tmp_path / "results.md"
    old.write_text(OLD_DOC)
    section = results.kept_motions_section(str(old))
    assert section.splitlines() == [
        "## motions: every library motion, 20 repeats, in every world", "",
        "Measured by `scripts/results.py --repeat 20` at stride revision `abc1234`.", "",
        "Each cell", "", "| table |"]
    # Kept again under a newer header, the section still names the run that measured it.
    old.write_text("# Results\n\nWritten by `scripts/results.py --skip-motions` (stride "
                   "revision `def5678`)\n\n" + section + "\n\n## marathon runs\n\nnew runs\n")
    assert results.kept_motions_section(str(old)) == section


def test_skipping_motions_without_a_motions_section_says_so(tmp_path):
    old = tmp_path / "results.md"
    old.write_text("# Results\n\n## marathon runs\n\nruns\n")
    with pytest.raises(SystemExit, match="has no motions section to keep"):
        results.kept_motions_section(str(old))
    with pytest.raises(SystemExit, match="absent.md"):
        results.kept_motions_section(str(tmp_path / "absent.md"))


def motion(dx, dy, dtheta_deg):
    return {"dx": dx, "dy": dy, "dtheta_deg": dtheta_deg}


def test_a_veer_is_judged_by_its_step_not_by_its_small_sideways_part():
    recorded = motion(0.861, 0.0545, 8.1)
    drifted = motion(0.861, 0.060, 8.1)  # dy 10 % off, the step 0.6 % off
    assert results.displacement_error(drifted, recorded) < 0.01
    assert results.component_error(drifted, recorded) > 0.10


def test_a_short_step_or_a_short_turn_misses():
    assert results.displacement_error(motion(0.35, 0.0, 0.0), motion(0.392, 0.0, 0.0)) > 0.10
    turn = motion(0.003, 0.002, 19.6)
    assert results.displacement_error(motion(0.0, 0.0, 17.0), turn) > 0.10
    # A spot turn's step is below the size that matters: only its turn counts.
    assert results.displacement_error(motion(0.009, -0.005, 19.5), turn) < 0.01


def test_skip_motions_runs_only_the_marathons_and_keeps_the_motions(fakes, tmp_path,
                                                                     monkeypatch):
    out = tmp_path / "results.md"
    out.write_text(OLD_DOC)
    monkeypatch.setattr(sys, "argv", ["results.py", "--sim", os.path.join(fakes.dir, "stride-sim"),
                                      "--out", str(out), "--worlds", "2", "--jobs", "4",
                                      "--library", "absent.yaml", "--skip-motions"])
    assert results.main() == 0
    assert {call["argv"][0] for call in fakes.logged()} == {"marathon"}
    doc = out.read_text()
    headings = [line for line in doc.splitlines() if line.startswith("## ")]
    assert headings == ["## motions: every library motion, 20 repeats, in every world",
                        "## marathon runs", "## circle: the paper's 6.2 m circle",
                        "## circle in the randomised worlds",
                        "## hurocup: one lap of the marathon course"]
    assert "Measured by `scripts/results.py --repeat 20` at stride revision `abc1234`." in doc
    assert "| table |" in doc and "old runs" not in doc
    # The fake finishes even physics seeds only: the laps (2, 1), not (1, 0) or (3, 2).
    assert "Finished 1 of 3; mean time of the finished runs: 42.0 s." in doc


def circle_run(finished, time_s, deviation_m, friction):
    return {"finished": finished, "time_s": time_s, "max_deviation_m": deviation_m, "falls": 0,
            "world": {"friction": friction, "index": 1}}


def test_a_randomised_world_row_counts_its_lights_and_times_only_the_finished():
    runs = {(1, light): circle_run(light != 4, 40.0 + light, 0.1 + 0.01 * light, 0.71)
            for light in results.LIGHT_SEEDS}
    runs[(1, 4)]["time_s"] = 300.0  # unfinished: at the time limit
    table = results.randomised_circle_table(runs, 1)
    row = table.splitlines()[2]
    assert row.startswith("| 1 | 9 of 10 | 45.0 | 40.0-49.0 | 0.145 | 0.190 | 0 | friction 0.71")
    assert table.endswith("Finished 9 of 10; the times are over the finished runs.")
