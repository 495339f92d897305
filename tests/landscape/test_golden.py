"""Evaluations written by an older landscape replay to the same bits today.

``data/golden_evaluations.json`` holds genomes evaluated by landscape at the commit it names,
each with the problem description a store of that time recorded (its config without the solver
settings added since), under that time's default physics and under three older ones. A change
to the simulator that moves any bit of any of them breaks every store written before it.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from landscape.registry import rebuild

_GOLDEN = json.loads((Path(__file__).parent / "data" / "golden_evaluations.json").read_text())


def test_the_golden_file_is_of_the_old_physics():
    configs = [c["problem"]["args"]["config"] for c in _GOLDEN["cases"]]
    assert all("solver" not in c and "servo_mode" not in c for c in configs)
    assert len({json.dumps(c, sort_keys=True) for c in configs}) == 4


@pytest.mark.parametrize("case", _GOLDEN["cases"], ids=lambda c: f"{c['physics']}-{c['problem']['name']}")
def test_an_old_evaluation_replays_to_the_bit(case):
    problem = rebuild(case["problem"])
    e = problem.evaluate(np.array([float.fromhex(x) for x in case["genome"]]))
    assert (e.fitness.hex(), e.steps, e.halt, e.gait.__dict__) == (
        case["fitness"], case["steps"], case["halt"], case["gait"])
