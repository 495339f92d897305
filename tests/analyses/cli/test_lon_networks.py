"""``landscape report-networks`` passes the node identity through: the basin identity's report, its cost, bad input."""

import json

from tests.analyses.helpers import one_line_error, run

PROBLEM = 'bypass:bypass={"peak_width":0.3}'
LON = ["--runs", "4", "--budget", "600", "--climb", "gaussian:0.01", "--kick", "gaussian:0.1", "--precision", "1",
       "--fitness-precision", "1", "--precisions", "0", "--resamples", "20"]


def test_the_report_by_basin(capsys, tmp_path):
    out = tmp_path / "rep"
    code, _, _ = run(capsys, "report-networks", "--problem", PROBLEM, *LON, "--identity", "basin",
                     "--basin-tolerance", "0.1", "--out", str(out))
    assert code == 0
    readme = (out / "README.md").read_text()
    assert "nodes by basin" in readme and "dips at most 0.1 of the lower one's fitness" in readme
    assert "| 1 start | full: basins |" in readme
    summary = json.loads((out / "summary.json").read_text())
    full = summary["landscapes"]["1"]["spaces"]["full"]
    assert full["basins"]["tolerance"] == 0.1 and list(full["identities"]) == ["basin"]
    assert full["metrics"]["optima"]["value"] == full["basins"]["basins"]
    assert (out / "full-basin-cmlon.png").exists() and (out / "control-midpoints-basins.csv").exists()


def test_one_identity_at_a_time(capsys, tmp_path):
    code, _, err = run(capsys, "report-networks", "--problem", PROBLEM, *LON, "--identity", "rounded,basin",
                       "--out", str(tmp_path / "o"))
    assert code == 2 and one_line_error(err) and "takes one --identity" in err, err
    assert not (tmp_path / "o").exists()
