"""The paper's GA with a complete lineage log, and the one evaluation path analyses use.

Public names:

* The GA: :class:`GAConfig`, :class:`GeneticAlgorithm` (ask and tell), :func:`breed`,
  :func:`evolve_into` (a run into a sink), :func:`evolve_run` (a run of a store), :func:`generation_rng`.
* Runs of a store: :func:`create_runs`, :func:`extend_runs`, :func:`resume_targets`,
  :func:`evolve_runs`.
* The store: :func:`open_store` (:mod:`evolve.store`), :class:`Lineage` (reading it),
  :class:`Individual`.
* Evaluations: :class:`Evaluator` (cached, on any executor), :class:`EvaluationCache`,
  :func:`cache_path_for`, :class:`Where` and the executors :class:`SerialExecutor`,
  :class:`PoolExecutor`, :class:`DaskExecutor`.
* Files: :class:`FileKind` (is this SQLite file ours, and of which schema).
"""

from evolve.cache import EvaluationCache, cache_path_for
from evolve.config import GAConfig
from evolve.evaluator import Evaluator
from evolve.executors import DaskExecutor, PoolExecutor, SerialExecutor, Where
from evolve.ga import GeneticAlgorithm, breed, evolve_into, evolve_run, generation_rng
from evolve.lineage import Individual, Lineage
from evolve.runs import create_runs, evolve_runs, extend_runs, resume_targets
from evolve.sqlite_file import FileKind
from evolve.store import open_store

__all__ = [
    "DaskExecutor",
    "EvaluationCache",
    "Evaluator",
    "FileKind",
    "GAConfig",
    "GeneticAlgorithm",
    "Individual",
    "Lineage",
    "PoolExecutor",
    "SerialExecutor",
    "Where",
    "breed",
    "cache_path_for",
    "create_runs",
    "evolve_into",
    "evolve_run",
    "evolve_runs",
    "extend_runs",
    "generation_rng",
    "open_store",
    "resume_targets",
]
