"""What a page states: no physics for a study of no simulation, a shared command once, figures full size on a click."""

import json

from tests.analyses.helpers import run


def test_a_study_of_a_function_problem_has_no_physics_line(capsys, tmp_path):
    store, folder, page = tmp_path / "s.db", tmp_path / "stn", tmp_path / "p.html"
    assert run(capsys, "evolve", "--problem", "bypass", "--runs", "2", "--population", "12", "--generations", "3",
               "--workers", "1", "--db", str(store))[0] == 0
    assert run(capsys, "stn", str(store), "--out", str(folder))[0] == 0
    runs = json.loads((folder / "summary.json").read_text())["store_runs"][0]["runs"]
    assert [r["simulated"] for r in runs] == [False, False]  # recorded with the study, from each run's problem
    assert run(capsys, "report", str(folder), "--out", str(page))[0] == 0
    html = page.read_text()
    assert "Physics:</strong> not stated" not in html and "none: no run of the study's stores is a simulation" in html


def test_the_page_names_a_command_once_and_opens_figures_full_size(capsys, tmp_path):
    store, folder, page = tmp_path / "s.db", tmp_path / "stn", tmp_path / "p.html"
    assert run(capsys, "evolve", "--problem", "bypass", "--runs", "2", "--population", "12", "--generations", "3",
               "--workers", "1", "--db", str(store))[0] == 0
    assert run(capsys, "stn", str(store), "--out", str(folder))[0] == 0
    command = json.loads((folder / "summary.json").read_text())["command"]
    (folder / "README.md").write_text(f"# STN\n\n```sh\n{command}\n```\n")  # the README shows the same command
    assert run(capsys, "report", str(folder), "--out", str(page))[0] == 0
    html = page.read_text()
    assert html.count(f">{command}<") == 2  # the README's block, and the provenance's once (not twice)
    assert 'figure img.full { max-width: none' in html and 'classList.toggle("full")' in html
