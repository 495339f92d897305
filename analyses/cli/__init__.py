"""The ``landscape`` command line (``analyses.cli:main`` is the console script).

One module per command (``agents``, ``evaluate``, ``evolve``, ``runs``, ``replay``, ``lineage``,
``bench``, ``compare``, ``report_evolution``, ``knockout``, ``robustness``, ``backup``), each with
``add_command`` and ``run``; :mod:`analyses.cli.parser` holds the parser, :mod:`analyses.cli.args` the
argument types and the flag groups they share; :mod:`analyses.cli.main` registers them, each built only when
its command is typed. Public name: :func:`main`.
"""

from analyses.cli.main import main

__all__ = ["main"]
