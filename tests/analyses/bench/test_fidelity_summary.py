"""A fidelity report read back from its summary.json and re-rendered, with no physics run.

The committed report's stores are gone, so its numbers can only be re-rendered, never measured
again: what is asserted is that reading loses nothing (floats to the bit, tuples where the
dataclasses hold tuples), that a re-render writes the same README, and that bad input is one line.
"""

import json
from dataclasses import fields
from pathlib import Path

import pytest

from analyses.bench.fidelity import NOT_A_BENCH, Agreement, CandidateResult, FidelityBench
from analyses.bench.fidelity_report import read_fidelity_report, write_fidelity_report
from analyses.bench.servo import DRIVES, Tracking
from landscape.biped.config import SimConfig
from tests.analyses.helpers import one_line_error, run

COMMITTED = Path(__file__).parents[3] / "reports" / "solver-fidelity"
PROVENANCE = {"command", "machine", "versions", "stores", "store_runs", "ga"}
"""The keys :func:`analyses.output.provenance.provenance` may add to a summary."""


def _result(name, k, *, base=False, chaos=False):
    track = () if chaos else tuple(
        Tracking(d.name, k * (0.1 + 0.2) * i, 40.72182647451009, 0.0 if d.name == "step" else None, k * 1e-17)
        for i, d in enumerate(DRIVES))
    agree = (Agreement("random", 3, None if k == 2 else 1 / 3, 2 / 3, k * 0.016360043859571682, 1.0),
             Agreement("evolved", 2, None, 0.5, k * 8.406, 0.5))
    cfg = SimConfig(solver_iterations=100 if base else 1000).to_dict()
    return CandidateResult(name, cfg, base, track, agree, 8.350138862694116 * (k + 1), 2535.7946092537672, 0.1 * k + 1)


def _bench():
    results = (_result("pgs-1000 (reference)", 0), _result("pgs-100", 1, base=True), _result("pgs-30", 2),
               _result("reference leaned 0.0001", 3, chaos=True))
    mix = (("random", 1, "random, seed 0"), ("random", 2, "random, seed 0"), ("random", 3, "random, seed 0"),
           ("evolved", 1, "s1.db run 0 id 97 (gen 0)"), ("evolved", 2, "s2.db run 0 id 13 (gen 0)"))
    return FidelityBench(results=results, mix=mix, passes=2)


def _through_json(d):
    return json.loads(json.dumps(d, indent=2, allow_nan=False))


def test_a_bench_reads_back_field_by_field_with_its_tuples_and_floats_exact():
    bench = _bench()
    back = FidelityBench.from_dict(_through_json(bench.to_dict()))
    assert back == bench
    for f in fields(FidelityBench):
        assert getattr(back, f.name) == getattr(bench, f.name)
    assert isinstance(back.results, tuple) and isinstance(back.mix, tuple) and all(type(m) is tuple for m in back.mix)
    r = back.results[1]
    assert isinstance(r.tracking, tuple) and isinstance(r.agreement, tuple) and isinstance(r.tracking[0], Tracking)
    assert r.tracking[1].deviation == 0.1 + 0.2 and r.tracking[1].deviation != 0.3  # to the bit
    assert r.agreement[0].spearman == 1 / 3 and back.results[2].agreement[0].spearman is None
    assert r.tracking[0].overshoot == 0.0 and r.tracking[1].overshoot is None and back.results[3].tracking == ()


def test_the_committed_summary_reads_back_to_the_same_json():
    saved = json.loads((COMMITTED / "summary.json").read_text())
    own = {f.name for f in fields(FidelityBench)}
    assert set(saved) - own <= PROVENANCE
    body = {k: v for k, v in saved.items() if k in own}
    bench = FidelityBench.from_dict(body)
    assert _through_json(bench.to_dict()) == body
    assert len(bench.results) == 18 and sum(r.base for r in bench.results) == 1 and len(bench.mix) == 41
    assert FidelityBench.from_dict(_through_json(bench.to_dict())) == bench


@pytest.mark.parametrize("spoil, said", [
    (lambda d: d.pop("passes"), "lacks passes"),
    (lambda d: d["results"][0].update(extra=1), "results[0] has unknown extra"),
    (lambda d: d["results"][1]["tracking"][0].update(deviation="0.5"), "results[1].tracking[0].deviation"),
    (lambda d: d["results"][0]["agreement"][1].pop("spearman"), "results[0].agreement[1] lacks spearman"),
    (lambda d: d.update(mix="random"), "mix is not a list"),
    (lambda d: d["mix"][0].pop(), "mix[0] is not"),
    (lambda d: [r.update(base=False) for r in d["results"]], "none of them the base physics"),
])
def test_what_is_not_a_bench_is_refused_by_name(spoil, said):
    d = _through_json(_bench().to_dict())
    spoil(d)
    with pytest.raises(ValueError, match=NOT_A_BENCH) as caught:
        FidelityBench.from_dict(d)
    assert said in str(caught.value)


def test_a_re_render_keeps_the_command_and_machine_and_every_number(capsys, tmp_path):
    first = tmp_path / "first"
    write_fidelity_report(_bench(), first, command="landscape bench --part fidelity --store gone.db", cores="9 cores")
    again = tmp_path / "again"
    code, out, err = run(capsys, "bench", "--part", "fidelity", "--from-summary", str(first / "summary.json"),
                         "--report", str(again))
    assert code == 0 and "| pgs-30 |" in out and err == ""
    assert (again / "README.md").read_text() == (first / "README.md").read_text()
    readme = (again / "README.md").read_text()
    assert "landscape bench --part fidelity --store gone.db\n" in readme and "Machine: 9 cores." in readme
    old, new = (json.loads((d / "summary.json").read_text()) for d in (first, again))
    own = {f.name for f in fields(FidelityBench)}
    assert {k: new[k] for k in own} == {k: old[k] for k in own}
    assert "--from-summary" in new["command"] and "--from-summary" not in old.get("command", "")
    saved = read_fidelity_report(again / "summary.json")
    assert saved.bench == _bench() and saved.command == "landscape bench --part fidelity --store gone.db"


def test_the_committed_report_re_renders_to_its_readme(capsys, tmp_path):
    out = tmp_path / "rerender"
    code, _, _ = run(capsys, "bench", "--part", "fidelity", "--from-summary", str(COMMITTED / "summary.json"),
                     "--report", str(out))
    assert code == 0
    assert (out / "README.md").read_text() == (COMMITTED / "README.md").read_text(), (
        "the renderer changed the committed README: re-render it with landscape bench --part fidelity "
        "--from-summary reports/solver-fidelity/summary.json --report reports/solver-fidelity")


def test_bad_input_is_one_line_and_writes_nothing(capsys, tmp_path):
    good = tmp_path / "good"
    write_fidelity_report(_bench(), good, command="landscape bench --part fidelity", cores="2 cores")
    other = tmp_path / "other"
    other.mkdir()
    (other / "summary.json").write_text(json.dumps({"results": [{"run": 0}], "machine": "x"}))
    (other / "README.md").write_text((good / "README.md").read_text())
    notjson = tmp_path / "notjson"
    notjson.mkdir()
    (notjson / "summary.json").write_text("{")
    lonely = tmp_path / "lonely"
    lonely.mkdir()
    (lonely / "summary.json").write_text((good / "summary.json").read_text())
    cases = [
        (["--from-summary", str(tmp_path / "missing.json")], "does not exist"),
        (["--from-summary", str(other / "summary.json")], NOT_A_BENCH),
        (["--from-summary", str(notjson / "summary.json")], "not JSON"),
        (["--from-summary", str(lonely / "summary.json")], "README.md does not exist"),
        (["--from-summary", str(good / "summary.json"), "--store", "gone.db"], "--store belong to a new one"),
        (["--from-summary", str(good / "summary.json"), "--machine", "3 cores"], "--machine belong"),
    ]
    out = tmp_path / "out"
    for extra, said in cases:
        code, _, err = run(capsys, "bench", "--part", "fidelity", *extra, "--report", str(out))
        assert code == 2 and one_line_error(err) and said in err, (extra, err)
        assert not out.exists()
    (lonely / "README.md").write_text("# a README of something else\n")
    code, _, err = run(capsys, "bench", "--part", "fidelity", "--from-summary", str(lonely / "summary.json"),
                       "--report", str(out))
    assert code == 2 and one_line_error(err) and "does not state the command" in err and not out.exists()
    code, _, err = run(capsys, "bench", "--part", "ga", "--from-summary", str(good / "summary.json"))
    assert code == 2 and one_line_error(err) and "--part fidelity" in err
