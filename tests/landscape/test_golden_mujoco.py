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
