"""The biped landscape of Bongard & Paul (2001): a physics-free core of problems, and the biped.

The core (this package's modules) is the genotype-fitness map any problem shares: the
:class:`Problem` protocol and its capabilities, genome layouts, the registry, subspaces, synthetic
problems, the conformance checks, evaluations and errors. It imports no physics. The paper's
biped (body, controller, physics, starts, baselines, films) is :mod:`landscape.biped`, a room of
its own: its names below are imported from there on first use, so ``from landscape import
make_problem`` works as it always did while reading a trace or building a synthetic problem never
loads pybullet.

Public names:

* Problems: :class:`Problem` (the protocol), its capabilities :class:`Smoothable` and
  :class:`Simulated`, :func:`make_problem` (the four agents of Table 2), :class:`BipedProblem`,
  :data:`RUN_SETS`, :class:`FunctionProblem`, :class:`FunctionConfig`, :func:`check_problem`.
* Genomes: :class:`GenomeLayout`, :class:`Locus`.
* The body and its control: :class:`Morphology`, :class:`Blocks`, :class:`Controller`.
* Physics: :class:`SimConfig`, :class:`Simulator`, :class:`StartPose`.
* Results: :class:`Evaluation`, :class:`GaitSummary`, :data:`HALTS`.
* Baselines: :func:`fall_baseline`, :class:`HoldPose`.
* Synthetic landscapes: :mod:`landscape.synthetic` (:func:`bypass_problem`,
  :func:`rugged_problem`), :mod:`landscape.funnels` (:func:`funnel_problem`).
* Rebuilding from a description (:mod:`landscape.registry`): :func:`rebuild`,
  :func:`register_problem`, :func:`register_function`, :func:`registered_problems`,
  :func:`run_set_of`, :func:`physics_of`.
* Subspaces (:mod:`landscape.subspace`): :func:`freeze`, :func:`freeze_morphology`,
  :class:`Subspace`.
* Errors: :class:`InputError`, the one error type for input a user can fix.
"""

from typing import Any

from landscape.check import ProblemCheckError, check_problem
from landscape.errors import InputError
from landscape.evaluation import HALTS, Evaluation, GaitSummary
from landscape.function_problem import FunctionConfig, FunctionProblem
from landscape.funnels import funnel_problem
from landscape.genome import GenomeLayout, Locus
from landscape.problem import Problem, Simulated, Smoothable
from landscape.registry import (
    physics_of,
    rebuild,
    register_function,
    register_problem,
    registered_problems,
    run_set_of,
)
from landscape.subspace import Subspace, freeze, freeze_morphology
from landscape.synthetic import bypass_problem, rugged_problem

_BIPED = {
    "HoldPose": "baseline",
    "fall_baseline": "baseline",
    "SimConfig": "config",
    "Controller": "controller",
    "Blocks": "morphology",
    "Morphology": "morphology",
    "RUN_SETS": "problem",
    "BipedProblem": "problem",
    "RunSet": "problem",
    "make_problem": "problem",
    "Simulator": "simulate",
    "StartPose": "simulate",
}
"""The biped's public names and their modules under :mod:`landscape.biped`, imported on first use."""


def __getattr__(name: str) -> Any:
    """A biped name, imported from :mod:`landscape.biped` the first time it is asked for (PEP 562)."""
    if name not in _BIPED:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f"landscape.biped.{_BIPED[name]}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_BIPED})


__all__ = [
    "HALTS",
    "RUN_SETS",
    "BipedProblem",
    "Blocks",
    "Controller",
    "Evaluation",
    "FunctionConfig",
    "FunctionProblem",
    "GaitSummary",
    "GenomeLayout",
    "HoldPose",
    "InputError",
    "Locus",
    "Morphology",
    "Problem",
    "ProblemCheckError",
    "RunSet",
    "SimConfig",
    "Simulated",
    "Simulator",
    "Smoothable",
    "StartPose",
    "Subspace",
    "bypass_problem",
    "check_problem",
    "fall_baseline",
    "freeze",
    "freeze_morphology",
    "funnel_problem",
    "make_problem",
    "physics_of",
    "rebuild",
    "register_function",
    "register_problem",
    "registered_problems",
    "rugged_problem",
    "run_set_of",
]
