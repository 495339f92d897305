import json
from pathlib import Path

from analyses.html.document import Code, Figure, Prose, Table
from analyses.html.markdown import read_markdown
from analyses.html.provenance import provenance
from tests.analyses.html.helpers import README, SUMMARY

REPORTS = Path(__file__).resolve().parents[3] / "reports"


def _facts(summary, readme=README):
    md = read_markdown(readme, lambda src: Figure(src, src, None)) if readme is not None else None
    return {f.name: f for f in provenance(summary, md, None)}


def test_what_the_summary_and_readme_hold_is_present_and_the_rest_absent_with_a_reason():
    facts = _facts(SUMMARY)
    present = {n for n, f in facts.items() if f.present}
    assert present == {"Commands", "Stores", "Physics", "Seeds", "Settings and budgets", "Cost"}
    assert all(f.note for f in facts.values() if not f.present)
    assert isinstance(facts["Commands"].blocks[0], Code)
    seeds = facts["Seeds"].blocks[0]
    assert seeds.rows == (("settings", "", "7"),)  # where the seed is: the key that holds it
    settings = dict(facts["Settings and budgets"].blocks[0].rows)
    assert settings["walks"] == "4" and settings["budget"] == "200"


def test_nothing_at_all_leaves_every_fact_absent():
    facts = _facts(None, readme=None)
    assert not any(f.present for f in facts.values())
    assert facts["Summary JSON"].note == "the folder holds no summary.json"


def test_a_committed_walking_study_gives_its_biped_physics_ga_and_seeds():
    summary = json.loads((REPORTS / "earlier-physics" / "walking-converged-servos" / "summary.json").read_text())
    facts = _facts(summary, (REPORTS / "earlier-physics" / "walking-converged-servos" / "README.md").read_text())
    physics = facts["Physics"].blocks
    assert isinstance(physics[0], Prose) and "100 solver iterations" in physics[0].text
    assert isinstance(physics[1], Table) and ("solver_iterations", "100") in physics[1].rows
    assert "population 300" in facts["GA"].blocks[0].text
    seeds = facts["Seeds"].blocks[0].rows
    assert [r[2] for r in seeds] == ["51", "51"] and "store scratch/solver100/set1.db" in seeds[0][1]
    assert not facts["Package versions"].present


def test_a_seed_in_a_list_is_where_its_item_names_itself():
    summary = {"store_runs": [{"store": "a.db", "runs": [{"run": 0, "seed": 5}, {"run": 1, "seed": 6}]}],
               "walks": [{"seed": 9}]}
    rows = _facts(summary, readme=None)["Seeds"].blocks[0].rows
    assert rows == (("store_runs a.db / runs run 0", "run 0", "5"), ("store_runs a.db / runs run 1", "run 1", "6"),
                    ("walks #1", "", "9"))
