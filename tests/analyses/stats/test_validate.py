"""Bad input: one clear line naming what is wrong, raised as landscape's InputError, from every entry point."""

import numpy as np
import pytest

from analyses.stats import (
    a12,
    compare_groups,
    compare_pairs,
    detectable_a12,
    detectable_margin,
    ecdf,
    equivalence_test,
    expected_running_time,
    holm,
    mann_whitney_power,
    wilcoxon_power,
)
from landscape.errors import InputError

X, Y = [1.0, 2.0, 3.0], [2.0, 3.0, 4.0]

CASES = [
    (lambda: compare_groups(X, Y, alpha=0), "alpha must lie strictly between 0 and 1"),
    (lambda: compare_groups(X, Y, alpha=1), "alpha must lie strictly between 0 and 1"),
    (lambda: compare_groups(X, Y, alpha=float("nan")), "alpha must lie strictly between 0 and 1"),
    (lambda: compare_groups(X, Y, alpha="high"), "alpha must be a number"),
    (lambda: compare_groups(X, Y, confidence=1.5), "confidence must lie strictly between 0 and 1"),
    (lambda: compare_groups([1.0], Y, names=("set 2", "set 1")), "group 'set 2' has 1 value"),
    (lambda: compare_groups(X, [1.0, np.nan, 2.0]), "holds nan at position 1"),
    (lambda: compare_groups(X, Y, alternative="bigger"), "alternative must be one of greater, less, two-sided"),
    (lambda: compare_groups(X, Y, names="set 2"), "names must be two group names"),
    (lambda: compare_groups(np.ones((2, 2)), Y), "flat sequence"),
    (lambda: a12([], Y), "has 0 value"),
    (lambda: compare_pairs([1.0, 2.0, 3.0], [1.0, 2.0]), "as many 'after' as 'before'"),
    (lambda: compare_pairs([1.0, float("inf")], [1.0, 2.0]), "holds inf"),
    (lambda: equivalence_test(X, Y, margin=0.5), "margin (in A12 units) must lie strictly between 0 and 0.5"),
    (lambda: equivalence_test(X, Y, margin=-0.1), "margin (in A12 units) must lie strictly between 0 and 0.5"),
    (lambda: equivalence_test(X, Y, alpha=0.6), "alpha (of each one-sided test) must lie strictly between 0 and 0.5"),
    (lambda: detectable_margin(10, 10, power=1.0), "power must lie strictly between 0 and 1"),
    (lambda: holm({}, family="H1-H4"), "holds no tests"),
    (lambda: holm({"a": 1.2}, family="H1-H4"), "the p of 'a' is 1.2"),
    (lambda: holm({"a": float("nan")}, family="H1-H4"), "the p of 'a' is nan"),
    (lambda: holm({"a": 0.1}, family=" "), "needs a name"),
    (lambda: holm({"a": "low"}, family="f"), "must be a number in [0, 1]"),
    (lambda: holm({"a": 0.1}, family="f", alpha=0), "alpha must lie strictly between 0 and 1"),
    (lambda: holm([compare_groups(X, Y), compare_groups(Y, X, names=("x", "y"))], family="f"), "holds 'x > y' twice"),
    (lambda: mann_whitney_power(1.2, 10, 10), "A12 must lie in [0, 1]"),
    (lambda: mann_whitney_power(0.7, 1, 10), "at least 2 values"),
    (lambda: wilcoxon_power(-1.5, 10), "r_rb must lie in [-1, 1]"),
    (lambda: detectable_a12(10, 10, alpha=1.5), "alpha must lie strictly between 0 and 1"),
    (lambda: ecdf([np.nan, 1.0]), "holds nan"),
    (lambda: expected_running_time([10], 100), "at least 2 runs"),
    (lambda: expected_running_time([10, 20], [100]), "one budget for every run"),
    (lambda: expected_running_time([10, 200], 100), "run 1 hit the target at 200 evaluations, beyond its budget"),
    (lambda: expected_running_time([10, -1], 100), "evaluation counts >= 0"),
    (lambda: expected_running_time([10, 20], 0), "budgets must be positive"),
]


@pytest.mark.parametrize(("call", "message"), CASES, ids=[m for _, m in CASES])
def test_bad_input_is_one_clear_line(call, message):
    with pytest.raises(InputError) as caught:
        call()
    assert message in str(caught.value) and "\n" not in str(caught.value)
