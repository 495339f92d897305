"""The funnel landscapes: which funnel holds a genome, by construction."""

import numpy as np
import pytest

from landscape import funnel_problem, rugged_problem
from landscape.funnels import funnel_of


def test_the_funnel_of_a_genome_is_the_higher_cone():
    two = funnel_problem(n_control=60, funnels=2, second=0.95, amplitude=0.3)
    assert funnel_of(two, np.full(60, 0.5)) == 0 and funnel_of(two, np.full(60, -0.5)) == 1
    # halfway the global cone is higher (1 against 0.95 at equal distance)
    assert funnel_of(two, np.zeros(60)) == 0
    # nearer the local top by more than the height difference: the local funnel
    near = np.full(60, -0.5) + 0.1
    assert funnel_of(two, near) == 1
    assert two.evaluate(np.full(60, 0.5)).fitness > two.evaluate(np.full(60, -0.5)).fitness  # the global is higher
    assert funnel_of(funnel_problem(n_control=60, funnels=1), np.full(60, -0.5)) == 0


def test_other_problems_and_lengths_are_refused():
    with pytest.raises(ValueError, match="not a funnel problem"):
        funnel_of(rugged_problem(n_control=2, n_morphology=0), np.zeros(2))
    with pytest.raises(ValueError, match="a genome of 3 loci"):
        funnel_of(funnel_problem(n_control=2), np.zeros(3))
