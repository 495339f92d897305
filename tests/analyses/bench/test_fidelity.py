"""The fidelity bench: servo drives, agreement with the reference, and what the command accepts.

No speed is asserted (a loaded machine decides those); what is asserted is the work measured and
the facts the bench exists to show, each of which could fail.
"""

import json

import numpy as np
import pytest

from analyses.bench.fidelity import REFERENCE, Candidate, bench_fidelity, timed_rows
from analyses.bench.mix import evolved_genomes, random_genomes
from analyses.bench.servo import DRIVE_STEPS, DRIVES, run_drive, tracking
from landscape.biped.body import JOINT_RANGES
from landscape.biped.config import SimConfig
from tests.analyses.helpers import one_line_error, run

_DRIVE = {d.name: d for d in DRIVES}


def test_a_drive_repeats_to_the_bit_and_a_held_body_keeps_its_joint_limits():
    cfg = SimConfig()
    a = run_drive(cfg, _DRIVE["push"])
    assert a.shape == (DRIVE_STEPS, 6) and np.array_equal(a, run_drive(cfg, _DRIVE["push"]))
    t = tracking(_DRIVE["push"], a, a, cfg.time_step)
    assert t.deviation == 0.0 and t.limit_excess < 0.1  # pushed at 60 N m, the stops hold
    low, high = np.array(JOINT_RANGES).T
    assert np.all(a[-1] >= low - 1e-3) and np.all(a[-1] <= high + 1e-3)
    assert t.steady_error > 10  # the targets lie half a range beyond the stops


def test_a_solver_stopped_short_deviates_more_on_a_free_body():
    ref = run_drive(SimConfig(solver_iterations=1000), _DRIVE["kick"])
    dev = {n: tracking(_DRIVE["kick"], run_drive(SimConfig(solver_iterations=n), _DRIVE["kick"]), ref,
                       1 / 240).deviation for n in (5, 100)}
    assert dev[5] > 2 * dev[100] > 0


def test_the_bench_scores_the_reference_as_agreeing_with_itself():
    base = SimConfig(max_steps=80)
    mix = random_genomes(1, seed=4, run_sets=(1, 2))
    candidates = [Candidate("pgs-10", {"solver_iterations": 10}), Candidate("chaos", REFERENCE.settings, lean=1e-4)]
    done = []
    bench = bench_fidelity(base, mix, candidates=candidates, passes=1, progress=done.append)
    assert sum(done) == len(timed_rows(base, candidates)) * (len(mix) + len(DRIVES))  # the bar ends full
    ref, pgs10, chaos, base_row = bench.results
    assert [r.name for r in bench.results] == [REFERENCE.name, "pgs-10", "chaos", "base"] and base_row.base
    assert base_row.ratio == 1.0 and all(r.evaluations_per_s > 0 for r in bench.results)
    (a,) = ref.agreement
    assert (a.group, a.genomes, a.same_halt, a.median_abs_diff, a.same_walker) == ("random", 2, 1.0, 0.0, 1.0)
    assert all(t.deviation == 0.0 for t in ref.tracking) and len(pgs10.tracking) == len(DRIVES)
    assert chaos.tracking == () and pgs10.agreement[0].median_abs_diff > 0
    json.dumps(bench.to_dict(), allow_nan=False)


def test_evolved_genomes_come_from_the_store_each_once(tmp_path):
    from evolve import SerialExecutor
    from tests.evolve.helpers import BIPED, evolve_store

    path = tmp_path / "s.db"
    evolve_store(path, SerialExecutor(BIPED))
    mix = evolved_genomes([str(path)], per_run=3)
    assert 1 <= len(mix) <= 3 and {g.run_set for g in mix} == {2} and {g.group for g in mix} == {"evolved"}
    assert len({g.genome.tobytes() for g in mix}) == len(mix)
    from evolve import Lineage

    with Lineage(path) as lin:
        last = lin.best(0)
    (only,) = evolved_genomes([str(path)], per_run=1, walkers=0)
    assert only.genome.tobytes() == last.genome.tobytes()  # one generation: the last, not the first


def test_the_command_prints_both_tables_and_refuses_a_bad_candidate(capsys, tmp_path):
    code, out, _ = run(capsys, "bench", "--part", "fidelity", "--random", "1", "--steps", "40", "--passes", "1",
                       "--candidate", "pgs-7:solver_iterations=7,solver_inner_iterations=2")
    assert code == 0 and "Servo tracking" in out and "| pgs-7 |" in out and "Agreement with the reference" in out
    code, _, err = run(capsys, "bench", "--part", "fidelity", "--random", "1", "--candidate", "x:solver_iterations=0")
    assert code == 2 and one_line_error(err) and "solver_iterations" in err
    with pytest.raises(SystemExit):
        run(capsys, "bench", "--part", "fidelity", "--candidate", "no-settings")
    assert one_line_error(capsys.readouterr().err)
    code, _, err = run(capsys, "bench", "--part", "fidelity", "--random", "1", "--candidate", "x:max_steps=10")
    assert code == 2 and one_line_error(err) and "--candidate x: max_steps cannot differ" in err
    code, _, err = run(capsys, "bench", "--part", "fidelity", "--random", "1", "--candidate", "x:ankle=1")
    assert code == 2 and one_line_error(err) and err.count("--candidate x:") == 1 and "--physics" not in err
    code, _, err = run(capsys, "bench", "--part", "fidelity", "--random", "0")
    assert code == 2 and one_line_error(err) and "mix is empty" in err
    code, _, err = run(capsys, "bench", "--part", "fidelity", "--store", str(tmp_path / "none.db"))
    assert code == 2 and one_line_error(err)


def test_the_trade_off_figure_and_the_report_are_written(capsys, tmp_path):
    out, rep = tmp_path / "tradeoff.png", tmp_path / "rep"
    code, _, _ = run(capsys, "bench", "--part", "fidelity", "--random", "1", "--steps", "30", "--passes", "1",
                     "--figure", str(out), "--report", str(rep), "--machine", "2 cores, a test")
    assert code == 0 and out.stat().st_size > 10_000 and (rep / "tradeoff.png").stat().st_size > 10_000
    readme = (rep / "README.md").read_text()
    assert "Servo tracking" in readme and "Agreement with the reference" in readme and "2 cores, a test" in readme
    assert "Generated by:" in readme and "4 genomes (1 random of run set 1" in readme  # argv is pytest's here
    summary = json.loads((rep / "summary.json").read_text())
    assert summary["results"][0]["name"] == REFERENCE.name
    missing = str(tmp_path / "no" / "f.png")
    code, _, err = run(capsys, "bench", "--part", "fidelity", "--random", "1", "--figure", missing)
    assert code == 2 and one_line_error(err)
