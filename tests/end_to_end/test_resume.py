"""Resumable per-house work: a layout run killed with SIGKILL mid-stage leaves the old outputs
and no half file, and the rerun reuses every checkpointed house and writes the same bytes as an
uninterrupted run. Plus the checkpoint store on its own: keys, chunks, damage, staleness."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from pipeline.checkpoint import Checkpoint, CheckpointError, checkpoint_root
from pipeline.config import REPO_ROOT, ExecutionParams, parse_params
from pipeline.io import atomic_dir
from pipeline.paths import Artifacts
from stages import describe, layout
from tests.support.tiny import procedural_assets

N_HOUSES = 20
PARAMS = {
    "seed": 4,
    "execution": {"workers": 1},
    "describe": {"n_houses": N_HOUSES},
    "layout": {"n_pictures": 2, "split": {"test_scene_types": 2, "valid_houses": 2}},
}
FINALS = {"houses.parquet", "rejected.parquet", "metrics.json", "pictures"}
TEMP = re.compile(r"^\..+\.\d+\.tmp$")
ONE = ExecutionParams(workers=1)  # in this process: the lambdas below need not pickle


def write_params(base: Path) -> Path:
    data = {**PARAMS, "describe": {**PARAMS["describe"], "llm": {"cache_dir": str(base / "llm")}}}
    path = base / "params.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def prepare(base: Path) -> tuple[Path, Artifacts]:
    """params.yaml and the descriptions and (procedural) asset index the layout stage reads,
    under base."""
    base.mkdir(parents=True, exist_ok=True)
    params_path = write_params(base)
    from pipeline.config import load_params

    artifacts = Artifacts(base / "artifacts")
    describe.run(load_params(params_path), artifacts)
    procedural_assets(artifacts)
    return params_path, artifacts


def start_layout(params_path: Path, artifacts: Artifacts) -> subprocess.Popen:
    # A batch after every house: the first appears long before the stage is done.
    env = {**os.environ, "DIVSCENE_NO_PROGRESS": "1", "DIVSCENE_CHECKPOINT_SECONDS": "0"}
    return subprocess.Popen(
        [sys.executable, "-m", "stages.layout", "--params", str(params_path),
         "--artifacts", str(artifacts.root)],
        cwd=REPO_ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        start_new_session=True,  # its own process group: the kill reaches the pool too
    )


def houses_outputs(artifacts: Artifacts) -> dict[str, bytes]:
    """The stage's files under their final names (temporary files of writers left out)."""
    out = artifacts.houses
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*"))
            if p.is_file() and not any(TEMP.match(part) for part in p.relative_to(out).parts)}


def stored_items(artifacts: Artifacts) -> int:
    dirs = list((checkpoint_root(artifacts) / "layout").glob("*"))
    assert len(dirs) == 1, dirs
    return Checkpoint("layout", dirs[0], {}).finished


def wait_for_batches(proc: subprocess.Popen, artifacts: Artifacts, n: int, timeout_s: float
                     ) -> None:
    stage_root = checkpoint_root(artifacts) / "layout"
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if len(list(stage_root.glob("*/*.ckpt"))) >= n:
            return
        if proc.poll() is not None:
            pytest.fail(f"the stage ended before {n} batches: {proc.stderr.read().decode()}")
        time.sleep(0.05)
    pytest.fail(f"no {n} checkpoint batches after {timeout_s} s")


@pytest.mark.slow
def test_killed_layout_resumes_to_the_same_bytes(tmp_path):
    clean_params, clean = prepare(tmp_path / "clean")
    assert layout.main(["--params", str(clean_params), "--artifacts", str(clean.root)]) == 0
    expected = houses_outputs(clean)

    params_path, artifacts = prepare(tmp_path / "killed")
    out = artifacts.stage_dir("houses")
    old = {"houses.parquet": b"old", "rejected.parquet": b"old", "metrics.json": b"old",
           "pictures/old.png": b"old"}
    for name, data in old.items():
        (out / name).parent.mkdir(exist_ok=True)
        (out / name).write_bytes(data)

    proc = start_layout(params_path, artifacts)
    try:
        wait_for_batches(proc, artifacts, n=3, timeout_s=40)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
    assert proc.returncode == -signal.SIGKILL
    # The old outputs are untouched and nothing else sits under a final name.
    assert houses_outputs(artifacts) == old
    assert {p.name for p in out.iterdir() if not TEMP.match(p.name)} == FINALS
    stored = stored_items(artifacts)
    assert 3 <= stored < N_HOUSES

    proc = start_layout(params_path, artifacts)
    _, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 0, stderr.decode()
    match = re.search(r"layout: reused (\d+) of (\d+) items .* computed (\d+)", stderr.decode())
    assert match, stderr.decode()
    assert [int(g) for g in match.groups()] == [stored, N_HOUSES, N_HOUSES - stored]
    assert houses_outputs(artifacts) == expected
    assert not [p.name for p in out.iterdir() if TEMP.match(p.name)]  # leftovers cleared
    assert not (checkpoint_root(artifacts) / "layout").exists()


# --- the store on its own ------------------------------------------------------------------


def square(x: int, calls: list[int]) -> int:
    calls.append(x)
    return x * x


def test_only_missing_items_are_computed_across_chunks(tmp_path):
    items = list(range(10))
    calls: list[int] = []
    checkpoint = Checkpoint("demo", tmp_path / "ck", {"stage": "demo"})
    first = checkpoint.map(lambda x: square(x, calls), items[:6], str, ONE)
    assert [next(first) for _ in range(4)] == [0, 1, 4, 9]
    first.close()  # the consumer stops (as a failing stage would): what it got is stored
    assert checkpoint.finished == 4

    calls.clear()
    again = Checkpoint("demo", tmp_path / "ck", {"stage": "demo"})
    got = [*again.map(lambda x: square(x, calls), items[:6], str, ONE),
           *again.map(lambda x: square(x, calls), items[6:], str, ONE)]  # a second chunk
    assert got == [x * x for x in items]
    assert calls == [4, 5, 6, 7, 8, 9]
    assert (again.reused, again.computed) == (4, 6)
    again.finish()
    assert not (tmp_path / "ck").exists()


def test_a_damaged_batch_is_recomputed(tmp_path):
    checkpoint = Checkpoint("demo", tmp_path / "ck", {})
    list(checkpoint.map(lambda x: [x] * 1000, range(3), str, ONE))
    (batch,) = (tmp_path / "ck").glob("*.ckpt")
    batch.write_bytes(batch.read_bytes()[:-10])
    calls: list[int] = []
    again = Checkpoint("demo", tmp_path / "ck", {})
    assert again.finished == 0
    assert list(again.map(lambda x: square(x, calls), range(3), str, ONE)) == [0, 1, 4]
    assert calls == [0, 1, 2]


def test_a_bad_flush_interval_is_named(tmp_path, monkeypatch):
    monkeypatch.setenv("DIVSCENE_CHECKPOINT_SECONDS", "soon")
    with pytest.raises(CheckpointError, match="DIVSCENE_CHECKPOINT_SECONDS.*'soon'"):
        Checkpoint("demo", tmp_path / "ck", {})


def test_duplicate_keys_are_an_error(tmp_path):
    checkpoint = Checkpoint("demo", tmp_path / "ck", {})
    with pytest.raises(CheckpointError, match="'a'"):
        list(checkpoint.map(str, ["a", "b", "a"], str, ONE))


def _fingerprint_dir(params: dict, artifacts: Artifacts) -> Path:
    return Checkpoint.for_stage("layout", parse_params(params), artifacts).directory


def test_fingerprint_follows_params_and_inputs_not_execution(tmp_path):
    _, artifacts = prepare(tmp_path / "a")
    first = _fingerprint_dir(PARAMS, artifacts)
    assert first.exists()
    assert _fingerprint_dir({**PARAMS, "execution": {"workers": 2, "backend": "ray"}},
                            artifacts) == first
    # Same output location, other params: another checkpoint, and the stale one is removed.
    rooms = _fingerprint_dir({**PARAMS, "layout": {**PARAMS["layout"], "max_rooms": 3}},
                             artifacts)
    assert rooms != first and not first.exists()
    cells = _fingerprint_dir({**PARAMS, "grid": {"cell_size_m": 0.5}}, artifacts)
    assert cells not in {first, rooms} and not rooms.exists()
    assert _fingerprint_dir(PARAMS, artifacts) == first and not cells.exists()
    # The same inputs for another output location: its own checkpoint, this one kept.
    accepted = artifacts.descriptions / "accepted.parquet"
    beside = Artifacts(tmp_path / "a" / "artifacts2")
    beside.descriptions.mkdir(parents=True)
    (beside.descriptions / "accepted.parquet").write_bytes(accepted.read_bytes())
    assert checkpoint_root(beside) == checkpoint_root(artifacts)
    assert _fingerprint_dir(PARAMS, beside) != first and first.exists()
    # Other input bytes.
    accepted.write_bytes(accepted.read_bytes() + b"\0")
    assert _fingerprint_dir(PARAMS, artifacts) not in {first, rooms, cells}


def test_replaced_dir_keeps_the_old_directory_on_failure(tmp_path):
    final = tmp_path / "pictures"
    final.mkdir()
    (final / "old.png").write_bytes(b"old")
    with pytest.raises(RuntimeError), atomic_dir(final) as tmp:
        (tmp / "new.png").write_bytes(b"new")
        raise RuntimeError("killed")
    assert [p.name for p in tmp_path.iterdir()] == ["pictures"]
    assert (final / "old.png").read_bytes() == b"old"
    with atomic_dir(final) as tmp:
        (tmp / "new.png").write_bytes(b"new")
    assert [p.name for p in final.iterdir()] == ["new.png"]
    assert [p.name for p in tmp_path.iterdir()] == ["pictures"]
