"""A run records the versions that decide its fitness, the optional MuJoCo engine's included."""

import json
from importlib import metadata

import pytest

from evolve.provenance import fitness_identity, versions


def test_the_mujoco_version_is_recorded_where_it_is_installed():
    try:
        want = metadata.version("mujoco")
    except metadata.PackageNotFoundError:
        pytest.skip("mujoco is not installed here (the optional extra)")
    assert versions()["mujoco"] == want


def test_recording_mujoco_leaves_the_cache_identity_as_it_was():
    v = versions()
    assert "mujoco" not in fitness_identity(v)  # caches of pybullet evaluations stay valid
    assert json.loads(json.dumps(v)) == v
