"""The biped landscape of Bongard & Paul (2001): genome, body, controller, physics, problems.

Public names:

* Problems: :class:`Problem` (the protocol), :func:`make_problem` (the four agents of Table 2),
  :class:`BipedProblem`, :data:`RUN_SETS`, :class:`FunctionProblem`, :class:`FunctionConfig`,
  :func:`check_problem`.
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

from landscape.baseline import HoldPose, fall_baseline
from landscape.check import ProblemCheckError, check_problem
from landscape.config import SimConfig
from landscape.controller import Controller
from landscape.errors import InputError
from landscape.evaluation import HALTS, Evaluation, GaitSummary
from landscape.function_problem import FunctionConfig, FunctionProblem
from landscape.funnels import funnel_problem
from landscape.genome import GenomeLayout, Locus
from landscape.morphology import Blocks, Morphology
from landscape.problem import RUN_SETS, BipedProblem, Problem, RunSet, make_problem
from landscape.registry import (
    physics_of,
    rebuild,
    register_function,
    register_problem,
    registered_problems,
    run_set_of,
)
from landscape.simulate import Simulator, StartPose
from landscape.subspace import Subspace, freeze, freeze_morphology
from landscape.synthetic import bypass_problem, rugged_problem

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
    "Simulator",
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
