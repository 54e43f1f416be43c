"""`divscene show site`: the static site of a built dataset, written from the tiny run and opened
from disk in headless Chromium (Debian's `chromium` and `chromium-driver`, driven by Selenium):
the index filters, a click leads to an episode whose frames, plan and samples are shown."""

from __future__ import annotations

import html
import io
import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pipeline.parquet import iter_records
from pipeline.pictures.frames import OUTLINE_RGB
from pipeline.pictures.show import load_episode
from pipeline.pictures.site import write_site
from schemas.episode import Episode

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--window-size=1400,1000"]


@pytest.fixture(scope="module")
def site(tiny_run, tmp_path_factory):
    dest = tmp_path_factory.mktemp("site") / "site"
    report = write_site(tiny_run.artifacts, dest, tiny_run.params.sim)
    return dest, report


def _index(dest: Path) -> dict:
    text = (dest / "index.html").read_text()
    return json.loads(re.search(r"window\.DIVSCENE_INDEX=(.*?);</script>", text).group(1))


def test_every_house_episode_and_frame_is_written(site, tiny_run):
    dest, report = site
    episodes = list(iter_records(tiny_run.artifacts.episodes / "episodes.parquet", Episode))
    index = _index(dest)
    assert [e["episode_id"] for e in index["episodes"]] == [e.episode_id for e in episodes]
    assert report.episodes == len(episodes)
    assert report.frames == sum(e.n_actions for e in episodes)
    assert report.rerender_mismatch == 0
    for ep in episodes:
        page = (dest / "episodes" / f"{ep.episode_id}.html").read_text()
        assert page.count("<div class=frame>") == ep.n_actions
        assert html.escape(ep.target_type) in page  # "baker's" is "baker&#x27;s"
        assert (dest / "episodes" / ep.episode_id / "map.png").is_file()
    for house in index["houses"]:
        assert (dest / "houses" / f"{house['house_id']}.png").is_file()
    assert "http://" not in (dest / "index.html").read_text()
    assert "https://" not in (dest / "index.html").read_text()


def test_the_done_frame_has_its_target_outlined(site, tiny_run):
    dest, report = site
    assert report.outlined > 0
    ep = next(iter(iter_records(tiny_run.artifacts.episodes / "episodes.parquet", Episode)))
    _, steps = load_episode(ep.episode_id, tiny_run.artifacts)
    shown = Image.open(dest / "episodes" / ep.episode_id / f"{ep.n_actions - 1:03d}.jpg")
    stored = Image.open(io.BytesIO(steps[-1].image.bytes))

    def magenta(picture: Image.Image) -> np.ndarray:  # JPEG blurs the thin outline's colour
        rgb = np.asarray(picture.convert("RGB"), np.int32)
        return np.abs(rgb - np.array(OUTLINE_RGB)).sum(axis=2) < 160

    assert (magenta(shown) & ~magenta(stored)).sum() >= 10


def test_the_samples_are_on_their_episode_page(site, tiny_run):
    dest, report = site
    assert report.samples > 0
    index = _index(dest)
    ep = next(e for e in index["episodes"] if e["samples"])
    page = (dest / "episodes" / f"{ep['episode_id']}.html").read_text()
    assert page.count("<div class=sample ") == ep["samples"]
    assert "chain of thought" in page and "instruction" in page


@pytest.fixture
def browser(tmp_path):
    if CHROMIUM is None or CHROMEDRIVER is None:
        pytest.skip("chromium and chromedriver are not installed (apt-get install chromium "
                    "chromium-driver; `make test` installs them)")
    webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed "
                                    "(pip install -e '.[test]')")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in [*FLAGS, f"--user-data-dir={tmp_path / 'profile'}"]:
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_page_load_timeout(60)
    yield driver
    driver.quit()


def _loaded_images(driver, css: str) -> list[int]:
    return driver.execute_script(
        "return Array.from(document.querySelectorAll(arguments[0])).map(i => i.complete ? "
        "i.naturalWidth : -1)", css)


@pytest.mark.slow
def test_a_browser_clicks_from_the_index_to_an_episode(site, browser, tmp_path):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select, WebDriverWait

    dest, _ = site
    index = _index(dest)
    browser.get((dest / "index.html").as_uri())
    rows = browser.find_elements(By.CSS_SELECTOR, "#episodes-body tr")
    assert len(rows) == len(index["episodes"])
    split = index["episodes"][0]["split"]
    Select(browser.find_element(By.ID, "split")).select_by_value(split)
    shown = browser.find_elements(By.CSS_SELECTOR, "#episodes-body tr")
    assert len(shown) == sum(e["split"] == split for e in index["episodes"]) < len(rows)
    target = index["episodes"][0]["target"]
    browser.find_element(By.ID, "target").send_keys(target)
    shown = browser.find_elements(By.CSS_SELECTOR, "#episodes-body tr")
    assert shown and all(target.lower() in r.text.lower() for r in shown)
    ep = index["episodes"][0]
    browser.find_element(By.LINK_TEXT, ep["episode_id"]).click()
    page = f"episodes/{ep['episode_id']}.html"
    WebDriverWait(browser, 30).until(lambda d: d.current_url.endswith(page))
    WebDriverWait(browser, 30).until(
        lambda d: d.execute_script("return document.readyState") == "complete")
    frames = _loaded_images(browser, "#frames img")
    assert len(frames) == ep["n_actions"] and all(w > 0 for w in frames)
    assert _loaded_images(browser, "#plan")[0] > 0
    assert _loaded_images(browser, "#house-picture")[0] > 0
    samples = browser.find_elements(By.CSS_SELECTOR, "#samples .sample")
    assert len(samples) == ep["samples"] > 0
    assert "chain of thought" in samples[0].text
    resources = browser.execute_script(
        "return Array.from(document.querySelectorAll('[src],[href]')).map(e => e.src || e.href)")
    assert resources and all(r.startswith("file://") for r in resources)
    browser.save_screenshot(str(tmp_path / "episode.png"))
    browser.execute_script("document.getElementById('frames').scrollIntoView()")
    browser.save_screenshot(str(tmp_path / "frames.png"))
    browser.back()
    browser.save_screenshot(str(tmp_path / "index.png"))
    assert Image.open(tmp_path / "frames.png").size[0] > 0
