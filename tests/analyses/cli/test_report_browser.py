"""``landscape report``'s pages opened in a real headless browser (Debian's chromium and chromium-driver).

Each page must load with nothing in the console at error level (a script error, or anything its
Content-Security-Policy refused to load), every image decoded (natural width above 0), every
figure of the folder and every section of its README present, nothing fetched but data URIs,
every link inside the page landing on an id, and its tables sorted by a click. A screenshot of
each is taken; set LANDSCAPE_SCREENSHOTS to a folder to keep them.
"""

import os
import re
import shutil
from pathlib import Path

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

from tests.analyses.helpers import run
from tests.analyses.html.helpers import make_study

REPORTS = Path(__file__).resolve().parents[3] / "reports"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--window-size=1280,1600")

pytestmark = pytest.mark.skipif(CHROMIUM is None or DRIVER is None,
                                reason="chromium or chromedriver is not installed "
                                       "(apt-get install -y chromium chromium-driver; .ci/run does)")


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in FLAGS:
        options.add_argument(flag)
    options.add_argument(f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)  # a driver path: no Selenium Manager
    yield driver
    driver.quit()


def _headings(readme):
    """The README's section headings, read independently of the page's own reader (fenced code skipped)."""
    out, fenced = [], False
    for line in readme.splitlines():
        if line.lstrip().startswith(("```", "~~~")):
            fenced = not fenced
        elif not fenced and (m := re.match(r"^#{2,6}\s+(.*?)\s*$", line)):
            out.append(re.sub(r"[`*]", "", m.group(1)))
    return out


def _open(browser, page, shot):
    browser.get(page.resolve().as_uri())
    browser.get_log("browser")  # nothing before this load counts; read again below
    browser.refresh()
    browser.save_screenshot(str(shot))
    assert shot.stat().st_size > 0
    if os.environ.get("LANDSCAPE_SCREENSHOTS"):
        shutil.copy(shot, Path(os.environ["LANDSCAPE_SCREENSHOTS"]) / shot.name)


def _check_loaded(browser, figures):
    errors = [e for e in browser.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    assert errors == [], errors
    images = browser.execute_script(
        "return Array.from(document.images).map(i => [i.complete, i.naturalWidth, i.alt]);")
    assert len(images) >= len(figures) > 0
    assert all(done and width > 0 for done, width, _ in images), images
    names = {e.text for e in browser.find_elements(By.CSS_SELECTOR, "figure figcaption code")}
    assert names >= set(figures)  # every figure of the folder is on the page
    fetched = browser.execute_script("return performance.getEntriesByType('resource').map(r => r.name);")
    assert all(name.startswith("data:") for name in fetched), fetched
    dangling = browser.execute_script(
        "return Array.from(document.querySelectorAll('a[href^=\"#\"]')).map(a => a.getAttribute('href'))"
        ".filter(h => h.length > 1 && !document.getElementById(h.slice(1)));")
    assert dangling == []  # every link inside the page (contents, index, a README's link to its CSV) lands


def _headings_in(browser, scope):
    return {h.text.strip() for h in browser.find_elements(By.CSS_SELECTOR, f"{scope} :is(h2, h3, h4, h5, h6)")}


def test_a_synthetic_study_loads_whole_and_its_tables_sort(browser, capsys, tmp_path):
    folder = make_study(tmp_path / "study")
    page = tmp_path / "study.html"
    assert run(capsys, "report", str(folder), "--out", str(page))[0] == 0
    _open(browser, page, tmp_path / "synthetic-study.png")
    _check_loaded(browser, ["plane.png", "extra.png"])
    shown = _headings_in(browser, "article.study")
    assert set(_headings((folder / "README.md").read_text())) == {"Results", "A subsection", "Cost"}
    assert {"Results", "A subsection", "Cost", "Verdicts", "Other figures", "Provenance", "Files"} <= shown
    assert browser.find_element(By.ID, "provenance").is_displayed()
    assert "A12 = 0.41 [0.22, 0.63]" in browser.find_element(By.CSS_SELECTOR, ".verdict").text

    table = browser.find_element(By.CSS_SELECTOR, "#results table.sortable")
    header = table.find_elements(By.CSS_SELECTOR, "thead th")[1]

    def column():
        return [r.find_elements(By.TAG_NAME, "td")[1].text for r in table.find_elements(By.CSS_SELECTOR, "tbody tr")]

    assert column() == ["10.5", "2", "33.25"]
    header.click()
    assert column() == ["2", "10.5", "33.25"] and header.get_attribute("aria-sort") == "ascending"
    header.click()
    assert column() == ["33.25", "10.5", "2"] and header.get_attribute("aria-sort") == "descending"
    assert [e for e in browser.get_log("browser") if e["level"] == "SEVERE"] == []


def _study_folders():
    return sorted(p.parent for p in REPORTS.rglob("summary.json") if (p.parent / "README.md").is_file())


def _figures(folder):
    return sorted(p.name for p in folder.iterdir() if p.suffix.lower() in (".png", ".gif", ".jpg", ".svg"))


def test_the_committed_report_with_the_most_figures_loads_whole(browser, capsys, tmp_path):
    folder = max(_study_folders(), key=lambda f: (len(_figures(f)), f.name))
    page = tmp_path / "committed.html"
    assert run(capsys, "report", str(folder), "--out", str(page))[0] == 0
    _open(browser, page, tmp_path / f"committed-{folder.name}.png")
    _check_loaded(browser, _figures(folder))
    expected = _headings((folder / "README.md").read_text())
    assert expected and set(expected) <= _headings_in(browser, "article.study")
    assert browser.find_element(By.ID, "provenance").is_displayed()


def test_the_index_of_reports_embeds_every_study(browser, capsys, tmp_path):
    page = tmp_path / "reports.html"
    assert run(capsys, "report", str(REPORTS), "--out", str(page))[0] == 0
    _open(browser, page, tmp_path / "reports-index.png")
    folders = _study_folders()
    _check_loaded(browser, sorted({f for folder in folders for f in _figures(folder)}))
    rows = browser.find_elements(By.CSS_SELECTOR, "table.studies tbody tr")
    for folder in folders:  # each embedded as its own article, by its path below reports/
        parts = folder.relative_to(REPORTS).parts
        article = browser.find_element(By.ID, "study-" + "-".join(re.sub(r"[^a-z0-9]+", "-", p.lower()).strip("-")
                                                                  for p in parts))
        assert "study" in article.get_attribute("class").split()
        shown = {h.text.strip() for h in article.find_elements(By.CSS_SELECTOR, "h3, h4, h5, h6")}
        assert set(_headings((folder / "README.md").read_text())) <= shown, folder
        assert article.find_element(By.CSS_SELECTOR, ".provenance")
    assert len(rows) >= len({f.relative_to(REPORTS).parts[0] for f in folders})
