"""What the power curves validated: the budget a path search needs, and its detection rate, by landscape and body.

The power curves of ``docs/bypass.md`` (:mod:`analyses.bypass.power`) are measured once and kept here
as numbers, so that ``landscape bypass``, ``test-bypass`` and the reports can warn, before they spend
anything, when a budget is below the one at which a search was right in 90 % of bypasses with at
most 5 % false ones, and can weigh a run of no-bypass verdicts against the rate measured at its
budget. Apart from the curve itself, since reading them needs none of its machinery.
"""

from __future__ import annotations

from landscape.errors import InputError

TARGET_RATE, FALSE_MAX = 0.9, 0.05
"""What a validated budget must reach: right in 90 % of bypasses, a false bypass in at most 5 %."""

VALIDATED_REPLICATES = {"body": 3, "random": 5, "follow": 3}
"""Path searches a space at which the power curve ran each search: its detectors' replicates, and what
``landscape bypass --replicates`` is by default for the search (a validated budget holds at these)."""

VALIDATED = {"body": 790, "random": None, "follow": 2961}
"""The smallest budget a path search at which the power curve in ``docs/bypass.md`` found each search
right in at least 90 % of seeds, with at most 5 % false bypasses, at that budget and every larger one
(at its detector's replicates), on the smooth family: 790 a path is the new detector's share of 5,000
evaluations a detection (:func:`path_budget`); ``None``: at no budget measured (the random search, up
to 20,000). The follow search was not measured on the smooth family; its 2,961 (its share of 20,000)
is where it met the targets on the chaotic twin (:data:`CHAOTIC_MEASURED`), which is no easier."""

CHAOTIC_MEASURED: dict[str, dict[int, tuple[tuple[int, int], tuple[int, int]]]] = {
    "random": {459: ((0, 20), (0, 20)), 959: ((0, 20), (0, 20)), 1959: ((0, 20), (0, 20))},
    "body": {790: ((9, 20), (6, 20)), 1623: ((10, 20), (2, 20)), 3290: ((17, 20), (0, 20))},
    "follow": {711: ((12, 20), (0, 20)), 2961: ((19, 20), (0, 20))},
}
"""The chaotic twin's measurements (``docs/bypass.md``: the family with ``white=0.2``, 3 body loci,
one start), by search and budget a path: (right, tried) on the bypass member and (``bypass``
verdicts, tried) on the split twin. Where the biped lives, these decide (:func:`validated_budget`
with ``landscape="chaotic"``)."""

CHAOTIC_LOCI = 3
"""The body the chaotic twin was measured with (the family's default)."""

LANDSCAPES = ("smooth", "chaotic")
"""What a validated budget is read from: the smooth family, or its chaotic twin."""

DEFAULT_LANDSCAPE = "chaotic"
"""Where the advisor reads validated budgets and detection rates from unless told: the chaotic twin,
whose small-step spread is the biped's single start's (docs/bypass.md, a chaotic twin); the smooth
family's budgets are smaller, and hold only on a landscape as smooth as it."""

MEASURED_RIGHT = {
    3: {290: (0, 20), 790: (20, 20), 1623: (20, 20), 3290: (20, 20)},
    8: {790: (1, 20), 1623: (0, 20), 3290: (20, 20)},
}
"""The body search's bypass landscapes right over tried, by body loci and budget a path (3
replicates), as docs/bypass.md measured them on the family in 63 and 68 dimensions (20 seeds; with
8 body loci, ``--family n_morphology=8``): what a run of no bypass verdicts is weighed against
(:func:`detection_rate`; the bound: :func:`analyses.bypass.share.share_bound`). A body of 3 loci
is found from 790 a path, one of 8 (run set 4's) only from 3,290."""


def detection_rate(body_loci: int, budget: int, replicates: int = 3, *, landscape: str = DEFAULT_LANDSCAPE,
                   search: str = "body") -> tuple[int, int] | None:
    """Right over tried at the largest budget measured at or below ``budget`` for this many body loci.

    On the smooth family, the body search's (:data:`MEASURED_RIGHT`); on the chaotic twin
    (``landscape="chaotic"``), ``search``'s with 3 body loci (:data:`CHAOTIC_MEASURED`). None when
    nothing was measured at or below it, for another body size, or for other replicates than the
    power curve's (:data:`VALIDATED_REPLICATES`).

    Raises:
        InputError: On a landscape other than ``smooth`` or ``chaotic``.
    """
    if landscape not in LANDSCAPES:
        raise InputError(f"landscape {landscape!r}: expected one of {', '.join(LANDSCAPES)}")
    if landscape == "chaotic":
        chaotic = CHAOTIC_MEASURED.get(search, {}) if body_loci == CHAOTIC_LOCI else {}
        measured = {b: right for b, (right, _) in chaotic.items()}
    else:
        measured = MEASURED_RIGHT.get(body_loci, {}) if search == "body" else {}
    if not measured or replicates != VALIDATED_REPLICATES.get(search):
        return None
    below = [b for b in measured if b <= budget]
    return measured[max(below)] if below else None


def _met(right: tuple[int, int], false: tuple[int, int] | None = None) -> bool:
    return right[0] >= TARGET_RATE * right[1] and (false is None or false[0] <= FALSE_MAX * false[1])


def chaotic_validated_budget(search: str) -> int | None:
    """The smallest budget a path from which the search met both targets on the chaotic twin, at every larger one too.

    ``None`` when it met them at no budget measured, or was not measured.
    """
    measured = CHAOTIC_MEASURED.get(search, {})
    budgets = sorted(measured)
    good = [b for i, b in enumerate(budgets) if all(_met(*measured[c]) for c in budgets[i:])]
    return good[0] if good else None


def validated_budget(search: str, body_loci: int | None = None, *,
                     landscape: str = DEFAULT_LANDSCAPE) -> int | None:
    """The smallest budget a path from which the power curve found the search right in at least 90 %.

    On the smooth family (``landscape="smooth"``): with ``body_loci`` measured
    (:data:`MEASURED_RIGHT`), from that body's curve (every larger budget right too); otherwise the
    family's defaults (:data:`VALIDATED`). On the chaotic twin (``landscape="chaotic"``), where the
    biped's single start lives, the default: :func:`chaotic_validated_budget`, measured with 3 body loci; for
    another body measured on the smooth family (8 loci), the larger of that and the smooth family's for
    the body (a chaotic fitness makes no body easier), ``None`` when either is or the search was not
    measured with that body; a body measured nowhere gets the family's, as on the smooth family.

    Raises:
        InputError: On a landscape other than ``smooth`` or ``chaotic``.
    """
    if landscape not in LANDSCAPES:
        raise InputError(f"landscape {landscape!r}: expected one of {', '.join(LANDSCAPES)}")
    if landscape == "chaotic":
        chaotic = chaotic_validated_budget(search)
        if body_loci is None or body_loci == CHAOTIC_LOCI or chaotic is None:
            return chaotic
        if body_loci not in MEASURED_RIGHT:  # a body measured nowhere: the family's, as on the smooth family
            return chaotic
        smooth = validated_budget(search, body_loci) if search == "body" else None  # 8 loci: the body search's only
        return None if smooth is None else max(chaotic, smooth)
    measured = MEASURED_RIGHT.get(body_loci) if search == "body" and body_loci is not None else None
    if measured is None:
        return VALIDATED.get(search)
    budgets = sorted(measured)
    good = [b for i, b in enumerate(budgets) if all(_met(measured[c]) for c in budgets[i:])]
    return good[0] if good else None


def budget_warning(budget: int, replicates: int, search: str, body_loci: int | None = None, *,
                   landscape: str = DEFAULT_LANDSCAPE) -> str | None:
    """One line when a detection's budget is below the one the power curve validated, else ``None``.

    Args:
        budget: Evaluations a path search.
        replicates: Searches per space.
        search: ``body``, ``follow`` or ``random``.
        body_loci: The body's loci, when the curve was measured for that body (run set 4's 8 need more).
        landscape: ``smooth`` (the family) or ``chaotic`` (its chaotic twin, where the biped lives).
    """
    valid = validated_budget(search, body_loci, landscape=landscape)
    where = "" if landscape == "smooth" else " on the chaotic twin"
    if valid is None:
        return (f"warning: the {search} search was right in under 90 % of seeds, or gave over 5 % false bypasses, or "
                f"was not measured, at every budget of the power curve{where} (docs/bypass.md): a real bypass may well "
                "be missed")
    if budget * replicates < valid * VALIDATED_REPLICATES[search]:
        body = "" if body_loci is None or body_loci not in MEASURED_RIGHT else f" with {body_loci} body loci"
        return (f"warning: {budget} evaluations a path x {replicates} replicates is below the {valid} x "
                f"{VALIDATED_REPLICATES[search]} the power curve validated{where} for the {search} search{body} "
                "(docs/bypass.md); a real bypass may be missed")
    return None


