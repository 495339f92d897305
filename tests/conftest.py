import pytest

from landscape.config import SimConfig
from landscape.problem import make_problem


@pytest.fixture(scope="session")
def problems():
    """The four agents of Table 2 with the default settings, built once."""
    return {n: make_problem(n) for n in (1, 2, 3, 4)}


@pytest.fixture(scope="session")
def short_problem():
    """Run set 2 with evaluations capped at 300 steps."""
    return make_problem(2, SimConfig(max_steps=300))
