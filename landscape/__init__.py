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
  :func:`rugged_problem`).
"""

from landscape.baseline import HoldPose, fall_baseline
from landscape.check import ProblemCheckError, check_problem
from landscape.config import SimConfig
from landscape.controller import Controller
from landscape.evaluation import HALTS, Evaluation, GaitSummary
from landscape.function_problem import FunctionConfig, FunctionProblem
from landscape.genome import GenomeLayout, Locus
from landscape.morphology import Blocks, Morphology
from landscape.problem import RUN_SETS, BipedProblem, Problem, RunSet, make_problem
from landscape.simulate import Simulator, StartPose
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
    "Locus",
    "Morphology",
    "Problem",
    "ProblemCheckError",
    "RunSet",
    "SimConfig",
    "Simulator",
    "StartPose",
    "bypass_problem",
    "check_problem",
    "fall_baseline",
    "make_problem",
    "rugged_problem",
]
