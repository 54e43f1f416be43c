"""Progress bars end at n/n, with the total whenever it is known, and the slow user commands
(`export llava`, `show frames`) have one. Run as users run them: subprocesses with the bars on
(not a terminal, so rich prints each bar's final state once)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pipeline.config import REPO_ROOT

BAR = re.compile(r"^(?P<name>[^━\n]+?) [━╸╺ ]*\s(?P<done>\d+)/(?P<total>\d+|\?) ", re.M)

SCRIPT = """
import tempfile
from pathlib import Path
from pipeline.checkpoint import Checkpoint
from pipeline.config import ExecutionParams
from pipeline.progress import track

items = track(range(5), "closed after its items", total=5)
for _ in range(5):
    next(items)
items.close()  # what Checkpoint.map does with map_ordered's results
ck = Checkpoint("demo", Path(tempfile.mkdtemp()) / "ck", {})
assert list(ck.map(abs, [-1, -2, -3], str, ExecutionParams(workers=1), "a list")) == [1, 2, 3]
one = ExecutionParams(workers=1)  # two maps on one checkpoint, as the episodes stage's waves
assert list(ck.map(abs, iter([-4, -5]), str, one, "a second wave", total=2)) == [4, 5]
resumed = Checkpoint("demo", ck.directory, {})  # an interrupted run's 5 items, then 2 more
assert list(resumed.map(abs, iter(range(-1, -5, -1)), str, one, "resumed", total=4)) == [
    1, 2, 3, 4]
assert list(resumed.map(abs, iter([-5, -6, -7]), str, one, "resumed 2", total=3)) == [5, 6, 7]
"""


def _env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "DIVSCENE_NO_PROGRESS"}
    return {**env, "COLUMNS": "200", "PYTHONPATH": str(REPO_ROOT)}


def bars(text: str) -> dict[str, tuple[int, str]]:
    return {m["name"].strip(): (int(m["done"]), m["total"]) for m in BAR.finditer(text)}


def _run(args: list[str], cwd: Path) -> dict[str, tuple[int, str]]:
    done = subprocess.run(args, cwd=cwd, env=_env(), capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return bars(done.stdout + done.stderr)


def test_bars_reach_their_known_total(tmp_path: Path) -> None:
    found = _run([sys.executable, "-c", SCRIPT], tmp_path)
    assert found == {"closed after its items": (5, "5"), "a list": (3, "3"),
                     "a second wave": (2, "2"),  # "resumed" computes nothing: no bar
                     "resumed 2": (2, "2")}, found


def test_describe_counts_the_descriptions_it_was_asked_for(tmp_path: Path) -> None:
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(
        {"describe": {"n_houses": 6, "spare_fraction": 0.0}}))
    found = _run([sys.executable, "-m", "stages.describe", "--params", "params.yaml",
                  "--artifacts", str(tmp_path / "artifacts")], tmp_path)
    assert found == {"describe: descriptions accepted": (6, "6")}, found


@pytest.mark.slow
def test_export_llava_and_show_frames_show_their_progress(tiny_run, tmp_path: Path) -> None:
    root = str(tiny_run.artifacts.root)
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json")))
    found = _run([sys.executable, "-m", "pipeline.cli", "export", "llava", "out",
                  "--artifacts", root], tmp_path)
    n = tiny_run.metrics["postprocess"]["samples_after"]
    assert found == {"export llava: samples": (n, str(n))}, found
    found = _run([sys.executable, "-m", "pipeline.cli", "show", "frames", "--artifacts", root,
                  "-o", "pictures"], tmp_path)
    done, total = found["show frames: houses"]
    assert str(done) == total and done >= 1, found
