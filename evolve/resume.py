"""Whether a resume asks for the run a store began: every requested setting compared with the store's.

A resumed run must be the run the store began (its seed, problem, GA and physics decide every
bit), so a resume that names a setting the store was not made with is refused, naming each one.
The comparison lives here, beside the store, so that any front end (the CLI, a study, a script)
asks the same question: it fills in a :class:`ResumeRequest` with what it was given, ``None`` for
what it was not, and :func:`resume_conflicts` says what differs.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from evolve.lineage import Lineage


@dataclass(frozen=True)
class ResumeRequest:
    """What a resume was given; ``None`` (or empty) for what it leaves to the store.

    Attributes:
        run_set: One biped run set, ``--run-set``.
        run_sets: Several biped run sets side by side, ``--run-sets``.
        problem: A problem's description, and the recipe it was given as (``bypass:n_control=4``).
        seed: The experiment's seed.
        runs: Runs per run set (or problem).
        ga: GA settings by the flag that gave them: ``{"--population": ("population", 300)}``
            (the field of the stored GA, and the value).
        generations: The last generation asked for (a resume may raise it, never lower it).
        physics: Physics settings by the flag that gave them: ``{"--steps": ("max_steps", 400)}``.
    """

    run_set: int | None = None
    run_sets: tuple[int, ...] | None = None
    problem: tuple[dict[str, Any], str] | None = None
    seed: int | None = None
    runs: int | None = None
    ga: Mapping[str, tuple[str, Any]] = field(default_factory=dict)
    generations: int | None = None
    physics: Mapping[str, tuple[str, Any]] = field(default_factory=dict)


def recipe(description: dict[str, Any]) -> str:
    """A stored problem as ``factory:key=value,...``, as ``--problem`` would name it."""
    args = description.get("args") or {}
    flat = ",".join(f"{k}={v}" for k, v in sorted(args.items()) if not isinstance(v, dict))
    return f"{description.get('factory')}" + (f":{flat}" if flat else "")


def resume_conflicts(path: str | Path, request: ResumeRequest) -> list[str]:
    """Every requested setting whose value differs from what the store was made with, as ``flag value (...)``."""
    from landscape.biped.config import SimConfig  # only a store with physics has settings to compare

    with Lineage(path) as lin:
        table = lin.runs()
        runs = [int(r) for r in table["run"]]
        out: list[str] = []

        def differ(flag: str, given: Any, stored: list[Any]) -> None:
            values = sorted({str(v) for v in stored})
            if given is not None and any(v != given for v in stored):
                out.append(f"{flag} {given} (the store has {', '.join(values)})")

        if request.run_set is not None:
            differ("--run-set", request.run_set, [lin.run_set(r) for r in runs])
        if request.run_sets is not None:
            stored_sets = sorted({lin.run_set(r) for r in runs}, key=str)
            if sorted(request.run_sets) != stored_sets:
                out.append(f"--run-sets {','.join(map(str, request.run_sets))} (the store has "
                           f"{','.join(map(str, stored_sets))})")
        if request.problem is not None:
            wanted, given = request.problem  # compared whole: two problems may share a name
            stored = [lin.problem(r) for r in runs]
            if any(d != wanted for d in stored):
                out.append(f"--problem {given} (the store has {', '.join(sorted({recipe(d) for d in stored}))})")
        differ("--seed", request.seed, [int(s) for s in table["seed"]])
        if request.runs is not None:
            groups = [lin.group(r) for r in runs]
            differ("--runs", request.runs, [groups.count(g) for g in groups])
        for flag, (name, value) in request.ga.items():
            differ(flag, value, [lin.ga(r)[name] for r in runs])
        if request.generations is not None:
            below = [r for r in runs if request.generations < lin.ga(r)["generations"]]
            if below:
                out.append(f"--generations {request.generations} is below the {lin.ga(below[0])['generations']} "
                           f"run {below[0]} is set to (--generations only raises)")
        if request.physics:  # older stores' missing keys read as they meant
            physics = [lin.physics(r) for r in runs]
            full = [None if p is None else SimConfig.from_dict(p).to_dict() for p in physics]
            for flag, (key, value) in request.physics.items():
                differ(flag, value, [p[key] if p is not None else "no physics" for p in full])
    return out
