"""Fixtures every test shares, the one rule for workers in tests, and the fast lane's list of slow tests.

``pytest -m "not slow"`` is the fast lane; the full run (``pytest``, as CI runs it) keeps every test.
The slow ones are listed here, not in their files, so the lane is set in one place: modules and
tests measured with ``pytest --durations=0`` at several seconds or more each (simulating the biped
end to end, starting worker pools and processes, power studies of an instrument).
"""

import os

import pytest

os.environ.setdefault("LANDSCAPE_WORKERS", "1")  # commands default to every core; tests to one unless they say

from landscape.config import SimConfig
from landscape.problem import make_problem

SLOW_MODULES = (
    "tests/analyses/bypass/test_detector.py",  # 44 detector runs in 2 and 63 dimensions: 20 min measured in all
    "tests/analyses/bench/test_fidelity.py",  # solver settings against PGS-1000 on the biped
    "tests/analyses/bench/test_crash.py",  # SIGKILLs of real evolutions
    "tests/analyses/cli/test_stops.py",  # Ctrl-C of real processes with pools
    "tests/analyses/cli/test_files.py",  # stores written by real processes, pools
    "tests/analyses/cli/test_compare.py",  # the main job end to end on the biped
    "tests/analyses/cli/test_bypass.py",  # the bypass command on stores, the smoothed biped
    "tests/analyses/report/test_landscape.py",  # the landscape report end to end
    "tests/analyses/report/test_networks.py",  # the network report end to end
    "tests/analyses/replication/test_report.py",  # the replication report end to end
    "tests/landscape/test_exactness.py",  # the biped's bits across processes
    "tests/evolve/test_exact.py",  # a run's bits on every executor
    "tests/evolve/test_dask_cluster.py",  # a local Dask cluster
    "tests/evolve/test_pool.py",  # worker pools started, killed and replaced: 8-19 s a test at load 10
)
"""Modules whose every test is slow."""

SLOW_TESTS = (
    "tests/analyses/cli/test_evolve.py::test_a_store_being_written_is_refused_to_a_second_process",  # 959 s measured
    "tests/analyses/cli/test_evolve.py::test_runs_json",
    "tests/analyses/cli/test_evolve.py::test_physics_overrides_are_stored_and_bad_ones_refused",
    "tests/analyses/cli/test_evolve.py::test_a_run_under_another_solver_stores_it_and_replays_under_it",
    "tests/evolve/test_study.py::test_a_study_stopped_and_moved_to_a_fresh_clone_ends_identical",  # a pool of 2
    "tests/evolve/test_study.py::test_a_study_on_a_dask_cluster_gives_the_same_archives",  # a local Dask cluster
    "tests/evolve/test_old_physics.py::test_an_old_physics_store_resumes",  # the biped at PGS-100
    "tests/evolve/test_store.py::test_a_store_killed_at_any_step_of_its_creation",  # 24 forked creations, 10 s
    "tests/analyses/cli/test_evolve.py::test_a_second_writer_through_a_hard_link",  # a second process, 13 s
)
"""Single tests that are slow in a module that is otherwise fast."""


def pytest_collection_modifyitems(config, items):
    """Marks the tests of :data:`SLOW_MODULES` and :data:`SLOW_TESTS` ``slow``."""
    for item in items:
        path = item.nodeid.split("::")[0]
        if path in SLOW_MODULES or any(item.nodeid.startswith(t) for t in SLOW_TESTS):
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="session")
def problems():
    """The four agents of Table 2 with the default settings, built once."""
    return {n: make_problem(n) for n in (1, 2, 3, 4)}


@pytest.fixture(scope="session")
def short_problem():
    """Run set 2 with evaluations capped at 300 steps."""
    return make_problem(2, SimConfig(max_steps=300))
