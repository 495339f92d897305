"""reports/engine-robustness/study.toml reads, and pins what its comments and README say."""

from pathlib import Path

import pytest

from evolve.study_file import read_study

pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")

REPORTS = Path(__file__).resolve().parents[2] / "reports"


def test_the_engine_study_is_the_replications_protocol_under_the_chosen_mujoco_setting():
    study, replication = read_study(REPORTS / "engine-robustness/study.toml"), read_study(
        REPORTS / "replication/study.toml")
    assert study.ga == replication.ga and study.numerics == replication.numerics
    p, r = study.physics, replication.physics
    assert p.engine == "mujoco" and r.engine == "pybullet"
    for shared in ("servo_force", "spinning_friction", "time_step", "max_steps", "starts", "friction", "gravity"):
        assert getattr(p, shared) == getattr(r, shared), shared
    # docs/physics.md, mujoco_fidelity: the hard contacts at 8 substeps
    assert (p.mujoco_substeps, p.mujoco_contact_dmin, p.mujoco_contact_dmax, p.mujoco_cone, p.mujoco_noslip_iterations,
            p.mujoco_iterations, p.mujoco_tolerance) == (8, 0.99, 0.999, "elliptic", 20, 200, 1e-10)
    assert p.mujoco_contact_timeconst == 2 * p.time_step / p.mujoco_substeps
    assert {s.label: len(s.seeds) for s in study.sets} == {"1": 10, "2": 10}
    assert {s.label: s.run_set for s in study.sets} == {"1": 1, "2": 2}
    ours = {seed for s in study.sets for seed in s.seeds}
    assert not ours & {seed for s in replication.sets for seed in s.seeds}
