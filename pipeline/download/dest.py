"""DEST's safety: manifest paths inside it, no writing through a symlink, one run at a time
(a lock file), and what a finished run leaves behind."""

from __future__ import annotations

import fcntl
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from pipeline.download.errors import DownloadError
from pipeline.manifest import LOCK_NAME, ManifestFile


def check_inside(dest: Path, files: list[ManifestFile]) -> None:
    root = dest.resolve()
    for entry in files:
        target = (dest / entry.path).resolve()
        if not target.is_relative_to(root):
            raise DownloadError(f"manifest path {entry.path!r} resolves outside {dest}: refusing")


def refuse_symlinks(dest: Path, path: Path) -> None:
    """Every component of `path` below `dest` that exists must not be a symlink."""
    rel = path.relative_to(dest)
    current = dest
    for part in rel.parts:
        current = current / part
        if current.is_symlink():
            raise DownloadError(f"{current}: is a symlink inside {dest}; refusing to write "
                                "through it (remove it and rerun)")


@contextmanager
def dest_lock(dest: Path) -> Iterator[None]:
    """An exclusive lock on DEST for the whole run, or DownloadError when another run has it."""
    path = dest / LOCK_NAME
    refuse_symlinks(dest, path)
    fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            # the holder removes the file as it finishes: a lock on a removed file is no lock
            if os.fstat(fd).st_ino != os.stat(path, follow_symlinks=False).st_ino:
                raise BlockingIOError
        except (BlockingIOError, FileNotFoundError):
            raise DownloadError(f"{dest}: another download into it is running (lock {path}); "
                                "wait for it to finish") from None
        try:
            yield
        finally:
            path.unlink(missing_ok=True)  # while still held, so DEST ends as the dataset
    finally:
        os.close(fd)  # releases the lock


def remove_empty_dirs(root: Path) -> None:
    if not root.is_dir():
        return
    for path in sorted((p for p in root.rglob("*") if p.is_dir()), reverse=True):
        if not any(path.iterdir()):
            path.rmdir()
    if not any(root.iterdir()):
        root.rmdir()
