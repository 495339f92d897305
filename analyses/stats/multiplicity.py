"""Holm's correction over a named family of tests, so that a report's verdicts survive multiplicity.

Holm (1979): sort the family's k p-values, multiply the i-th smallest (from 0) by ``k - i``, make the
results non-decreasing in that order and cap them at 1; a test is rejected when its adjusted p is at
most alpha. It controls the chance of any false rejection in the family at alpha, as Bonferroni does,
while rejecting at least as often. A family is named (``H1-H4``, ``network metrics``) because a
corrected p means nothing without the tests it was corrected over; the tests check the adjustment
against statsmodels' ``multipletests(method='holm')``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any, Protocol

import numpy as np

from analyses.stats import validate
from landscape.errors import InputError


class Tested(Protocol):
    """Anything with a label and a p: every comparison result of this package."""

    label: str
    p: float


@dataclass(frozen=True)
class HolmFamily:
    """A family of tests with their Holm-adjusted p-values.

    Attributes:
        family: The family's name, as reports state it (``H1-H4``).
        labels: Each test's label, in the order given.
        p: Each test's own p.
        adjusted: Each test's Holm-adjusted p.
        rejected: ``adjusted <= alpha``.
        alpha: The family-wise level.
    """

    family: str
    labels: tuple[str, ...]
    p: tuple[float, ...]
    adjusted: tuple[float, ...]
    rejected: tuple[bool, ...]
    alpha: float

    @property
    def size(self) -> int:
        """The number of tests in the family."""
        return len(self.labels)

    def adjusted_p(self, label: str) -> float:
        """The Holm-adjusted p of the test ``label``.

        Raises:
            InputError: No test of that label in the family.
        """
        return self.adjusted[self._index(label)]

    def is_rejected(self, label: str) -> bool:
        """Whether the test ``label`` is rejected within the family."""
        return self.rejected[self._index(label)]

    def _index(self, label: str) -> int:
        if label not in self.labels:
            raise InputError(f"no test {label!r} in the family {self.family!r}; it holds {', '.join(self.labels)}")
        return self.labels.index(label)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def holm_adjust(p: Sequence[float] | np.ndarray) -> np.ndarray:
    """Holm-adjusted p-values, in the order given."""
    values = np.asarray(p, dtype=float)
    order = np.argsort(values, kind="stable")
    steps = (len(values) - np.arange(len(values))) * values[order]
    adjusted = np.empty_like(values)
    adjusted[order] = np.minimum(np.maximum.accumulate(steps), 1.0)
    return adjusted


def holm(tests: Mapping[str, float] | Sequence[Tested], *, family: str, alpha: float = 0.05) -> HolmFamily:
    """Holm's correction over ``tests``, a family named ``family``.

    Args:
        tests: ``{label: p}``, or results with ``label`` and ``p`` (comparisons, equivalence tests; an
            equivalence test gives its declared primary's p, ``primary_p``).
        family: The family's name, stated wherever an adjusted p is.
        alpha: The family-wise level.

    Raises:
        InputError: No tests, a label twice, a p outside [0, 1] or NaN, alpha outside (0, 1), no name.
    """
    pairs = (list(tests.items()) if isinstance(tests, Mapping)
             else [(t.label, getattr(t, "primary_p", t.p)) for t in tests])
    if not pairs:
        raise InputError(f"the family {family!r} holds no tests; give at least one label and its p")
    if not str(family).strip():
        raise InputError("a Holm family needs a name (the claims it covers, such as 'H1-H4')")
    labels = tuple(str(label) for label, _ in pairs)
    twice = sorted({label for label in labels if labels.count(label) > 1})
    if twice:
        raise InputError(f"the family {family!r} holds {twice[0]!r} twice; give each test a distinct label")
    try:
        p = np.array([float(v) for _, v in pairs])
    except (TypeError, ValueError):
        raise InputError(f"every p of the family {family!r} must be a number in [0, 1]") from None
    bad = np.flatnonzero(~((p >= 0) & (p <= 1)))
    if len(bad):
        raise InputError(f"the p of {labels[bad[0]]!r} is {p[bad[0]]}; a p-value lies in [0, 1]")
    level = validate.probability(alpha, "alpha")
    adjusted = holm_adjust(p)
    return HolmFamily(family=str(family), labels=labels, p=tuple(float(v) for v in p),
                      adjusted=tuple(float(v) for v in adjusted), rejected=tuple(bool(v <= level) for v in adjusted),
                      alpha=level)
