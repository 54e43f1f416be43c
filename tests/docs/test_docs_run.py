"""Docs that run: every ```sh and ```python block of README.md and docs/*.md is executed, in
file order, as a user would run it from the repository root, on the session's tiny build (with
its eval and publish stages run too), so an example that no longer holds fails here.

A block that cannot run here (it builds the default dataset, needs a DVC remote, runs the test
suite itself) says why on the line before it: `<!-- docs-test: skip: <reason> -->`. The one
rewrite: docs/publishing.md's example download DEST `/data/divscene` becomes a folder of the
sandbox.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pipeline.config import REPO_ROOT
from pipeline.paths import Artifacts

pytestmark = pytest.mark.slow
DOCS = [REPO_ROOT / "README.md", *sorted((REPO_ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^(?P<indent>[ \t]*)```(?P<lang>[\w-]*)\n(?P<body>.*?)^(?P=indent)```",
                   re.S | re.M)
SKIP = re.compile(r"<!-- docs-test: skip: (?P<reason>[^>]+?) -->\s*$")
RUN = ("sh", "python")


def blocks(path: Path) -> list[tuple[int, str, str, str | None]]:
    """(line, language, code, skip reason) of every fenced block."""
    text = path.read_text()
    out = []
    for m in FENCE.finditer(text):
        before = text[:m.start()].rstrip("\n ").rsplit("\n", 1)[-1]
        skip = SKIP.search(before)
        body = "\n".join(line[len(m["indent"]):] for line in m["body"].splitlines())
        out.append((text[:m.start()].count("\n") + 1, m["lang"], body,
                    skip["reason"] if skip else None))
    return out


@pytest.fixture(scope="module")
def sandbox(tiny_run, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    """A folder laid out like the repository after a build: artifacts/ (the tiny build's copy,
    eval and publish run), params.yaml (its params), .venv (this venv)."""
    import stages.eval
    import stages.publish

    work = tmp_path_factory.mktemp("docs")
    shutil.copytree(tiny_run.artifacts.root, work / "artifacts")
    artifacts = Artifacts(work / "artifacts")
    stages.eval.run(tiny_run.params, artifacts)
    stages.publish.run(tiny_run.params, artifacts)
    (work / "params.yaml").write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json")))
    (work / ".venv").symlink_to(Path(sys.executable).parent.parent)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}",
           "HOME": str(work / "home"), "HF_HOME": str(work / "hf"), "HF_HUB_OFFLINE": "1",
           "HF_DATASETS_OFFLINE": "1", "DIVSCENE_NO_PROGRESS": "1", "PYTHONPATH": str(REPO_ROOT)}
    return work, env


def _run(lang: str, code: str, work: Path, env: dict[str, str]) -> subprocess.CompletedProcess:
    code = code.replace("/data/divscene", str(work / "data" / "divscene"))
    args = ["bash", "-euo", "pipefail", "-c", code] if lang == "sh" else [sys.executable, "-c",
                                                                           code]
    return subprocess.run(args, cwd=work, env=env, capture_output=True, text=True, timeout=600)


@pytest.mark.parametrize("doc", DOCS, ids=[p.name for p in DOCS])
def test_every_example_runs_on_the_tiny_build(doc: Path, sandbox) -> None:
    work, env = sandbox
    ran = 0
    for line, lang, code, skip in blocks(doc):
        if lang not in RUN:
            continue
        if skip:
            assert len(skip.split()) >= 3, f"{doc.name}:{line}: say why it is not run"
            continue
        done = _run(lang, code, work, env)
        assert done.returncode == 0, (f"{doc.name}:{line} ({lang}) failed:\n{code}\n"
                                      f"{done.stdout[-2000:]}\n{done.stderr[-3000:]}")
        ran += 1
    # the examples each doc runs (README.md's build the default dataset and are skipped)
    least = {"outputs.md": 2, "params.md": 1, "using.md": 3, "publishing.md": 2}
    assert ran >= least.get(doc.name, 0), ran


def test_the_commands_the_docs_name_exist(sandbox) -> None:
    work, env = sandbox
    publishing = (REPO_ROOT / "docs" / "publishing.md").read_text()
    assert "`hf upload " in publishing and "huggingface-cli upload <" not in publishing
    done = subprocess.run([str(Path(sys.executable).parent / "hf"), "upload", "--help"],
                          env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and "REPO_ID" in done.stdout
    assert "git describe --always" not in publishing


def test_the_docs_show_eval_example_names_an_evaluation_episode(sandbox) -> None:
    """docs/outputs.md's `show eval` needs an episode the eval stage ran: validation or test, in
    the default build as in the tiny one."""
    import pyarrow.parquet as pq

    outputs = (REPO_ROOT / "docs" / "outputs.md").read_text()
    shown = re.findall(r"divscene show eval \w+ (house-\d+-ep\d+)", outputs)
    assert shown
    work, _ = sandbox
    rows = pq.read_table(work / "artifacts/episodes/episodes.parquet",
                         columns=["episode_id", "split"]).to_pylist()
    split = {r["episode_id"]: r["split"] for r in rows}
    assert all(split.get(e) in ("validation", "test") for e in shown), shown
