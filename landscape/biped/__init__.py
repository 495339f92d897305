"""The paper's biped: body, controller, physics, starts, baselines and films (pybullet).

The room of :mod:`landscape` that simulates: everything here may import pybullet, and nothing in
the core imports it (the core reaches it only by name, when a biped is asked for). Modules:
:mod:`~landscape.biped.problem` (the four agents of Table 2 as problems), :mod:`~landscape.biped.config`
(``SimConfig``: every physics setting), :mod:`~landscape.biped.body` (the multibody),
:mod:`~landscape.biped.morphology`, :mod:`~landscape.biped.controller`,
:mod:`~landscape.biped.kinematics`, :mod:`~landscape.biped.simulate`, :mod:`~landscape.biped.starts`,
:mod:`~landscape.biped.baseline`, :mod:`~landscape.biped.render` and :mod:`~landscape.biped.animation`
(films), :mod:`~landscape.biped.units`.
"""

from landscape.biped.baseline import HoldPose, fall_baseline
from landscape.biped.config import SimConfig
from landscape.biped.controller import Controller
from landscape.biped.morphology import Blocks, Morphology
from landscape.biped.problem import RUN_SETS, BipedProblem, RunSet, make_problem
from landscape.biped.simulate import Simulator, StartPose

__all__ = [
    "RUN_SETS",
    "BipedProblem",
    "Blocks",
    "Controller",
    "HoldPose",
    "Morphology",
    "RunSet",
    "SimConfig",
    "Simulator",
    "StartPose",
    "fall_baseline",
    "make_problem",
]
