"""Stores whose bypass answer is known: a bypass family member's peaks A and B as final bests and as an improvement.

Four runs, imported (``landscape import``): run 0's final best is A, run 1's B; run 2 starts
at A and its one child is B with its body moved by 0.01 (a body-editing best-so-far
improvement); run 3's final best is A. So the pairs are one improvement (A, B') and two pairs of
final bests, (A, B) and (B', A): every pair joins the family's two peaks, and the member's kind
says the right verdict of all three.
"""

import json

import numpy as np

from analyses.cli.main import main
from landscape.registry import rebuild
from landscape.synthetic import bypass_family_peaks

SIZE = {"n_control": 16, "n_morphology": 2, "peak_width": 0.3}


def spec(kind: str, seed: int = 0, **more) -> str:
    """The member as ``--problem`` names it."""
    args = {**SIZE, "kind": kind, "seed": seed, **more}
    return "bypass_family:" + ",".join(f"{k}={v}" for k, v in args.items())


def member(kind: str, seed: int = 0, **more):
    """The member itself."""
    return rebuild({"factory": "bypass_family", "args": {**SIZE, "kind": kind, "seed": seed, **more}})


def peak_store(tmp_path, kind: str, seed: int = 0, name: str | None = None, **more):
    """Writes the four runs of the module docstring as a store; returns its path."""
    problem = member(kind, seed, **more)
    a, b = bypass_family_peaks(problem)
    moved = b.copy()
    moved[problem.layout.morphology_loci[0]] += 0.01
    f = {k: float(problem.evaluate(g).fitness) for k, g in (("a", a), ("b", b), ("m", moved))}
    rows = [
        {"id": 0, "run": 0, "generation": 0, "genome": a.tolist(), "fitness": f["a"], "populations": [0]},
        {"id": 1, "run": 1, "generation": 0, "genome": b.tolist(), "fitness": f["b"], "populations": [0]},
        {"id": 2, "run": 2, "generation": 0, "genome": a.tolist(), "fitness": f["a"], "populations": [0, 1]},
        {"id": 3, "run": 2, "generation": 1, "parents": [2], "operators": "mutation", "genome": moved.tolist(),
         "fitness": f["m"], "populations": [1]},
        {"id": 4, "run": 3, "generation": 0, "genome": a.tolist(), "fitness": f["a"], "populations": [0]},
    ]
    source = tmp_path / f"{name or kind}.jsonl"
    source.write_text("".join(json.dumps(r) + "\n" for r in rows))
    db = tmp_path / f"{name or kind}.db"
    assert main(["import", str(source), "--problem", spec(kind, seed, **more), "--db", str(db)]) == 0
    assert np.isfinite(list(f.values())).all()
    return db
