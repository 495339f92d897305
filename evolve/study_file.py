"""The study file: a TOML a person writes and reads, naming every run of a study.

A study is a set of run sets, each a list of seeds; every run is one lineage store of one run,
evolved from its seed under the study's protocol and physics, and archived when it completes
(:mod:`evolve.archive`). The file is the whole recipe: the same file gives the same runs, bit for
bit, on any machine and any executor. An example, the paper's Table 2 at its own scale::

    [study]
    name = "replication"
    archive = "archive"                  # compact archives, beside this file (committed)
    work = "../../scratch/replication"   # full stores (generated data, not committed)

    [protocol]                           # GAConfig.scaled(population, **the rest)
    population = 300
    generations = 299

    [physics]                            # SimConfig settings; the rest take the defaults
    solver_iterations = 20

    [stages]
    first = 10                           # stage 1: the first 10 seeds of every set

    [sets.1]
    run_set = 1
    seeds = "1001-1030"

    [sets."1t"]                          # set 1': the body of each final best of set 2, fixed
    transplant = "2"
    seeds = "5001-5030"                  # the i-th seed takes the body of set 2's i-th run

A set names what it evolves by one of ``run_set`` (the biped of Table 2, under ``[physics]``),
``problem`` (any registered problem: ``{factory = "rugged", args = {n = 8, n_optima = 3}}``) or
``transplant`` (another set whose final bests' bodies are frozen, one run per body; listed after
that set). Seeds are unique over the whole study, so no two runs share a random stream.
"""

from __future__ import annotations

import math
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from evolve.config import GAConfig
from landscape.biped.config import SimConfig
from landscape.errors import InputError
from landscape.numerics import FMA_FLOOR, PLAIN_FLOOR
from landscape.registry import rebuild

_TOP = {"study", "protocol", "physics", "stages", "sets"}
_STUDY = {"name", "description", "archive", "work", "numerics"}
_SET = {"run_set", "problem", "transplant", "seeds"}
_MAX_SEED = 2**63 - 1
_MAX_RUNS = 10_000


@dataclass(frozen=True)
class RunSetPlan:
    """One set of a study: what it evolves and from which seeds.

    Attributes:
        label: The set's name in the file (``"1"``, ``"1t"``).
        seeds: Its seeds, in the file's order (the i-th run of the set).
        run_set: The biped's run set (Table 2), or ``None``.
        problem: A problem description (``{"factory", "args"}``), or ``None``.
        transplant: The label of the set whose final-best bodies this set fixes, or ``None``.
    """

    label: str
    seeds: tuple[int, ...]
    run_set: int | None = None
    problem: dict[str, Any] | None = None
    transplant: str | None = None


@dataclass(frozen=True)
class StudyFile:
    """A parsed study file (see the module docstring); paths are resolved against the file's folder.

    Attributes:
        path: The file.
        name: The study's name.
        description: A sentence for the report.
        archive: The folder of archives (committed with the study).
        work: The folder of full stores (not committed).
        ga: The protocol every run follows.
        physics: The biped's physics, whole (every setting, defaults filled in when parsed).
        sets: The sets, in the file's order.
        first_stage: Runs a set in stage 1 (``None``: one stage).
        numerics: The numerics floor every run must be evolved on (:mod:`landscape.numerics`), or
            ``None`` (any floor, but one for all the study's runs: the first archive's).
    """

    path: Path
    name: str
    description: str
    archive: Path
    work: Path
    ga: GAConfig
    physics: SimConfig
    sets: tuple[RunSetPlan, ...]
    first_stage: int | None = None
    numerics: str | None = None

    def set(self, label: str) -> RunSetPlan:
        """The set of that label."""
        return next(s for s in self.sets if s.label == label)


def _fail(path: Path, where: str, what: str) -> InputError:
    return InputError(f"{path}: {where}: {what}")


def _seeds(path: Path, where: str, value: Any) -> tuple[int, ...]:
    """``"1-30"``, ``"1-10,15"`` or a list of whole numbers."""
    items: list[int] = []
    if isinstance(value, str):
        for part in filter(None, (p.strip() for p in value.split(","))):
            low, sep, high = part.partition("-")
            try:
                a, b = (int(low), int(high)) if sep else (int(part), int(part))
            except ValueError:
                raise _fail(path, where, f"{part!r} is not a seed or a range like 1001-1030") from None
            if b < a:
                raise _fail(path, where, f"range {part!r} runs backwards; write it low-high")
            if b - a >= _MAX_RUNS:
                raise _fail(path, where, f"range {part!r} holds {b - a + 1} seeds; at most {_MAX_RUNS} a set")
            items += range(a, b + 1)
    elif isinstance(value, list) and all(isinstance(v, int) and not isinstance(v, bool) for v in value):
        items = list(value)
    else:
        raise _fail(path, where, "expected a list of whole numbers or a string like \"1001-1030\"")
    if not items:
        raise _fail(path, where, "no seeds; give at least one")
    bad = [s for s in items if not 0 <= s <= _MAX_SEED]
    if bad:
        raise _fail(path, where, f"seed {bad[0]} is out of range; expected 0 to 2**63 - 1")
    if len(items) > _MAX_RUNS:
        raise _fail(path, where, f"{len(items)} seeds; at most {_MAX_RUNS} a set")
    return tuple(items)


def _table(path: Path, where: str, value: Any, known: set[str]) -> Mapping[str, Any]:
    if not isinstance(value, dict):
        raise _fail(path, where, "expected a table")
    unknown = sorted(set(value) - known)
    if unknown:
        raise _fail(path, f"{where}.{unknown[0]}" if where else unknown[0],
                    f"unknown key; expected one of {', '.join(sorted(known))}")
    return value


def _set(path: Path, label: str, value: Any, earlier: list[str]) -> RunSetPlan:
    where = f"sets.{label}"
    table = _table(path, where, value, _SET)
    if "seeds" not in table:
        raise _fail(path, where, "no seeds; add e.g. seeds = \"1001-1010\"")
    seeds = _seeds(path, f"{where}.seeds", table["seeds"])
    kinds = [k for k in ("run_set", "problem", "transplant") if k in table]
    if len(kinds) != 1:
        raise _fail(path, where, "give exactly one of run_set (the biped), problem or transplant"
                    + (f"; it gives {' and '.join(kinds)}" if kinds else ""))
    kind = kinds[0]
    value = table[kind]
    if kind == "run_set":
        if not isinstance(value, int) or isinstance(value, bool) or value not in (1, 2, 3, 4):
            raise _fail(path, f"{where}.run_set", f"unknown run set {value!r}; expected 1, 2, 3 or 4 (Table 2)")
        return RunSetPlan(label, seeds, run_set=value)
    if kind == "problem":
        if not (isinstance(value, dict) and isinstance(value.get("factory"), str)
                and isinstance(value.get("args", {}), dict) and set(value) <= {"factory", "args"}):
            raise _fail(path, f"{where}.problem", "expected {factory = \"NAME\", args = {...}}")
        description = {"factory": value["factory"], "args": dict(value.get("args", {}))}
        try:
            rebuild(description)
        except (InputError, TypeError, ValueError) as exc:
            raise _fail(path, f"{where}.problem", str(exc)) from None
        return RunSetPlan(label, seeds, problem=description)
    if not isinstance(value, str) or value not in earlier:
        raise _fail(path, f"{where}.transplant", f"{value!r} names no set listed before it; expected one of "
                    f"{', '.join(earlier) or '(none)'}")
    return RunSetPlan(label, seeds, transplant=value)


def read_study(path: str | Path) -> StudyFile:
    """Reads and checks a study file; every fault is one line naming the field.

    Raises:
        InputError: If the file is missing, not TOML, or a field is unknown, missing or out of range.
    """
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text())
    except FileNotFoundError:
        raise InputError(f"{p}: no such study file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{p}: cannot read it ({exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{p}: not valid TOML: {exc}") from None
    _table(p, "", data, _TOP)
    study = _table(p, "study", data.get("study", {}), _STUDY)
    if not isinstance(study.get("name"), str) or not study["name"]:
        raise _fail(p, "study.name", "missing; name the study, e.g. name = \"replication\"")
    for key in ("archive", "work"):
        if not isinstance(study.get(key), str) or not study[key]:
            raise _fail(p, f"study.{key}", "missing; give a folder relative to the study file")
    numerics = study.get("numerics")
    if numerics is not None and (not isinstance(numerics, str) or not (
            numerics in (FMA_FLOOR, PLAIN_FLOOR) or re.fullmatch(r"libm [0-9a-f]{12}", numerics))):
        raise _fail(p, "study.numerics", f"{numerics!r}; expected {FMA_FLOOR!r}, {PLAIN_FLOOR!r} or the 'libm "
                    "<digest>' that 'landscape --version' prints for another machine")
    folder = p.resolve().parent
    protocol = dict(_table(p, "protocol", data.get("protocol", {}), set(GAConfig().to_dict())))
    try:
        ga = GAConfig.scaled(protocol.pop("population", 300), **protocol)
    except (TypeError, ValueError) as exc:
        raise _fail(p, "protocol", str(exc)) from None
    physics = dict(_table(p, "physics", data.get("physics", {}), set(SimConfig().to_dict())))
    try:
        config = SimConfig(**{**SimConfig().to_dict(), **physics})
    except (TypeError, ValueError) as exc:
        raise _fail(p, "physics", str(exc)) from None
    stages = _table(p, "stages", data.get("stages", {}), {"first"})
    first = stages.get("first")
    if first is not None and (not isinstance(first, int) or isinstance(first, bool) or first < 1):
        raise _fail(p, "stages.first", f"{first!r}; expected a whole number of runs a set, at least 1")
    raw_sets = data.get("sets")
    if not isinstance(raw_sets, dict) or not raw_sets:
        raise _fail(p, "sets", "no sets; add at least one, e.g. [sets.1] with run_set = 1 and seeds")
    sets: list[RunSetPlan] = []
    owner: dict[int, str] = {}
    for label, value in raw_sets.items():
        plan = _set(p, label, value, [s.label for s in sets])
        for seed in plan.seeds:
            if seed in owner:
                where = "the same set" if owner[seed] == label else f"sets.{owner[seed]}"
                raise _fail(p, f"sets.{label}.seeds", f"seed {seed} is given twice (also in {where}); every run "
                            "needs a seed of its own")
            owner[seed] = label
        sets.append(plan)
    for plan in sets:
        if plan.transplant is not None and len(plan.seeds) > len(next(s for s in sets if s.label == plan.transplant)
                                                                  .seeds):
            raise _fail(p, f"sets.{plan.label}.seeds", f"{len(plan.seeds)} seeds, but set {plan.transplant} has "
                        "fewer runs to take bodies from")
    if not math.isfinite(ga.mutations_mean):
        raise _fail(p, "protocol.mutations_mean", "expected a finite number")
    for key, bound in (("population", 100_000), ("generations", 100_000)):
        if getattr(ga, key) > bound:
            raise _fail(p, f"protocol.{key}", f"{getattr(ga, key)} is more than {bound:,}, the most a study runs")
    return StudyFile(path=p, name=study["name"], description=str(study.get("description", "")),
                     archive=(folder / study["archive"]).resolve(), work=(folder / study["work"]).resolve(),
                     ga=ga, physics=config, sets=tuple(sets), first_stage=first, numerics=numerics)
