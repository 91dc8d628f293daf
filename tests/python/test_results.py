"""scripts/results.py keeps the sections other scripts write into docs/results.md."""

import os
import sys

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
