"""``--json`` on evolve, backup and study status: what the text says, as data, on stdout alone."""

import json

from evolve.lineage import Lineage
from tests.analyses.helpers import run
from tests.evolve.helpers import tiny_study


def test_evolve_backup_and_runs_say_the_same_runs_in_json(capsys, tmp_path):
    store, copy = tmp_path / "s.db", tmp_path / "c.db"
    code, out, _ = run(capsys, "evolve", "--problem", "bypass", "--population", "10", "--generations", "2",
                       "--workers", "1", "--db", str(store), "--json")
    assert code == 0
    evolved = json.loads(out)
    assert [r["generations_completed"] for r in evolved] == [2] and evolved[0]["status"] == "completed"
    assert "best_steps" not in evolved[0] and "best_halt" not in evolved[0]  # not the biped's columns
    code, out, _ = run(capsys, "runs", str(store), "--json")
    assert code == 0 and json.loads(out) == evolved
    code, out, _ = run(capsys, "evolve", "--resume", "--db", str(store), "--json")
    assert code == 0 and json.loads(out) == []  # nothing to resume: no run evolved
    code, out, _ = run(capsys, "backup", str(store), str(copy), "--json")
    with Lineage(store) as lin:
        individuals = len(lin.individuals())
    assert code == 0 and json.loads(out) == {"source": str(store), "copy": str(copy), "runs": 1,
                                             "individuals": individuals, "generations_completed": [2]}




def test_study_status_in_json_counts_what_the_text_counts(capsys, tmp_path):
    f = tmp_path / "s.toml"
    f.write_text(tiny_study("[1, 2]"))
    code, out, _ = run(capsys, "study", "status", str(f), "--json")
    assert code == 0
    before = json.loads(out)
    assert before["planned_runs"] == 2 and before["sets"] == [{"label": "a", "planned": 2, "archived": 0,
                                                                "in_progress": []}]
    assert run(capsys, "study", "run", str(f), "--workers", "1", "--max-runs", "1")[0] == 0
    code, out, _ = run(capsys, "study", "status", str(f), "--json")
    after = json.loads(out)
    assert code == 0 and after["sets"][0]["archived"] == 1 and after["generations_left"] < before["generations_left"]
    text = run(capsys, "study", "status", str(f))[1]
    assert f"{after['generations_left']:,} generations left" in text
