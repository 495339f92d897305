"""The verdict rules, the difference and its interval, against barriers worked by hand."""

import pytest

from analyses.bypass.verdict import decide
from landscape.errors import InputError


def test_the_best_rule_takes_the_lowest_barrier_of_each_space():
    v = decide([1.0, 1.0, 0.98], [1.0, 0.1, 0.9], rule="best", tolerance=0.05, lower=2.0)
    assert v.verdict == "bypass" and v.frozen == 0.98 and v.free == 0.1
    assert v.difference == pytest.approx(0.88) and v.relative == pytest.approx(0.44)
    low, high = v.interval
    assert low <= v.relative <= high and low == pytest.approx(0.0, abs=0.02)  # a draw without replicate 2 finds none


def test_the_median_rule_misses_what_one_replicate_found():
    v = decide([1.0, 1.0, 0.98], [1.0, 0.1, 0.9], rule="median", tolerance=0.05, lower=2.0)
    assert v.verdict == "no bypass (barrier in both)" and v.frozen == 1.0 and v.free == 0.9
    assert v.spread == pytest.approx(0.45)  # the free barriers' interquartile range, larger than the difference


def test_control_path_high_and_barrier_in_both():
    assert decide([0.01, 0.2], [0.0, 0.0], tolerance=0.05, lower=1.0).verdict == "no bypass (control path high)"
    v = decide([0.5, 0.6], [0.49, 0.6], tolerance=0.05, lower=1.0)
    assert v.verdict == "no bypass (barrier in both)" and v.free == 0.49
    # a free barrier above its frozen partner counts the frozen path, which is a free path too
    assert decide([0.5], [0.7], tolerance=0.05, lower=1.0).free == 0.5


def test_one_replicate_has_no_interval_and_a_non_positive_end_is_absolute():
    v = decide([0.8], [0.1], tolerance=0.05, lower=-3.0)
    assert v.interval is None and v.scale == 1.0 and v.relative == pytest.approx(0.7)


@pytest.mark.parametrize(("kwargs", "fragment"), [
    ({"tolerance": -0.1}, "a tolerance of -0.1"),
    ({"tolerance": float("nan")}, "a tolerance of nan"),
    ({"alpha": 0.0}, "an alpha of 0.0"),
    ({"alpha": 1.5}, "an alpha of 1.5"),
    ({"rule": "mean"}, "verdict rule 'mean'"),
])
def test_bad_settings_are_one_clear_line(kwargs, fragment):
    with pytest.raises(InputError, match=fragment) as err:
        decide([1.0, 0.9], [0.5, 0.4], **({"tolerance": 0.05, "lower": 1.0} | kwargs))
    assert "\n" not in str(err.value)
    with pytest.raises(InputError, match="as many of each"):
        decide([1.0, 0.9], [0.5], tolerance=0.05, lower=1.0)
