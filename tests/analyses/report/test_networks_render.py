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


def test_every_value_behind_the_per_run_tests_is_published(report, tmp_path):
    import csv

    write_network_report(report, tmp_path / "o", command=COMMAND)
    rows = list(csv.DictReader((tmp_path / "o" / "per-run.csv").open()))
    landscape = report.landscapes[1]
    assert len(rows) == len(landscape.labels) * report.settings.lon.runs
    assert landscape.per_run
    for c in landscape.per_run:  # each test's medians are those of the published rows
        measure = c.label.rsplit(": ", 1)[1]

        def values(space, measure=measure):
            return [float(r[measure]) for r in rows if r["space"] == space and r[measure] != ""]

        assert (np.median(values(c.names[0])), np.median(values("full"))) == pytest.approx(c.medians)
    assert "`per-run.csv`" in (tmp_path / "o" / "README.md").read_text()


def test_a_maximum_is_shown_only_when_the_per_run_test_backs_it(report, tmp_path):
    from dataclasses import replace

    landscape = report.landscapes[1]
    name = landscape.labels[1]
    forged = {n: {m: dict(v) for m, v in d.items()} for n, d in landscape.differences.items()}
    for metric in ("best", "optima"):  # intervals that exclude 0, on a maximum and on a count
        forged[name][metric].update(difference=1.0, low=0.5, high=1.5, shown=True)
    (test,) = [c for c in landscape.per_run if c.names[0] == name and c.label.endswith(": best fitness")]
    assert not report.family.is_rejected(test.label)  # 3 runs a space: no per-run test can reject
    readme = write_network_report(replace(report, landscapes={1: replace(landscape, differences=forged)}),
                                  tmp_path / "o", command=COMMAND).read_text()
    best = next(line for line in readme.splitlines() if line.startswith("| best |") and "[0.5, 1.5]" in line)
    optima = next(line for line in readme.splitlines() if line.startswith("| optima |") and "[0.5, 1.5]" in line)
    assert "not shown" in best and "*shown*" not in best.split("|")[2]
    assert "*shown*" in optima


def test_the_body_is_placed_among_the_final_bests_and_many_dimensions_are_said_uninformative(report, tmp_path):
    from dataclasses import replace

    from analyses.report.networks import body_source
    from landscape.synthetic import bypass_family_peaks
    from tests.analyses.bypass.run_set_stores import member, peak_store

    readme = write_network_report(report, tmp_path / "o", command=COMMAND).read_text()
    assert "The body of id 3: a body that is no final best of the" in readme
    assert "uninformative" not in readme  # a few loci: no such claim
    wide = write_network_report(replace(report, loci=63), tmp_path / "w", command=COMMAND).read_text()
    assert "In 63 dimensions two runs share a location only where they agree on every one of 63 loci" in wide
    store = str(peak_store(tmp_path, "ridge"))
    _, b = bypass_family_peaks(member("ridge"))
    moved = b.copy()
    moved[member("ridge").layout.morphology_loci[0]] += 0.01
    assert "run 1 of" in body_source([store], b) and "the fittest of the 4 runs' final bests" in body_source([store], b)
    assert "run 2 of" in body_source([store], moved) and "number 2 by fitness" in body_source([store], moved)
