"""Every random stream the project draws with a key, derived in one place from a seed.

A stream is named by what it is for (a run's generation, a walk's step, a climb's try), never by
the order in which it is asked for, so a resumed run, a worker process or another batch size draws
exactly what an unbroken serial run would. All derivations are NumPy's own:

* :func:`spawned` — ``SeedSequence(seed, spawn_key=key)``: the GA's stream of generation ``g`` of
  run ``r`` (key ``(r, g)``) since its first store, and the knockouts' null edits of a run;
* :func:`stream` — ``default_rng([seed, *key])`` (``default_rng(seed)`` without a key): the
  samplers' streams (walk steps, LON climbs and kicks, smoothing neighbours, synthetic families);
* :func:`derived_seed` — a new integer seed from ``[seed, *key]``: each walk and LON run of a study;
* :func:`children` — ``SeedSequence(seed).spawn(n)``: independent streams for n parts.

Their bits are fixed: each stored run and committed validation was drawn from one of them, so a
new derivation gets a new name here rather than a change to an old one. Statistical resampling
(bootstraps, power draws) takes ``default_rng(seed)`` directly, the same as :func:`stream` with no key.
"""

from __future__ import annotations

import numpy as np


def spawned(seed: int, *key: int) -> np.random.Generator:
    """The stream ``SeedSequence(seed, spawn_key=key)``."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=tuple(key)))


def stream(seed: int, *key: int) -> np.random.Generator:
    """The stream ``default_rng([seed, *key])``, or ``default_rng(seed)`` without a key."""
    return np.random.default_rng([seed, *key] if key else seed)


def derived_seed(seed: int, *key: int) -> int:
    """A non-negative 63-bit seed drawn from ``SeedSequence([seed, *key])``."""
    return int(np.random.SeedSequence([seed, *key]).generate_state(1, dtype=np.uint64)[0] >> 1)


def children(seed: int, n: int) -> list[np.random.SeedSequence]:
    """``n`` independent seed sequences spawned from ``seed``."""
    return np.random.SeedSequence(seed).spawn(n)
