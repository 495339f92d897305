"""One line of text per test, for reports: the effect, its interval, p, Holm's p and what it could see.

A line reads, for a comparison in a family::

    set 2 > set 1: A12 = 0.63 [0.48, 0.78], p = 0.04 (exact), Holm p = 0.12 (family: H1-H4, 4 tests);
    not rejected, smallest detectable A12 at n = 10/10 (alpha 0.05/4): 0.87

Within a family the verdict is the family's (Holm's p against its alpha), and the detectable effect
(or margin) is stated at Bonferroni's ``alpha / k``, the strictest step of Holm's procedure, so it
is an upper bound on what the family could have detected; alone, a test is judged at its own alpha.
An effect whose resamples were all equal (complete separation) is shown without an interval.
"""

from __future__ import annotations

from analyses.stats.effect_size import EffectSize
from analyses.stats.equivalence import EquivalenceTest, detectable_margin
from analyses.stats.multiplicity import HolmFamily
from analyses.stats.paired import PairedComparison
from analyses.stats.running_time import RunningTime
from analyses.stats.two_groups import GroupComparison
from landscape.errors import InputError

INTERIM = "interim, no verdict before the planned counts"
Result = GroupComparison | PairedComparison | EquivalenceTest | RunningTime


def _p(p: float) -> str:
    return f"{p:.2g}"


def _effect(effect: EffectSize) -> str:
    if effect.method == "degenerate":
        return f"{effect.name} = {effect.estimate:.2f} (every resample the same: no interval)"
    return f"{effect.name} = {effect.estimate:.2f} [{effect.low:.2f}, {effect.high:.2f}]"


def _tests(n: int) -> str:
    return "1 test" if n == 1 else f"{n} tests"


def _holm(label: str, family: HolmFamily | None) -> str:
    if family is None:
        return ""
    return f", Holm p = {_p(family.adjusted_p(label))} (family: {family.family}, {_tests(family.size)})"


def _level(family: HolmFamily | None) -> str:
    """The level a family's detectable effect is stated at (nothing for a test alone)."""
    return f" (alpha {family.alpha:g}/{family.size})" if family is not None and family.size > 1 else ""


def _comparison(r: GroupComparison | PairedComparison, family: HolmFamily | None, verdict: bool = True) -> str:
    if isinstance(r, GroupComparison):
        effect, sizes = r.a12, f"n = {r.n[0]}/{r.n[1]}"
    else:
        effect, sizes = r.r_rb, (f"{r.nonzero} nonzero pair" + ("" if r.nonzero == 1 else "s")
                          + (f" of {r.pairs}" if r.nonzero != r.pairs else ""))
    name = effect.name
    head = (f"{r.label}: {_effect(effect)}, p = {_p(r.p)} ({r.method})"
            f"{_holm(r.label, family)}")
    if not verdict:
        return f"{head}; {INTERIM}, {sizes}"
    rejected = family.is_rejected(r.label) if family is not None else r.rejected
    if rejected:
        return f"{head}; rejected, {sizes}"
    alpha = family.alpha / family.size if family is not None else r.alpha
    detectable = r.detectable_at(alpha) if family is not None else r.detectable
    if detectable is None:
        return (f"{head}; not rejected, no {name} is detectable at {sizes}{_level(family)} "
                f"(smallest possible p = {_p(r.smallest_p)})")
    return f"{head}; not rejected, smallest detectable {name} at {sizes}{_level(family)}: {detectable:.2f}"


def _equivalence(r: EquivalenceTest, family: HolmFamily | None, verdict: bool = True) -> str:
    interval = ("no interval (no spread)" if r.interval is None else
                f"the TOST's {1 - 2 * r.alpha:.0%} Brunner-Munzel interval [{r.interval[0]:.2f}, {r.interval[1]:.2f}]")
    upper = f"{r.names[0]} not above {r.names[1]} by A12 {0.5 + r.margin:g} or more"
    if r.primary == "non-superiority":  # the declared claim first, the two-sided equivalence beside it
        head = (f"{r.label} (margin {r.margin:g} in A12): {_effect(r.a12)}, {interval}, non-superiority "
                f"({upper}, the primary) p = {_p(r.p_upper)}{_holm(r.label, family)}, TOST p = {_p(r.p)}")
    else:
        head = (f"{r.label} (margin {r.margin:g} in A12): {_effect(r.a12)}, "
                f"{interval}, TOST p = {_p(r.p)}{_holm(r.label, family)}")
    sizes = f"n = {r.n[0]}/{r.n[1]}"
    if not verdict:
        return f"{head}; {INTERIM}, {sizes}"
    shown = family.is_rejected(r.label) if family is not None else r.primary_p <= r.alpha
    if r.primary == "non-superiority":
        both = ("a large effect either way is excluded too (TOST)" if r.equivalent else
                "a large effect the other way is not excluded (TOST not shown)")
        return (f"{head}; {'not superior' if shown else 'not shown not superior'}, {both}, {sizes}")
    if shown:
        return f"{head}; equivalent, {sizes}"
    alpha = family.alpha / family.size if family is not None else r.alpha
    margin = detectable_margin(*r.n, alpha=alpha, power=r.power) if family is not None else r.detectable_margin
    if margin is None:
        return f"{head}; not shown equivalent, and no margin under 0.5 could be at {sizes}{_level(family)}"
    return (f"{head}; not shown equivalent, smallest margin shown with power {r.power:g} at {sizes}"
            f"{_level(family)}: {margin:.2f}")


def _running_time(r: RunningTime) -> str:
    def num(v: float) -> str:
        return "inf" if v == float("inf") else f"{v:,.0f}"

    target = f", {r.target}" if r.target else ""
    return (f"{r.name or 'runs'}{target}: ERT = {num(r.ert)} [{num(r.low)}, {num(r.high)}] evaluations "
            f"({r.hits}/{r.runs} runs hit)")


def render(result: Result, family: HolmFamily | None = None, *, verdict: bool = True) -> str:
    """One line for ``result``; with ``family``, its Holm p and the family's verdict.

    With ``verdict=False`` (an interim look, short of a study's planned counts) the line gives the
    effect, its interval and p, says ``interim, no verdict``, and gives no verdict or detectable effect.

    Raises:
        InputError: ``result`` is not in ``family``, or is not a result of this package.
    """
    if isinstance(result, GroupComparison | PairedComparison):
        return _comparison(result, family, verdict)
    if isinstance(result, EquivalenceTest):
        return _equivalence(result, family, verdict)
    if isinstance(result, RunningTime):
        return _running_time(result)
    raise InputError(f"cannot render a {type(result).__name__}; give a comparison, an equivalence test or an ERT")


def render_family(family: HolmFamily, *, verdict: bool = True) -> str:
    """One line for a Holm family: each test's p, adjusted p and verdict (none with ``verdict=False``)."""
    tests = "; ".join(f"{label}: p = {_p(p)}, Holm p = {_p(a)}{' (rejected)' if r and verdict else ''}"
                      for label, p, a, r in zip(family.labels, family.p, family.adjusted, family.rejected, strict=True))
    return f"family {family.family} (Holm, alpha {family.alpha:g}, {_tests(family.size)}): {tests}"
