"""Scale and departures: the fitness scale beside the paper's, and the walker rule's sensitivity."""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy import stats

from analyses.replication.scale import VARIANTS, set_scales, walker_sensitivity


def _run(label, seed, fitness, *, steps=2000, upright=None, touchdowns=10, curve=None):
    return SimpleNamespace(label=label, seed=seed, fitness=fitness, steps=steps,
                           steps_upright=steps if upright is None else upright, alternating_touchdowns=touchdowns,
                           halt="completed" if steps == 2000 else "fallen",
                           walker=steps == 2000 and (upright is None or upright == steps) and touchdowns >= 4
                           and fitness >= 4, best_curve=np.linspace(12.0, fitness, 300) if curve is None else curve)


def _runs(runs):
    labels = list(dict.fromkeys(r.label for r in runs))
    return SimpleNamespace(runs=tuple(runs), study=SimpleNamespace(sets=[SimpleNamespace(label=x) for x in labels]),
                           of=lambda x: [r for r in runs if r.label == x])


def test_a_final_best_15_steps_short_of_upright_walks_under_a_looser_rule_and_is_a_near_miss():
    runs = _runs([_run("3", 3015, 88.0, upright=1985),  # set 3 seed 3015's miss
                  _run("3", 3007, 110.4, touchdowns=6),  # a walker of three strides
                  _run("3", 3013, 66.0, steps=1862, upright=1811),  # fell at step 1862
                  _run("3", 3010, 19.4, steps=722)])  # fell early: no near miss
    (w,) = walker_sensitivity(runs, 2000)
    counts = dict(w.counts)
    assert w.stored == 1 and counts[VARIANTS[0].name] == 1  # the rule, recomputed, gives the archives' count
    assert counts["up to 20 steps not upright (1 %)"] == 2 and counts["lasting and upright 95 % of the steps"] == 2
    assert counts["lasting and upright 90 % of the steps"] == 3  # 1862 steps, 1811 upright: above 1800
    assert counts["8 alternating touchdowns (four strides)"] == 0  # 3007, the one walker, has 6
    assert [(m.seed, m.miss) for m in w.near_misses] == [(3015, "15 steps not upright")]


def test_the_scale_gives_generation_0_170_and_the_final_bests_with_their_skew_and_ks():
    rng = np.random.default_rng(3)
    fitness = np.concatenate([rng.uniform(20, 40, 12), [90.0, 105.0]])  # a long right tail
    runs = _runs([_run("2", i, f, curve=np.r_[10.0 + i, np.full(169, 20.0 + i), np.full(130, f)])
                  for i, f in enumerate(fitness)])
    two, pooled = set_scales(runs)
    assert two.label == "2" and pooled.label == "all" and two.runs == 14
    assert two.start == (10.0, pytest.approx(16.5), 23.0) and two.at_170[1] == pytest.approx(np.median(fitness))
    assert two.final == (fitness.min(), np.median(fitness), fitness.max())
    assert two.skewness == pytest.approx(stats.skew(fitness)) and two.skewness > 1
    low, high = fitness.min(), fitness.max()
    assert two.ks_uniform_p == stats.kstest(fitness, "uniform", args=(low, high - low)).pvalue < 0.05


def test_the_slip_rules_count_is_the_bench_walker_counts_on_a_committed_walker(tmp_path):
    import shutil
    from pathlib import Path

    from analyses.bench.slip import run_slips, walker_counts
    from analyses.replication.collect import collect
    from analyses.replication.scale import SLIP_VARIANT, slip_walkers
    from evolve.study_file import read_study

    repo = Path(__file__).resolve().parents[3] / "reports" / "replication"
    (tmp_path / "archive").mkdir()
    archive = shutil.copy(repo / "archive" / "set4-seed4006.lineage", tmp_path / "archive")  # set 4's fittest walks
    text = (repo / "study.toml").read_text()
    text = text[:text.index("[sets.1]")].replace('work = "../../scratch/replication"', 'work = "work"')
    (tmp_path / "study.toml").write_text(text + '[sets.4]\nrun_set = 4\nseeds = "4006"\n')
    runs = collect(read_study(tmp_path / "study.toml"))
    assert [r.walker for r in runs.runs] == [True]
    slips = slip_walkers(runs)
    assert slips == {"4": walker_counts(run_slips([archive]))["set4"][2]}
    (w,) = walker_sensitivity(runs, 2000, slips)
    assert w.counts[-1] == (SLIP_VARIANT, slips["4"])
