"""The numbers of docs/architecture.md: the CLI's share, its commands' logic, literals in flags, the import graph.

Run from a checkout: ``python -m tests.architecture_numbers`` (JSON), ``--twice`` (flags whose default a
dataclass field of the same name also holds, one line each, for reading by hand). Lines are every
line of the ``.py`` files of ``landscape/``, ``evolve/`` and ``analyses/`` (tests are apart).
"""

import ast
import json
import sys
from pathlib import Path

import networkx as nx

from tests.test_layers import _imports, _modules

ROOT = Path.cwd()
SWEEP = {"badinput.py", "badinput_cases.py", "badinput_studies.py"}  # the bad-input sweep's cases, not commands
SHARED = {"args.py", "bounds.py", "problem_args.py", "problem_spec.py", "main.py", "__init__.py", "__main__.py"}


def lines(paths):
    return sum(len(p.read_text().splitlines()) for p in paths)


def modules():
    return _modules()


def imports(path, mods):
    return _imports(path, mods)[0]


def layer(name):
    if name.startswith("analyses.cli"):
        return 3
    return {"landscape": 0, "evolve": 1, "analyses": 2}[name.split(".")[0]]


def numeric_in_flags(tree):
    """Numeric literals inside add_argument(...) calls: in default=, and anywhere but help=."""
    in_default = anywhere = 0
    for node in ast.walk(tree):
        if _add_argument(node):
            for kw in node.keywords:
                if kw.arg == "help":
                    continue
                for sub in ast.walk(kw.value):
                    if isinstance(sub, ast.Constant) and type(sub.value) in (int, float):
                        anywhere += 1
                        in_default += kw.arg == "default"
    return in_default, anywhere


MARKERS = {  # what a command does itself, read as text
    "SQL": (".execute(", ".executemany("),
    "evaluator/cache": ("EvaluationCache(", "Executor(", ".start("),
    "writes files": ("ReportFolder(", ".write_", "open(", "savefig("),
    "loops": (),
}


def command_logic(path):
    """Lines of a command module outside add_command, its run()'s statements, what it does itself."""
    text = path.read_text()
    tree = ast.parse(text)
    funcs = [n for n in tree.body if isinstance(n, ast.FunctionDef)]
    logic = sum(n.end_lineno - n.lineno + 1 for n in funcs if n.name != "add_command")
    run = next((n for n in funcs if n.name == "run"), None)
    run_statements = 0 if run is None else sum(1 for s in run.body if not (isinstance(s, ast.Expr)
                                                                          and isinstance(s.value, ast.Constant)))
    helpers = [n.name for n in funcs if n.name not in ("run", "add_command")]
    body = "\n".join("\n".join(text.splitlines()[n.lineno - 1:n.end_lineno]) for n in funcs if n.name != "add_command")
    does = [k for k, marks in MARKERS.items() if marks and any(m in body for m in marks)]
    loops = sum(isinstance(s, (ast.For, ast.While)) for n in funcs if n.name != "add_command" for s in ast.walk(n))
    if loops:
        does.append(f"{loops} loops")
    return {"lines": len(text.splitlines()), "logic_lines": logic, "run_statements": run_statements,
            "helpers": helpers, "does": does}


def main():
    mods = modules()
    package = [p for p in mods.values()]
    cli = [p for p in package if p.parts[-2] == "cli" and p.parts[-3] == "analyses"]
    cli_commands = [p for p in cli if p.name not in SWEEP | SHARED]
    report = {
        "package_lines": lines(package),
        "cli_lines": lines(cli),
        "cli_share": round(lines(cli) / lines(package), 4),
        "cli_lines_without_sweep": lines([p for p in cli if p.name not in SWEEP]),
        "cli_share_without_sweep": round(lines([p for p in cli if p.name not in SWEEP]) / lines(package), 4),
        "cli_files": len(cli),
    }
    graph = nx.DiGraph()
    for name, path in mods.items():
        graph.add_node(name)
        graph.add_edges_from((name, t) for t in imports(path, mods) if t != name)
    report["import_graph"] = {
        "modules": graph.number_of_nodes(), "edges": graph.number_of_edges(),
        "up_a_layer": sorted(f"{a} -> {b}" for a, b in graph.edges if layer(b) > layer(a)),
        "cycles": [sorted(c) for c in nx.strongly_connected_components(graph) if len(c) > 1],
        "cli_imported_by_analyses": sorted(a for a, b in graph.edges if layer(b) == 3 and layer(a) < 3),
        "edges_by_layer": {f"{x}->{y}": sum(1 for a, b in graph.edges if (layer(a), layer(b)) == (x, y))
                           for x in range(4) for y in range(4) if x >= y},
    }
    literals = {}
    for p in cli:
        d, a = numeric_in_flags(ast.parse(p.read_text()))
        if a:
            literals[p.name] = {"in_default": d, "in_flag": a}
    report["numeric_literals_in_flags"] = {"total_in_default": sum(v["in_default"] for v in literals.values()),
                                           "total_in_flag": sum(v["in_flag"] for v in literals.values()),
                                           "by_file": literals}
    report["commands"] = {p.stem: command_logic(p) for p in sorted(cli_commands)}
    json.dump(report, sys.stdout, indent=1)
    print()


def _add_argument(node):
    return isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "add_argument"


def _dataclass_defaults():
    """Field name -> {(default, where)} over every class with constant defaults outside the CLI."""
    fields = {}
    for path in modules().values():
        if "cli" in path.parts:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.ClassDef):
                continue
            for s in node.body:
                named = isinstance(s, ast.AnnAssign) and isinstance(s.target, ast.Name)
                if named and isinstance(s.value, ast.Constant):
                    where = f"{path.relative_to(ROOT)}:{node.name}"
                    fields.setdefault(s.target.id, set()).add((repr(s.value.value), where))
    return fields


def _flag_default(node):
    """A flag's default: its ``default=`` constant, or the ``(default X)`` of its help."""
    import re

    kw = {k.arg: k.value for k in node.keywords}
    given = kw.get("default")
    if isinstance(given, ast.Constant) and given.value not in (None, [], False):
        return repr(given.value)
    m = re.search(r"default (\S+?)[);,]", ast.unparse(kw["help"])) if "help" in kw else None
    return None if m is None else m.group(1)


def twice():
    """Flags whose default (default= or '(default X)' in help) a dataclass field of the same name also holds."""
    fields, out = _dataclass_defaults(), []
    for path in sorted((ROOT / "analyses" / "cli").glob("*.py")):
        for node in filter(_add_argument, ast.walk(ast.parse(path.read_text()))):
            names = [a.value for a in node.args if isinstance(a, ast.Constant) and str(a.value).startswith("--")]
            value = _flag_default(node) if names else None
            dest = names[0][2:].replace("-", "_") if names else None
            if value is not None and dest in fields:
                also = "; ".join(f"{w}={v}" for v, w in sorted(fields[dest]))
                out.append(f"{path.name} {names[0]}={value} | {also}")
    return out


if __name__ == "__main__":
    if "--twice" in sys.argv:
        print("\n".join(twice()))
    else:
        main()
