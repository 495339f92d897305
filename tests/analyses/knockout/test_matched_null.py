"""The selection-matched knockout null on landscapes whose answer is known.

When the real children are themselves random edits kept for beating a threshold, the matched null
must find nothing at run level, while the unmatched null (random edits not selected) finds the
selection; when the real body edits are chosen better than random ones, the matched null finds it.
"""

import numpy as np
import pytest

from analyses.knockout.edits import Edit, apply, decompose, plan
from analyses.knockout.matched_null import Improvement, NullSettings, matched_null, null_edits
from analyses.knockout.run_level import compare_sets, run_level_test
from analyses.stats import compare_pairs
from landscape.errors import InputError
from landscape.synthetic import rugged_problem

PROBLEM = rugged_problem(n_control=6, n_morphology=2, k=3, slope=0.5)
LAYOUT = PROBLEM.layout


def _fitness(genomes):
    return [PROBLEM.evaluate(g).fitness for g in genomes]


def _knockout(parent, edits):
    masks = plan(edits)
    return decompose(edits, dict(zip(masks, _fitness([apply(parent, edits, m) for m in masks]), strict=True)))


def _shape(rng, kind):
    body = Edit("morphology", (int(LAYOUT.morphology_loci[0]),), (0.0,), (0.0,), "b")
    control = Edit("control", tuple(int(i) for i in LAYOUT.control_loci[:2]), (0.0, 0.0), (0.0, 0.0), "c")
    return [body] if kind == "body" else [body, control]


def _events(seed, *, smart_body=False, runs=10, per_run=4):
    """Improvements whose children are random edits kept for beating the parent (smart: the body edit best of 8)."""
    rng = np.random.default_rng(seed)
    out = []
    for r in range(runs):
        for j in range(per_run):
            kind = "body" if j % 2 else "both"
            while True:
                parent = rng.uniform(-1, 1, len(LAYOUT))
                threshold = _fitness([parent])[0]
                for _ in range(200):
                    edits = null_edits(_shape(rng, kind), parent, LAYOUT, rng)
                    if smart_body:  # the body gene that does best on the parent alone, of 8 tries
                        b = edits[0]
                        options = [rng.uniform(-1, 1) for _ in range(8)]
                        scores = _fitness([apply(parent, [Edit(b.kind, b.loci, b.old, (v,), "")], 1) for v in options])
                        edits[0] = Edit(b.kind, b.loci, b.old, (options[int(np.argmax(scores))],), "smart")
                    child = apply(parent, edits, (1 << len(edits)) - 1)
                    if _fitness([child])[0] > threshold:
                        break
                else:
                    continue
                break
            out.append(Improvement(run=f"run{r}", key=(r, j), parent=parent, edits=tuple(edits), threshold=threshold,
                                   knockout=_knockout(parent, edits)))
    return out


def test_real_children_drawn_as_the_null_draws_them_show_nothing_while_the_unmatched_null_shows_selection():
    events = _events(1)
    null = matched_null(events, LAYOUT, _fitness, NullSettings(draws=20, batch=20))
    assert all(e.kept == 20 for e in null.events) and null.short == 0
    assert all(min(e.null["body"]) > e.threshold_gain for e in null.events if e.kind == "body")  # kept: selected
    for imp, e in zip(events, null.events, strict=True):  # the paper's measure: Moebius body part + interaction
        assert e.real["paper"] == pytest.approx(e.real["body"] + imp.knockout.interaction, abs=1e-12)
        # the landscape is separable (a sum over loci): no interaction, so the two measures agree draw by draw
        assert e.null["paper"] == pytest.approx(e.null["body"], abs=1e-9)
    matched = run_level_test(null.events, "body", "body", name="H0")
    assert matched.test.p > 0.05 and abs(matched.test.r_rb.estimate) < 0.6
    assert 0.3 < matched.mean_percentile < 0.7 and len(matched.draw_r_rb) == 20
    assert min(matched.draw_r_rb) < matched.test.r_rb.estimate < max(matched.draw_r_rb)
    rng = np.random.default_rng(5)  # the unmatched null: the same edits, not selected
    body = [e for e in events if e.kind == "body"]
    unselected = [_fitness([apply(e.parent, null_edits(e.edits, e.parent, LAYOUT, rng), 1)])[0]
                  - e.knockout.parent_fitness for e in body]
    old = compare_pairs([e.knockout.morphology_part for e in body], unselected, alternative="two-sided")
    assert old.p < 0.01 and old.r_rb.estimate > 0.8  # "better than random" is selection alone


def test_body_edits_chosen_better_than_random_are_found_at_run_level():
    smart = matched_null(_events(2, smart_body=True), LAYOUT, _fitness, NullSettings(draws=20, batch=20))
    plain = matched_null(_events(2), LAYOUT, _fitness, NullSettings(draws=20, batch=20))
    found = run_level_test(smart.events, "body", "all", name="smart")
    assert found.test.p < 0.01 and found.test.r_rb.estimate > 0.5 and found.mean_percentile > 0.7
    assert found.runs == 10 and found.events == 40
    both = run_level_test(smart.events, "control", "both", name="smart")  # the yardstick, beside the body's
    assert both.events == 20 and both.test is not None
    versus = compare_sets(smart.events, plain.events, ("smart", "plain"))
    assert versus.p < 0.05 and versus.a12.estimate > 0.5


def test_the_null_is_the_same_whatever_the_batches_are_evaluated_by_and_capped_by_its_tries():
    events = _events(3, runs=3, per_run=2)
    a = matched_null(events, LAYOUT, _fitness, NullSettings(draws=5, batch=7, seed=4))
    b = matched_null(events, LAYOUT, lambda gs: [f for g in gs for f in _fitness([g])], NullSettings(draws=5, batch=7,
                                                                                                      seed=4))
    assert a == b and a.evaluations == a.tries + 2 * 5 * sum(e.kind == "both" for e in a.events)
    capped = matched_null(events, LAYOUT, lambda gs: [-1.0] * len(gs), NullSettings(draws=5, max_tries=9, batch=4))
    assert all(e.kept == 0 and e.tries == 9 for e in capped.events) and capped.short == len(capped.events)
    assert run_level_test(capped.events, "body", "all", name="x").test is None
    with pytest.raises(InputError):
        NullSettings(draws=0)
