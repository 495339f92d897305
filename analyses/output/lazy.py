"""Lazy public names for the analysis subpackages (PEP 562).

A subpackage's ``__init__`` lists every public name and the module it lives in; a name's module
is imported the first time the name is used. So ``from analyses.knockout import decompose`` works
as usual, while a command that needs one module of a subpackage does not pay for matplotlib in
another (``landscape --help`` starts as fast as the packages below it allow).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any


def lazy_exports(package: str, where: dict[str, str]) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for a package whose public name ``n`` lives in ``package.where[n]``."""

    def __getattr__(name: str) -> Any:  # noqa: N807 (the module hook PEP 562 names)
        if name not in where:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(importlib.import_module(f"{package}.{where[name]}"), name)

    def __dir__() -> list[str]:  # noqa: N807
        return sorted(where)

    return __getattr__, __dir__
