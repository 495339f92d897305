"""Two studies of the same run sets under two engines: which sets answer each other, refused when none can.

The studies are matched by run set (the same ``run_set`` in both files), not by label, so the
replication's ``1`` and ``2`` meet the engine-robustness study's whatever either calls them. The
engine is each study's physics' (``engine``; pybullet when the file leaves it out). Every refusal
is one line that says what to do, before anything is simulated.
"""

from __future__ import annotations

from dataclasses import dataclass

from analyses.replication.collect import StudyRuns
from evolve.study_file import StudyFile
from landscape.errors import InputError


def engine_of(study: StudyFile) -> str:
    """The study's engine, from its physics."""
    return str(study.physics.engine)


def run_set_labels(study: StudyFile) -> dict[int, str]:
    """``{run set: label}`` of the study's sets that evolve one of the paper's run sets."""
    return {plan.run_set: plan.label for plan in study.sets if plan.run_set is not None}


@dataclass(frozen=True)
class EnginePair:
    """The two studies and the run sets they share.

    Attributes:
        studies: The study, then the one it is set against (``--against``).
        run_sets: The run sets both evolve, in increasing order.
    """

    studies: tuple[StudyFile, StudyFile]
    run_sets: tuple[int, ...]

    @property
    def engines(self) -> tuple[str, str]:
        """Each study's engine."""
        return engine_of(self.studies[0]), engine_of(self.studies[1])

    def label(self, which: int, run_set: int) -> str:
        """The label study ``which`` gives ``run_set``."""
        return run_set_labels(self.studies[which])[run_set]


def pair_studies(study: StudyFile, other: StudyFile) -> EnginePair:
    """The two studies, refused when they cannot answer each other.

    Raises:
        InputError: Both on one engine, two protocols, fitness scored apart, or no run set in common.
    """
    a, b = engine_of(study), engine_of(other)
    if a == b:
        raise InputError(f"{study.path} and {other.path} are both on {a}: give --against a study evolved under the "
                         "other engine (its [physics] engine)")
    if study.ga != other.ga:
        raise InputError(f"{study.path} and {other.path} evolve under two protocols ({_ga(study)}; {_ga(other)}): "
                         "engines are compared at one protocol; give studies whose [protocol] agrees")
    for key in FITNESS_KEYS:
        mine, theirs = getattr(study.physics, key), getattr(other.physics, key)
        if mine != theirs:
            raise InputError(f"{study.path} and {other.path} score fitness differently ({key} {mine} against "
                             f"{theirs}): give studies whose [physics] {key} agrees")
    common = sorted(set(run_set_labels(study)) & set(run_set_labels(other)))
    if not common:
        raise InputError(f"{study.path} (run sets {_sets(study)}) and {other.path} (run sets {_sets(other)}) have no "
                         "run set in common: give studies whose [sets] share a run_set")
    return EnginePair((study, other), tuple(common))


FITNESS_KEYS = ("max_steps", "time_step", "starts", "servo_force", "spinning_friction", "fall_rule")
"""The physics both studies must share: what a fitness is (its steps, step, starts, halt) and the body's drive
and feet as the replication pins them; the rest may differ with the engine (its solver, its contacts)."""


def _ga(study: StudyFile) -> str:
    ga = study.ga
    return f"population {ga.population}, generations 0-{ga.generations}"


def _sets(study: StudyFile) -> str:
    return ", ".join(map(str, sorted(run_set_labels(study)))) or "none"


def check_archived(pair: EnginePair, runs: tuple[StudyRuns, StudyRuns]) -> None:
    """Refuses a study that has archived no run of the shared run sets, saying how to evolve it.

    Raises:
        InputError: Naming the study and the command that evolves it.
    """
    for which, (study, got) in enumerate(zip(pair.studies, runs, strict=True)):
        if not any(got.of(pair.label(which, rs)) for rs in pair.run_sets):
            raise InputError(f"{study.path} has no archived run of run sets {', '.join(map(str, pair.run_sets))} "
                             f"yet: evolve it with landscape study run {study.path}")
