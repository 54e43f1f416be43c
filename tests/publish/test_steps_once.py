"""Publish's `steps` config is the episodes stage's own files: `python -m stages.publish`, as DVC
runs it, links them (the same bytes, the same inode) instead of writing a second copy, and
falls back to writing them only when they are not laid out as it would write them."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import pytest
import yaml

from pipeline.config import REPO_ROOT
from pipeline.hf_shards import iter_sharded_records
from pipeline.parquet import ShardedRecordWriter, iter_records
from schemas.episode import Episode, Step

pytestmark = pytest.mark.slow


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _publish(tiny_run, tmp_path: Path) -> Path:  # noqa: ANN001
    """A hard-linked copy of the tiny run (as `cp -al`), published by the stage's command."""
    root = tmp_path / "artifacts"
    shutil.copytree(tiny_run.artifacts.root, root, copy_function=os.link)
    params = tmp_path / "params.yaml"
    params.write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json"), sort_keys=False))
    env = {**os.environ, "DIVSCENE_NO_PROGRESS": "1"}
    done = subprocess.run([sys.executable, "-m", "stages.publish", "--params", str(params),
                           "--artifacts", str(root)], cwd=REPO_ROOT, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return root


def test_published_steps_are_the_episodes_files(tiny_run, tmp_path: Path) -> None:  # noqa: ANN001
    root = _publish(tiny_run, tmp_path)
    steps, published = root / "episodes" / "steps", root / "publish" / "data" / "steps"
    names = sorted(p.name for p in steps.glob("*.parquet"))
    assert {n.split("-")[0] for n in names} == {"train", "validation", "test"}, names
    assert names == sorted(p.name for p in published.glob("*.parquet"))
    for name in names:
        ours, theirs = (steps / name).stat(), (published / name).stat()
        assert (ours.st_dev, ours.st_ino) == (theirs.st_dev, theirs.st_ino), name  # one file
    manifest = json.loads((root / "publish" / "manifest.json").read_text())
    listed = {Path(f["path"]).name: f["sha256"] for f in manifest["files"]
              if f["path"].startswith("data/steps/")}
    assert listed == {name: _sha(steps / name) for name in names}
    metrics = json.loads((root / "publish_metrics.json").read_text())
    assert metrics["linked_files"] == len(names)
    # the files hold exactly the episodes stage's rows, split after split
    card = (root / "publish" / "README.md").read_text()
    rows = sum(pq.ParquetFile(published / n).metadata.num_rows for n in names)
    assert rows == tiny_run.metrics["episodes"]["steps"] and f"{rows:,}" in card


def test_steps_of_another_layout_are_written_with_the_same_rows(tiny_run, tmp_path: Path
                                                                ) -> None:  # noqa: ANN001
    """Steps in one `part-*` file set (not publish's layout): publish writes its own files,
    whose rows are the linked files' rows, and reports no file linked."""
    linked = _publish(tiny_run, tmp_path / "linked")
    root = tmp_path / "parts" / "artifacts"
    shutil.copytree(tiny_run.artifacts.root, root, copy_function=os.link)
    steps = root / "episodes" / "steps"
    records = _pipeline_order(root)
    shutil.rmtree(steps)
    with ShardedRecordWriter(steps, Step, rows_per_shard=50) as writer:
        writer.write_all(records)
    params = tmp_path / "parts" / "params.yaml"
    params.write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json"), sort_keys=False))
    done = subprocess.run([sys.executable, "-m", "stages.publish", "--params", str(params),
                           "--artifacts", str(root)], cwd=REPO_ROOT,
                          env={**os.environ, "DIVSCENE_NO_PROGRESS": "1"},
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    assert json.loads((root / "publish_metrics.json").read_text())["linked_files"] == 0
    a, b = linked / "publish" / "data" / "steps", root / "publish" / "data" / "steps"
    assert sorted(p.name for p in a.iterdir()) == sorted(p.name for p in b.iterdir())
    for path in sorted(a.iterdir()):  # the same rows, bytes and row groups
        assert _sha(path) == _sha(b / path.name), path.name
        assert path.stat().st_ino != (b / path.name).stat().st_ino


def _pipeline_order(root: Path) -> list[Step]:
    """The steps in the pipeline's order (the episodes file's), every split in one stream."""
    by_episode: dict[str, list[Step]] = {}
    for step in iter_sharded_records(root / "episodes" / "steps", Step):
        by_episode.setdefault(step.episode_id, []).append(step)
    return [s for e in iter_records(root / "episodes" / "episodes.parquet", Episode)
            for s in by_episode[e.episode_id]]
