"""Vargha-Delaney A12: the probability that a draw from one group exceeds a draw from the other.

``A12(x, y) = (#{x_i > y_j} + #{x_i = y_j} / 2) / (m n)`` over every pair (Vargha & Delaney 2000):
0.5 is no effect, 1 is every x above every y. It is the Mann-Whitney U of ``x`` divided by
``m n``, so it is the effect size of exactly the test beside it; it is computed here from its
definition (every pair compared), and the tests check it against scipy's U. Vargha and Delaney call
0.56, 0.64 and 0.71 small, medium and large effects.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from analyses.stats import validate
from analyses.stats.effect_size import EffectSize, bootstrap_effect


def _a12(x: np.ndarray, y: np.ndarray, axis: int = -1) -> np.ndarray:
    """A12 along ``axis`` (vectorised over leading axes, for the bootstrap)."""
    x, y = np.moveaxis(x, axis, -1), np.moveaxis(y, axis, -1)
    d = x[..., :, None] - y[..., None, :]
    return (np.count_nonzero(d > 0, axis=(-2, -1)) + 0.5 * np.count_nonzero(d == 0, axis=(-2, -1))) / (
        x.shape[-1] * y.shape[-1])


def a12(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray) -> float:
    """The probability that a draw from ``x`` exceeds one from ``y``, ties counted half.

    Raises:
        InputError: Fewer than 2 values in a group, or a non-finite value.
    """
    return float(_a12(validate.sample(x, "x"), validate.sample(y, "y")))


def a12_effect(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray, *, confidence: float = 0.95,
               seed: int = 0) -> EffectSize:
    """A12 of ``x`` over ``y`` with its BCa bootstrap interval (each group resampled on its own).

    Raises:
        InputError: Fewer than 2 values in a group, a non-finite value, or a confidence outside (0, 1).
    """
    xs, ys = validate.sample(x, "x"), validate.sample(y, "y")
    return bootstrap_effect("A12", (xs, ys), _a12, confidence=validate.probability(confidence, "confidence"),
                            seed=seed)
