"""A researcher's own problem through every command: from a module in the working directory, or an installed package.

The module is a file outside the tree, found from the working directory (as ``landscape`` run in
that folder finds it); the package is installed the way pip leaves one, a ``*.dist-info`` folder
with an ``entry_points.txt`` naming its factory in ``landscape.problems``, on the path. Each goes
through evolve, runs, lineage, knockout, walks, project, bypass, lon, stn, report-landscape,
report-networks and report at tiny budgets; a fresh process rebuilds each from its store alone,
and one that cannot import it says which module and how to fix it.
"""

import json
import os
import subprocess
import sys
import textwrap

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error

RIDGE = """
import numpy as np

from landscape import FunctionProblem, GenomeLayout, Locus{decorator_import}


{decorator}def make(n_control: int = 4, n_body: int = 2, width: float = 0.3):
    loci = tuple(Locus(f"c{{i}}", "control", -1.0, 1.0) for i in range(n_control)) + tuple(
        Locus(f"b{{i}}", "morphology", -1.0, 1.0) for i in range(n_body))

    def fitness(g):
        return float(3.0 * np.exp(-((g[n_control] - 0.5) / width) ** 2) - np.sum((g[:n_control] - 0.3) ** 2))

    return FunctionProblem(fitness, GenomeLayout(loci), name=f"{name}-{{n_control}}x{{n_body}}", unit="m")
"""


def _module(folder, name, *, decorated):
    code = RIDGE.format(decorator_import=", register_problem" if decorated else "",
                        decorator="@register_problem\n" if decorated else "", name=name)
    (folder / f"{name}.py").write_text(textwrap.dedent(code))


@pytest.fixture
def own_module(tmp_path, monkeypatch):
    """``ownridge.py`` in the working directory, not on the path: ``--problem ownridge:make``."""
    work = tmp_path / "work"
    work.mkdir()
    _module(work, "ownridge", decorated=True)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", os.getcwd())])
    monkeypatch.chdir(work)
    return work, "ownridge:make:n_control=4", {}


@pytest.fixture
def installed_package(tmp_path, monkeypatch):
    """A package ``ridgepkg`` installed with an entry point ``pkgridge``: ``--problem pkgridge``."""
    site = tmp_path / "site"
    (site / "ridgepkg").mkdir(parents=True)
    (site / "ridgepkg" / "__init__.py").write_text("")
    _module(site / "ridgepkg", "problems", decorated=False)  # declared by its entry point, not decorated
    info = site / "ridgepkg-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: ridgepkg\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[landscape.problems]\npkgridge = ridgepkg.problems:make\n")
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.syspath_prepend(str(site))
    monkeypatch.chdir(work)
    return work, "pkgridge:n_control=4", {"PYTHONPATH": str(site)}


def _cli(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    assert code == 0, err
    return out


def _every_command(capsys, spec):
    """Every command of issue 31 section 1 on the problem, from the command line; what each printed."""
    out = {"evolve": _cli(capsys, "evolve", "--db", "own.db", "--problem", spec, "--runs", "2", "--population", "10",
                          "--generations", "3")}
    out["runs"] = _cli(capsys, "runs", "own.db")
    best = json.loads(_cli(capsys, "runs", "own.db", "--json"))[0]["best_individual"]
    out["lineage"] = _cli(capsys, "lineage", "own.db", "--individual", str(best))
    out["knockout"] = _cli(capsys, "knockout", "own.db", "--improvements")
    out["walks"] = _cli(capsys, "walks", "--store", "own.db", "--final-bests", "--length", "3")
    out["walks --problem"] = _cli(capsys, "walks", "--problem", spec, "--walks", "2", "--length", "3")
    out["project"] = _cli(capsys, "project", "own.db", "--out", "proj")
    out["bypass"] = _cli(capsys, "bypass", "own.db", "--final-bests", "--budget", "30", "--replicates", "2")
    lon = ("--runs", "2", "--budget", "60", "--patience", "3", "--kick", "replace:2", "--resamples", "10")
    out["lon"] = _cli(capsys, "lon", "--problem", spec, *lon, "--out", "lon")
    out["lon --store"] = _cli(capsys, "lon", "--store", "own.db", *lon, "--out", "lon-store")
    out["stn"] = _cli(capsys, "stn", "own.db", "--out", "stn")
    out["report-landscape"] = _cli(capsys, "report-landscape", "own.db", "--out", "rl", "--walks", "2", "--length",
                                   "3", "--grid", "3", "--budget", "30", "--replicates", "2", "--improvements", "1")
    out["report-networks"] = _cli(capsys, "report-networks", "--problem", spec, "--stores", "own.db", *lon,
                                  "--out", "rn")
    out["report"] = _cli(capsys, "report", "rl", "--out", "rl.html")
    return out


def _check(work, out, name):
    assert f"{name}-4x2" in out["runs"] and "best (m)" in out["runs"] and "upright" not in out["runs"]
    assert "halt" not in out["lineage"].splitlines()[0] and "initial" in out["lineage"]
    assert "genomes evaluated" in out["knockout"] and " m," in out["knockout"] and "simulated" not in out["knockout"]
    with open(work / "lon-store" / "summary.json") as f:
        assert json.load(f)["spaces"][0]["problem"] == f"{name}-4x2"  # the store's problem, not the biped's
    for folder in ("proj", "lon", "stn", "rl", "rn"):
        assert (work / folder).is_dir(), folder
    assert (work / "rl.html").stat().st_size > 0


def _fresh_process(work, argv, env):
    """A command in a new process, as ``landscape`` typed in ``work`` (the store alone says how to rebuild)."""
    return subprocess.run([sys.executable, "-m", "analyses.cli", *argv], cwd=work, capture_output=True, text=True,
                          env={**os.environ, "LANDSCAPE_WORKERS": "1", **env})


def test_a_module_in_the_working_directory_goes_through_every_command(own_module, capsys):
    work, spec, env = own_module
    out = _every_command(capsys, spec)
    _check(work, out, "ownridge")
    with open(work / "rn" / "summary.json") as f:
        assert "ownridge" in json.dumps(json.load(f))
    again = _fresh_process(work, ["knockout", "own.db", "--improvements", "--json"], env)
    assert again.returncode == 0 and json.loads(again.stdout)["events"], again.stderr
    elsewhere = _fresh_process(work.parent, ["knockout", "work/own.db", "--improvements"], env)
    assert elsewhere.returncode == 2 and one_line_error(elsewhere.stderr)
    assert "module 'ownridge' is not found" in elsewhere.stderr and "PYTHONPATH" in elsewhere.stderr


def test_an_installed_package_goes_through_every_command(installed_package, capsys):
    work, spec, env = installed_package
    out = _every_command(capsys, spec)
    _check(work, out, "problems")
    import sqlite3

    con = sqlite3.connect(work / "own.db")
    described = json.loads(con.execute("SELECT problem FROM runs").fetchone()[0])
    con.close()
    assert described["factory"] == "ridgepkg.problems:make" and described["package"] == "ridgepkg"
    again = _fresh_process(work, ["lineage", "own.db", "--individual", "12"], env)
    assert again.returncode == 0, again.stderr
    missing = _fresh_process(work, ["walks", "--store", "own.db", "--final-bests", "--length", "3"], {})
    assert missing.returncode == 2 and one_line_error(missing.stderr)
    assert "module 'ridgepkg.problems' is not found" in missing.stderr and "pip install ridgepkg" in missing.stderr


@pytest.mark.parametrize(("argv", "message"), [
    (["lon", "--store", "own.db", "--steps", "10", "--out", "x"], "drop --steps and --physics"),
    (["lon", "--store", "own.db", "--body", "3", "--out", "x"], "--body applies to --space body"),
    (["lon", "--trace", "t.txt", "--store", "own.db"], "drop --problem, --run-set, --space, --store and --body"),
    (["evolve", "--db", "y.db", "--problem", "ownridge:make:colour=3"], "it has no argument 'colour'"),
    (["evolve", "--db", "y.db", "--problem", "ownridge:nothing"], "module 'ownridge' has no 'nothing'"),
    (["evolve", "--db", "y.db", "--problem", "os:getcwd"], "not marked as a problem"),
    (["evolve", "--db", "y.db", "--problem", "nomodule:make"], "module 'nomodule' is not found"),
])
def test_what_does_not_apply_or_does_not_import_is_refused_in_one_line(own_module, capsys, argv, message):
    _cli(capsys, "evolve", "--db", "own.db", "--problem", own_module[1], "--runs", "1", "--population", "6",
         "--generations", "1")
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2 and one_line_error(err) and message in err, err
    assert not (own_module[0] / "x").exists() and not (own_module[0] / "y.db").exists()
