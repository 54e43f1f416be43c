"""Resumable per-item work: a killed stage, rerun, loads the items it had finished instead of
computing them again, and writes the same bytes as an uninterrupted run.

DVC removes a stage's outputs before running it, so finished items are kept outside them, in
`<artifacts root>/../.cache/checkpoints/<stage>/<fingerprint>/` (for the default artifacts
root, the repository's `.cache/checkpoints/`). The fingerprint hashes everything an item's
result depends on: the stage, the params it declares in dvc.yaml, its dependencies (code in
full; data files by size, mtime and their first and last MiB), the shared code every stage
uses, the versions of the numeric packages, and the artifacts root the outputs go to. A stale
checkpoint therefore never matches; one of the same output location is removed on sight.

Items are stored in batch files, each written to a temporary name and renamed, so a kill
loses at most the batch in progress. `Checkpoint.finish()` removes the directory once the
stage's outputs are in place. One run per artifacts root at a time.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import re
import shutil
import sys
import time
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence, Sized
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any, TypeVar

import yaml

from pipeline.config import REPO_ROOT, ExecutionParams, Params
from pipeline.execution import map_ordered
from pipeline.io import atomic_file, pid_alive
from pipeline.paths import Artifacts

T = TypeVar("T")
U = TypeVar("U")

DVC_FILE = REPO_ROOT / "dvc.yaml"
FORMAT_VERSION = 1
PACKAGES = ["numpy", "scipy", "pybullet", "trimesh", "shapely", "manifold3d",
            "opencv-python-headless", "pillow", "pydantic"]
# A batch file is written when any of these is reached. The seconds bound how much finished
# work a kill can lose; DIVSCENE_CHECKPOINT_SECONDS overrides them (0: after every item).
BATCH_ITEMS = 64
BATCH_BYTES = 64 * 2**20
BATCH_SECONDS = 2.0
SECONDS_ENV = "DIVSCENE_CHECKPOINT_SECONDS"
SAMPLE_BYTES = 2**20  # of a large data file, the first and last MiB are hashed
FINGERPRINT_FILE = "fingerprint.json"
_TEMP_NAME = re.compile(r"^\..+\.(\d+)\.tmp$")  # .<name>.<pid>.tmp, as every writer names them


_DONE = object()


class CheckpointError(RuntimeError):
    """The stage's dvc.yaml entry cannot be read, or the items' keys are not unique."""


@dataclass(frozen=True)
class _Stored:
    path: Path
    offset: int
    size: int


class Checkpoint:
    """Finished items of one stage run, by key; see the module docstring."""

    def __init__(self, stage: str, directory: Path, fingerprint: dict) -> None:
        self.stage = stage
        self.directory = directory
        self.reused = 0
        self.computed = 0
        self._index: dict[str, _Stored] = {}
        self._pending: list[tuple[str, bytes]] = []
        self._pending_bytes = 0
        self._last_flush = time.monotonic()
        self._batch_seconds = _batch_seconds()
        directory.mkdir(parents=True, exist_ok=True)
        _remove_stale_temps(directory)
        self._load_index()
        # an interrupted run's items, not yet reused: stored in the items' order, they come
        # first in a later map's items (several maps share them: a stage's waves)
        self._resumed_left = len(self._index)
        marker = directory / FINGERPRINT_FILE
        if not marker.exists():
            _write_atomic(marker, json.dumps(fingerprint, indent=2, sort_keys=True).encode())
        self._next_batch = 1 + max((int(p.stem) for p in self._batch_files()), default=-1)

    @classmethod
    def for_stage(cls, stage: str, params: Params, artifacts: Artifacts,
                  dvc_file: Path = DVC_FILE) -> Checkpoint:
        """The checkpoint of `stage` writing under `artifacts` with these params and inputs.
        Leftover temporary files of killed writers beside the stage's outputs are removed."""
        entry = _dvc_stage(stage, dvc_file)
        fingerprint = stage_fingerprint(stage, entry, params, artifacts)
        digest = hashlib.sha256(json.dumps(fingerprint, sort_keys=True).encode()).hexdigest()
        stage_root = checkpoint_root(artifacts) / stage
        _remove_stale_checkpoints(stage_root, digest[:32], fingerprint["artifacts"])
        for out_dir in sorted({_artifact_path(o, artifacts).parent for o in _outs(entry)}):
            if out_dir.is_dir():
                _remove_stale_temps(out_dir)
        return cls(stage, stage_root / digest[:32], fingerprint)

    @property
    def finished(self) -> int:
        """Items stored so far (by this run or an interrupted one)."""
        return len(self._index)

    def map(self, fn: Callable[[T], U], items: Iterable[T], key_of: Callable[[T], str],
            execution: ExecutionParams | None = None, description: str = "items",
            total: int | None = None, files: Sequence[str | None] = ()) -> Iterator[U]:
        """Like map_ordered(fn, items, ...), but items whose key is stored are loaded rather
        than computed, and each computed result is stored. Items stream: only those in flight
        on the backend are held, and of the rest only their keys. Keys are unique across the
        stage. `files`: as map_ordered's."""
        source = iter(items)
        order: deque[tuple[str, bool]] = deque()  # (key, stored) of items read, not yet yielded
        todo: deque[T] = deque()  # items read, to compute, not yet handed to the backend
        seen: set[str] = set()

        def read_one() -> bool:
            item = next(source, _DONE)
            if item is _DONE:
                return False
            key = key_of(item)
            if key in seen:
                raise CheckpointError(f"{self.stage}: two items with the key {key!r}")
            seen.add(key)
            stored = key in self._index
            order.append((key, stored))
            if not stored:
                todo.append(item)
            return True

        def to_compute() -> Iterator[T]:  # read by the backend as it hands out work
            while todo or read_one():
                if todo:
                    yield todo.popleft()

        if total is None and isinstance(items, Sized):
            total = len(items)
        if total is not None:  # what this map computes: its items less the resumed ones
            resumed = min(total, self._resumed_left)
            self._resumed_left -= resumed
            total -= resumed
        computed = map_ordered(fn, to_compute(), execution, description, total, files)
        try:
            while order or read_one():
                key, stored = order.popleft()
                if stored:
                    self.reused += 1
                    yield self._load(key)
                    continue
                # The backend's next result is this item's: both keep the input order.
                blob = pickle.dumps(next(computed), protocol=pickle.HIGHEST_PROTOCOL)
                self._store(key, blob)
                self.computed += 1
                # Fresh and reused results both reach the stage unpickled: the same objects.
                yield pickle.loads(blob)
        finally:
            computed.close()
            self._flush()

    def finish(self) -> None:
        """The stage's outputs are in place: drop the checkpoint, say what was reused."""
        total = self.reused + self.computed
        if self.reused:
            print(f"{self.stage}: reused {self.reused} of {total} items from the checkpoint of "
                  f"an interrupted run, computed {self.computed}", file=sys.stderr)
        shutil.rmtree(self.directory, ignore_errors=True)
        for parent in (self.directory.parent, self.directory.parent.parent):
            try:
                parent.rmdir()  # only when empty
            except OSError:
                break

    # --- storage -------------------------------------------------------------------------

    def _batch_files(self) -> list[Path]:
        return sorted(self.directory.glob("*.ckpt"))

    def _load_index(self) -> None:
        for path in self._batch_files():
            try:
                stored = _read_header(path)
            except (OSError, EOFError, pickle.UnpicklingError, ValueError, KeyError):
                path.unlink(missing_ok=True)  # not ours or damaged: recompute its items
                continue
            for key, entry in stored.items():
                self._index.setdefault(key, entry)

    def _load(self, key: str) -> Any:
        entry = self._index[key]
        with open(entry.path, "rb") as f:
            f.seek(entry.offset)
            return pickle.loads(f.read(entry.size))

    def _store(self, key: str, blob: bytes) -> None:
        self._pending.append((key, blob))
        self._pending_bytes += len(blob)
        if (len(self._pending) >= BATCH_ITEMS or self._pending_bytes >= BATCH_BYTES
                or time.monotonic() - self._last_flush >= self._batch_seconds):
            self._flush()

    def _flush(self) -> None:
        self._last_flush = time.monotonic()
        if not self._pending:
            return
        keys = [key for key, _ in self._pending]
        header = {"format": FORMAT_VERSION, "keys": keys,
                  "sizes": [len(blob) for _, blob in self._pending]}
        path = self.directory / f"{self._next_batch:06d}.ckpt"
        _write_atomic(path, pickle.dumps(header), [blob for _, blob in self._pending])
        self._next_batch += 1
        self._pending, self._pending_bytes = [], 0
        for key, entry in _read_header(path).items():
            self._index[key] = entry


def _batch_seconds() -> float:
    value = os.environ.get(SECONDS_ENV)
    if value is None:
        return BATCH_SECONDS
    try:
        seconds = float(value)
    except ValueError:
        seconds = -1.0
    if not seconds >= 0:
        raise CheckpointError(f"{SECONDS_ENV}: expected seconds >= 0, got {value!r}")
    return seconds


def _read_header(path: Path) -> dict[str, _Stored]:
    """key -> where its result lies; ValueError when the file is not a whole batch."""
    with open(path, "rb") as f:
        header = pickle.load(f)
        offset = f.tell()
    if header["format"] != FORMAT_VERSION or len(header["keys"]) != len(header["sizes"]):
        raise ValueError(f"{path}: not a checkpoint batch of format {FORMAT_VERSION}")
    if offset + sum(header["sizes"]) != path.stat().st_size:
        raise ValueError(f"{path}: truncated")
    stored = {}
    for key, size in zip(header["keys"], header["sizes"], strict=True):
        stored[key] = _Stored(path, offset, size)
        offset += size
    return stored


def _write_atomic(path: Path, head: bytes, blobs: Iterable[bytes] = ()) -> None:
    with atomic_file(path, "wb", fsync=True) as f:
        f.write(head)
        for blob in blobs:
            f.write(blob)


# --- fingerprint ---------------------------------------------------------------------------


def checkpoint_root(artifacts: Artifacts) -> Path:
    return artifacts.root.resolve().parent / ".cache" / "checkpoints"


def stage_fingerprint(stage: str, entry: dict, params: Params, artifacts: Artifacts) -> dict:
    """Everything the stage's per-item results depend on, as JSON-able data."""
    values = params.model_dump(mode="json")
    declared = {}
    for name in _params(stage, entry):
        declared[name] = _lookup(values, name, stage)
    deps = {}
    # the stage's whole import closure (tests/end_to_end/test_dvc_deps.py)
    for dep in _deps(stage, entry):
        path = _artifact_path(dep, artifacts)
        deps[dep] = _tree_digest(path, data=dep.startswith("artifacts/"))
    return {
        "stage": stage,
        "params": declared,
        "deps": deps,
        "python": sys.version,
        "packages": {name: _version(name) for name in PACKAGES},
        "artifacts": str(artifacts.root.resolve()),
    }


def _dvc_stage(stage: str, dvc_file: Path) -> dict:
    try:
        stages = yaml.safe_load(dvc_file.read_text())["stages"]
    except (OSError, yaml.YAMLError, KeyError, TypeError) as exc:
        raise CheckpointError(f"{dvc_file}: cannot read the stages ({exc})") from None
    if stage not in stages:
        raise CheckpointError(f"{dvc_file}: no stage {stage!r}")
    return stages[stage]


def _entries(stage: str, entry: dict, field: str) -> list[str]:
    names = []
    for value in entry.get(field) or []:
        if isinstance(value, dict):  # `- path: {options}` or `- params.yaml: [keys]`
            if field == "params":
                for keys in value.values():
                    names.extend(keys)
            else:
                names.extend(value)
        elif isinstance(value, str):
            names.append(value)
        else:
            raise CheckpointError(f"dvc.yaml: stage {stage!r}: {field}: unreadable {value!r}")
    return names


def _params(stage: str, entry: dict) -> list[str]:
    return _entries(stage, entry, "params")


def _deps(stage: str, entry: dict) -> list[str]:
    return _entries(stage, entry, "deps")


def _outs(entry: dict) -> list[str]:
    return _entries("", entry, "outs")


def _lookup(values: dict, dotted: str, stage: str) -> Any:
    node: Any = values
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            raise CheckpointError(f"dvc.yaml: stage {stage!r} declares param {dotted!r}, "
                                  f"which params do not have")
        node = node[part]
    return node


def _artifact_path(dep: str, artifacts: Artifacts) -> Path:
    if dep == "artifacts" or dep.startswith("artifacts/"):
        return artifacts.root / dep.removeprefix("artifacts").lstrip("/")
    return REPO_ROOT / dep


def _tree_digest(path: Path, data: bool) -> str:
    if not path.exists():
        return "missing"
    files = [path] if path.is_file() else sorted(
        p for p in path.rglob("*")
        if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc")
    digest = hashlib.sha256()
    for file in files:
        digest.update(str(file.relative_to(path)).encode() + b"\0")
        digest.update(_file_digest(file, data).encode())
    return digest.hexdigest()


def _file_digest(path: Path, data: bool) -> str:
    """Code in full; a data file larger than two samples by size, mtime and both ends."""
    stat = path.stat()
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        if not data or stat.st_size <= 2 * SAMPLE_BYTES:
            digest.update(f.read())
        else:
            digest.update(f"{stat.st_size}:{stat.st_mtime_ns}".encode())
            digest.update(f.read(SAMPLE_BYTES))
            f.seek(-SAMPLE_BYTES, os.SEEK_END)
            digest.update(f.read(SAMPLE_BYTES))
    return digest.hexdigest()


def _version(package: str) -> str | None:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return None


# --- leftovers -----------------------------------------------------------------------------


def _remove_stale_checkpoints(stage_root: Path, keep: str, artifacts_root: str) -> None:
    """Checkpoints of the same output location but other inputs can never be reused."""
    if not stage_root.is_dir():
        return
    for other in stage_root.iterdir():
        if other.name == keep or not other.is_dir():
            continue
        try:
            owner = json.loads((other / FINGERPRINT_FILE).read_text())["artifacts"]
        except (OSError, ValueError, KeyError, TypeError):
            continue
        if owner == artifacts_root:
            shutil.rmtree(other, ignore_errors=True)


def _remove_stale_temps(directory: Path) -> None:
    """Temporary files and directories (.<name>.<pid>.tmp) of writers that are no longer
    running; a live writer's are left alone."""
    for path in directory.iterdir():
        match = _TEMP_NAME.match(path.name)
        if match is None or pid_alive(int(match.group(1))):
            continue
        if path.is_dir():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
