"""Epistasis arithmetic: interaction terms from every subset of edits, and sign-epistasis labels.

With ``n`` edits (mutations, or crossover segments) between a parent and its child, write
``f(T)`` for the fitness of the parent with the edits of subset ``T`` applied, so that
``f({})`` is the parent and ``f(all)`` the child. The interaction term of a subset ``S`` is the
Moebius inversion

    I(S) = sum over T subset of S of (-1)^(|S| - |T|) f(T),

the effect of ``S`` beyond everything its proper subsets explain, measured from the parent (the
"reference-based" or Taylor expansion of epistasis). ``I({i})`` is the additive effect of edit
``i`` on the parent, ``I({i, j})`` their pairwise interaction, and so on; the terms add up
exactly: ``f(all) - f({}) = sum over non-empty S of I(S)``.

Two groups of edits (morphology ``m`` and control ``k``) form a 2 x 2 factorial with
``f00 = f({})``, ``f10 = f(m)``, ``f01 = f(k)`` and ``f11 = f(m + k)``. Its interaction is
``f11 - f10 - f01 + f00``, and its sign-epistasis label follows Weinreich et al. (2005) and
Poelwijk et al. (2007): *none* (no interaction), *magnitude* (each group's effect keeps its
sign whatever the other group), *sign* (one group's effect changes sign with the other group
present), *reciprocal sign* (both do).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import numpy as np

Label = Literal["none", "magnitude", "sign", "reciprocal sign"]


def moebius(values: Sequence[float] | np.ndarray) -> np.ndarray:
    """Interaction terms of every subset from the fitness of every subset.

    Args:
        values: ``f(T)`` for every subset ``T`` of ``n`` edits, indexed by bit mask
            (bit ``i`` set means edit ``i`` is applied); ``2 ** n`` numbers.

    Returns:
        ``I(S)`` indexed the same way; ``I(0)`` is ``f({})``.
    """
    a = np.array(values, dtype=np.float64)
    size = a.size
    n = size.bit_length() - 1
    if size != 1 << n:
        raise ValueError(f"{size} values; expected 2 ** n, one per subset of n edits")
    for i in range(n):
        a = a.reshape(-1, 2, 1 << i)
        a[:, 1, :] -= a[:, 0, :]
        a = a.reshape(size)
    return a


def sign_label(f00: float, f10: float, f01: float, f11: float, *, tol: float = 1e-9) -> Label:
    """The sign-epistasis label of a 2 x 2 factorial (see the module docstring).

    Args:
        f00: Neither group applied (the parent).
        f10: Only the first group (morphology) applied.
        f01: Only the second group (control) applied.
        f11: Both applied (the child).
        tol: Interactions no larger than this in magnitude count as none, and effects no larger
            than this have no sign.
    """
    if abs(f11 - f10 - f01 + f00) <= tol:
        return "none"
    def flips(before: float, after: float) -> bool:  # a real change of sign, not float noise about 0
        return abs(before) > tol and abs(after) > tol and before * after < 0

    first_flips = flips(f10 - f00, f11 - f01)
    second_flips = flips(f01 - f00, f11 - f10)
    if first_flips and second_flips:
        return "reciprocal sign"
    if first_flips or second_flips:
        return "sign"
    return "magnitude"
