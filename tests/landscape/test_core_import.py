"""The core imports no physics: problems, registry, subspaces, checks and traces work with pybullet blocked.

Each case runs in a fresh interpreter where importing pybullet fails (``sys.modules["pybullet"]
= None``), so a stray import anywhere under the core is an ImportError, and it also asserts that
no module of :mod:`landscape.biped` was loaded. The biped itself is still reached through the old
names and by a store's description, lazily.
"""

import subprocess
import sys
import textwrap

import pytest

from tests.test_layers import GRAPH

BLOCKED = """
import sys
sys.modules["pybullet"] = None  # importing it now raises ImportError
"""

UNLOADED = """
loaded = sorted(m for m, module in sys.modules.items() if module is not None and
                (m.startswith("pybullet") or m.startswith("landscape.biped")))
assert loaded == [], loaded
print("ok")
"""


def _run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", BLOCKED + textwrap.dedent(code) + UNLOADED],
                          capture_output=True, text=True, timeout=120)


def test_the_core_works_with_pybullet_blocked(tmp_path):
    trace = tmp_path / "trace.txt"
    trace.write_text("1 0.5 a 0.75 b\n1 0.75 b 0.75 c\n2 0.25 x 0.5 a\n")  # the five columns, other tools' way
    done = _run(f"""
        import json
        import numpy as np
        import landscape
        from landscape import (GenomeLayout, InputError, Problem, check_problem, freeze, freeze_morphology,
                               rebuild, registered_problems, run_set_of)
        from landscape.bypass_family import bypass_family_problem
        from landscape.funnels import funnel_problem
        from analyses.lon.trace import read_trace

        rows = read_trace({str(trace)!r}).rows
        assert len(rows) == 3 and list(rows["node2"]) == ["b", "c", "a"]
        p = landscape.bypass_problem(n_control=3, n_morphology=2)
        assert isinstance(p, Problem) and len(check_problem(p)) == 7
        g = np.linspace(-0.9, 0.9, 5)
        again = rebuild(json.loads(json.dumps(p.describe())))
        assert again.evaluate(g).fitness.hex() == p.evaluate(g).fitness.hex()
        sub = freeze_morphology(p, g)
        assert len(sub.layout) == 3 and rebuild(sub.describe()).evaluate(g[:3]).fitness == sub.evaluate(g[:3]).fitness
        assert run_set_of(sub.describe()) is None and "biped" in registered_problems()
        assert funnel_problem(n_control=2).evaluate(np.zeros(2)).halt == "none"
        family = bypass_family_problem(n_control=4, n_morphology=2)
        assert rebuild(family.describe()).evaluate(np.zeros(6)).fitness == family.evaluate(np.zeros(6)).fitness
    """)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr


def test_the_biped_is_reached_by_its_old_names_and_by_a_description():
    code = """
        import numpy as np
        from landscape import SimConfig, make_problem
        from landscape.registry import rebuild
        p = make_problem(2, SimConfig(max_steps=30))
        g = np.full(63, 0.25)
        assert rebuild(p.describe()).evaluate(g).fitness.hex() == p.evaluate(g).fitness.hex()
        print("ok")
    """
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr
    blocked = _run("import landscape\nlandscape.make_problem(1)\n")
    assert blocked.returncode != 0 and "pybullet" in blocked.stderr  # the check above would have caught a leak


def test_a_description_alone_brings_the_biped_in():
    code = """
        import sys
        from landscape.registry import physics_of, rebuild, run_set_of
        d = {"factory": "biped", "args": {"run_set": 3}}
        assert "landscape.biped" not in sys.modules
        assert run_set_of(d) == 3 and physics_of(d) == {}
        assert rebuild(d).name == "biped-set3" and "landscape.biped" in sys.modules
        print("ok")
    """
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr


@pytest.mark.parametrize("core", sorted(m for m in GRAPH if m.startswith("landscape") and not
                                        m.startswith("landscape.biped")))
def test_no_core_module_imports_the_biped(core):
    assert [m for m in GRAPH.successors(core) if m.startswith("landscape.biped")] == []
