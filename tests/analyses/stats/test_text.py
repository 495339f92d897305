"""One line of text per test, with the numbers of the result it renders."""

import numpy as np
import pytest

from analyses.stats.equivalence import equivalence_test
from analyses.stats.multiplicity import holm
from analyses.stats.paired import compare_pairs
from analyses.stats.running_time import expected_running_time
from analyses.stats.text import render, render_family
from analyses.stats.two_groups import compare_groups
from landscape.errors import InputError

RNG = np.random.default_rng(3)
H1 = compare_groups(RNG.normal(0.5, 1, 10), RNG.normal(0, 1, 10), names=("set 2", "set 1"))
PAIRS = compare_pairs(RNG.normal(0.8, 1, 12), RNG.normal(0, 1, 12), names=("child", "parent"))
H4 = equivalence_test(RNG.normal(0, 1, 20), RNG.normal(0, 1, 20), names=("set 4", "set 3"))


def test_a_comparison_alone():
    line = render(H1)
    assert line.startswith(f"set 2 > set 1: A12 = {H1.a12.estimate:.2f} [{H1.a12.low:.2f}, {H1.a12.high:.2f}], "
                           f"p = {H1.p:.2g} (exact)")
    assert not H1.rejected
    assert line.endswith(f"; not rejected, smallest detectable A12 at n = 10/10: {H1.detectable:.2f}")
    assert "\n" not in line and "Holm" not in line


def test_in_a_family_the_verdict_and_the_detectable_effect_are_the_familys():
    family = holm([H1, PAIRS, H4], family="H1-H4")
    line = render(H1, family)
    assert f"Holm p = {family.adjusted_p(H1.label):.2g} (family: H1-H4, 3 tests)" in line
    assert line.endswith(f"smallest detectable A12 at n = 10/10 (alpha 0.05/3): {H1.detectable_at(0.05 / 3):.2f}")
    assert H1.detectable_at(0.05 / 3) > H1.detectable
    paired = render(PAIRS, family)
    assert paired.startswith("child > parent (paired): r_rb = ") and "12 nonzero pairs" in paired
    assert ("; rejected" in paired) == family.is_rejected(PAIRS.label)
    assert render_family(family).startswith("family H1-H4 (Holm, alpha 0.05, 3 tests): set 2 > set 1: p = ")


def test_an_equivalence_test_and_an_ert():
    line = render(H4)
    assert line.startswith("set 4 ~ set 3 (margin 0.21 in A12): A12 = ")
    interval = f"the TOST's 90% Brunner-Munzel interval [{H4.interval[0]:.2f}, {H4.interval[1]:.2f}]"
    assert f"{interval}, TOST p = {H4.p:.2g}" in line
    assert line.endswith("; equivalent, n = 20/20") == H4.equivalent
    far = equivalence_test([5, 6, 7, 8.0], [1, 2, 3, 4.5])
    assert render(far).endswith("not shown equivalent, and no margin under 0.5 could be at n = 4/4")
    ert = render(expected_running_time([100, None, 300, None], 1000, name="set 2", target="first real walker"))
    assert ert == "set 2, first real walker: ERT = 1,200 [200, inf] evaluations (2/4 runs hit)"


def test_degenerate_and_hopeless_cases_say_so():
    line = render(compare_groups([5.0, 6.0], [1.0, 2.0], names=("a", "b")))
    assert "A12 = 1.00 (every resample the same: no interval)" in line
    assert line.endswith("not rejected, no A12 is detectable at n = 2/2 (smallest possible p = 0.17)")


def test_a_test_outside_the_family_is_an_error():
    with pytest.raises(InputError, match="no test 'set 2 > set 1' in the family 'other'"):
        render(H1, holm({"x": 0.1}, family="other"))
    with pytest.raises(InputError, match="cannot render"):
        render(0.5)


def test_an_interim_line_gives_the_effect_and_no_verdict_and_non_superiority_names_its_primary():
    from analyses.stats import compare_groups, equivalence_test, holm, render, render_family

    rng = np.random.default_rng(4)
    x, y = rng.normal(size=12), rng.normal(size=12)
    g = compare_groups(x + 3, y, names=("a", "b"))
    fam = holm([g], family="F")
    assert "; rejected" in render(g, fam) and "(rejected)" in render_family(fam)
    interim = render(g, fam, verdict=False)
    assert "interim, no verdict before the planned counts" in interim and "rejected" not in interim
    assert f"A12 = {g.a12.estimate:.2f}" in interim and "(rejected)" not in render_family(fam, verdict=False)
    e = equivalence_test(x, y, names=("a", "b"), primary="non-superiority")
    assert e.primary_p == e.p_upper and holm([e], family="G").p == (e.p_upper,)
    line = render(e, holm([e], family="G"))
    assert f"the primary) p = {e.p_upper:.2g}" in line and f"TOST p = {e.p:.2g}" in line
    assert ("; not superior," in line) == (e.p_upper <= 0.05)
