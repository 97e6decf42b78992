"""The regenerated paper in a real browser: Debian's headless Chromium through chromedriver
(selenium) opens results/paper/paper.html and checks that every figure loads (natural size
> 0), that the paper-vs-reproduced table has one row per reported value, and that the page
logs no console error; a screenshot goes to results/paper/paper.png.

Opt-in like SLURM: .ci/run installs chromium and chromium-driver and sets MAGLEV_BROWSER=1,
which makes a missing browser a failure instead of a skip.
"""

import os
import shutil
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "results/paper/paper.html"
CHROMIUM, DRIVER = shutil.which("chromium"), shutil.which("chromedriver")
REQUIRED = os.environ.get("MAGLEV_BROWSER") == "1"

pytestmark = [
    pytest.mark.skipif(
        not REQUIRED and not (CHROMIUM and DRIVER),
        reason="no chromium/chromedriver (set MAGLEV_BROWSER=1, as .ci/run does, to require it)",
    ),
]


@pytest.fixture(scope="module")
def page(comparison):  # the DAG is up to date (tests/reproduction/test_comparison.py's fixture)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    assert CHROMIUM and DRIVER, "chromium and chromedriver must be installed (.ci/run does)"
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,2000"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    try:
        driver.get(PAPER.as_uri())
        driver.execute_script("return document.readyState")
        yield driver
    finally:
        driver.quit()


def test_every_figure_loads(page):
    images = page.execute_script(
        "return Array.from(document.images).map(i => "
        "[i.currentSrc.slice(0, 60), i.complete, i.naturalWidth, i.naturalHeight])"
    )
    assert len(images) >= 16, f"only {len(images)} images on the page"
    broken = [src for src, complete, w, h in images if not (complete and w > 0 and h > 0)]
    assert not broken, f"figures that did not load: {broken}"


def test_comparison_table_has_one_row_per_reported_value(page):
    reported = yaml.safe_load((ROOT / "paper/reported.yaml").read_text())
    ids = [row["id"] for group in reported.values() for row in group]
    rows = page.execute_script(
        "const t = document.getElementById('T_comparison');"
        "return t ? Array.from(t.querySelectorAll('tbody tr')).map(r => "
        "r.querySelector('td').textContent.trim()) : null;"
    )
    assert rows is not None, "no paper-vs-reproduced table (id T_comparison)"
    assert rows == ids


def test_no_console_errors_and_a_screenshot(page):
    errors = [e for e in page.get_log("browser") if e["level"] == "SEVERE"]
    assert not errors, errors
    shot = ROOT / "results/paper/paper.png"
    page.save_screenshot(str(shot))
    assert shot.stat().st_size > 10_000
