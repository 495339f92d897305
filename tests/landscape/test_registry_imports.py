"""Problems from outside the tree: ``module:factory``, ``module:function``, entry points, and what a miss says."""

import pickle
import re
import sys
import textwrap

import numpy as np
import pytest

from landscape import check_problem
from landscape.errors import InputError
from landscape.problem import Simulated, Smoothable, fitness_unit, summary_columns
from landscape.registry import rebuild, resolve

MODULE = """
import numpy as np
from landscape import FunctionProblem, GenomeLayout, Locus, register_function, register_problem


class Smooth:
    def __init__(self, n, starts=1):
        self.name, self.starts, self.config = f"smooth{n}", starts, None
        self.layout = GenomeLayout(tuple(Locus(f"c{i}", "control", -1.0, 1.0) for i in range(n)))
        self.fitness_unit, self.summary_columns = "J", ("steps",)

    def evaluate(self, genome, *, trajectory=False):
        from landscape.evaluation import Evaluation
        g = self.layout.validate(genome)
        return Evaluation(fitness=-float(g @ g) * self.starts, steps=3, halt="none")

    def with_starts(self, k):
        return Smooth(len(self.layout), k)

    def physics(self):
        return {"dt": 0.01}


@register_problem
def make(n: int = 3):
    return Smooth(n)


@register_function
def sphere(g):
    return -float(np.sum(g ** 2))


def unmarked(n: int = 3):
    return Smooth(n)
"""


@pytest.fixture
def plugin(tmp_path, monkeypatch):
    name = f"plugin_{tmp_path.name.replace('-', '_')}"
    (tmp_path / f"{name}.py").write_text(textwrap.dedent(MODULE))
    monkeypatch.syspath_prepend(str(tmp_path))
    yield name
    sys.modules.pop(name, None)


def test_a_decorated_factory_rebuilds_by_its_import_path_with_its_capabilities(plugin):
    p = rebuild({"factory": f"{plugin}:make", "args": {"n": 4}})
    assert p.describe() == {"factory": f"{plugin}:make", "args": {"n": 4}, "name": "smooth4", "genome_length": 4}
    assert isinstance(p, Smoothable) and isinstance(p, Simulated) and p.physics() == {"dt": 0.01}
    assert fitness_unit(p) == "J" and summary_columns(p) == ("steps",)
    smooth = p.with_starts(5)
    assert smooth.describe()["starts"] == 5 and smooth.evaluate(np.full(4, 0.5)).fitness == -5.0
    assert rebuild(smooth.describe()).evaluate(np.full(4, 0.5)).fitness == -5.0
    twin = pickle.loads(pickle.dumps(p))
    assert twin.evaluate(np.zeros(4)).fitness == p.evaluate(np.zeros(4)).fitness


def test_a_registered_function_is_a_problem_over_control_and_body_loci(plugin):
    p = rebuild({"factory": f"{plugin}:sphere", "args": {"control": 2, "morphology": 1}})
    assert p.layout.kinds == ("control", "control", "morphology") and p.evaluate([0.5, 0.5, 0.0]).fitness == -0.5
    assert fitness_unit(p) == "" and summary_columns(p) == ()
    check_problem(p)  # the conformance suite: rebuilt from its description to the same bits, among the rest
    with pytest.raises(InputError, match="takes control=N,morphology=M"):
        rebuild({"factory": f"{plugin}:sphere", "args": {"n": 2}})


def test_an_unmarked_function_is_never_called(plugin):
    with pytest.raises(InputError, match="not marked as a problem"):
        rebuild({"factory": f"{plugin}:unmarked", "args": {}})
    with pytest.raises(InputError, match="not marked as a problem"):
        rebuild({"factory": "os:getcwd", "args": {}})


def test_a_module_that_is_not_found_says_how_to_fix_it():
    with pytest.raises(InputError, match=re.escape("module 'nowhere_here' is not found; run from the folder that "
                                                   "holds nowhere_here.py, or add that folder to PYTHONPATH")):
        rebuild({"factory": "nowhere_here:make", "args": {}})
    with pytest.raises(InputError, match=r"install the package 'their-pkg' that provides it \(pip install their-pkg\)"):
        rebuild({"factory": "their_pkg.problems:make", "args": {}, "package": "their-pkg"})


def test_an_entry_point_names_an_installed_factory(tmp_path, monkeypatch):
    pkg = tmp_path / "eppkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(textwrap.dedent(MODULE).replace("@register_problem\n", ""))
    info = tmp_path / "eppkg-2.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: eppkg\nVersion: 2.0\n")
    (info / "entry_points.txt").write_text("[landscape.problems]\neptest = eppkg:unmarked\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    try:
        assert resolve("eptest") == ("eppkg:unmarked", "eppkg")
        p = rebuild({"factory": "eptest", "args": {"n": 2}})  # declared by its package: no decorator needed
        assert p.describe()["factory"] == "eppkg:unmarked" and p.describe()["package"] == "eppkg"
    finally:
        sys.modules.pop("eppkg", None)
