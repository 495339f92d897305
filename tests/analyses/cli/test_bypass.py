"""``landscape bypass`` end to end on stores of synthetic problems, and its bad input."""

import contextlib
import json
import sqlite3

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("bypass") / "b.db"
    assert main(["evolve", "--problem", "bypass", "--runs", "3", "--population", "10", "--generations", "3",
                 "--db", str(path)]) == 0
    return path


def test_final_bests_and_pairs(capsys, store, tmp_path):
    code, out, _ = run(capsys, "bypass", str(store), "--final-bests", "--pair", "0,5", "--replicates", "2",
                       "--budget", "300", "--out", str(tmp_path / "rep"), "--json")
    data = json.loads(out)
    assert code == 0 and len(data["pairs"]) == 1 + 3 and data["test"]["pairs"] == 4
    verdicts = {"bypass", "no bypass (control path high)", "no bypass (barrier in both)"}
    assert all(p["verdict"] in verdicts and len(p["frozen"]) == 2 for p in data["pairs"])
    assert data["evaluations"] == sum(p["evaluations"] for p in data["pairs"]) > 0
    assert not data["pairs"][0]["aligned"]  # not a biped: nothing to relabel
    assert len(list((tmp_path / "rep").glob("pair-*.png"))) == 4
    assert json.loads((tmp_path / "rep" / "summary.json").read_text())["test"] == data["test"]
    code, out, _ = run(capsys, "bypass", str(store), "--pair", "0,5", "--replicates", "1", "--budget", "300")
    assert code == 0 and "bypass in" in out and "one-sided Wilcoxon" in out


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--final-bests", "--budget", "0"], "--budget 0"),
    (["--final-bests", "--budget", "5"], "straight path alone needs"),
    ([], "give --pair"),
    (["--pair", "0,999999"], "no individual 999999"),
])
def test_bad_input_is_one_line(capsys, store, argv, fragment):
    code, _, err = run(capsys, "bypass", str(store), *argv)
    assert code == 2 and one_line_error(err) and fragment in err, err


def test_two_stores_with_pair_and_a_problem_without_a_body(capsys, store, tmp_path):
    code, _, err = run(capsys, "bypass", str(store), str(store), "--pair", "0,1")
    assert code == 2 and one_line_error(err)
    flat = tmp_path / "flat.db"
    assert main(["evolve", "--problem", "rugged:n_morphology=0", "--runs", "2", "--population", "6",
                 "--generations", "1", "--db", str(flat)]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "bypass", str(flat), "--final-bests")
    assert code == 2 and one_line_error(err) and "no morphological locus" in err
    for bad in (["--pair", "1"], ["--pair", "3,3"], ["--final-bests", "--quantile", "0.7"],
                ["--final-bests", "--seed", "-5"]):
        with pytest.raises(SystemExit):
            main(["bypass", str(store), *bad])
        err = capsys.readouterr().err
        assert one_line_error(err) and ("--pair" in err or "--quantile" in err or "--seed" in err), err


def test_morphological_improvements_and_a_smoothed_biped(capsys, store, tmp_path):
    from evolve import Lineage

    with Lineage(store) as lin:
        steps = [lin.morphological_improvements(r) for r in range(3)]
    best = max((row for df in steps for row in df.itertuples()), key=lambda r: r.gain, default=None)
    if best is not None:  # the largest gain is the one pair --improvements 1 takes
        code, out, _ = run(capsys, "bypass", str(store), "--improvements", "1", "--replicates", "1", "--budget", "100",
                           "--json")
        (pair,) = json.loads(out)["pairs"]
        assert code == 0 and (pair["a"], pair["b"]) == (best.parent, best.child) and best.body_mutations >= 1
    db = tmp_path / "biped.db"
    assert main(["evolve", "--run-set", "2", "--population", "6", "--generations", "1", "--steps", "40",
                 "--db", str(db)]) == 0
    capsys.readouterr()
    code, out, _ = run(capsys, "bypass", str(db), "--pair", "0,8", "--replicates", "1", "--budget", "30",
                       "--starts", "3", "--json")
    data = json.loads(out)
    assert code == 0 and data["settings"]["starts"] == 3 and data["pairs"][0]["aligned"] is True
    assert data["pairs"][0]["distance_after"] <= data["pairs"][0]["distance_before"]
    code, out, _ = run(capsys, "bypass", str(db), "--pair", "0,8", "--replicates", "1", "--budget", "30",
                       "--measure-starts", "2", "--json")  # searched on one start, measured on two
    data = json.loads(out)
    assert code == 0 and data["settings"]["measure_starts"] == 2 and data["pairs"][0]["decision"]["interval"] is None
    code, _, err = run(capsys, "bypass", str(store), "--final-bests", "--starts", "3")
    assert code == 2 and one_line_error(err) and "has no starts" in err


def test_a_budget_below_the_validated_one_warns_in_one_line_and_still_runs(capsys, store):
    code, out, err = run(capsys, "bypass", str(store), "--pair", "0,5", "--replicates", "1", "--budget", "200")
    warnings = [line for line in err.splitlines() if "warning" in line]
    assert code == 0 and len(warnings) == 1 and "below" in warnings[0] and "docs/bypass.md" in warnings[0]
    assert "difference" in out and "follow search, best replicate" in out  # the default search
    code, out, err = run(capsys, "bypass", str(store), "--pair", "0,5", "--budget", "3000")
    assert code == 0 and "warning" not in err  # 3000 a path at 3 replicates is above the validated 2961
    code, out, _ = run(capsys, "bypass", str(store), "--pair", "0,5", "--replicates", "2", "--budget", "200",
                       "--search", "random", "--json")
    data = json.loads(out)
    assert code == 0 and data["settings"]["rule"] == "median" and "under 90 %" in data["warning"]
    interval = data["pairs"][0]["decision"]["interval"]
    assert interval[0] <= data["pairs"][0]["decision"]["relative"] <= interval[1]


def test_pairs_from_different_problems_and_settings_out_of_range_are_one_line(capsys, store, tmp_path):
    other = tmp_path / "other.db"
    assert main(["evolve", "--problem", "bypass:n_control=3", "--runs", "2", "--population", "6", "--generations", "1",
                 "--db", str(other)]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "bypass", str(store), str(other), "--final-bests")
    assert code == 2 and one_line_error(err) and "different problems" in err
    for bad, flag in ((["--tolerance", "-1"], "--tolerance"), (["--tolerance", "nan"], "--tolerance"),
                      (["--alpha", "0"], "--alpha"), (["--alpha", "1.5"], "--alpha"), (["--search", "x"], "--search")):
        with pytest.raises(SystemExit):
            main(["bypass", str(store), "--final-bests", *bad])
        err = capsys.readouterr().err
        assert one_line_error(err) and flag in err, err
    code, _, err = run(capsys, "bypass", str(store), "--final-bests", "--measure-starts", "3")
    assert code == 2 and one_line_error(err) and "has no starts" in err


def test_a_store_of_the_bypass_family(capsys, tmp_path):
    db = tmp_path / "family.db"
    assert main(["evolve", "--problem", "bypass_family:n_control=6,n_morphology=2,kind=none,seed=2", "--runs", "2",
                 "--population", "6", "--generations", "1", "--db", str(db)]) == 0
    capsys.readouterr()
    code, out, _ = run(capsys, "bypass", str(db), "--final-bests", "--replicates", "1", "--budget", "200", "--json")
    data = json.loads(out)
    assert code == 0 and data["problem"] == "bypass-family-none-6c2m-seed2" and len(data["pairs"]) == 1


def _rows(cache):
    with contextlib.closing(sqlite3.connect(cache)) as con:
        return con.execute("SELECT count(*) FROM evaluations").fetchone()[0]


def test_a_cache_makes_a_second_run_identical_and_a_failed_run_leaves_no_folder(capsys, store, tmp_path, monkeypatch):
    cache = tmp_path / "bypass.cache.db"
    argv = ["bypass", str(store), "--pair", "0,5", "--replicates", "1", "--budget", "300", "--cache", str(cache),
            "--json"]
    code, first, _ = run(capsys, *argv)
    assert code == 0 and cache.stat().st_size > 0
    held = _rows(cache)
    code, second, _ = run(capsys, *argv)
    strip = [{k: v for k, v in json.loads(o).items() if k != "minutes"} for o in (first, second)]
    assert code == 0 and strip[0] == strip[1]
    assert _rows(cache) == held > 0  # nothing new was simulated
    (tmp_path / "not-a-cache.db").write_text("hello")
    code, _, err = run(capsys, "bypass", str(store), "--pair", "0,5", "--cache", str(tmp_path / "not-a-cache.db"),
                       "--out", str(tmp_path / "never"))
    assert code == 2 and one_line_error(err) and not (tmp_path / "never").exists()

    from analyses.output.report_folder import ReportFolder

    def fail(*_args, **_kwargs):
        raise RuntimeError("the test stops here")

    monkeypatch.setattr(ReportFolder, "write_json", fail)  # the figures are written, summary.json fails
    with pytest.raises(RuntimeError):
        main(["bypass", str(store), "--pair", "0,5", "--replicates", "1", "--budget", "300",
              "--out", str(tmp_path / "half")])
    assert not (tmp_path / "half").exists() and not list(tmp_path.glob(".half.*"))


def test_settings_come_from_one_dataclass_and_dry_run_stops_after_the_plan(capsys, store, tmp_path):
    from analyses.bypass.bypass_study import BypassSettings
    from analyses.cli.main import build_parser
    from analyses.cli.settings import settings_of

    args = build_parser().parse_args(["bypass", str(store), "--pair", "0,5"])
    assert settings_of(BypassSettings, args) == BypassSettings()  # no flag: the dataclass's defaults, all of them
    args = build_parser().parse_args(["bypass", str(store), "--pair", "0,5", "--budget", "400", "--no-align",
                                      "--search", "random", "--alpha", "0.1"])
    assert settings_of(BypassSettings, args) == BypassSettings(budget=400, align=False, search="random", alpha=0.1)
    help_text = build_parser()._subparsers._group_actions[0].choices["bypass"].format_help()
    flat = " ".join(help_text.split())
    assert "on the chaotic twin where the biped lives for a simulation, on the smooth family for any other" in flat
    assert "3 body, 5 random, 3 follow" in flat
    out_dir, cache = tmp_path / "never", tmp_path / "c.db"
    code, out, err = run(capsys, "bypass", str(store), "--pair", "0,5", "--final-bests", "--dry-run", "--workers", "1",
                         "--out", str(out_dir), "--cache", str(cache))
    assert code == 0 and out == "" and not list(tmp_path.iterdir())  # nothing run, nothing written
    from analyses.bypass.path import detection_evaluations

    each = sum(detection_evaluations(2961, 3))  # 3 searches a space at the follow's validated 2961, and the profiles
    assert f"landscape bypass: plan: about {4 * each:,} evaluations" in err and "below 5 pairs" in err
