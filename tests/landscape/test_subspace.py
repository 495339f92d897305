"""Subspaces: loci held, the rest free; morphology frozen is the fixed-morphology side of a comparison."""

import json

import numpy as np
import pytest

from landscape import (
    SimConfig,
    check_problem,
    freeze,
    freeze_morphology,
    make_problem,
    rebuild,
    run_set_of,
)
from landscape.synthetic import bypass_problem


def test_set_2_with_its_body_at_the_midpoints_is_set_1_to_the_bit():
    """Run set 1 is, by the paper's definition, run set 2's controller space with the body at its midpoints."""
    config = SimConfig(max_steps=300)
    set1, frozen = make_problem(1, config), freeze_morphology(make_problem(2, config))
    assert frozen.layout == set1.layout and frozen.name == "biped-set2/morphology-midpoint"
    rng = np.random.default_rng(2)
    for _ in range(3):
        g = rng.uniform(-1, 1, 60)
        a, b = set1.evaluate(g), frozen.evaluate(g)
        assert (a.fitness.hex(), a.steps, a.halt, a.gait) == (b.fitness.hex(), b.steps, b.halt, b.gait)


def test_a_frozen_evolved_body_holds_its_genes_and_round_trips():
    whole = make_problem(4, SimConfig(max_steps=60))
    body = whole.layout.random(np.random.default_rng(7))
    sub = freeze_morphology(whole, body)
    assert len(sub.layout) == 60 and run_set_of(sub.describe()) == 4
    control = np.random.default_rng(8).uniform(-1, 1, 60)
    embedded = sub.embed(control)
    assert np.array_equal(embedded[whole.layout.morphology_loci], body[whole.layout.morphology_loci])
    assert np.array_equal(sub.project(embedded), control)
    assert sub.evaluate(control).fitness.hex() == whole.evaluate(embedded).fitness.hex()
    twin = rebuild(json.loads(json.dumps(sub.describe())))
    assert twin.evaluate(control).fitness.hex() == sub.evaluate(control).fitness.hex()
    assert len(check_problem(sub, samples=1)) == 7


def test_a_subspace_of_a_subspace_and_of_a_synthetic_problem():
    p = bypass_problem(60, 4)
    sub = freeze(freeze_morphology(p), [0, 1], [0.5, -0.5], label="two-held")
    assert len(sub.layout) == 58 and sub.name == "bypass-60c4m/morphology-midpoint/two-held"
    check_problem(sub, samples=2)


@pytest.mark.parametrize(("loci", "values", "message"), [
    ([0, 0], [0.1, 0.2], "distinct loci"),
    ([70], [0.0], "distinct loci"),
    ([0], [1.5], "must lie in"),
    ([0, 1], [0.0], "one value per locus"),
])
def test_bad_subspaces_are_refused(loci, values, message):
    with pytest.raises(ValueError, match=message):
        freeze(bypass_problem(), loci, values)


def test_a_problem_without_a_body_has_no_morphology_to_freeze():
    with pytest.raises(ValueError, match="no morphological locus"):
        freeze_morphology(make_problem(1))
