"""What the power curves validated: a path search's budget and detection rate, by landscape, body and smoothing.

The power curves of ``docs/bypass.md`` (:mod:`analyses.bypass.power`) are measured once and kept here
as numbers, so that ``landscape bypass``, ``test-bypass`` and the reports can warn, before they spend
anything, when a budget is below the one at which a search was right in 90 % of bypasses with at
most 5 % false ones, and can weigh a run of no-bypass verdicts against the rate measured at its
budget. Apart from the curve itself, since reading them needs none of its machinery.

Two landscapes are read: the smooth family, and the chaotic twin that matches today's biped (the
family with ``white=0.5``, whose small-step spread is the biped's at one and three starts). On the
chaotic twin a rate holds only for the smoothing it was measured at (the starts searched on and
the starts profiled on): one start there hides nearly every bypass.
"""

from __future__ import annotations

from landscape.errors import InputError
from landscape.problem import Problem, Simulated, Smoothable

TARGET_RATE, FALSE_MAX = 0.9, 0.05
"""What a validated budget must reach: right in 90 % of bypasses, a false bypass in at most 5 %."""

VALIDATED_REPLICATES = {"body": 3, "random": 5, "follow": 3}
"""Path searches a space at which the power curve ran each search: its detectors' replicates, and what
``landscape bypass --replicates`` is by default for the search (a validated budget holds at these)."""

VALIDATED = {"body": 790, "random": None, "follow": 2961}
"""The smallest budget a path search at which the power curve in ``docs/bypass.md`` found each search
right in at least 90 % of seeds, with at most 5 % false bypasses, at that budget and every larger one
(at its detector's replicates), on the smooth family: 790 a path is the body curve's share of 5,000
evaluations a detection (:func:`analyses.bypass.power.path_budget`); ``None``: at no budget measured
(the random search, up to 20,000); 2,961 is the follow search's share of 20,000, where it was right
in 20 of 20 with no false bypass in 60 (``reports/bypass-widened/h-defaults``; the body curve, 19 of 20
at 790 in ``h-smooth-new``)."""

CHAOTIC_FAMILY = {"white": 0.5}
"""The chaotic twin the advisor reads: the family with white noise of half f(A) a step, whose
small-step spread (0.352 / 0.203 / 0.186 of fitness at 1 / 3 / 5 starts) is today's biped's
(0.321 / 0.230 / 0.121 over 16 of the replication's final bests; docs/bypass.md)."""

Measured = dict[int, tuple[tuple[int, int], tuple[int, int]]]
"""By budget a path: (right, tried) on the bypass member and (``bypass`` verdicts, tried) on the split twin."""

CHAOTIC_MEASURED: dict[tuple[str, int, int, int], Measured] = {
    ("follow", 3, 1, 5): {2961: ((3, 20), (0, 20))},
    ("follow", 3, 5, 15): {1460: ((18, 20), (0, 20)), 2961: ((18, 20), (0, 20)), 5960: ((16, 20), (0, 20))},
    ("follow", 8, 5, 15): {1460: ((17, 20), (0, 20)), 2961: ((17, 20), (0, 20)), 5960: ((17, 20), (0, 20))},
}
"""The chaotic twin's measurements (:data:`CHAOTIC_FAMILY`, 20 seeds), by (search, body loci, starts searched
on, starts profiled on): what was right and falsely a bypass at each budget a path, at the search's
replicates. The follow search of 8237a65 (CMA-ES in fixed-order arithmetic with the main class's
step-size rule; with 4 body loci or more, the march's body along the end-dip line):
``reports/bypass-widened/h-chaotic05-s5m15``, ``h-chaotic05-s5m15-body8``, ``h-chaotic05-s1m5`` (their
control and no-ridge twins: 0 of 40 false at 20,000 a detection each). Nothing else was measured on
this twin with this search (the body curve and the random search, on its predecessor only); where
the biped lives, these decide."""


CHAOTIC_LOCI = 3
"""The body the chaotic twin was measured with first (the family's default)."""

SIMULATED_SMOOTHING = (5, 15)
"""Starts searched on and starts profiled on by default for a simulated problem (``test-bypass``,
``bypass``, ``report-engines``): the smoothing at which the follow search was measured best on the
chaotic twin (3 body loci: 18, 18 and 16 of 20 at 1,460, 2,961 and 5,960 a path; 8: 17 of 20 at
each); searched on one start, 3 of 20."""



def smoothing_for(problem: Problem, starts: int | None, measure_starts: int | None) -> tuple[int, int | None]:
    """(starts searched on, starts profiled on or None: as searched): the ones given, else by problem.

    A simulated problem that can be smoothed defaults to :data:`SIMULATED_SMOOTHING` (searched over
    as many starts as asked, it is profiled over 15 unless that is fewer); any other to the starts it
    is scored on already (its physics' ``starts``, else one).
    """
    default = isinstance(problem, Simulated) and isinstance(problem, Smoothable)
    k = starts if starts is not None else SIMULATED_SMOOTHING[0] if default else own_starts(problem)
    m = (measure_starts if measure_starts is not None else
         SIMULATED_SMOOTHING[1] if default and k < SIMULATED_SMOOTHING[1] else None)
    return k, m


def own_starts(problem: Problem) -> int:
    """The starts a problem is scored on as it is: its physics' ``starts``, else one."""
    return int(problem.physics().get("starts", 1)) if isinstance(problem, Simulated) else 1


LANDSCAPES = ("smooth", "chaotic")
"""What a validated budget is read from: the smooth family, or the chaotic twin."""

DEFAULT_LANDSCAPE = "chaotic"
"""Where the advisor reads validated budgets and detection rates from unless told: the chaotic twin,
whose small-step spread is today's biped's; the smooth family's budgets are smaller, and hold only
on a landscape as smooth as it (the commands read it for a problem that is not a simulation,
:func:`landscape_for`)."""

SMOOTH_MEASURED = {
    "body": {3: {290: (1, 20), 790: (19, 20), 1623: (20, 20), 3290: (20, 20)},
             8: {790: (1, 20), 1623: (0, 20), 3290: (19, 20)}},
    "follow": {3: {2961: (20, 20)}},
}
"""Right over tried on the smooth family's bypass member, by search, body loci and budget a path (at
the search's replicates, 20 seeds), in 63 and 68 dimensions (with 8 body loci, ``--family
n_morphology=8``), with the body's CMA-ES of 8237a65 (fixed-order, the main class's step-size rule;
``reports/bypass-widened/h-smooth-new``, ``h-smooth-new-body8``, ``h-defaults``): a body of 3 loci is
found by the body curve from 790 a path, one of 8 (run set 4's) from 3,290 (19 of 20; 14 under the
reference's rule); the follow search at 2,961 found 20 of 20 (and again with its sites and smooth seed,
``j-defaults``)."""


def landscape_for(problem: Problem) -> str:
    """Whose measurements speak for this problem: the chaotic twin for a simulation, else the smooth family."""
    return "chaotic" if isinstance(problem, Simulated) else "smooth"


def _check(landscape: str) -> None:
    if landscape not in LANDSCAPES:
        raise InputError(f"landscape {landscape!r}: expected one of {', '.join(LANDSCAPES)}")


def _chaotic(search: str, body_loci: int, starts: int, measure_starts: int | None) -> Measured:
    return CHAOTIC_MEASURED.get((search, body_loci, starts, measure_starts or starts), {})


def _smooth(search: str, body_loci: int | None) -> Measured:
    """The smooth family's measurements for this body as :data:`Measured` (no false bypass was seen there)."""
    rows = SMOOTH_MEASURED.get(search, {}).get(body_loci, {}) if body_loci is not None else {}
    return {b: (right, (0, right[1])) for b, right in rows.items()}


def _measured_bodies(search: str) -> set[int]:
    return {k[1] for k in CHAOTIC_MEASURED if k[0] == search} | set(SMOOTH_MEASURED.get(search, {}))


def detection_rate(body_loci: int, budget: int, replicates: int = 3, *, landscape: str = DEFAULT_LANDSCAPE,
                   search: str = "body", starts: int = 1, measure_starts: int | None = None) -> tuple[int, int] | None:
    """Right over tried at the largest budget measured at or below ``budget``.

    On the smooth family, the search's with this body (:data:`SMOOTH_MEASURED`); on the chaotic twin, the
    search's with this body at this smoothing (:data:`CHAOTIC_MEASURED`; ``measure_starts`` None:
    profiled on the starts searched). None when nothing was measured at or below it, or for other
    replicates than the power curve's (:data:`VALIDATED_REPLICATES`).

    Raises:
        InputError: On a landscape other than ``smooth`` or ``chaotic``.
    """
    _check(landscape)
    if landscape == "chaotic":
        measured = {b: right for b, (right, _) in _chaotic(search, body_loci, starts, measure_starts).items()}
    else:
        measured = {b: right for b, (right, _) in _smooth(search, body_loci).items()}
    if not measured or replicates != VALIDATED_REPLICATES.get(search):
        return None
    below = [b for b in measured if b <= budget]
    return measured[max(below)] if below else None


def _met(right: tuple[int, int], false: tuple[int, int] | None = None) -> bool:
    return right[0] >= TARGET_RATE * right[1] and (false is None or false[0] <= FALSE_MAX * false[1])


def chaotic_validated_budget(search: str, body_loci: int = CHAOTIC_LOCI, starts: int = 1,
                             measure_starts: int | None = None) -> int | None:
    """The smallest budget a path from which the search met both targets on the chaotic twin, at every larger one too.

    ``None`` when it met them at no budget measured, or was not measured with this body and smoothing.
    """
    measured = _chaotic(search, body_loci, starts, measure_starts)
    budgets = sorted(measured)
    good = [b for i, b in enumerate(budgets) if all(_met(*measured[c]) for c in budgets[i:])]
    return good[0] if good else None


def validated_budget(search: str, body_loci: int | None = None, *, landscape: str = DEFAULT_LANDSCAPE,
                     starts: int = 1, measure_starts: int | None = None) -> int | None:
    """The smallest budget a path from which the power curve found the search right in at least 90 %.

    On the smooth family: with ``body_loci`` measured (:data:`SMOOTH_MEASURED`), from that body's
    curve (every larger budget right too); otherwise the family's defaults (:data:`VALIDATED`). On the
    chaotic twin (the default): :func:`chaotic_validated_budget` for this body and smoothing; a body
    measured nowhere reads the 3-locus measurements, as on the smooth family.

    Raises:
        InputError: On a landscape other than ``smooth`` or ``chaotic``.
    """
    _check(landscape)
    if landscape == "chaotic":
        loci = body_loci if body_loci in _measured_bodies(search) else CHAOTIC_LOCI
        return chaotic_validated_budget(search, loci, starts, measure_starts)
    measured = _smooth(search, body_loci)
    if not measured:
        return VALIDATED.get(search)
    budgets = sorted(measured)
    good = [b for i, b in enumerate(budgets) if all(_met(*measured[c]) for c in budgets[i:])]
    return good[0] if good else None


def advised_budget(search: str, body_loci: int | None = None, *, landscape: str = DEFAULT_LANDSCAPE, starts: int = 1,
                   measure_starts: int | None = None) -> int | None:
    """The budget a path commands default to: validated on the chaotic twin, else its best, else the smooth one.

    Where no budget met the targets on the chaotic twin, the smallest at which the search had its
    highest measured rate there with at most 5 % false bypasses (more budget bought nothing); where
    the twin measured nothing for this body and smoothing, the smooth family's advice. On
    the smooth family (``landscape="smooth"``), its validated budget, else its best measured one
    for this body by the same rule.
    """
    valid = validated_budget(search, body_loci, landscape=landscape, starts=starts, measure_starts=measure_starts)
    if valid is not None:
        return valid
    if landscape == "smooth":
        return _best_clean(_smooth(search, body_loci))
    loci = body_loci if body_loci in _measured_bodies(search) else CHAOTIC_LOCI
    best = _best_clean(_chaotic(search, loci, starts, measure_starts))
    return best if best is not None else advised_budget(search, body_loci, landscape="smooth")


def _best_clean(measured: Measured) -> int | None:
    """The smallest budget at the highest rate right among those with at most 5 % false bypasses and any right."""
    clean = {b: right for b, (right, false) in measured.items() if false[0] <= FALSE_MAX * false[1] and right[0] > 0}
    if not clean:
        return None
    best = max(r[0] / r[1] for r in clean.values())
    return min(b for b, r in clean.items() if r[0] / r[1] == best)


def advised_for(problem: Problem, search: str, starts: int, measure_starts: int | None) -> int | None:
    """:func:`advised_budget` for a problem: its body, the landscape that speaks for it, this smoothing."""
    return advised_budget(search, int(problem.layout.morphology_loci.size), landscape=landscape_for(problem),
                          starts=starts, measure_starts=measure_starts)


def _smoothing(starts: int, measure_starts: int | None) -> str:
    searched = "one start" if starts == 1 else f"{starts} starts"
    measured = measure_starts or starts
    return f"searched on {searched}" + ("" if measured == starts else f", profiled over {measured}")


def _best(measured: Measured) -> tuple[int, tuple[int, int]]:
    """The smallest budget with the highest rate right, and that rate."""
    top = max(r[0] / r[1] for r, _ in measured.values())
    b = min(b for b, (r, _) in measured.items() if r[0] / r[1] == top)
    return b, measured[b][0]


def _unvalidated(search: str, body: str, where: str, measured: Measured) -> str:
    """The warning where a search was measured and no budget validated: its best rate, and why it is not enough."""
    b, (right, tried) = _best(measured)
    found = (f"warning: the {search} search{body} found at best {right} of {tried} bypasses{where} ({b} "
             f"evaluations a path x {VALIDATED_REPLICATES[search]})")
    if right >= TARGET_RATE * tried:  # 90 % there, but not at every larger budget
        top = max(measured)
        (r, t), _ = measured[top]
        return (f"{found}, but {r} of {t} at {top}, so no budget is validated (90 % at a budget and every larger "
                "one, docs/bypass.md): a real bypass may be missed")
    return f"{found}, short of the 90 % a validated budget needs (docs/bypass.md): a real bypass may be missed"


def _measured_text(search: str, body_loci: int) -> str:
    rows = []
    for (s, loci, k, m), measured in sorted(CHAOTIC_MEASURED.items()):
        if s == search and loci == body_loci:
            b, (right, tried) = _best(measured)
            rows.append(f"{right} of {tried} {_smoothing(k, m)} ({b} a path)")
    return "measured there: " + "; ".join(rows) if rows else "nothing measured there for this body"


def budget_warning(budget: int, replicates: int, search: str, body_loci: int | None = None, *,
                   landscape: str = DEFAULT_LANDSCAPE, starts: int = 1,
                   measure_starts: int | None = None) -> str | None:
    """One line when a detection's budget is below the one the power curve validated, else ``None``.

    Args:
        budget: Evaluations a path search.
        replicates: Searches per space.
        search: ``body``, ``follow`` or ``random``.
        body_loci: The body's loci, when the curve was measured for that body (run set 4's 8 need more).
        landscape: ``smooth`` (the family) or ``chaotic`` (its chaotic twin, where the biped lives).
        starts: Starts the search is run on (the chaotic twin's rates hold at their own smoothing).
        measure_starts: Starts the paths are profiled on (None: as searched).
    """
    valid = validated_budget(search, body_loci, landscape=landscape, starts=starts, measure_starts=measure_starts)
    measured_body = body_loci is not None and body_loci in _measured_bodies(search)
    loci = body_loci if measured_body and body_loci is not None else CHAOTIC_LOCI
    body = f" with {body_loci} body loci" if measured_body else ""
    where = "" if landscape == "smooth" else f" on the chaotic twin {_smoothing(starts, measure_starts)}"
    if valid is None and landscape == "chaotic":
        measured = _chaotic(search, loci, starts, measure_starts)
        if not measured:
            return (f"warning: the {search} search{body} was not measured on the chaotic twin "
                    f"{_smoothing(starts, measure_starts)}, so its power on a fitness as chaotic as today's biped is "
                    f"unknown ({_measured_text(search, loci)}; docs/bypass.md)")
        return _unvalidated(search, body, where, measured)
    if valid is None and _smooth(search, body_loci):
        return _unvalidated(search, body, " on the smooth family", _smooth(search, body_loci))
    if valid is None:
        return (f"warning: the {search} search was right in under 90 % of seeds, or gave over 5 % false bypasses, or "
                "was not measured, at every budget of the power curve (docs/bypass.md): a real bypass may well be "
                "missed")
    if budget * replicates < valid * VALIDATED_REPLICATES[search]:
        return (f"warning: {budget} evaluations a path x {replicates} replicates is below the {valid} x "
                f"{VALIDATED_REPLICATES[search]} the power curve validated{where} for the {search} search{body} "
                "(docs/bypass.md); a real bypass may be missed")
    return None
