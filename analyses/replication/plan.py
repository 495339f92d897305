"""What remaking the replication report would cost, counted from the archives before anything is simulated.

``report-replication FILE --dry-run`` prints it and simulates nothing (unless asked to sample the
matched null's acceptance: ``--knockouts --null-draws N --dry-run`` draws the sample of
:func:`analyses.replication.null_cost.null_cost`, whose own cost is stated). The counts are exact where
the work is fixed by the archives:

* the re-scoring: each final best over ``starts`` starts, and each variable-body final controller on
  the default body from one start and over ``starts`` (:func:`analyses.replication.rescore.rescore`);
* the knockouts: every subset of edits of each best-so-far improvement (:func:`analyses.knockout.edits.plan`),
  and as many for the unselected random edits of each body-editing one; a cache answers the
  parent and the child from the log, so this is an upper bound by at most two an event;
* the films: one evaluation each (:func:`analyses.replication.gaits.film_choices`), and the Fig. 5
  paths: 3 evaluations a set with a body-editing improvement
  (:func:`analyses.replication.fig5_events.fig5_trajectories`);
* the slip rule: 2 simulations a real walker (:func:`analyses.replication.scale.slip_walkers`).

The matched null's cost is not fixed: it keeps random children until ``draws`` beat the previous
best, so it is given as bounds (every event keeps its ``draws`` at once; every event spends its
``max_tries``) and, when sampled, as the sample's extrapolation. Time is at the study's own rate,
its archives' evaluation seconds over their evaluations (wall time of the study's workers).
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from analyses.knockout.edits import plan as subsets
from analyses.knockout.matched_null import NullSettings
from analyses.knockout.study import edits_of, improvements
from analyses.output.tables import plural
from analyses.replication.collect import StudyRuns
from analyses.replication.gaits import film_choices
from analyses.replication.null_cost import NullCost, cost_lines
from analyses.replication.rescore import biped_description
from evolve.lineage import Lineage


@dataclass(frozen=True)
class NullBounds:
    """The matched null's evaluations at its two extremes.

    Attributes:
        events: Body-editing improvements (the null's events).
        both: Those that edit the control as well (each kept child of these costs 2 evaluations more).
        fewest: At least: every event keeps its ``draws`` in its first batches (their parts not counted).
        most: At most: every event spends ``max_tries``, and each kept child of an event with both kinds
            costs 2 evaluations more.
        read: Runs whose null a journal holds, left out of the other fields: read, not drawn, when
            their knockouts measure as they did (a line's key is checked only then).
        read_events: Their body-editing events.
    """

    events: int
    both: int
    fewest: int
    most: int
    read: int = 0
    read_events: int = 0


@dataclass(frozen=True)
class ReplicationPlan:
    """The report's cost, counted (see the module docstring).

    Attributes:
        runs: Archived runs.
        starts: The re-scoring's starts.
        rescore_evaluations: The re-scoring's evaluations (0 without it).
        rescore_simulations: Their simulations (an evaluation over k starts is k).
        improvements: Best-so-far improvements over all runs.
        knockout_evaluations: The knockouts' evaluations, real and unselected random (0 without them).
        films: Films (0 without ``--gaits``).
        paths: The Fig. 5 paths' evaluations (0 without the knockouts).
        slip: The slip rule's simulations (2 a real walker; 0 off the biped).
        null: The matched null's bounds (None without it).
        sample: The matched null's sampled estimate (None unless sampled).
        seconds_per_evaluation: The study's wall seconds an evaluation, from its archives.
    """

    runs: int
    starts: int
    rescore_evaluations: int
    rescore_simulations: int
    improvements: int
    knockout_evaluations: int
    films: int
    null: NullBounds | None
    sample: NullCost | None
    seconds_per_evaluation: float
    paths: int = 0
    slip: int = 0

    @property
    def simulations(self) -> int:
        """Simulations outside the matched null (re-scoring, knockouts, films, Fig. 5 paths)."""
        return self.rescore_simulations + self.knockout_evaluations + self.films + self.paths + self.slip


def replication_plan(runs: StudyRuns, *, starts: int = 5, rescoring: bool = True, knockouts: bool = False,
                     gaits: bool = False, null: NullSettings | None = None, sample: NullCost | None = None,
                     journaled: Collection[str] = ()) -> ReplicationPlan:
    """Counts the report's evaluations from the archives (nothing is simulated).

    ``journaled``: the archives' file names whose matched null a journal holds (counted as read).
    """
    biped = bool(runs.runs) and all(biped_description(r.problem) is not None for r in runs.runs)
    rescoring = rescoring and biped
    variable = sum(bool(r.body_genes.size) for r in runs.runs)
    evaluations = (len(runs.runs) + 2 * variable) if rescoring else 0  # as replicate: the biped's alone
    simulations = (len(runs.runs) * starts + variable * (1 + starts)) if rescoring else 0
    found = knocked = body = both = read = read_events = 0
    drawn: set[str] = set()  # the sets with a body-editing improvement: their Fig. 5 paths are drawn
    for run in runs.runs if knockouts else ():
        held, edited = run.path.name in journaled, 0  # edited: the run's body-editing events
        with Lineage(run.path) as lin:
            layout = lin.rebuild(0).layout
            for i in improvements(lin):
                child = lin.individual(i)
                edits = edits_of(child, lin.individual(child.parent1), layout)
                n = len(subsets(edits))
                found += 1
                kinds = {e.kind for e in edits}
                knocked += n * (2 if "morphology" in kinds else 1)  # a body-editing event: its unselected null too
                if "morphology" in kinds:
                    drawn.add(run.label)
                    edited += 1
                both += kinds == {"morphology", "control"} and not held
        body += 0 if held else edited
        read += held and edited > 0
        read_events += edited if held else 0
    bounds = None
    if null is not None and knockouts:
        first = min(null.max_tries, -(-null.draws // null.batch) * null.batch)  # whole batches
        bounds = NullBounds(events=body, both=both, fewest=body * first,
                            most=body * null.max_tries + 2 * null.draws * both, read=read, read_events=read_events)
    seconds = sum(r.seconds for r in runs.runs) / max(1, sum(r.evaluations for r in runs.runs))
    return ReplicationPlan(runs=len(runs.runs), starts=starts, rescore_evaluations=evaluations,
                           rescore_simulations=simulations, improvements=found, knockout_evaluations=knocked,
                           films=len(film_choices(runs.runs)) if gaits else 0, null=bounds, sample=sample,
                           seconds_per_evaluation=seconds, paths=3 * len(drawn),
                           slip=2 * sum(r.walker for r in runs.runs) if biped else 0)


def journal_words(n: NullBounds) -> str:
    """``the null of 29 runs (138 events) read from the journal, not counted above``."""
    return (f"the null of {plural(n.read, 'run')} ({plural(n.read_events, 'event')}) read from the journal, not "
            "counted above (a run is drawn again if its knockouts or the null's settings differ from its line's)")


def _time(evaluations: float, rate: float) -> str:
    seconds = evaluations * rate
    return (f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:,.0f} min" if seconds < 7200 else
            f"{seconds / 3600:,.1f} h")


def plan_lines(p: ReplicationPlan) -> list[str]:
    """The plan in words, each cost at the study's own rate."""
    rate = p.seconds_per_evaluation
    lines = [f"{p.runs} archived runs; the study's rate: {rate * 1000:.1f} ms of wall an evaluation (its archives' "
             "evaluation seconds over their evaluations, on its workers)"]
    if p.rescore_evaluations:
        lines.append(f"re-scoring over {p.starts} starts and on the default body: {p.rescore_evaluations:,} evaluations"
                     f", {p.rescore_simulations:,} simulations, about {_time(p.rescore_simulations, rate)}")
    if p.improvements:
        lines.append(f"knockouts: {p.improvements:,} improvements, at most {p.knockout_evaluations:,} evaluations "
                     f"(real and unselected random edits; the cache answers some), about "
                     f"{_time(p.knockout_evaluations, rate)}")
    if p.films:
        lines.append(f"films: {p.films} (one evaluation each, rendered: about 5-70 s of one core a film)")
    if p.slip:
        lines.append(f"the slip rule: {p.slip} simulations (each real walker again, with its contacts)")
    if p.paths:
        lines.append(f"Fig. 5 paths: {p.paths} evaluations with trajectories (3 a variable set)")
    if p.null is not None:
        n = p.null
        lines.append(f"matched null: {n.events:,} body-editing events ({n.both:,} with control edits too): between "
                     f"{n.fewest:,} and {n.most:,} evaluations, {_time(n.fewest, rate)} to {_time(n.most, rate)}"
                     + (f"; {journal_words(n)}" if n.read else ""))
    if p.sample is not None:
        lines += [f"matched null, sampled: {line}" for line in cost_lines(p.sample)]
        if p.sample.evaluations:
            lines.append(f"matched null, sampled: about {p.sample.needed:,.0f} evaluations, "
                         f"{_time(p.sample.needed, rate)} at the study's rate")
    lines.append(f"in all, outside the matched null: {p.simulations:,} simulations, about {_time(p.simulations, rate)}")
    return lines
