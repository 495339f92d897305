"""Relabelling hidden neurons: the same network, found again, and what the rounding does to fitness."""

import numpy as np
import pytest

from analyses.bypass.align import align_hidden, network_loci
from landscape import SimConfig, bypass_problem, make_problem
from landscape.biped.body import JOINT_RANGES
from landscape.biped.controller import HIDDEN_PERMUTATIONS, Controller, permuted_weight_order


@pytest.mark.parametrize("perm", HIDDEN_PERMUTATIONS)
def test_a_relabelled_network_gives_the_same_outputs_up_to_rounding(perm):
    rng = np.random.default_rng(sum(perm))
    w = rng.uniform(-4, 4, 60)
    one, two = Controller(w, JOINT_RANGES), Controller(w[permuted_weight_order(perm)], JOINT_RANGES)
    worst = 0.0
    for _ in range(300):
        touch, angles = rng.choice([-1.0, 1.0], 2), rng.uniform(-0.6, 0.6, 6)
        worst = max(worst, float(np.max(np.abs(np.subtract(one.act(*touch, angles), two.act(*touch, angles))))))
    assert worst < 1e-12
    if perm == (0, 1, 2):
        assert worst == 0.0 and np.array_equal(permuted_weight_order(perm), np.arange(60))


def test_alignment_finds_the_relabelling_and_leaves_other_problems_alone():
    p = make_problem(2, SimConfig(max_steps=300))
    rng = np.random.default_rng(3)
    a = p.layout.random(rng)
    loci = network_loci(p.layout)
    b = a.copy()
    b[loci] = a[loci][permuted_weight_order((2, 0, 1))]
    al = align_hidden(p.layout, a, b)
    assert al.applies and al.distance_before > 1 and al.distance_after == 0.0 and np.array_equal(al.genome, a)
    # the body genes are not network genes: they stay
    assert np.array_equal(al.genome[p.layout.morphology_loci], b[p.layout.morphology_loci])
    # a relabelled random genome falls the same way up to rounding, which the gait's chaos can grow
    # (measured over 40 of them at 300 steps: median 4e-13, at most 8.3e-4 under PGS-20 x 5, 1.5e-8 under PGS-100)
    assert abs(p.evaluate(b).fitness - p.evaluate(a).fitness) < 1e-3
    syn = bypass_problem()
    other = align_hidden(syn.layout, np.zeros(3), np.ones(3) * 0.5)
    assert not other.applies and np.array_equal(other.genome, np.ones(3) * 0.5)
