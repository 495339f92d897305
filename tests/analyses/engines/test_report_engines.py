"""``landscape report-engines``: two tiny studies (pybullet and MuJoCo) end to end, its plan, and its refusals."""

import hashlib
import json
import sys
from pathlib import Path

import pytest

from analyses.cli.main import main
from analyses.replication.collect import collect
from analyses.stats import compare_groups
from evolve.study_file import read_study
from tests.analyses.helpers import one_line_error, run

STUDY = """
[study]
name = "tiny-{engine}"
archive = "archive"
work = "work"
[protocol]
population = 6
generations = 1
[physics]
max_steps = 60
{physics}
[sets.1]
run_set = 1
seeds = "{first}"
[sets.2]
run_set = 2
seeds = "{second}"
"""


def _file(folder: Path, engine: str, first: str = "1-2", second: str = "11-12", name: str = "study.toml") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    physics = 'engine = "mujoco"' if engine == "mujoco" else ""
    (folder / name).write_text(STUDY.format(engine=engine, physics=physics, first=first, second=second))
    return folder / name


def _tree(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "dir"
            for p in sorted(folder.rglob("*"))}


def _refused(capsys, folder, *argv):
    before = _tree(folder)
    code, out, err = run(capsys, "report-engines", *argv)
    assert code != 0 and one_line_error(err) and out == "", err
    assert _tree(folder) == before
    return err


def test_the_plan_says_which_counts_are_bounds_and_which_estimates():
    from analyses.cli.report_engines import plan_lines
    from analyses.engines.study import PartPlan

    lines = plan_lines((PartPlan("knockouts", "mujoco", 10, 10, 1.0), PartPlan("bypass", "mujoco", 20, 20, 1.0),
                        PartPlan("chaos", "mujoco", 30, 60, 1.0)))
    assert [x.split(": ")[1].split(" evaluations")[0] for x in lines[:3]] == ["at most 10", "about 20", "30"]


def test_two_studies_on_one_engine_are_refused(tmp_path, capsys):
    a, b = _file(tmp_path / "a", "pybullet"), _file(tmp_path / "b", "pybullet", "21-22", "31-32")
    err = _refused(capsys, tmp_path, str(a), "--against", str(b))
    assert "both on pybullet" in err and "--against" in err


def test_flags_of_a_part_not_asked_for_are_refused(tmp_path, capsys):
    a, b = _file(tmp_path / "a", "pybullet"), _file(tmp_path / "b", "pybullet", "21-22", "31-32")
    for flag, part in (("--null-draws", "--knockouts"), ("--chaos-starts", "--chaos"), ("--neighbours", "--chaos")):
        err = _refused(capsys, tmp_path, str(a), "--against", str(b), flag, "3")
        assert f"pass {part} with it" in err
    for flag in ("--bypass-starts", "--bypass-measure-starts"):
        err = _refused(capsys, tmp_path, str(a), "--against", str(b), flag, "3")
        assert "pass --bypass-pairs N with it" in err
    err = _refused(capsys, tmp_path, str(a), "--against", str(b), "--null-journal", str(tmp_path / "j.jsonl"))
    assert "pass --knockouts with it" in err
    err = _refused(capsys, tmp_path, str(a), "--against", str(b), "--bypass-journal", str(tmp_path / "j.jsonl"))
    assert "pass --bypass-pairs N with it" in err


def test_a_bypass_journal_that_is_not_one_or_a_folder_is_refused(tmp_path, capsys):
    a, b = _file(tmp_path / "a", "pybullet"), _file(tmp_path / "b", "pybullet", "21-22", "31-32")
    other = tmp_path / "null.jsonl"
    other.write_text(json.dumps({"version": 1, "key": "k", "run": "r", "events": [], "evaluations": 0}) + "\n")
    err = _refused(capsys, tmp_path, str(a), "--against", str(b), "--bypass-pairs", "2", "--bypass-journal",
                   str(other))
    assert "not a test-bypass journal line" in err and "give another --bypass-journal" in err
    err = _refused(capsys, tmp_path, str(a), "--against", str(b), "--bypass-pairs", "2", "--bypass-journal",
                   str(tmp_path))
    assert "--bypass-journal" in err


@pytest.fixture
def mujoco_present():
    pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")


def test_studies_without_a_shared_run_set_or_without_archives_are_refused(tmp_path, capsys, mujoco_present):
    a = _file(tmp_path / "a", "pybullet")
    b = _file(tmp_path / "b", "mujoco", "21-22", "31-32")
    err = _refused(capsys, tmp_path, str(a), "--against", str(b))
    assert "no archived run" in err and f"landscape study run {a}" in err
    (tmp_path / "c").mkdir()
    only = tmp_path / "c/study.toml"
    only.write_text(b.read_text().split("[sets.1]")[0] + '[sets.4]\nrun_set = 4\nseeds = "41"\n')
    err = _refused(capsys, tmp_path, str(a), "--against", str(only))
    assert "no run set in common" in err


def test_studies_of_two_protocols_or_two_fitnesses_are_refused(tmp_path, capsys, mujoco_present):
    a = _file(tmp_path / "a", "pybullet")
    b = _file(tmp_path / "b", "mujoco", "21-22", "31-32")
    b.write_text(b.read_text().replace("population = 6", "population = 8"))
    err = _refused(capsys, tmp_path, str(a), "--against", str(b))
    assert "two protocols" in err and "population 6" in err and "population 8" in err
    b.write_text(b.read_text().replace("population = 8", "population = 6").replace("max_steps = 60", "max_steps = 70"))
    err = _refused(capsys, tmp_path, str(a), "--against", str(b))
    assert "max_steps 60 against 70" in err


def test_a_mujoco_study_without_mujoco_is_one_line(tmp_path, capsys, monkeypatch):
    a, b = _file(tmp_path / "a", "pybullet"), _file(tmp_path / "b", "mujoco", "21-22", "31-32")
    monkeypatch.setitem(sys.modules, "mujoco", None)  # as on a machine without the extra
    err = _refused(capsys, tmp_path, str(a), "--against", str(b))
    assert "pip install 'landscape[mujoco]'" in err


@pytest.fixture(scope="module")
def studies(tmp_path_factory):
    """Two tiny studies of run sets 1 and 2, 2 runs a set, one under each engine, evolved and archived."""
    pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")
    root = tmp_path_factory.mktemp("engines")
    files = _file(root / "pyb", "pybullet"), _file(root / "muj", "mujoco", "21-22", "31-32")
    for f in files:
        assert main(["study", "run", str(f), "--workers", "1"]) == 0
    return root, files


@pytest.mark.slow
def test_the_report_of_two_tiny_studies(studies, capsys):
    root, (pyb, muj) = studies
    out = root / "report"
    code, text, err = run(capsys, "report-engines", str(muj), "--against", str(pyb), "--out", str(out), "--chaos",
                          "--chaos-starts", "2", "--neighbours", "1", "--knockouts", "--null-draws", "2",
                          "--workers", "1")
    assert code == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["README.md", "final-bests.png", "summary.json"]
    summary = json.loads((out / "summary.json").read_text())
    h1 = summary["conclusions"][0]
    assert h1["name"] == "H1" and h1["final"] and h1["agreement"] in ("both", "neither", "one (mujoco)",
                                                                     "one (pybullet)")
    for reading, file in zip(h1["readings"], (muj, pyb), strict=True):
        runs = collect(read_study(file))
        t = compare_groups(runs.fitness("2"), runs.fitness("1"), names=("set 2", "set 1"))
        assert reading["estimate"] == pytest.approx(t.a12.estimate) and reading["p"] == pytest.approx(t.p)
        assert reading["verdict"] == ("shown" if t.rejected else "not shown")
        side = next(s for s in summary["sides"] if s["study"] == str(file))
        for label in ("1", "2"):
            assert side["walkers"][label]["runs"] == 2
            assert side["walkers"][label]["old_rule"] == sum(r.walker for r in runs.of(label))
        assert len(side["chaos"]["bests"]) == 4
    chaos = summary["conclusions"][2]
    assert chaos["name"] == "chaos" and all(r["holds"] is not None for r in chaos["readings"])
    knocked = summary["conclusions"][1]
    assert knocked["name"] == "knockouts" and all(  # one generation: too few body-editing improvements to test
        r["holds"] is not None or r["verdict"].startswith("not tested: fewer than 2 runs") for r in knocked["readings"])
    assert all(s["knockouts"] is not None for s in summary["sides"])  # the part ran on both engines
    assert [r["verdict"] for r in summary["conclusions"][3]["readings"]] == [
        "not tested: not asked for (--bypass-pairs)"] * 2
    readme = (out / "README.md").read_text()
    assert "| H1 |" in readme and "## Real walkers, old rule and slip rule" in readme and "final-bests.png" in readme
    assert "## Knockouts: the body's share" in readme and "## The chaos, engine beside engine" in readme
    assert text.splitlines()[0].startswith("mujoco: runs so far") and "H1:" in text


@pytest.mark.slow
def test_an_interim_study_gives_estimates_and_no_verdict_words(studies, capsys):
    root, (pyb, muj) = studies
    more = muj.parent / "more.toml"  # the same archives, one seed more planned in set 2: an interim look
    more.write_text(muj.read_text().replace('"31-32"', '"31-33"'))
    out = root / "interim"
    code, _, err = run(capsys, "report-engines", str(pyb), "--against", str(more), "--out", str(out),
                          "--workers", "1")
    assert code == 0, err
    h1 = json.loads((out / "summary.json").read_text())["conclusions"][0]
    assert not h1["final"] and h1["agreement"].startswith("interim")
    assert all(r["verdict"].startswith("interim") and r["estimate"] is not None for r in h1["readings"])
    row = next(line for line in (out / "README.md").read_text().splitlines() if line.startswith("| H1 |"))
    assert "shown" not in row and "both" not in row and "neither" not in row and "interim" in row


@pytest.mark.slow
def test_dry_run_prints_the_plan_and_writes_nothing(studies, capsys):
    root, (pyb, muj) = studies
    before = _tree(root)
    code, text, err = run(capsys, "report-engines", str(pyb), "--against", str(muj), "--dry-run", "--knockouts",
                          "--chaos", "--workers", "1")
    assert code == 0 and text == ""
    lines = err.splitlines()
    assert all(line.startswith("landscape report-engines: plan: ") for line in lines)
    assert sum("chaos, " in line for line in lines) == 2 and sum("knockouts, " in line for line in lines) == 2
    assert "4 final bests, 17 genomes each at 1 start and at 5" in err  # 8 neighbours of each kind, K 5
    assert _tree(root) == before


@pytest.mark.slow
def test_a_rerun_with_the_cache_simulates_nothing_and_gives_the_same_report(studies, capsys):
    root, (pyb, muj) = studies
    argv = ["report-engines", str(muj), "--against", str(pyb), "--chaos", "--chaos-starts", "2", "--neighbours", "1",
            "--workers", "1", "--cache", str(root / "cache.db")]
    summaries = []
    for out in ("first", "second"):
        code, _, err = run(capsys, *argv, "--out", str(root / out))
        assert code == 0, err
        summaries.append(json.loads((root / out / "summary.json").read_text()))
    first, second = ([s["chaos"]["simulated"] for s in x["sides"]] for x in summaries)
    assert min(first) > 0 and second == [0, 0]
    assert summaries[0]["conclusions"] == summaries[1]["conclusions"]



def test_the_bypass_journal_is_handed_to_each_engines_bypass_test(tmp_path, monkeypatch):
    import analyses.engines.parts as parts
    from analyses.bypass.journal import Journal

    seen = []

    class Done:
        verdicts = ("verdict",)

    monkeypatch.setattr(parts, "run_bypass_test",
                        lambda plan, where, cache, journal, figures, progress: seen.append((journal, figures)) or Done)
    journal = Journal(tmp_path / "bypass.jsonl")
    assert parts.bypass_verdict("plan", ":memory:", None, journal) == "verdict"
    assert parts.bypass_verdict("plan", ":memory:", None) == "verdict"
    assert seen == [(journal, False), (None, False)]  # the report draws no pair: lines without figures serve


def test_the_null_journal_is_handed_to_each_engines_matched_null(tmp_path, monkeypatch):
    import analyses.engines.parts as parts
    from analyses.knockout.null_journal import NullJournal

    seen = []
    monkeypatch.setattr(parts, "restrict", lambda runs, labels: runs)
    monkeypatch.setattr(parts, "has_body", lambda runs, label: True)
    monkeypatch.setattr(parts, "knockout_runs", lambda runs, evaluator_for: "knocked")
    monkeypatch.setattr(parts, "knockout_null", lambda runs, knocked, ev, null, journal, progress: seen.append(journal))
    for journal in (None, tmp_path / "null.jsonl"):
        parts.knockouts("runs", ["2"], None, ":memory:", None, journal)
    assert seen[0] is None and isinstance(seen[1], NullJournal) and seen[1].path == tmp_path / "null.jsonl"
