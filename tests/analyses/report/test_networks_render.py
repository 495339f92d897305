"""The network report is written from its result alone: no evaluation, no store read, the same bytes twice."""

import json

import numpy as np
import pytest

from analyses.cli.main import main
from analyses.lon.sample import LonSettings
from analyses.report.networks import NetworkSettings, study_networks
from analyses.report.networks_render import write_network_report
from analyses.stn import study as stn
from analyses.walks.steps import GaussianStep
from landscape.function_problem import FunctionProblem
from landscape.subspace import Subspace
from landscape.synthetic import Bypass, bypass_problem

COMMAND = "landscape report-networks --problem bypass"


def _refuse(*args, **kwargs):
    raise AssertionError("the renderer computed")


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    db = tmp_path_factory.mktemp("nets") / "b.db"
    assert main(["evolve", "--problem", 'bypass:bypass={"peak_width":0.3}', "--population", "8", "--generations",
                 "3", "--workers", "1", "--db", str(db)]) == 0
    settings = NetworkSettings(lon=LonSettings(runs=3, budget=200, climb=GaussianStep(0.01), kick=GaussianStep(0.1),
                                               patience=10), precision=1, precisions=(0,), resamples=5,
                               stn_precisions=(0,), stn_grids=(4,))
    p = bypass_problem(bypass=Bypass(peak_width=0.3))
    return study_networks(p, settings, body=("id 3", np.full(len(p.layout), 0.5)), stores=[str(db)])


def test_the_report_is_the_result_s_and_nothing_is_evaluated_or_read(report, tmp_path, monkeypatch):
    for cls in (FunctionProblem, Subspace):
        monkeypatch.setattr(cls, "evaluate", _refuse)
    for name in ("read_lineages", "open_lineage", "fit_pca"):
        monkeypatch.setattr(stn, name, _refuse)
    path = write_network_report(report, tmp_path / "o", command=COMMAND)
    readme = path.read_text()
    assert COMMAND in readme and "| evaluations | 600 | 600 | 600 |" in readme
    assert "![control (body of id 3)](control-body-of-id-3-cmlon.png)" in readme and "![STN](stn.png)" in readme
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    landscape = report.landscapes[1]
    assert summary["landscapes"]["1"]["differences"] == json.loads(json.dumps(landscape.differences))
    assert list(summary["landscapes"]["1"]["spaces"]) == list(landscape.labels)
    assert summary["stn"]["networks"] == json.loads(json.dumps(report.stn.metrics))
    for r in landscape.study.spaces:
        assert (tmp_path / "o" / f"{r.space}-trace.csv").exists() and (tmp_path / "o" / f"{r.space}-cmlon.png").exists()


def test_a_result_written_twice_gives_the_same_bytes(report, tmp_path):
    write_network_report(report, tmp_path / "a", command=COMMAND)
    write_network_report(report, tmp_path / "b", command=COMMAND)
    names = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "b").iterdir()) and "stn.png" in names
    for name in names:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
