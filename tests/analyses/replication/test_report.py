"""The replication report from a study's archives: claims, Holm, re-scoring, and its files."""

import json
from dataclasses import replace

import numpy as np
import pytest
from scipy import stats

from analyses.replication.claims import transplant_pairs
from analyses.replication.report import write_replication
from analyses.replication.study_result import replicate
from evolve import SerialExecutor
from evolve.study import run_study
from evolve.study_file import read_study
from landscape import SimConfig, make_problem

SYNTHETIC = """
[study]
name = "synthetic"
archive = "archive"
work = "work"
[protocol]
population = 10
generations = 3
[sets.1]
problem = {factory = "rugged", args = {n_control = 6, k = 3}}
seeds = "1-3"
[sets.2]
problem = {factory = "bypass", args = {n_control = 4}}
seeds = "11-13"
[sets.3]
problem = {factory = "rugged", args = {n_control = 6, k = 3, slope = 0.2}}
seeds = "31-33"
[sets.4]
problem = {factory = "bypass", args = {n_control = 5}}
seeds = "41-43"
[sets.1t]
transplant = "2"
seeds = "51-53"
"""

BIPED = """
[study]
name = "biped"
archive = "archive"
work = "work"
[protocol]
population = 6
generations = 1
[physics]
max_steps = 60
[sets.1]
run_set = 1
seeds = [1]
[sets.2]
run_set = 2
seeds = [2]
[sets.1t]
transplant = "2"
seeds = [3]
"""


def _study(tmp_path, text):
    (tmp_path / "study.toml").write_text(text)
    study = read_study(tmp_path / "study.toml")
    run_study(study, SerialExecutor)
    return study


def test_the_claims_are_tested_with_holm_over_those_present(tmp_path):
    study = _study(tmp_path, SYNTHETIC)
    result = replicate(study, knockouts=True)
    c = result.claims
    assert result.rescores is None  # not the biped: nothing to smooth
    assert c.h1 is not None and c.h3 is not None and c.h4 is not None and c.h1_smoothed is None
    s1, s2 = result.runs.fitness("1"), result.runs.fitness("2")
    u = stats.mannwhitneyu(s2, s1, alternative="greater")
    assert c.h1.u == u.statistic and c.h1.a12.estimate == pytest.approx(u.statistic / 9)
    assert [f.size for f in c.families] == [2, 1]  # H1 and H3 without blocks; H4 with them
    by_index = {r.index: r.fitness for r in result.runs.of("2")}  # run i of set 1t holds the body of set 2's run i
    a, b = transplant_pairs(result.runs)
    assert sorted(zip(a, b, strict=True)) == sorted((by_index[t.index], t.fitness) for t in result.runs.of("1t"))
    d = a - b
    assert c.h3_paired.pairs == 3 and c.h3_paired.w_plus == stats.rankdata(np.abs(d[d != 0]))[d[d != 0] > 0].sum()
    assert c.family_of(c.h3_paired.label) is None  # a check, outside Holm's families
    assert c.family_of(c.h1.label).adjusted_p(c.h1.label) >= c.h1.p
    assert c.family_of(c.h4.label).adjusted_p(c.h4.label) == c.h4.p  # a family of one
    assert [s.label for s in result.sets] == ["1", "2", "3", "4", "1t"]
    by_set = {s.label: s for s in result.knockouts.sets}
    for label in ("2", "4"):
        body = [e for e in by_set[label].events if e.knockout.morphology_edits]
        assert len(by_set[label].null) == len(body)
        assert [(k.morphology_edits, k.control_edits) for k in by_set[label].null] == [
            (e.knockout.morphology_edits, e.knockout.control_edits) for e in body]
    assert not by_set["1t"].null  # a transplant run has no body loci to edit
    assert all(s.runs == 3 for s in result.sets)
    written = {p.name for p in write_replication(result, tmp_path)}
    assert {"README.md", "summary.json", "runs.csv", "fitness.png", "ecdf.png", "bodies.png"} <= written
    text = (tmp_path / "README.md").read_text()
    assert "runs so far per set (1, 2, 3, 4, 1t): 3, 3, 3, 3, 3 of 3, 3, 3, 3, 3" in text
    assert "A12" in text and "Holm" in text and "not yet tested: H1 smoothed" in text
    assert "## Knockouts over every run" in text and "**H3, paired by body**" in text
    assert "## What this stage says" in text and "- **H1 smoothed**: " in text and "**Not yet tested**" in text
    assert "interim looks" not in text  # every set at its planned count: these are the confirmatory tests
    assert "## Scale, the walker rule" not in text  # not the biped: the paper's scale and walker rule do not apply
    assert result.fig5 == () and "fig5.png" not in written  # no centre-of-mass paths off the biped
    assert [r.name for r in result.reading] == ["H1", "H1 smoothed", "H3", "H4"]
    sec = result.secondary  # the pre-specified secondary tests, counted here from the curves
    flat = [sum(r.best_curve[-1] <= r.best_curve[len(r.best_curve) // 2] for r in result.runs.of(x)) for x in "12"]
    assert sec.stagnation.counts == ((flat[0], 3), (flat[1], 3))
    assert sec.stagnation.p == stats.fisher_exact([[flat[0], 3 - flat[0]], [flat[1], 3 - flat[1]]],
                                                  alternative="greater")[1]
    assert sec.blocks.n == (6, 6) and sec.com == ()  # no centre of mass off the biped
    assert [b.label for b in sec.bodies] == ["2", "4"] and "## The paper's other claims, as pre-specified tests" in text
    from evolve.lineage import Lineage

    for b in sec.bodies:  # H2 recomputed from the archives: against uniform genes and against generation 0's bests
        starts, finals = [], np.array([r.body_genes for r in result.runs.of(b.label)])
        for r in result.runs.of(b.label):
            with Lineage(r.path) as lin:
                starts.append(lin.best(0, 0).genome[lin.rebuild(0).layout.morphology_loci])
        starts, loci = np.array(starts), range(len(b.loci))
        assert b.ks_p == tuple(stats.kstest(finals[:, j], "uniform", args=(-1.0, 2.0)).pvalue for j in loci)
        assert b.start_p == tuple(stats.ks_2samp(finals[:, j], starts[:, j]).pvalue for j in loci)
    assert "against generation 0's bests" in text
    h4 = result.reading[3]  # at the planned 3/3: non-superiority its primary, its power simulated
    assert h4.verdict.value in ("shown", "not shown") and h4.p_upper == c.h4.p_upper
    assert c.family_of(c.h4.label).p == (c.h4.p_upper,)  # Holm takes the primary's p
    assert f"Its power at n = 3/3 for equal sets, simulated: {h4.power_planned:.2f}" in text
    settings = json.loads((tmp_path / "summary.json").read_text())["settings"]
    assert settings["planned"] == {"1": 3, "2": 3, "3": 3, "4": 3, "1t": 3} and settings["knockouts"] is True
    assert (tmp_path / "study.toml").exists() and len(list((tmp_path / "archive").glob("*.lineage"))) == 15
    assert 0 < result.knockouts.simulated <= result.knockouts.evaluations
    replicate(study, knockouts=True, cache=tmp_path / "c.db")
    again = replicate(study, knockouts=True, cache=tmp_path / "c.db")  # all read from the cache: the same tests
    assert again.knockouts.simulated == 0 and again.knockouts.evaluations == result.knockouts.evaluations
    assert [s.test for s in again.knockouts.sets] == [s.test for s in result.knockouts.sets]
    write_replication(again, tmp_path / "again")
    assert "genomes evaluated (0 simulated this time" in (tmp_path / "again" / "README.md").read_text()


def test_the_biped_final_bests_are_scored_again_on_the_smoothed_landscape(tmp_path):
    study = _study(tmp_path, BIPED)
    result = replicate(study, starts=3)
    r = result.rescores
    assert r is not None and r.starts == 3
    assert [x.label for x in r.rows] == ["1", "2", "1t"]
    run2 = result.runs.of("2")[0]
    config = replace(SimConfig(max_steps=60), starts=3)
    assert r.rows[1].smoothed == make_problem(2, config).evaluate(run2.full_genome).fitness
    default = run2.full_genome.copy()
    default[make_problem(2).layout.morphology_loci] = 0
    assert r.rows[1].default_body == make_problem(2, SimConfig(max_steps=60)).evaluate(default).fitness
    assert r.rows[0].default_body is None and r.rows[2].default_body is None
    from analyses.replication.collect import StudyRuns
    from analyses.replication.secondary import assess_secondary

    twice = StudyRuns(study=study, runs=(run2, run2), planned=result.runs.planned)  # the centre of mass needs 2 runs
    (com,) = assess_secondary(twice, com_samples=50).com
    biped = make_problem(2, SimConfig(max_steps=60))
    rng, genome, ratios = np.random.default_rng([0, 50]), run2.full_genome.copy(), []
    for _ in range(50):  # the reference drawn again by hand: uniform genes at the body loci
        genome[biped.layout.morphology_loci] = rng.uniform(-1.0, 1.0, biped.layout.morphology_loci.size)
        ratios.append(biped.morphology(genome).com_height_ratio)
    assert (com.low, com.high) == (np.quantile(ratios, 0.025), np.quantile(ratios, 0.975))
    assert com.final_median == run2.com_height_ratio and com.test.n == (2, 50)
    transplant = result.runs.of("1t")[0]
    assert np.array_equal(transplant.full_genome[make_problem(2).layout.morphology_loci], run2.body_genes)
    assert r.rows[1].default_body_smoothed == make_problem(2, config).evaluate(default).fitness
    assert r.evaluations == 5 and r.simulations == 3 * 3 + 1 + 3 and r.simulated == 5
    again = replicate(study, starts=3, cache=tmp_path / "c.db")
    assert again.rescores.simulated == 5
    cached = replicate(study, starts=3, cache=tmp_path / "c.db").rescores
    assert cached.simulated == 0 and cached.rows == r.rows  # the cache answers all, to the same scores
    write_replication(replicate(study, starts=3, cache=tmp_path / "c.db"), tmp_path / "rep")
    text = (tmp_path / "rep" / "README.md").read_text()
    assert "5 evaluations (0 simulated this time, the rest read from the cache" in text
    assert "3 starts (standing still, and leaned +0.001, -0.001 rad)" in text


def test_each_sets_fittest_final_best_is_filmed_to_its_logged_fitness(tmp_path):
    from PIL import Image

    study = _study(tmp_path, BIPED)
    result = replicate(study, rescoring=False, gaits=True)  # filmed here; the renderer only writes
    from landscape.biped import render

    def refuse(*args, **kwargs):
        raise AssertionError("the renderer filmed")

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(render, "film", refuse)
        write_replication(result, tmp_path / "rep")
    text = (tmp_path / "rep" / "README.md").read_text()
    assert "## The gaits" in text
    for label in ("1", "2", "1t"):  # the transplant filmed in the whole biped, its body filled in
        run = result.runs.of(label)[0]
        gif = tmp_path / "rep" / f"gait-set{label}.gif"
        with Image.open(gif) as im:
            assert im.n_frames == run.steps // 12 + 1 + (run.steps % 12 > 0)
        assert f"![set {label}, fittest final best](gait-set{label}.gif)" in text
    import json

    gaits = json.loads((tmp_path / "rep" / "summary.json").read_text())["gaits"]
    assert [g["filmed"] for g in gaits] == [g["fitness"] for g in gaits]
    assert [(g["label"], g["role"]) for g in gaits] == [("1", "fittest"), ("2", "fittest"), ("1t", "fittest")]
    assert "Set 2 (no final best of this set is a real walker): ![set 2, fittest final best](gait-set2.gif)" in text
    assert "## Scale, the walker rule, and departures from the paper" in text  # a biped study: its scale and rule
    assert "- **weight scale**: a synapse weight is 4 x its gene" in text


def test_the_mean_curves_are_the_archives_population_means(tmp_path):
    from evolve.lineage import Lineage

    study = _study(tmp_path, SYNTHETIC)
    result = replicate(study, rescoring=False)
    run = result.runs.of("2")[0]
    with Lineage(run.path) as lin:
        assert np.array_equal(run.mean_curve, lin.generation_stats(0)["mean"].to_numpy())
    assert np.all(run.mean_curve <= run.best_curve)
    written = {p.name for p in write_replication(result, tmp_path / "rep")}
    assert "means.png" in written and "![means](means.png)" in (tmp_path / "rep" / "README.md").read_text()


def test_a_stage_short_of_the_planned_counts_says_its_tests_are_interim_looks(tmp_path):
    (tmp_path / "study.toml").write_text(SYNTHETIC)
    study = read_study(tmp_path / "study.toml")
    run_study(study, SerialExecutor, max_runs=10)
    result = replicate(study, rescoring=False)
    assert sorted(s.runs for s in result.sets) == [2, 2, 2, 2, 2] and result.claims.h1 is not None
    write_replication(result, tmp_path / "rep")
    text = (tmp_path / "rep" / "README.md").read_text()
    assert "2, 2, 2, 2, 2 of 3, 3, 3, 3, 3" in text and "These are interim looks" in text
    assert all(r.verdict.value.startswith("interim") for r in result.reading if r.name != "H1 smoothed")
    head, claims = text.split("## What this stage says")[1].split("## Table 2")[0], text.split("## The claims")[1]
    claims = claims.split("![fitness]")[0]
    for words in ("**Shown", "**Not shown", "rejected", "; equivalent,", "; not superior,"):  # no verdict words
        assert words not in head and words not in claims, words
    assert head.count("(interim look at n = 2/2 of the planned 3/3: no verdict before the planned counts)") == 3


def test_the_knockouts_are_tested_against_random_children_selected_as_the_real_ones(tmp_path):
    from analyses.knockout.matched_null import NullSettings

    study = _study(tmp_path, SYNTHETIC)
    result = replicate(study, rescoring=False, knockouts=True, null=NullSettings(draws=5, max_tries=300, batch=25))
    n = result.knockout_null
    assert [s.label for s in n.sets] == ["1", "2", "3", "4"]  # every set with body loci (1t's body is held)
    by_set = {s.label: s for s in result.knockouts.sets}
    for s in n.sets:
        body = [e for e in by_set[s.label].events if e.knockout.morphology_edits]
        assert len(s.null.events) == len(body) and [t.measure for t in s.tests] == ["body", "body", "body", "paper",
                                                                                   "control"]
        assert all(e.kept <= 5 and e.tries <= 300 for e in s.null.events)
        for e in s.null.events:  # every kept child beat the threshold: its gain is the paper's measure + control part
            assert all(p + c > e.threshold_gain for p, c in zip(e.null["paper"], e.null["control"], strict=True))
    write_replication(result, tmp_path / "rep")
    text = (tmp_path / "rep" / "README.md").read_text()
    head = text.split("## What this stage says")[1].split("## Table 2")[0]
    assert "- **Knockouts, set 2** (against random children of the same parent that, like the real ones" in head
    yardstick = next(s for s in n.sets if s.label == "4").tests[-1]  # the control part, beside the body's
    assert yardstick.measure == "control" and yardstick.test is not None
    assert (f"against the random children's: r_rb = {yardstick.test.r_rb.estimate:.2f}, p = {yardstick.test.p:.2g} "
            f"over {yardstick.runs} runs") in head
    assert "than random edits of as many loci" not in head  # the unselected null is no longer a headline
    assert "## Knockouts against selected random children" in text and "unselected null, no verdict" in text
    assert "Moebius body part plus the morphology x control interaction" in text
    from analyses.knockout.study import FIG5_TIERS

    _, meets = FIG5_TIERS[0]  # the Fig. 5 analogue's rate, counted here
    two = next(s for s in result.knockouts.sets if s.label == "2")
    like = sum(meets(e.knockout, e.origin) for e in two.events)
    assert f"- set 2: {like} of {len(two.events)} improvements are a mutant with a body edit" in text
    saved = json.loads((tmp_path / "rep" / "summary.json").read_text())["knockout_null"]
    assert [s["set"] for s in saved["sets"]] == ["1", "2", "3", "4"] and saved["settings"]["draws"] == 5
    assert (n.contrast is None) == (min(n.sets[1].primary.runs, n.sets[3].primary.runs) < 2)


def test_a_null_journal_gives_the_same_null_and_draws_only_what_it_lacks(tmp_path):
    from analyses.knockout.matched_null import NullSettings
    from analyses.knockout.null_journal import NullJournal

    study = _study(tmp_path, SYNTHETIC)
    settings = NullSettings(draws=5, max_tries=300, batch=25)
    fresh = replicate(study, rescoring=False, knockouts=True, null=settings).knockout_null
    journal = tmp_path / "null.jsonl"
    first = replicate(study, rescoring=False, knockouts=True, null=settings, null_journal=journal).knockout_null
    runs = len(NullJournal(journal).lines)
    assert runs >= 2 and first.sets == fresh.sets  # the same events, draws and tests, journal or not
    lines = journal.read_text().splitlines()
    journal.write_text("\n".join(lines[:-1]) + "\n" + lines[-1][:40])  # killed while writing the last run
    resumed = replicate(study, rescoring=False, knockouts=True, null=settings, null_journal=journal).knockout_null
    assert resumed.sets == fresh.sets and len(NullJournal(journal).lines) == runs
    assert journal.read_text().splitlines()[:-1] == lines[:-1]  # the whole lines kept as they were


def test_the_knockouts_and_the_null_show_their_progress_in_a_log(tmp_path, monkeypatch, capsys):
    from analyses.knockout.matched_null import NullSettings

    monkeypatch.setenv("LANDSCAPE_PROGRESS_SECONDS", "0")  # a line at every run, as a log gets one a minute
    study = _study(tmp_path, SYNTHETIC)
    replicate(study, rescoring=False, knockouts=True, null=NullSettings(draws=5, max_tries=300, batch=25),
              progress=True)
    err = capsys.readouterr().err
    assert "knockouts: " in err and "matched null: " in err and "genomes asked" in err
    assert "matched null: done" in err and "knockouts: done" in err


def test_each_variable_sets_most_fig5_like_improvement_is_drawn_with_its_paths(tmp_path):
    study = _study(tmp_path, BIPED.replace("population = 6", "population = 8").replace("generations = 1",
                                                                                       "generations = 4"))
    result = replicate(study, rescoring=False, knockouts=True)
    from analyses.knockout.study import fig5_choice

    (label, paths), = result.fig5  # set 2 alone: set 1's body is fixed, set 1t's held
    two = next(s for s in result.knockouts.sets if s.label == "2")
    event, _ = fig5_choice(two.events)
    k = event.knockout
    assert label == "2" and paths.event == event
    assert [(p.label, p.fitness) for p in paths.paths] == [("parent", k.parent_fitness), ("child", k.child_fitness),
                                                           ("child, morphology undone", k.morphology_undone_fitness)]
    written = {p.name for p in write_replication(result, tmp_path / "rep")}
    assert "fig5.png" in written and "![fig5](fig5.png)" in (tmp_path / "rep" / "README.md").read_text()
    saved = json.loads((tmp_path / "rep" / "summary.json").read_text())
    assert saved["fig5"] == [{"set": "2", "store": "set2-seed2.lineage", "individual": event.individual,
                              "generation": event.generation,
                              "paths": [{"label": p.label, "fitness": p.fitness} for p in paths.paths]}]
    rule = saved["scale"]["walker_rule"]
    assert [w["label"] for w in rule] == ["1", "2", "1t"]
    assert [w["stored"] for w in rule] == [sum(r.walker for r in result.runs.of(x)) for x in ("1", "2", "1t")]


def test_a_resumed_null_counts_only_the_runs_it_draws(tmp_path, monkeypatch, capsys):
    # the rate and ETA are of the runs drawn: runs read from the journal would make them look fast
    from analyses.knockout.matched_null import NullSettings
    from analyses.knockout.null_journal import NullJournal

    monkeypatch.setenv("LANDSCAPE_PROGRESS_SECONDS", "0")
    study = _study(tmp_path, SYNTHETIC)
    settings = NullSettings(draws=5, max_tries=300, batch=25)
    journal = tmp_path / "null.jsonl"
    replicate(study, rescoring=False, knockouts=True, null=settings, null_journal=journal)
    lines = journal.read_text().splitlines()
    runs = len(lines)
    journal.write_text(lines[0] + "\n")  # one run held, the others to draw
    capsys.readouterr()
    replicate(study, rescoring=False, knockouts=True, null=settings, null_journal=journal, progress=True)
    err = capsys.readouterr().err
    assert f"matched null: 1 of {runs} runs read from {journal}" in err
    assert f"matched null: {runs - 1}/{runs - 1} runs" in err and f"/{runs} runs" not in err
    assert len(NullJournal(journal).lines) == runs
