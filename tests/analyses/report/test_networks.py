"""The network report on the bypass landscape (its answer known) with STNs of two stores; bad input."""

import json

import pytest

from analyses.cli.main import main
from analyses.report.networks_render import _reading
from tests.analyses.helpers import one_line_error, run

PROBLEM = 'bypass:bypass={"peak_width":0.3}'
LON = ["--runs", "6", "--budget", "800", "--climb", "gaussian:0.01", "--kick", "gaussian:0.1", "--precision", "1",
       "--fitness-precision", "1", "--precisions", "0,2", "--resamples", "40"]


@pytest.fixture(scope="module")
def stores(tmp_path_factory):
    d = tmp_path_factory.mktemp("nets")
    out = []
    for seed in (1, 2):
        out.append(str(d / f"b{seed}.db"))
        assert main(["evolve", "--problem", PROBLEM, "--population", "8", "--generations", "3", "--seed", str(seed),
                     "--db", out[-1]]) == 0
    return out


def test_the_report_says_the_body_removes_a_funnel(capsys, stores, tmp_path):
    out = tmp_path / "rep"
    code, _, _ = run(capsys, "report-networks", "--problem", PROBLEM, *LON, "--body-store", stores[0], "--body", "3",
                     "--stores", *stores, "--out", str(out))
    assert code == 0
    readme = (out / "README.md").read_text()
    for part in ("## Single start: local optima networks", "**Control-only minus full**", "**Precision sensitivity**",
                 "## Search trajectory networks", "## What it shows", "| 1 start | full | 4800 |"):
        assert part in readme, part
    assert "Physics:" not in readme  # a synthetic problem has none
    summary = json.loads((out / "summary.json").read_text())
    diff = summary["landscapes"]["1"]["differences"]["control (midpoints)"]
    assert diff["local_funnels"]["difference"] == 1 and diff["local_funnels"]["shown"]
    assert set(summary["landscapes"]["1"]["spaces"]) == {"full", "control (midpoints)", "control (body of id 3)"}
    assert (out / "control-midpoints-cmlon.png").exists() and (out / "stn.png").exists()
    assert (out / "full-trace.csv").exists() and summary["stn"]["runs"] == 2
    line = next(x for x in readme.splitlines() if "control (midpoints) minus full" in x)
    assert line.endswith("evidence for the claim."), line
    # run against run: 3 measures x 2 control-only spaces, one Holm family, each test with A12 and its power
    tests = summary["landscapes"]["1"]["per_run"]
    labels = summary["holm"]["labels"]
    assert len(labels) == len(tests) == 6 and {t["label"] for t in tests} == set(labels)
    assert all(t["alternative"] == "two-sided" and 2 <= min(t["n"]) <= max(t["n"]) <= 6 for t in tests)
    assert "**Run against run**" in readme and readme.count("Holm p = ") >= 6
    assert "saturated" not in readme  # the bypass landscape's runs share funnels


def _diff(value, low, high):
    return {"difference": value, "low": low, "high": high, "shown": low > 0 or high < 0}


@pytest.mark.parametrize(("local", "proportion", "verdict"), [
    ((1, 0.5, 2), (-0.2, -0.4, -0.1), "evidence for the claim"),
    ((-1, -2, -0.5), (0.0, -0.1, 0.1), "evidence against the claim"),
    ((1, 0.5, 2), (0.2, 0.1, 0.4), "mixed"),
    ((0, -1, 1), (0.0, -0.1, 0.1), "no evidence either way"),
])
def test_the_reading_weighs_each_difference_against_the_predicted_sign(local, proportion, verdict):
    metrics = {m: {"value": 3, "low": None, "high": None} for m in ("funnels", "runs", "optima")}
    metrics["global_funnel_proportion"] = {"value": 0.5, "low": None, "high": None}
    diff = {"local_funnels": _diff(*local), "global_funnel_proportion": _diff(*proportion),
            "funnels": _diff(0, -1, 1)}
    lines = _reading({1: {"spaces": {"full": {"metrics": metrics}}, "differences": {"control": diff}}}, None)
    line = next(x for x in lines if "control minus full" in x)
    assert verdict in line, line


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--problem", "rugged:n_morphology=0"], "no morphological locus"),
    (["--problem", PROBLEM, "--budget", "0"], "--budget 0"),
    (["--problem", PROBLEM, "--body", "3"], "go together"),
    (["--problem", PROBLEM, "--starts", "1,3"], "has no starts"),
    (["--problem", PROBLEM, "--precision", "-1"], "precision -1"),
])
def test_bad_input_is_one_line(capsys, tmp_path, argv, fragment):
    code, _, err = run(capsys, "report-networks", *argv, "--out", str(tmp_path / "o"))
    assert code == 2 and one_line_error(err) and fragment in err, err
    assert not (tmp_path / "o").exists()


def test_stn_stores_of_two_problems_are_refused_before_any_sampling(capsys, stores, tmp_path):
    other = tmp_path / "other.db"
    assert main(["evolve", "--problem", "rugged:n_control=3,n_morphology=1", "--population", "6", "--generations",
                 "2", "--db", str(other)]) == 0
    capsys.readouterr()
    cache = tmp_path / "c.cache.db"
    code, _, err = run(capsys, "report-networks", "--problem", PROBLEM, *LON, "--stores", stores[0], str(other),
                       "--cache", str(cache), "--out", str(tmp_path / "o"))
    assert code == 2 and one_line_error(err) and "one problem at a time" in err, err
    assert not (tmp_path / "o").exists() and "plan:" not in err and "evals" not in err  # no plan, no sampling
    if cache.exists():
        import sqlite3

        with sqlite3.connect(cache) as con:
            assert con.execute("SELECT COUNT(*) FROM evaluations").fetchone() == (0,)


@pytest.mark.parametrize(("funnels", "saturated"), [(20, True), (12, False)])
def test_a_funnel_count_equal_to_the_runs_is_called_saturated(funnels, saturated):
    metrics = {"funnels": {"value": funnels}, "runs": {"value": 20}, "optima": {"value": 70},
               "global_funnel_proportion": {"value": 0.03}}
    diff = {m: _diff(0, 0, 0) for m in ("local_funnels", "global_funnel_proportion", "funnels")}
    spaces = {"full": {"metrics": metrics}, "control": {"metrics": metrics}}
    record = {"spaces": spaces, "differences": {"control": diff}}
    text = "\n".join(_reading({1: record}, None))
    assert ("The funnel count is saturated" in text) is saturated


def test_every_figure_the_readme_names_is_written_under_either_identity(capsys, tmp_path):
    import re

    for identity in ("rounded", "basin"):
        out = tmp_path / identity
        code, _, _ = run(capsys, "report-networks", "--problem", PROBLEM, "--runs", "3", "--budget", "300",
                         "--climb", "gaussian:0.01", "--kick", "gaussian:0.1", "--identity", identity, "--resamples",
                         "20", "--out", str(out))
        named = re.findall(r"!\[[^]]*\]\(([^)]+)\)", (out / "README.md").read_text())
        assert code == 0 and named and all((out / n).is_file() for n in named), (identity, named)
