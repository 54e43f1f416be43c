"""Atomic writes: a file or a directory appears under its final name only when complete.

Every writer goes through here. The temporary sits beside the target as `.<name>.<pid>.tmp`
(pipeline/checkpoint.py sweeps the ones whose writer died), so a killed run leaves the previous
file or directory, or none, never a half-written one.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any


def temp_path(final: Path) -> Path:
    """Where a writer of `final` puts its bytes until they are complete."""
    return final.with_name(f".{final.name}.{os.getpid()}.tmp")


@contextmanager
def atomic_file(path: Path | str, mode: str = "w", fsync: bool = False,
                encoding: str | None = None) -> Iterator[IO[Any]]:
    """An open temporary file that replaces `path` when the block succeeds and is removed when
    it fails. `fsync` makes the bytes durable before the rename (files a resume relies on)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = temp_path(path)
    try:
        with open(tmp, mode, encoding=encoding) as f:
            yield f
            if fsync:
                f.flush()
                os.fsync(f.fileno())
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    os.replace(tmp, path)


def write_bytes(path: Path | str, data: bytes, fsync: bool = False) -> None:
    with atomic_file(path, "wb", fsync=fsync) as f:
        f.write(data)


def write_text(path: Path | str, text: str) -> None:
    with atomic_file(path, "w") as f:
        f.write(text)


def json_text(data: object) -> str:
    """Keys sorted and numpy scalars as numbers, so identical data gives identical bytes."""
    return json.dumps(data, indent=2, sort_keys=True, default=_default) + "\n"


def write_json(path: Path | str, data: object) -> None:
    write_text(path, json_text(data))


def _default(value: object) -> object:
    if hasattr(value, "item"):  # numpy scalars
        return value.item()
    raise TypeError(f"not JSON serialisable: {value!r}")


def fresh_temp_dir(final: Path) -> Path:
    """An empty temporary directory for building `final`; the temporaries of `final` that
    killed runs left (`.<name>.<pid>.tmp` and `.<name>.old.<pid>.tmp`, pid no longer running)
    are removed first, so a killed publish or a full disk holds no space past the next run."""
    tmp = temp_path(final)
    remove_dead_temps(final)
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    return tmp


def remove_dead_temps(final: Path) -> list[Path]:
    """Remove the temporaries beside `final` whose writer's pid is not running; the removed."""
    removed: list[Path] = []
    if not final.parent.is_dir():
        return removed
    pattern = re.compile(rf"^\.{re.escape(final.name)}\.(?:old\.)?(\d+)\.tmp$")
    for path in final.parent.iterdir():
        match = pattern.match(path.name)
        if match is None or pid_alive(int(match.group(1))):
            continue
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
        removed.append(path)
    return removed


def pid_alive(pid: int) -> bool:
    """Whether a process of this id runs (ours counts; one we may not signal counts too)."""
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def replace_dir(tmp: Path, final: Path) -> None:
    """Put the finished directory `tmp` in place of `final` (whatever `final` held before)."""
    old = final.with_name(f".{final.name}.old.{os.getpid()}.tmp")
    if final.exists():
        os.replace(final, old)
    os.replace(tmp, final)
    shutil.rmtree(old, ignore_errors=True)


@contextmanager
def atomic_dir(final: Path) -> Iterator[Path]:
    """A fresh temporary directory that replaces `final` as a whole when the block succeeds:
    a kill leaves the previous directory (or none), never a partly written one."""
    tmp = fresh_temp_dir(final)
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    replace_dir(tmp, final)


def sha256_file(path: Path | str, chunk: int = 1 << 20) -> str:
    """The hex sha256 of a file's bytes, read in chunks (the one file hash of the pipeline)."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(chunk):
            digest.update(block)
    return digest.hexdigest()
