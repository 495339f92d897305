"""Running the CLI in-process, and what a good error looks like."""

from analyses.cli.main import main


def run(capsys, *argv):
    """Runs ``landscape ARGV``; returns (exit code, stdout, stderr)."""
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(err):
    """One line saying 'error', and no traceback."""
    lines = [x for x in err.strip().splitlines() if x.strip()]
    return len(lines) == 1 and "error" in lines[0] and "Traceback" not in err


TINY_MUJOCO_STUDY = """
[study]
name = "tiny-mujoco"
archive = "archive"
work = "work"

[protocol]
population = 12
generations = 1

[physics]
engine = "mujoco"
max_steps = 50

[sets.1]
run_set = 1
seeds = "11"

[sets.2]
run_set = 2
seeds = "12"
"""
"""A study of one run a set (run sets 1 and 2) evolved under MuJoCo in seconds: 12 genomes, one generation, 50 steps."""
