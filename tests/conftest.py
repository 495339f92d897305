"""Fixtures every test shares, the one rule for workers in tests, and the fast lane's list of slow tests.

``pytest -m "not slow"`` is the fast lane; the full run (``pytest``, as CI runs it) keeps every test.
The slow ones are listed here, not in their files, so the lane is set in one place: modules and
tests measured with ``pytest --durations=0`` at several seconds or more each (simulating the biped
end to end, starting worker pools and processes, power studies of an instrument).
"""

import os

import pytest

os.environ.setdefault("LANDSCAPE_WORKERS", "1")  # commands default to every core; tests to one unless they say

from landscape.biped.config import SimConfig
from landscape.biped.problem import make_problem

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
    "tests/analyses/replication/test_contradictions.py",  # 13 contradicting study files: 16 s
    "tests/analyses/replication/test_manifest.py",  # studies evolved and reported twice: 12 s
    "tests/landscape/test_exactness.py",  # the biped's bits across processes
    "tests/evolve/test_replay.py",  # a committed set-4 archive replayed whole (37 biped simulations)
    "tests/landscape/test_mujoco.py",  # the biped in MuJoCo: check_problem for every run set, a held drive
    "tests/landscape/test_kernels.py",  # the golden and exactness tests again under six BLAS/SIMD variants
    "tests/evolve/test_exact.py",  # a run's bits on every executor
    "tests/evolve/test_dask_cluster.py",  # a local Dask cluster
    "tests/evolve/test_pool.py",  # worker pools started, killed and replaced: 8-19 s a test at load 10
    "tests/analyses/bypass/test_power.py",  # 39 s over 4 tests, measured at load 7-150
    "tests/analyses/cli/test_bypass_power.py",  # 64 s over 10 tests, measured at load 7-150
    "tests/analyses/cli/test_evolve.py",  # 1000 s over 11 tests, measured at load 7-150
    "tests/analyses/cli/test_flags.py",  # 46 s over 10 tests, measured at load 7-150
    "tests/analyses/cli/test_knockout.py",  # 329 s over 5 tests, measured at load 7-150
    "tests/analyses/cli/test_lon.py",  # 692 s over 20 tests, measured at load 7-150
    "tests/analyses/cli/test_lon_networks.py",  # 67 s over 2 tests, measured at load 7-150
    "tests/analyses/cli/test_main.py",  # 194 s over 19 tests, measured at load 7-150
    "tests/analyses/cli/test_project.py",  # 97 s over 11 tests, measured at load 7-150
    "tests/analyses/cli/test_report_browser.py",  # 43 s over 3 tests, measured at load 7-150
    "tests/analyses/cli/test_report_evolution.py",  # 62 s over 5 tests, measured at load 7-150
    "tests/analyses/cli/test_smoothing.py",  # 26 s over 2 tests, measured at load 7-150
    "tests/analyses/cli/test_stn.py",  # 27 s over 7 tests, measured at load 7-150
    "tests/analyses/cli/test_walks.py",  # 21 s over 11 tests, measured at load 7-150
    "tests/analyses/evolution/test_robustness.py",  # 21 s over 9 tests, measured at load 7-150
    "tests/analyses/lon/test_sample.py",  # 376 s over 13 tests, measured at load 7-150
    "tests/analyses/lon/test_validation.py",  # 22 s over 1 test, measured at load 7-150
    "tests/analyses/walks/test_measures.py",  # 51 s over 7 tests, measured at load 7-150
    "tests/analyses/walks/test_walk.py",  # 84 s over 11 tests, measured at load 7-150
    "tests/evolve/test_store.py",  # 21 s over 13 tests, measured at load 7-150
    "tests/evolve/test_study.py",  # 50 s over 17 tests, measured at load 7-150
    "tests/analyses/cli/test_own_problem.py",  # two problems through 12 commands: 77-85 s each at load 15
    "tests/evolve/test_import_docs.py",  # docs/import.md's DEAP run, import and knockout: 80 s at load 15
    "tests/analyses/cli/test_your_own_problem_guide.py",  # docs/your-own-problem.md's 13 commands: 546 s at load 17
    "tests/analyses/report/test_report_plans.py",  # both reports planned and run: 30-35 s at load 6
    "tests/analyses/lon/test_sampling.py",  # LON samplings with their pilots and caches: 30-35 s at load 6
)
"""Modules whose every test is slow."""

SLOW_TESTS = (
    "tests/evolve/test_archive_integrity.py::test_a_study_killed_while_archiving_leaves_nothing_once_resumed",  # 5 s
    "tests/evolve/test_archive_integrity.py::test_backup_changes_no_byte_of_the_source_beside_a_killed_writer",  # 5 s
    "tests/analyses/test_budget.py::test_cli_plans_against_what_each_command_spent",
    "tests/analyses/test_budget.py::test_the_landscape_report_plans_above_what_it_spends",
    "tests/analyses/bypass/test_run_set_test.py::test_a_ridge_through_the_body_is_found_in_every_pair_and_a_control",
    "tests/analyses/cli/test_test_bypass.py::test_a_report_of_one_verdict",  # 6 and 2 detections: 8-9 s at load 10
    "tests/analyses/cli/test_evolve.py::test_a_store_being_written_is_refused_to_a_second_process",  # 959 s measured
    "tests/analyses/cli/test_evolve.py::test_runs_json",
    "tests/analyses/cli/test_evolve.py::test_physics_overrides_are_stored_and_bad_ones_refused",
    "tests/analyses/cli/test_evolve.py::test_a_run_under_another_solver_stores_it_and_replays_under_it",
    "tests/evolve/test_study.py::test_a_study_stopped_and_moved_to_a_fresh_clone_ends_identical",  # a pool of 2
    "tests/evolve/test_study.py::test_a_study_on_a_dask_cluster_gives_the_same_archives",  # a local Dask cluster
    # the biped at PGS-100
    "tests/evolve/test_old_physics.py::test_an_old_physics_store_resumes_under_its_own_physics_to_the_same_bits",
    "tests/evolve/test_store.py::test_a_store_killed_at_any_step_of_its_creation",  # 24 forked creations, 10 s
    "tests/analyses/cli/test_evolve.py::test_a_second_writer_through_a_hard_link",  # a second process, 13 s
    "tests/analyses/lon/test_basin.py::test_the_same_bits_on_workers_and_the_cost_counted",  # 24.0 s
    "tests/analyses/stats/test_multiplicity.py::test_agrees_with_statsmodels",  # 16.6 s
    "tests/analyses/cli/test_replay.py::test_the_filmed_replay_gives_the_same_bits_as_the_plain_one",  # 12.7 s
    # 11.1 s
    "tests/analyses/walks/test_smoothing.py::test_k_1_is_the_problem_itself_and_every_k_scores_the_same_neighbours",
    "tests/analyses/cli/test_synthetic.py::test_knockouts_and_both_reports_work_on_it",  # 9.1 s
    "tests/analyses/knockout/test_matched_null.py::test_body_edits_chosen_better_than_random_are_found_at_run_level",
    # 6.3 s and 3.0 s: the matched null's known answers
    "tests/analyses/knockout/test_matched_null.py::"
    "test_real_children_drawn_as_the_null_draws_them_show_nothing_while_the_unmatched_null_shows_selection",
    "tests/analyses/walks/test_information.py::test_white_noise_has_the_analytic_information_content",  # 7.7 s
    "tests/analyses/cli/test_bounds.py::test_a_walk_study_beyond_memory_is_refused_with_the_memory_it_needs",  # 7.1 s
    # 6.5 s
    "tests/evolve/test_evaluator.py::test_a_pool_gives_the_same_bits_and_starts_only_when_something_is_missing",
    # 6.0 s
    "tests/analyses/stats/test_equivalence.py::test_the_level_holds_at_the_margin_and_the_detectable_margin_has_its_power",
    "tests/analyses/bypass/test_body_curve.py::test_the_same_bits_for_a_seed_whatever_numpys_global_state",  # 4.8 s
    "tests/analyses/test_selection.py::test_the_readers_of_stores_take_the_filter",  # 4.3 s
    "tests/analyses/projection/test_plane.py::test_the_figures_are_written",  # 4.3 s
    "tests/evolve/test_lock.py::test_a_writer_through_a_hard_link_is_refused_as_a_second_writer",  # 4.2 s
    "tests/landscape/test_synthetic.py::test_rugged_optima_counted_on_a_grid",  # 3.8 s
    # 3.8 s
    "tests/evolve/test_ga.py::test_clones_take_the_run_s_evaluation_and_the_store_is_the_one_re_simulating_writes",
    "tests/analyses/cli/test_synthetic.py::test_a_frozen_morphology_biped_round_trips_through_a_store",  # 2.9 s
    "tests/analyses/stats/test_vargha_delaney.py::test_interval_covers_the_true_a12_about_as_often_as_it_says",  # 2.8 s
    "tests/evolve/test_lineage.py::test_real_walkers_are_found_by_their_logged_gait",  # 2.7 s
    "tests/analyses/bypass/test_body_curve.py::test_the_curve_finds_the_body_ridge_and_keeps_the_controller",  # 2.7 s
    # 2.4 s
    "tests/analyses/stats/test_bootstrap.py::test_the_interval_covers_the_true_median_about_as_often_as_it_says",
    "tests/evolve/test_ga.py::test_logged_evaluations_replay",  # 2.1 s
    # 2.1 s
    "tests/analyses/cli/test_synthetic.py::test_the_store_holds_the_problem_and_every_logged_evaluation_replays",
    "tests/analyses/cli/test_replay.py::test_the_text_output_names_the_file_written",  # 2.0 s
    "tests/analyses/cli/test_engine_absent.py::test_a_fresh_interpreter_without_mujoco_refuses_the_study_in_one_line",
    # the bad-input sweep (issue 30): every case, 1,270+, about 5 min of cases at load 13; one command's, 9 s
    "tests/analyses/cli/test_badinput.py::test_the_whole_sweep_passes_every_check",
    "tests/analyses/cli/test_badinput.py::test_the_sweep_of_one_command_passes",
    # 27 fresh interpreters, one a command's parser: 38 s at load 4
    "tests/analyses/cli/test_startup.py::test_a_commands_parser_loads_only_the_libraries_its_flags_need",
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
