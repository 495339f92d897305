"""The layers hold: landscape < evolve < analyses < the CLI, no import cycles, argparse only in the CLI.

Reads every module's imports with ``ast`` (those inside functions too: an import moved into a
function to dodge a cycle is still a cycle) and checks them with networkx.
"""

import ast
from pathlib import Path

import networkx as nx

from analyses.cli.main import COMMANDS

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("landscape", "evolve", "analyses")


def _modules():
    out = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = path
    return out


def _imports(path, modules):
    """The modules of ours that ``path`` imports, and every top-level name it imports."""
    ours, names = set(), set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            # ``from pkg import sub`` imports the module pkg.sub when there is one
            targets = [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in modules else node.module
                       for a in node.names]
        else:
            continue
        for t in targets:
            names.add(t.split(".")[0])
            while t and t not in modules and "." in t:
                t = t.rsplit(".", 1)[0]
            if t in modules:
                ours.add(t)
    return ours, names


def _graph():
    modules = _modules()
    graph, external = nx.DiGraph(), {}
    for name, path in modules.items():
        graph.add_node(name)
        ours, names = _imports(path, modules)
        external[name] = names
        graph.add_edges_from((name, t) for t in ours if t != name)
    # the command modules, which main imports by name when one is typed (analyses.cli.parser.Commands)
    graph.add_edges_from(("analyses.cli.main", f"analyses.cli.{module}") for _, module, _ in COMMANDS)
    return graph, external


GRAPH, EXTERNAL = _graph()


def _layer(module):
    return module.split(".")[0]


def test_the_graph_is_read():
    assert len(GRAPH) > 40 and GRAPH.has_edge("evolve.store", "evolve.sqlite_file")
    assert GRAPH.has_edge("analyses.stats.paired", "analyses.stats.validate")  # a `from analyses.stats import validate`
    assert GRAPH.has_edge("analyses.cli.main", "analyses.cli.test_bypass")  # a command's module, imported by name


def test_landscape_imports_neither_evolve_nor_analyses():
    bad = [(a, b) for a, b in GRAPH.edges if _layer(a) == "landscape" and _layer(b) != "landscape"]
    assert bad == []


def test_evolve_does_not_import_analyses():
    bad = [(a, b) for a, b in GRAPH.edges if _layer(a) == "evolve" and _layer(b) == "analyses"]
    assert bad == []


def test_only_the_cli_imports_the_cli():
    bad = [(a, b) for a, b in GRAPH.edges if b.startswith("analyses.cli") and not a.startswith("analyses.cli")]
    assert bad == []


def test_no_import_cycles():
    cycles = [sorted(c) for c in nx.strongly_connected_components(GRAPH) if len(c) > 1]
    assert cycles == []


def test_argparse_only_in_the_cli():
    bad = [m for m, names in EXTERNAL.items() if "argparse" in names and not m.startswith("analyses.cli")]
    assert bad == []
