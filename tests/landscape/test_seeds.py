"""The one home of keyed random streams gives the bits each old derivation gave."""

import numpy as np

from landscape.seeds import children, derived_seed, spawned, stream


def test_each_derivation_is_numpys_own_to_the_bit():
    a = spawned(7, 2, 5).random(4)
    assert np.array_equal(a, np.random.default_rng(np.random.SeedSequence(7, spawn_key=(2, 5))).random(4))
    assert np.array_equal(stream(7, 3, 1).random(4), np.random.default_rng([7, 3, 1]).random(4))
    assert np.array_equal(stream(7).random(4), np.random.default_rng(7).random(4))
    assert derived_seed(7, 4) == int(np.random.SeedSequence([7, 4]).generate_state(1, dtype=np.uint64)[0] >> 1)
    assert 0 <= derived_seed(2**62, 9) < 2**63
    kids = children(7, 3)
    assert [k.spawn_key for k in kids] == [(0,), (1,), (2,)] and kids[0].entropy == 7


def test_streams_named_apart_differ():
    draws = [spawned(1, 0, 0), spawned(1, 0, 1), spawned(1, 1, 0), stream(1, 0, 0), stream(1, 0, 1)]
    values = [g.random() for g in draws]
    assert len(set(values)) == len(values)
