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
