import pytest

from analyses.cli.main import main
from landscape.numerics import numerics_floor


def test_version_names_the_packages_and_the_numerics_floor(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    out = " ".join(capsys.readouterr().out.split())
    assert out.startswith("landscape ") and "pybullet " in out and f"numerics: {numerics_floor()}" in out
