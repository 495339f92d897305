"""The paper's GA with a complete lineage log: evolve, store, resume, in parallel.

Public names: :class:`GAConfig`, :class:`Lineage` (reading a store), :class:`Individual`,
:func:`evolve_run`, :func:`create_runs`, :func:`breed`,
:func:`generation_rng`, :func:`open_store`, :class:`StoreError`, and the executors
:class:`SerialExecutor`, :class:`PoolExecutor`, :class:`DaskExecutor` with :class:`ProblemSpec`.
"""

from evolve.config import GAConfig
from evolve.executors import DaskExecutor, PoolExecutor, ProblemSpec, SerialExecutor
from evolve.ga import breed, create_runs, evolve_run, generation_rng
from evolve.lineage import Individual, Lineage
from evolve.store import StoreError, open_store

__all__ = [
    "DaskExecutor",
    "GAConfig",
    "Individual",
    "Lineage",
    "PoolExecutor",
    "ProblemSpec",
    "SerialExecutor",
    "StoreError",
    "breed",
    "create_runs",
    "evolve_run",
    "generation_rng",
    "open_store",
]
