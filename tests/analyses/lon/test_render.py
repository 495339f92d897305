"""A LON study is written from its result alone: no evaluation, the files those of the result."""

import networkx as nx
import pytest

from analyses.lon.basin import BasinSettings
from analyses.lon.render import write_lon_report
from analyses.lon.sample import LonSettings
from analyses.lon.study import lon_study
from analyses.lon.trace import read_trace
from analyses.walks.steps import GaussianStep
from landscape.function_problem import FunctionProblem
from landscape.subspace import Subspace, freeze_morphology
from landscape.synthetic import bypass_problem


def _refuse(*args, **kwargs):
    raise AssertionError("the renderer evaluated a genome")


@pytest.fixture(scope="module")
def study():
    p = bypass_problem()
    settings = LonSettings(runs=3, budget=150, climb=GaussianStep(0.01), kick=GaussianStep(0.1), patience=10)
    return lon_study({"full": p, "control": freeze_morphology(p)}, settings, precision=1, precisions=(0,),
                     resamples=5, identities=("rounded", "basin"), basin=BasinSettings(points=3))


def test_the_files_are_the_result_s_and_nothing_is_evaluated(study, tmp_path, monkeypatch):
    monkeypatch.setattr(FunctionProblem, "evaluate", _refuse)
    monkeypatch.setattr(Subspace, "evaluate", _refuse)
    summary = write_lon_report(study, tmp_path / "o", settings={"runs": 3}, warnings=["w"])
    assert summary["settings"] == {"runs": 3} and summary["warnings"] == ["w"]
    assert summary["spaces"] == [r.to_dict() for r in study.spaces]
    for r in study.spaces:
        for identity, tag in (("rounded", r.space), ("basin", f"{r.space}-basin")):
            assert read_trace(tmp_path / "o" / f"{tag}-trace.csv").rows.equals(r.traces[identity].rows)
            cmlon = nx.read_graphml(tmp_path / "o" / f"{tag}-cmlon.graphml")
            assert set(cmlon) == set(r.networks[identity].cmlon)
            assert (tmp_path / "o" / f"{tag}-cmlon.png").stat().st_size > 0
        assert (tmp_path / "o" / f"{r.space}-basins.csv").exists()


def test_a_result_written_twice_gives_the_same_bytes(study, tmp_path):
    write_lon_report(study, tmp_path / "a", settings={}, warnings=[])
    write_lon_report(study, tmp_path / "b", settings={}, warnings=[])
    names = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "b").iterdir()) and len(names) == 2 * 11 + 1
    for name in names:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
