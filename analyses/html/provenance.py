"""A study's provenance from what its folder holds: commands, stores, versions, physics, GA, seeds, settings, cost.

Every fact is looked for in the summary JSON (by the keys our reports write) and, where a README
states it, in the README; a fact found nowhere is kept as absent with the reason, so the page
says what it does not know instead of leaving it out. The summary's other keys are the study's
results, which its sections show.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from typing import Any

from analyses.html.document import Attachment, Block, Code, Fact, Item, Items, Prose, Table
from analyses.html.inline import plain_text
from analyses.html.markdown import Markdown

MAX_ROWS = 60
"""Rows of a provenance table shown before the rest is left to the summary JSON."""

_PHYSICS_LINE = re.compile(r"^(?:\w+\s){0,2}physics(?:\s\([^)]*\))?:\s*(.+)", re.IGNORECASE | re.DOTALL)
_MACHINE_LINE = re.compile(r"^machine:\s*(.+)", re.IGNORECASE | re.DOTALL)
_COST_KEYS = frozenset({"evaluations", "simulations", "candidates", "minutes", "seconds", "evaluations_per_s"})
_BIPED_KEYS = frozenset({"servo_force", "servo_time_constant", "spinning_friction", "friction", "time_step",
                         "weight_scale", "max_steps", "fall_rule", "starts"})
"""The settings the biped's physics is stated by (older stores may lack the solver's, which read as before)."""
_VERSION_KEYS = ("versions", "package_versions", "packages", "provenance")


def value_text(x: Any) -> str:
    """A JSON value as a cell: floats exact (``repr``), lists joined, null as ``null``."""
    if x is None:
        return "null"
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, float):
        return repr(x)
    if isinstance(x, list):
        return ", ".join(value_text(v) for v in x)
    if isinstance(x, dict):
        return json.dumps(x, sort_keys=True)
    return str(x)


def leaves(x: Any, path: tuple[str, ...] = ()) -> Iterator[tuple[tuple[str, ...], Any]]:
    """Every scalar (or list of scalars) in a JSON value, with its path of keys and list positions."""
    if isinstance(x, dict):
        for k, v in x.items():
            yield from leaves(v, (*path, str(k)))
    elif isinstance(x, list) and any(isinstance(v, (dict, list)) for v in x):
        for i, v in enumerate(x):
            yield from leaves(v, (*path, str(i)))
    else:
        yield path, x


def _paths_table(rows: list[tuple[tuple[str, ...], Any]], what: str) -> Table:
    shown = rows[:MAX_ROWS]
    return Table((what, "value"), tuple((" / ".join(p), value_text(v)) for p, v in shown),
                 total_rows=len(rows) if len(rows) > len(shown) else None)


def _records_table(records: list[dict[str, Any]]) -> Table:
    """A list of JSON objects as a table over the union of their keys."""
    columns: list[str] = []
    for r in records:
        columns.extend(k for k in r if k not in columns)
    rows = tuple(tuple(value_text(r.get(c, "")) if c in r else "" for c in columns) for r in records[:MAX_ROWS])
    return Table(tuple(columns), rows, total_rows=len(records) if len(records) > MAX_ROWS else None)


def _prose_of(readme: Markdown | None) -> list[str]:
    return [plain_text(b.text) for b in (readme.blocks() if readme else []) if isinstance(b, Prose)]


def _codes_of(readme: Markdown | None) -> list[Code]:
    return [b for b in (readme.blocks() if readme else []) if isinstance(b, Code)
            and any(line.lstrip("$ ").startswith("landscape ") for line in b.text.splitlines())]


def _distinct(texts: list[str]) -> list[str]:
    return list(dict.fromkeys(t.strip().rstrip(".") for t in texts if t.strip()))


def readme_physics(readme: Markdown | None) -> list[str]:
    """The physics a README states in its own lines (``Physics: ...``, ``Base physics (...): ...``), each once."""
    return _distinct([m.group(1) for t in _prose_of(readme) if (m := _PHYSICS_LINE.match(t))])


def summary_physics(summary: dict[str, Any] | None) -> list[dict[str, Any]]:
    """The physics settings a summary records (``physics``: one object or a list of them)."""
    p = (summary or {}).get("physics")
    items = p if isinstance(p, list) else [p] if isinstance(p, dict) else []
    return [x for x in items if isinstance(x, dict)]


def physics_texts(summary: dict[str, Any] | None, readme: Markdown | None) -> tuple[str, ...]:
    """The physics a study was made under, in words: the summary's settings, else the README's lines."""
    from analyses.output.settings import physics_text  # the biped's settings in words; loads its config
    from landscape.biped.config import SimConfig

    texts = []
    for p in summary_physics(summary):
        try:  # the biped's words only for its settings; a partial dict would be filled with values it never had
            if not set(p) >= _BIPED_KEYS:
                raise KeyError
            texts.append(physics_text(SimConfig.from_dict(p).to_dict()))
        except (KeyError, TypeError, ValueError):  # not the biped's settings: show them as they are
            texts.append(", ".join(f"{k} {value_text(v)}" for k, v in sorted(p.items())))
    return tuple(_distinct(texts) or readme_physics(readme))


def simulated(summary: dict[str, Any] | None) -> bool:
    """False when the summary's stores say that none of their runs is a simulation: it then has no physics."""
    runs = [r for s in (summary or {}).get("store_runs") or () if isinstance(s, dict)
            for r in (s.get("runs") if isinstance(s.get("runs"), list) else ())]
    return not runs or any(not isinstance(r, dict) or r.get("simulated", True) is not False for r in runs)


def _physics_fact(summary: dict[str, Any] | None, readme: Markdown | None) -> Fact:
    texts = physics_texts(summary, readme)
    if not texts and not simulated(summary):
        return Fact("Physics", (Prose("none: no run of the study's stores is a simulation"),))
    if not texts:
        return Fact("Physics", note="neither summary.json (no 'physics' key) nor the README states the physics")
    blocks: list[Block] = [Prose(t) for t in texts]
    settings = summary_physics(summary)
    if settings:
        keys = sorted({k for p in settings for k in p})
        heads = ("setting", *(f"physics {i + 1}" for i in range(len(settings)))) if len(settings) > 1 else (
            "setting", "value")
        blocks.append(Table(heads, tuple((k, *(value_text(p.get(k, "")) for p in settings)) for k in keys),
                            caption="The full settings, as summary.json records them"))
    else:
        blocks.append(Prose("(from the README; summary.json records no physics settings)"))
    return Fact("Physics", tuple(blocks))


def _versions_fact(summary: dict[str, Any] | None) -> Fact:
    for path, value in _keyed(summary, _VERSION_KEYS):
        if isinstance(value, dict) and value:
            return Fact("Package versions", (Table(("package", "version"), tuple(
                (str(k), value_text(v)) for k, v in sorted(value.items())), caption=" / ".join(path)),))
    return Fact("Package versions", note="the folder records none (summary.json has no 'versions' key); the "
                                         "lineage stores behind it record them with every run")


def _keyed(summary: dict[str, Any] | None, names: tuple[str, ...]) -> Iterator[tuple[tuple[str, ...], Any]]:
    """Values under a key of one of ``names`` anywhere in the summary, outermost first."""
    def visit(x: Any, path: tuple[str, ...]) -> Iterator[tuple[tuple[str, ...], Any]]:
        if isinstance(x, dict):
            for k, v in x.items():
                if k in names:
                    yield (*path, k), v
                else:
                    yield from visit(v, (*path, k))
        elif isinstance(x, list):
            for i, v in enumerate(x):
                yield from visit(v, (*path, str(i)))
    yield from visit(summary or {}, ())


def _commands_fact(summary: dict[str, Any] | None, readme: Markdown | None) -> Fact:
    blocks: list[Block] = list(_codes_of(readme))
    for key in ("command", "commands", "argv"):
        value = (summary or {}).get(key)
        if isinstance(value, str):
            blocks.append(Code(value, "sh"))
        elif isinstance(value, list) and value:
            blocks.append(Code("\n".join(value_text(v) for v in value), "sh"))
    shown = {b.text.strip(): b for b in blocks if isinstance(b, Code)}  # a command the README and summary share, once
    blocks = list(shown.values())
    return Fact("Commands", tuple(blocks), note="" if blocks else
                "the README shows no landscape command and summary.json names none")


def _ga_fact(summary: dict[str, Any] | None) -> Fact:
    ga = (summary or {}).get("ga")
    items = ga if isinstance(ga, list) else [ga] if isinstance(ga, dict) else []
    texts = []
    for g in items:
        try:
            from analyses.output.settings import ga_text

            texts.append(ga_text(g))
        except (KeyError, TypeError, ValueError):
            texts.append(value_text(g))
    if not texts:
        return Fact("GA", note="summary.json has no 'ga' key (a study of stored runs or of sampling, or not recorded)")
    return Fact("GA", tuple(Prose(t) for t in _distinct(texts)))


_NAMING_KEYS = ("store", "run_set", "run", "name", "group", "space")
"""Keys beside a seed that say whose it is."""


def _seeds_fact(summary: dict[str, Any] | None) -> Fact:
    rows = []
    for path, value in _keyed(summary, ("seed", "seeds")):
        owner = _at(summary, path[:-1])
        named = ", ".join(f"{k} {value_text(owner[k])}" for k in _NAMING_KEYS if k in owner)
        rows.append((_readable_path(summary, path[:-1]) or "the summary", named, value_text(value)))
    if not rows:
        return Fact("Seeds", note="summary.json records no seed")
    shown = rows[:MAX_ROWS]
    return Fact("Seeds", (Table(("where", "whose", "seed"), tuple(shown),
                                total_rows=len(rows) if len(rows) > len(shown) else None),))


def _readable_path(summary: Any, path: tuple[str, ...]) -> str:
    """A path of keys as a reader says it: a list's item by the name it gives itself, not its position.

    ``store_runs / 0 / runs / 1`` reads "store_runs ridge.db / runs run 1" (a store's first item names
    it by its ``store``); an item that names itself by nothing keeps its place, counted from 1.
    """
    words, here = [], summary
    for key in path:
        if isinstance(here, list):
            here = here[int(key)]
            named = next((f"{k} {value_text(here[k])}" if k in ("run", "run_set", "group") else value_text(here[k])
                          for k in _NAMING_KEYS if isinstance(here, dict) and k in here), None)
            words[-1] += f" {named}" if named else f" #{int(key) + 1}"
        else:
            here = here[key]
            words.append(key)
    return " / ".join(words)


def _settings_fact(summary: dict[str, Any] | None) -> Fact:
    s = (summary or {}).get("settings")
    rows = list(leaves(s)) if isinstance(s, dict) else []
    rows += [(p, v) for p, v in leaves({k: v for k, v in (summary or {}).items() if k != "settings"})
             if p and p[-1] == "budget"]
    if not rows:
        return Fact("Settings and budgets", note="summary.json has no 'settings' key and no budget")
    return Fact("Settings and budgets", (_paths_table(rows, "setting"),))


def _at(summary: Any, path: tuple[str, ...]) -> Any:
    """The value at a path of keys and list positions (as :func:`leaves` gives them)."""
    for key in path:
        summary = summary[int(key)] if isinstance(summary, list) else summary[key]
    return summary


def _where(summary: dict[str, Any], path: tuple[str, ...]) -> str:
    """A path of keys, with the name the object there gives itself (its 'analysis' or 'name'), when it has one."""
    owner = _at(summary, path)
    name = next((owner[k] for k in ("analysis", "name") if isinstance(owner, dict) and k in owner), None)
    return " / ".join(path) + (f" ({value_text(name)})" if name is not None else "")


def _costs_elsewhere(summary: dict[str, Any]) -> Table | None:
    """Costs recorded beside the results (a space's evaluations and minutes): one row per object that holds them."""
    rows: dict[tuple[str, ...], dict[str, Any]] = {}
    for path, value in leaves(summary):
        if path and path[-1] in _COST_KEYS and not isinstance(value, list):
            rows.setdefault(path[:-1], {})[path[-1]] = value
    if not rows:
        return None
    columns = [k for k in sorted(_COST_KEYS) if any(k in r for r in rows.values())]
    body = [(_where(summary, p), *(value_text(r[k]) if k in r else "" for k in columns)) for p, r in rows.items()]
    return Table(("where", *columns), tuple(body[:MAX_ROWS]), caption="Recorded beside the results",
                 total_rows=len(body) if len(body) > MAX_ROWS else None)


def _cost_fact(summary: dict[str, Any] | None) -> Fact:
    s = summary or {}
    blocks: list[Block] = []
    costs = s.get("costs")
    if isinstance(costs, list) and costs and all(isinstance(c, dict) for c in costs):
        blocks.append(_records_table(costs))
    if isinstance(s.get("time_estimate"), dict):
        blocks.append(_paths_table(list(leaves(s["time_estimate"])), "time estimate"))
    rest = {k: v for k, v in s.items() if k not in ("costs", "time_estimate", "settings")}
    if found := _costs_elsewhere(rest):
        blocks.append(found)
    return Fact("Cost", tuple(blocks), note="" if blocks else
                "summary.json records no cost (no 'costs', no evaluations, simulations or minutes)")


def _machine_fact(summary: dict[str, Any] | None, readme: Markdown | None) -> Fact:
    value = (summary or {}).get("machine")
    texts = [value_text(value)] if value is not None else []
    texts += [m.group(1) for t in _prose_of(readme) if (m := _MACHINE_LINE.match(t))]
    if not texts:
        return Fact("Machine", note="neither summary.json nor the README names the machine")
    return Fact("Machine", tuple(Prose(t) for t in _distinct(texts)))


def _stores_fact(summary: dict[str, Any] | None) -> Fact:
    stores = (summary or {}).get("stores")
    if not isinstance(stores, list) or not stores:
        return Fact("Stores", note="summary.json names no lineage store")
    return Fact("Stores", (Items(tuple(Item(f"`{value_text(s)}`") for s in stores)),))


def provenance(summary: dict[str, Any] | None, readme: Markdown | None, summary_file: Attachment | None,
               summary_problem: str = "") -> tuple[Fact, ...]:
    """Every provenance fact of a study, present or said absent.

    Args:
        summary: The summary JSON (None when the folder has none or it cannot be read).
        readme: The README read (None when the folder has none).
        summary_file: The summary JSON as a download, when the folder has one.
        summary_problem: Why the summary could not be read, when it could not.
    """
    if summary_file is None:
        summary_fact = Fact("Summary JSON", note="the folder holds no summary.json")
    elif summary is None:
        summary_fact = Fact("Summary JSON", (summary_file,), note=summary_problem)
    else:
        keys = ", ".join(f"`{k}`" for k in summary)
        summary_fact = Fact("Summary JSON", (Prose(f"Its top-level keys: {keys}."), summary_file))
    return (_commands_fact(summary, readme), _stores_fact(summary), _versions_fact(summary),
            _physics_fact(summary, readme), _ga_fact(summary), _seeds_fact(summary), _settings_fact(summary),
            _cost_fact(summary), _machine_fact(summary, readme), summary_fact)

