"""The command line starts light: ``landscape --help`` and a mistyped command load no library, and a command's parser
loads only what its flags need; the work's libraries load when it runs. Counted in a fresh interpreter, not timed."""

import json
import subprocess
import sys

from analyses.cli.main import COMMANDS

LIBRARIES = ("numpy", "scipy", "pandas", "matplotlib", "sklearn", "cma", "networkx", "statsmodels", "pybullet")

WORK = ("scipy.stats", "matplotlib", "sklearn", "cma", "networkx", "statsmodels")
"""The analyses' libraries: numpy, pandas and pybullet load with ``landscape`` and ``evolve``."""

PARSER_NEEDS = {
    "smoothing": ("scipy.stats",),  # SmoothingSettings (analyses.walks.smoothing)
    "walks": ("scipy.stats", "sklearn"),  # KINDS (analyses.walks.study), WalksSettings (.walks_study)
    "bypass": ("scipy.stats", "matplotlib", "cma"),  # BypassSettings, SEARCHES, RULES (analyses.bypass)
    "bypass-power": ("scipy.stats", "matplotlib", "cma"),  # PowerSettings (analyses.bypass.power_study)
    "test-bypass": ("scipy.stats", "matplotlib", "cma"),  # BypassTestSettings (analyses.bypass.run_set_plan)
    "report-landscape": ("scipy.stats", "matplotlib", "sklearn", "cma"),  # LandscapeSettings (analyses.report)
    "report-networks": ("scipy.stats", "matplotlib", "sklearn", "networkx"),  # NetworkSettings, lon's settings
    "lon": ("scipy.stats", "sklearn", "networkx"),  # BasinSettings, SamplingSettings (analyses.lon)
    "stn": ("scipy.stats", "matplotlib", "sklearn", "networkx"),  # StnSettings (analyses.stn.settings)
    "report-engines": ("scipy.stats", "matplotlib", "cma"),  # EnginesSettings (analyses.engines.study)
}
"""The commands whose flags' defaults or choices live in a module that imports an analysis library at its top."""


def loaded(code: str, names: tuple[str, ...]) -> dict[str, list[str]]:
    """``code`` run in a fresh interpreter; after each ``mark("step")`` in it, which of ``names`` were loaded."""
    prelude = ("import io, json, sys\nseen = {}\n"
               f"def mark(step): seen[step] = [n for n in {names!r} if n in sys.modules]\n")
    done = subprocess.run([sys.executable, "-c", prelude + code + "\nprint(json.dumps(seen))"],
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout.splitlines()[-1])


def test_help_a_mistyped_command_and_the_import_load_no_library():
    code = """
import contextlib
mark("python")
import analyses.cli.main
mark("import")
from analyses.cli.main import main
for step, argv in (("--help", ["--help"]), ("no command", []), ("mistyped", ["evovle"]), ("bad flag", ["--bogus"])):
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        try:
            main(argv)
        except SystemExit as exc:
            seen["exit " + step] = exc.code
    mark(step)
"""
    seen = loaded(code, LIBRARIES)
    steps = ("python", "import", "--help", "no command", "mistyped", "bad flag")
    assert {k: v for k, v in seen.items() if not k.startswith("exit ")} == {step: [] for step in steps}
    assert (seen["exit --help"], seen["exit no command"], seen["exit mistyped"], seen["exit bad flag"]) == (0, 2, 2, 2)


def test_a_commands_parser_loads_only_the_libraries_its_flags_need():
    for name, _, _ in COMMANDS:
        code = ("from analyses.cli.main import build_parser\n"
                f"build_parser(lazy=True)._subparsers._group_actions[0].build({name!r})\nmark('parser')\n")
        assert loaded(code, WORK)["parser"] == list(PARSER_NEEDS.get(name, ())), name


def test_the_check_sees_a_library_loaded():
    assert loaded("import scipy.stats\nmark('x')", WORK)["x"] == ["scipy.stats"]
