"""The fast lane's list of slow tests names tests that exist, and the marker is registered (issue 23, item 16)."""

from pathlib import Path

from tests import conftest

ROOT = Path(__file__).resolve().parent.parent


def test_every_slow_module_and_test_named_exists():
    for module in conftest.SLOW_MODULES:
        assert (ROOT / module).is_file(), module
    for test in conftest.SLOW_TESTS:
        module, name = test.split("::")
        assert f"def {name}" in (ROOT / module).read_text(), test  # a name, or the start of names it marks


def test_the_slow_marker_is_registered(pytestconfig):
    assert any(m.startswith("slow:") for m in pytestconfig.getini("markers"))


def test_the_project_docs_stand_on_their_own():
    """No link out of the project (a clone has no ../shared), and a reading is said in the project's words."""
    docs = [ROOT / "README.md", ROOT / "tests" / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    for doc in docs:
        assert "../shared" not in doc.read_text(), doc
    assert "A reading is" in (ROOT / "README.md").read_text()
