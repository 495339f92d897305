"""Knockout arithmetic: Moebius terms, sign labels, and exact recovery on a planted polynomial."""

import itertools

import numpy as np
import pytest

from analyses.knockout.edits import Edit, apply, decompose, mutation_edits, plan, segment_edits
from analyses.knockout.epistasis import moebius, sign_label
from landscape.synthetic import multilinear_of, multilinear_problem


def test_moebius_terms_add_up_and_invert():
    rng = np.random.default_rng(1)
    values = rng.normal(size=1 << 5)
    terms = moebius(values)
    assert terms[0] == values[0]
    assert terms[1:].sum() == pytest.approx(values[-1] - values[0], abs=1e-12)
    for mask in range(1 << 5):  # f(T) = sum of I(S) over S subset of T
        assert sum(terms[s] for s in range(1 << 5) if s & mask == s) == pytest.approx(values[mask], abs=1e-12)
    with pytest.raises(ValueError, match="2 \\*\\* n"):
        moebius([1.0, 2.0, 3.0])


@pytest.mark.parametrize(("f", "label"), [
    ((0, 1, 2, 3), "none"),             # additive
    ((0, 1, 2, 5), "magnitude"),        # both still help, more together
    ((0, -1, 2, 3), "sign"),            # morphology hurts alone, helps with control
    ((0, -1, -2, 3), "reciprocal sign"),  # each hurts alone, together they help
])
def test_sign_labels(f, label):
    assert sign_label(*map(float, f)) == label


def _mutant(problem, rng, loci):
    parent = rng.uniform(-1, 1, len(problem.layout))
    child = parent.copy()
    child[loci] = rng.uniform(-1, 1, len(loci))
    return parent, child


def _evaluate(problem, parent, edits, masks):
    return {m: problem.evaluate(apply(parent, edits, m)).fitness for m in masks}


def test_decomposition_recovers_planted_effects_exactly():
    problem = multilinear_problem(n_control=8, n_morphology=3, seed=4, order=3, terms=40)
    poly = multilinear_of(problem)
    rng = np.random.default_rng(0)
    morph = [int(i) for i in problem.layout.morphology_loci[:2]]
    loci = sorted([*morph, *[int(i) for i in problem.layout.control_loci[[0, 2, 4, 7]]]])
    parent, child = _mutant(problem, rng, loci)
    edits = mutation_edits(parent, child, problem.layout)
    assert [e.loci[0] for e in edits] == loci and sum(e.kind == "morphology" for e in edits) == 2
    k = decompose(edits, _evaluate(problem, parent, edits, plan(edits)))
    new = {i: child[i] for i in loci}
    for e in k.edits:
        assert e.additive == pytest.approx(poly.interaction(parent, new, e.loci), abs=1e-12)
    assert k.interactions is not None and len(k.interactions) == 2 ** 6 - 1 - 6
    for idx, value in k.interactions:
        assert value == pytest.approx(poly.interaction(parent, new, tuple(loci[i] for i in idx)), abs=1e-12)
    # the 2 x 2 parts are sums of the planted terms by kind
    def part(pred):
        return sum(poly.interaction(parent, new, s) for r in range(1, 7) for s in itertools.combinations(loci, r)
                   if pred(set(s)))
    assert k.morphology_part == pytest.approx(part(lambda s: s <= set(morph)), abs=1e-12)
    assert k.control_part == pytest.approx(part(lambda s: not s & set(morph)), abs=1e-12)
    assert k.interaction == pytest.approx(part(lambda s: s & set(morph) and s - set(morph)), abs=1e-12)
    assert k.gain == pytest.approx(k.morphology_part + k.control_part + k.interaction, abs=1e-12)
    assert k.child_fitness == problem.evaluate(child).fitness and k.evaluations == 64


def test_crossover_segments_split_by_kind():
    problem = multilinear_problem(n_control=8, n_morphology=3, seed=2)
    poly = multilinear_of(problem)
    rng = np.random.default_rng(3)
    p1, p2 = rng.uniform(-1, 1, (2, len(problem.layout)))
    point = 5
    child = np.concatenate([p1[:point], p2[point:]])
    edits = segment_edits(p1, child, problem.layout)
    morph_loci = tuple(int(i) for i in problem.layout.morphology_loci if i >= point)
    control_loci = tuple(int(i) for i in problem.layout.control_loci if i >= point)
    assert [(e.kind, e.loci) for e in edits] == [("morphology", morph_loci), ("control", control_loci)]
    k = decompose(edits, _evaluate(problem, p1, edits, plan(edits)))
    new = {i: child[i] for i in range(point, len(child))}
    everything = [s for r in range(1, len(new) + 1) for s in itertools.combinations(sorted(new), r)]
    morph_part = sum(poly.interaction(p1, new, s) for s in everything if set(s) <= set(morph_loci))
    assert k.morphology_part == pytest.approx(morph_part, abs=1e-12)
    assert k.gain == pytest.approx(k.morphology_part + k.control_part + k.interaction, abs=1e-12)
    assert k.morphology_undone_fitness == problem.evaluate(apply(p1, edits, 2)).fitness  # control segment only


def test_many_edits_fall_back_to_singles_and_groups():
    problem = multilinear_problem(n_control=12, n_morphology=2, seed=5)
    rng = np.random.default_rng(6)
    parent, child = _mutant(problem, rng, list(range(12)))
    edits = mutation_edits(parent, child, problem.layout)
    masks = plan(edits, max_subset_edits=10)
    assert len(masks) == len(set(masks)) <= 4 + 2 * 12
    k = decompose(edits, _evaluate(problem, parent, edits, masks))
    assert k.interactions is None and len(k.edits) == 12
    assert k.gain == pytest.approx(k.morphology_part + k.control_part + k.interaction, abs=1e-12)


def test_fig5_numbers_map_onto_the_fields():
    edits = [Edit("morphology", (10,), (0.0,), (1.0,), "m"), *[Edit("control", (i,), (0.0,), (1.0,), "c")
                                                                 for i in range(7)]]
    full, morph = (1 << 8) - 1, 1
    fitness = {1 << i: 15.5 for i in range(8)} | {full ^ (1 << i): 20.0 for i in range(8)}
    fitness |= {0: 15.03, full: 23.17, full ^ morph: 20.87, morph: 14.0}  # the paper's three, and f10
    k = decompose(edits, fitness)
    assert k.paper_morphology_contribution == pytest.approx(2.3)
    assert k.paper_control_contribution == pytest.approx(5.84)
    assert k.morphology_undone_fitness == 20.87 and k.control_undone_fitness == 14.0
    assert k.label == "sign"  # morphology hurts the parent (-1.03) but helps the child (+2.3)


def test_fig5_paths_that_coincide_stay_distinguishable():
    import matplotlib.pyplot as plt

    from analyses.knockout.figure import draw_paths

    t = np.column_stack([np.linspace(0, 1, 50), np.linspace(0, 5, 50), np.full(50, 9.0)])
    moved = t + np.array([0.0, 1.0, 0.0])
    fig = draw_paths([("parent", t, 5.0), ("child", moved, 6.0), ("child, morphology undone", t.copy(), 5.0)])
    ax = fig.axes[0]
    texts = [x.get_text() for x in ax.get_legend().get_texts()]
    assert texts[2] == "child, morphology undone: 5.00 ul (the same path as the parent)"
    styles = {str(line.get_linestyle()) for line in ax.get_lines() if len(line.get_xdata()) > 1}
    assert len(styles) == 3  # three dash patterns: a path drawn over another still shows
    plt.close(fig)
