"""The landscape report on stores of synthetic problems: every section, its files, its costs."""

import json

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
    assert readme.count("## problem") == 2 and (out / "bypass-4c2m-plane.png").stat().st_size > 10_000
    summary = json.loads((out / "summary.json").read_text())
    body_group = summary["groups"]["problem bypass-4c2m"]
    assert {c["analysis"] for c in body_group["costs"]} == {"random walks", "ridge walks", "Fig. 6 plane",
                                                             "bypass verdicts"}
    assert all(c["evaluations"] > 0 for c in body_group["costs"]) and body_group["bypass"]["pairs"] == 3 + 2
    flat_group = summary["groups"]["problem rugged-3x3"]  # no body: walks in the full space only, no verdicts
    assert "bypass" not in flat_group and list(flat_group["random"]) == ["full, from randoms (3)",
                                                                       "full, from final bests (2)"]


def test_bad_input_is_one_line(capsys, stores, tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_text("no")
    code, _, err = run(capsys, "report-landscape", str(junk), "--out", str(tmp_path / "r"))
    assert code == 2 and one_line_error(err)
    code, _, err = run(capsys, "report-landscape", str(stores[0]), "--out", str(tmp_path / "r"), "--budget", "0")
    assert code == 2 and one_line_error(err) and "--budget 0" in err
