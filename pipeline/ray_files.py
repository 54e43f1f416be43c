"""Files a Ray task reads by path (the asset library, the texture catalogue), carried to worker
nodes that share no disk with the driver.

The driver packs each folder or file once into a tar of fixed order and metadata, puts the bytes
in Ray's object store and sends each task (path as the driver names it, content digest, object
ref). A worker materialises the bytes once per node into `<tmp>/divscene-ray-files/<digest>/`
(written under a temporary name and renamed, so workers racing for it agree) and the task's
function gets its paths rewritten to that copy (`relocate`). The path is keyed by content, so
the per-process memos of the library loaders (keyed by path) hit across tasks, and a rerun with
unchanged files reuses the copy already on the node.
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import os
import shutil
import tarfile
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from functools import partial
from pathlib import Path, PurePath
from typing import Any

LOCAL_DIR = "divscene-ray-files"


@dataclass(frozen=True)
class Shipped:
    """One folder or file of the driver's, as a task receives it."""

    path: str  # as the driver's task arguments name it
    digest: str  # sha256 of the packed bytes; "" when the driver has no such path
    ref: Any  # the ObjectRef of the packed bytes (None when absent)
    is_file: bool = False  # a single file, packed under its own name


def pack(path: Path) -> bytes:
    """A tar of `path` (a folder's files in sorted order, or one file) with no owner, time or
    mode of the driver's: the same content gives the same bytes, hence the same digest."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w", format=tarfile.PAX_FORMAT) as tar:
        if path.is_file():
            _add(tar, path, path.name)
        else:
            for file in sorted(p for p in path.rglob("*") if p.is_file()):
                _add(tar, file, file.relative_to(path).as_posix())
    return buf.getvalue()


def _add(tar: tarfile.TarFile, file: Path, name: str) -> None:
    info = tarfile.TarInfo(name)
    info.size = file.stat().st_size
    info.mode = 0o644
    with open(file, "rb") as f:
        tar.addfile(info, f)


def digest_of(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def local_root() -> Path:
    return Path(tempfile.gettempdir()) / LOCAL_DIR


def materialise(shipped: Shipped, get: Any) -> str:
    """This node's copy of a shipped path (fetched with `get(ref)` the first time on the node);
    for a path the driver did not have, a path that does not exist here either."""
    root = local_root()
    name = Path(shipped.path).name
    if not shipped.digest:
        return str(root / "absent" / name)
    target = root / shipped.digest
    if not target.is_dir():
        root.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{shipped.digest}.", suffix=".tmp", dir=root))
        try:
            with tarfile.open(fileobj=io.BytesIO(get(shipped.ref)), mode="r") as tar:
                tar.extractall(tmp, filter="data")
            os.rename(tmp, target)
        except OSError:
            if not target.is_dir():  # not another worker's win: a real failure
                raise
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    return str(target / name) if shipped.is_file else str(target)


def relocate(value: Any, where: dict[str, str]) -> Any:
    """`value` with every path under a key of `where` moved under its value: strings and paths,
    in partials' arguments, dataclass fields, tuples and lists (what the stages hand to
    map_ordered). Anything else is kept as it is."""
    if not where:
        return value
    if isinstance(value, partial):
        return partial(value.func, *relocate(value.args, where),
                       **{k: relocate(v, where) for k, v in value.keywords.items()})
    if isinstance(value, str):
        return _moved(value, where)
    if isinstance(value, PurePath):
        return type(value)(_moved(str(value), where))
    if isinstance(value, tuple | list):
        return type(value)(relocate(v, where) for v in value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        changes = {f.name: relocate(getattr(value, f.name), where)
                   for f in dataclasses.fields(value) if f.init}
        return dataclasses.replace(value, **changes)
    return value


def _moved(path: str, where: dict[str, str]) -> str:
    for old, new in where.items():
        if path == old:
            return new
        if path.startswith(old.rstrip(os.sep) + os.sep):
            return new + path[len(old.rstrip(os.sep)):]
    return path


def wanted(paths: Iterable[str | os.PathLike | None]) -> list[str]:
    """The distinct paths to ship, in the order given (None: nothing)."""
    return list(dict.fromkeys(str(p) for p in paths if p is not None))
