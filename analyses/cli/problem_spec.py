"""``--problem SPEC``: a built-in synthetic problem, your own factory or function by import path, or an installed one.

Three forms, each with optional ``KEY=VALUE`` arguments (JSON values):

* ``bypass:n_control=4``: a built-in synthetic problem (checked by :mod:`analyses.cli.problem_args`);
* ``ridge:make:n_body=2``: the factory ``make`` of your module ``ridge`` (from the path or the
  working directory), decorated with ``@landscape.register_problem``; or ``ridge:sphere:control=20,
  morphology=2``, a fitness function decorated with ``@landscape.register_function`` over that
  many control and body loci;
* ``ridge:n_body=2``: a problem an installed package declares in the entry-point group
  ``landscape.problems`` under the name ``ridge``.

The store records the import path (and the package), so every later command rebuilds it, and one
that cannot import it says which module is missing and how to get it (``docs/your-own-problem.md``).
"""

from __future__ import annotations

import argparse
import inspect
import json
from typing import Any

from analyses.cli.problem_args import build_problem, check_problem_args
from landscape.errors import InputError
from landscape.registry import (
    factory_parameters,
    installed_problems,
    is_import_path,
    rebuild,
    registered_problems,
    resolve,
)

NOT_FLAT = ("biped", "subspace", "function")
"""Built-in factories whose arguments are not flat (the biped has --run-set; the others wrap a problem)."""


def flat_factories() -> tuple[str, ...]:
    """The built-in synthetic problems ``NAME[:KEY=VALUE,...]`` names."""
    return tuple(n for n in registered_problems() if n not in NOT_FLAT and not is_import_path(n))

HELP = ("the problem: a built-in one (bypass, rugged, ...: NAME[:KEY=VALUE,...]), your own factory or fitness "
        "function (MODULE:FACTORY[:KEY=VALUE,...]), or an installed package's (its entry point's NAME)")
METAVAR = "SPEC"


def _arguments(text: str, value: str, example: str) -> dict[str, Any]:
    args: dict[str, Any] = {}
    for item in filter(None, text.split(",")):
        key, sep, raw = item.partition("=")
        if not sep or not key:
            raise argparse.ArgumentTypeError(f"{item!r} in {value!r}: expected KEY=VALUE, e.g. {example}")
        try:
            args[key] = json.loads(raw)
        except json.JSONDecodeError:
            args[key] = raw
    return args


def _known() -> str:
    installed = sorted(installed_problems())
    return (f"{', '.join(flat_factories())}, MODULE:FACTORY for your own"
            + (f", or an installed one ({', '.join(installed)})" if installed else ""))


def split_spec(value: str) -> tuple[str, dict[str, Any]]:
    """``(factory, args)`` of a spec, the factory an import path for your own or an installed problem.

    Raises:
        argparse.ArgumentTypeError: For a name nothing has, or arguments not ``KEY=VALUE``.
    """
    head, _, rest = value.partition(":")
    second, _, tail = rest.partition(":")
    if head in flat_factories():  # a built-in name is never a module's
        args = _arguments(rest, value, f"{head}:n_control=4")
        check_problem_args(head, args)
        return head, args
    if second and "=" not in second:  # MODULE:FACTORY[:ARGS]
        factory = f"{head}:{second}"
        return factory, _arguments(tail, value, f"{factory}:n=4")
    found = resolve(head) if head and head in installed_problems() else None
    if found is None:
        raise argparse.ArgumentTypeError(f"unknown problem {head!r}; expected {_known()} (for the biped, use "
                                         "--run-set)")
    return found[0], _arguments(rest, value, f"{head}:n=4")


def problem_spec(value: str) -> tuple[str, dict[str, Any]]:
    """The argument type of ``--problem``: the spec parsed, and an imported factory's arguments checked.

    Raises:
        argparse.ArgumentTypeError: In one line (a missing module says how to fix it).
    """
    factory, args = split_spec(value)
    if is_import_path(factory):
        try:
            check_factory_args(factory, args)
        except InputError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return factory, args


def check_factory_args(factory: str, args: dict[str, Any]) -> None:
    """An imported factory is given only keys it takes, and every key it needs.

    Raises:
        InputError: Naming the keys, and what the factory takes.
    """
    params = factory_parameters(factory)
    if params is None:
        return
    takes = ", ".join(f"{k}={p.default!r}" if p.default is not inspect.Parameter.empty else k
                      for k, p in params.items()) or "no arguments"
    unknown = [k for k in args if k not in params]
    if unknown:
        raise InputError(f"--problem {factory}: it has no argument {unknown[0]!r}; it takes {takes}")
    needed = [k for k, p in params.items() if p.default is inspect.Parameter.empty and k not in args]
    if needed:
        raise InputError(f"--problem {factory}: it needs {', '.join(needed)}; it takes {takes}, e.g. "
                         f"{factory}:{needed[0]}=...")


def problem_of_spec(factory: str, args: dict[str, Any]) -> Any:
    """The problem of a parsed ``--problem`` (an imported one describes itself by its import path).

    Raises:
        InputError: What the factory refuses, in one line.
    """
    if not is_import_path(factory):
        return build_problem(factory, args)
    try:
        return rebuild({"factory": factory, "args": args})
    except (ValueError, TypeError, ArithmeticError) as exc:
        if isinstance(exc, InputError):
            raise
        raise InputError(f"--problem {factory}: {exc}") from None


def spec_text(factory: str, args: dict[str, Any]) -> str:
    """The spec as typed back: ``factory[:KEY=VALUE,...]`` (an import path's arguments after its second colon)."""
    given = ",".join(f"{k}={json.dumps(v) if not isinstance(v, str) else v}" for k, v in args.items())
    return factory + (f":{given}" if given else "")


def problem_of_store(path: str, run_set: int | None = None) -> Any:
    """The one problem of a store's runs (of ``run_set``'s, if given), rebuilt: what ``--store`` names.

    The caller checks the store first (``analyses.cli.args.check_stores``).

    Raises:
        InputError: If the store's runs are of several problems (naming them and the flag that picks
            one) or of none, or the problem cannot be rebuilt here (saying how to fix it).
    """
    from evolve.lineage import Lineage

    with Lineage(path) as lin:
        runs = [int(r) for r in lin.runs()["run"] if run_set is None or lin.run_set(int(r)) == run_set]
        descriptions: list[dict[str, Any]] = []
        for r in runs:
            if lin.problem(r) not in descriptions:
                descriptions.append(lin.problem(r))
        if not descriptions:
            raise InputError(f"{path} holds no run; evolve into it first")
        if len(descriptions) > 1:
            names = ", ".join(str(d.get("name")) for d in descriptions)
            raise InputError(f"{path} holds runs of {len(descriptions)} problems ({names}); pick one with --run-set, "
                             "or name it with --problem")
        return lin.rebuild(runs[0])
