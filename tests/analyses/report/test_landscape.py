"""The landscape report on stores of synthetic problems: every section, its files, its costs."""

import json
import sqlite3

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def stores(tmp_path_factory):
    d = tmp_path_factory.mktemp("landscape")
    body, flat = d / "body.db", d / "flat.db"
    assert main(["evolve", "--problem", "bypass:n_control=4,n_morphology=2", "--runs", "3", "--population", "10",
                 "--generations", "4", "--db", str(body)]) == 0
    assert main(["evolve", "--problem", "rugged:n_control=3,n_morphology=0", "--runs", "2", "--population", "6",
                 "--generations", "2", "--db", str(flat)]) == 0
    return body, flat


def test_the_report_holds_every_analysis_with_its_cost(capsys, stores, tmp_path):
    body, flat = stores
    out = tmp_path / "rep"
    code, _, _ = run(capsys, "report-landscape", str(body), str(flat), "--out", str(out), "--budget", "200",
                     "--length", "20", "--walks", "3", "--grid", "11", "--improvements", "2", "--replicates", "2")
    assert code == 0
    readme = (out / "README.md").read_text()
    for part in ("random walks (replace:1, 20 steps)", "ridge walks (gaussian:0.01, 20 steps)", "Bypass verdicts",
                 "one-sided Wilcoxon", "**Cost**", "control, from randoms (3)"):
        assert part in readme, part
    assert readme.count("### problem") == 2 and (out / "bypass-4c2m-plane.png").stat().st_size > 10_000
    assert "No PCA of the lineages" in readme  # two problems share no frame
    assert "## What it shows about the paper's claim" in readme and "2 runs" in readme and "## Choosing K" not in readme
    summary = json.loads((out / "summary.json").read_text())
    body_group = summary["landscapes"]["single start"]["groups"]["problem bypass-4c2m"]
    assert {c["analysis"] for c in body_group["costs"]} == {"random walks", "ridge walks", "Fig. 6 plane",
                                                             "bypass verdicts"}
    assert all(c["evaluations"] > 0 for c in body_group["costs"])
    bypass = body_group["bypass"]
    tested = bypass["best-so-far improvements that edit the body"]
    assert 1 <= tested["pairs"] <= 2 and "comparison" in tested  # at most --improvements 2, one an event
    claims = {f["claim"] for f in body_group["findings"]}
    assert "ridge walks from final bests: max_distance" in claims and len(claims) == len(body_group["findings"])
    # no body: walks in the full space only, no verdicts
    flat_group = summary["landscapes"]["single start"]["groups"]["problem rugged-3x3"]
    assert "bypass" not in flat_group and list(flat_group["random"]) == ["full, from randoms (3)",
                                                                       "full, from final bests (2)"]


@pytest.fixture(scope="module")
def biped_store(tmp_path_factory):
    path = tmp_path_factory.mktemp("biped") / "set2.db"
    assert main(["evolve", "--run-set", "2", "--runs", "2", "--population", "6", "--generations", "2",
                 "--physics", "max_steps=60", "--db", str(path)]) == 0
    return path


def test_two_landscapes_the_choice_of_k_and_what_holds_on_both(capsys, biped_store, tmp_path):
    out, cache = tmp_path / "rep", tmp_path / "eval.cache.db"
    argv = ["report-landscape", str(biped_store), "--out", str(out), "--budget", "40", "--length", "4", "--walks",
            "3", "--grid", "4", "--improvements", "1", "--replicates", "2", "--starts", "1,3", "--choose", "1,3",
            "--cache", str(cache)]
    code, _, _ = run(capsys, *argv)
    assert code == 0
    readme = (out / "README.md").read_text()
    for part in ("## Choosing K", "## Single start", "## Smoothed over 3 starts", "## Which conclusions hold",
                 "same on all", "| total |"):
        assert part in readme, part
    summary = json.loads((out / "summary.json").read_text())
    assert [lv["k"] for lv in summary["smoothing"]["levels"]] == [1, 3]
    assert set(summary["landscapes"]) == {"single start", "smoothed over 3 starts"}
    assert (out / "2-k3-plane.png").exists() and (out / "2-plane.png").exists() and (out / "pca.png").exists()
    assert summary["pca"]["generations"] == [0, 1, 2] and summary["pca"]["genomes"] == 2 * 3 * 6
    rows = summary["agreement"]["run set 2"]
    assert rows and all(set(r["verdicts"]) == set(summary["landscapes"]) for r in rows)
    # the smoothed landscape costs 3 simulations an evaluation
    def cost(landscape):
        return {c["analysis"].split(": ")[-1]: c["simulations"] for c in summary["costs"]
                if c["analysis"].startswith(landscape)}

    k1, k3 = cost("single"), cost("smoothed")
    assert k3["random walks"] == 3 * k1["random walks"]
    # run again on the cache: the same numbers, and nothing simulated again (the cache gains no entry)
    def numbers(path):
        data = json.loads((path / "summary.json").read_text())["landscapes"]
        for landscape in data.values():
            for group in landscape["groups"].values():
                group.pop("costs")
        return data

    with sqlite3.connect(cache) as con:
        (entries,) = con.execute("SELECT COUNT(*) FROM evaluations").fetchone()
    code, _, _ = run(capsys, *argv[:3], str(tmp_path / "again"), *argv[4:])
    with sqlite3.connect(cache) as con:
        assert con.execute("SELECT COUNT(*) FROM evaluations").fetchone() == (entries,) and entries > 0
    assert code == 0 and numbers(tmp_path / "again") == numbers(out)


def test_bad_input_is_one_line(capsys, stores, tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_text("no")
    code, _, err = run(capsys, "report-landscape", str(junk), "--out", str(tmp_path / "r"))
    assert code == 2 and one_line_error(err)
    code, _, err = run(capsys, "report-landscape", str(stores[0]), "--out", str(tmp_path / "r"), "--budget", "0")
    assert code == 2 and one_line_error(err) and "--budget 0" in err
    code, _, err = run(capsys, "report-landscape", str(stores[0]), "--out", str(tmp_path / "r"), "--starts", "1,3")
    assert code == 2 and one_line_error(err) and "no starts" in err and not (tmp_path / "r").exists()


def test_the_renderer_writes_from_results_alone(stores, tmp_path, monkeypatch):
    """The study evaluates; the renderer only draws and writes: twice the same bytes, with evaluation blocked."""
    from analyses.report.landscape import write_landscape_report
    from analyses.report.landscape_study import LandscapeSettings, study_landscape
    from evolve import evaluator, lineage

    body, flat = stores
    result = study_landscape([str(body), str(flat)], settings=LandscapeSettings(
        walks=2, length=8, grid=5, budget=60, replicates=2, improvements=2))
    assert [g.name for g in result.landscapes[0].groups] == ["problem bypass-4c2m", "problem rugged-3x3"]
    bypass = result.landscapes[0].groups[0].bypass
    assert bypass is not None and len(bypass.detections) == len(bypass.pairs) == bypass.test.pairs >= 1

    def refuse(*args, **kwargs):
        raise AssertionError("a renderer evaluated or read a store")

    monkeypatch.setattr(evaluator.Evaluator, "__init__", refuse)
    monkeypatch.setattr(lineage.Lineage, "__init__", refuse)
    one = write_landscape_report(result, tmp_path / "one", command="x").parent
    two = write_landscape_report(result, tmp_path / "two", command="x").parent
    names = sorted(p.name for p in one.iterdir())
    assert names == sorted(p.name for p in two.iterdir()) and "bypass-4c2m-bypass.csv" in names
    assert all((one / n).read_bytes() == (two / n).read_bytes() for n in names)
    summary = json.loads((one / "summary.json").read_text())
    group = summary["landscapes"]["single start"]["groups"]["problem bypass-4c2m"]
    assert group["findings"][-1]["kind"] == "bypass" and group["findings"][-1]["verdict"] == bypass.finding.verdict
    # two Holm families: the bypass tests, and the walk comparisons; every finding's test in its own, by label
    assert set(summary["holm"]) == {"bypass", "walk"}
    for f in group["findings"]:
        if f["test"] is not None:
            assert f["test"]["label"].startswith("single start, problem bypass-4c2m: ")
            assert f["test"]["label"] in summary["holm"][f["kind"]]["labels"]
    assert "bypass verdicts" in summary["holm"]["bypass"]["family"] and len(summary["holm"]["bypass"]["labels"]) == 1


def test_the_log_says_which_bypass_pair_it_is_on(capsys, stores, tmp_path, monkeypatch):
    monkeypatch.setenv("LANDSCAPE_PROGRESS_SECONDS", "0")  # a line at every step
    code, _, err = run(capsys, "report-landscape", str(stores[0]), "--out", str(tmp_path / "r"), "--budget", "60",
                       "--length", "4", "--walks", "2", "--grid", "4", "--improvements", "2", "--replicates", "2")
    assert code == 0 and "bypass verdicts, pair 2 of 2 (" in err and "min a pair so far)" in err, err
