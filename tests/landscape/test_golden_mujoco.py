"""MuJoCo evaluations written by an older landscape replay to the same bits today, whatever came before.

``data/golden_mujoco.json`` holds genomes of all four run sets evaluated under the mujoco engine
at the commit it names, before the world's model was kept per body and its data reused: both
servos, one start and three, random genomes and short climbs. Any change to the MuJoCo world, the
loop or the shared sensing, halts and controller that moves a bit of one of them breaks every
MuJoCo store written before it. Each case is replayed twice, the second time after every other
case, so a kept model or a reused ``MjData`` that carried anything over from another body, start
or servo would show.
"""

import json
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")

from landscape.registry import rebuild

_GOLDEN = json.loads((Path(__file__).parent / "data" / "golden_mujoco.json").read_text())


def _replayed(case: dict) -> tuple:
    e = rebuild(case["problem"]).evaluate(np.array([float.fromhex(x) for x in case["genome"]]))
    return e.fitness.hex(), e.steps, e.halt, e.gait.__dict__


def _expected(case: dict) -> tuple:
    return case["fitness"], case["steps"], case["halt"], case["gait"]


def test_the_golden_file_covers_every_run_set_both_servos_and_several_starts():
    args = [c["problem"]["args"] for c in _GOLDEN["cases"]]
    assert {a["run_set"] for a in args} == {1, 2, 3, 4}
    assert {c["servo"] for c in _GOLDEN["cases"]} == {"constraint", "actuator"}
    assert {a["config"]["starts"] for a in args} == {1, 3}
    assert all(a["config"]["engine"] == "mujoco" for a in args)


def test_old_mujoco_evaluations_replay_to_the_bit_in_any_order():
    cases = _GOLDEN["cases"]
    first = [_replayed(c) for c in cases]
    again = [_replayed(c) for c in reversed(cases)][::-1]
    expected = [_expected(c) for c in cases]
    assert first == expected
    assert again == expected


def _arrays(model) -> dict:
    """Every array of an ``MjModel``, its options and its statistics, as bytes."""
    out = {}
    for owner, prefix in ((model, ""), (model.opt, "opt."), (model.stat, "stat.")):
        for name in dir(owner):
            value = getattr(owner, name, None) if not name.startswith("_") else None
            if isinstance(value, (np.ndarray, float, int)) and not isinstance(value, bool):
                out[prefix + name] = np.asarray(value).tobytes()
    return out


@pytest.mark.parametrize("settings", [{}, {"mujoco_servo": "actuator", "self_collision": False}])
@pytest.mark.parametrize("run_set", [1, 2, 3, 4])
def test_a_body_compiled_from_its_layouts_spec_is_the_text_compiled_array_by_array(monkeypatch, run_set, settings):
    import mujoco

    from landscape.biped import mujoco_model
    from landscape.biped.config import SimConfig
    from landscape.biped.problem import make_problem
    from landscape.biped.start_pose import StartPose

    monkeypatch.setattr(mujoco_model, "_COMPILED", {})
    monkeypatch.setattr(mujoco_model, "_SPECS", {})
    problem = make_problem(run_set, SimConfig(engine="mujoco", **settings))
    rng = np.random.default_rng(run_set)
    for lean in (0.0, 0.0, 0.0, 0.05, 0.0):
        body = problem.morphology(problem.layout.random(rng))
        position, orientation = StartPose(lean=lean).base_pose()
        pose = {"base_position": position, "base_orientation": orientation, "servo": problem.config.mujoco_servo}
        kept = mujoco_model.compiled(body, problem.config, **pose).model
        text = mujoco.MjModel.from_xml_string(mujoco_model.mjcf(body, problem.config, **pose))
        mine, theirs = _arrays(kept), _arrays(text)
        assert len(mine) > 200 and [k for k in theirs if mine.get(k) != theirs[k]] == []
    assert len(mujoco_model._SPECS) == 2  # one layout a start: the later bodies were written into a parsed spec
