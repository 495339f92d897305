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
