"""One file's transfer: resumed from its partial file, retried, verified from the file read back
before the rename into place."""

from __future__ import annotations

import hashlib
import os
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO

from rich.progress import Progress

from pipeline.download.dest import refuse_symlinks
from pipeline.download.errors import (
    DownloadError,
    NotTheFile,
    Stopped,
    TransferFailed,
    printable,
)
from pipeline.download.sources import Source
from pipeline.io import sha256_file
from pipeline.manifest import PARTIAL_DIR, ManifestFile

RETRIES = 3  # failed transfers per file, each resuming where the last stopped


BACKOFF_S = 0.2


_HTML_STARTS = (b"<!doctype html", b"<html", b"<head", b"<body")


_HTML_SUFFIXES = (".html", ".htm", ".md", ".txt")


@dataclass
class _Partial:
    """The bytes of a partial file so far: their count and running sha256."""

    size: int = 0
    digest: hashlib._Hash = field(default_factory=hashlib.sha256)

    def add(self, block: bytes) -> None:
        self.digest.update(block)
        self.size += len(block)

    def reset(self) -> None:
        self.size, self.digest = 0, hashlib.sha256()


def _looks_like_html(first: bytes, entry: ManifestFile) -> bool:
    return not entry.path.lower().endswith(_HTML_SUFFIXES) \
        and first.lstrip()[:16].lower().startswith(_HTML_STARTS)


def matches(path: Path, entry: ManifestFile) -> bool:
    return path.is_file() and path.stat().st_size == entry.size \
        and sha256_file(path) == entry.sha256


class Fetcher:
    def __init__(self, source: Source, dest: Path, progress: Progress, task: int,
                 retries: int) -> None:
        self.source = source
        self.dest = dest
        self.progress = progress
        self.task = task
        self.retries = retries
        self.lock = threading.Lock()
        self.stop = threading.Event()  # set on Ctrl-C: every transfer stops at its next chunk
        self.fetched = self.skipped = self.bytes = 0

    def _advance(self, n: int) -> None:
        self.progress.advance(self.task, n)

    def fetch(self, entry: ManifestFile) -> None:
        if self.stop.is_set():
            raise Stopped(entry.path)
        final = self.dest / entry.path
        if matches(final, entry):
            self._advance(entry.size)
            with self.lock:
                self.skipped += 1
            return
        partial = self.dest / PARTIAL_DIR / entry.path
        refuse_symlinks(self.dest, partial)
        refuse_symlinks(self.dest, final)
        got = (0, "")
        for attempt in range(2):
            if attempt:  # the bytes did not verify: once more from scratch
                partial.unlink(missing_ok=True)
            try:
                self._transfer(entry, partial)
            except NotTheFile:
                partial.unlink(missing_ok=True)
                raise
            got = (partial.stat().st_size, sha256_file(partial))  # the file, not the stream
            if got == (entry.size, entry.sha256):
                final.parent.mkdir(parents=True, exist_ok=True)
                os.replace(partial, final)
                with self.lock:
                    self.fetched += 1
                return
        partial.unlink(missing_ok=True)
        raise DownloadError(
            f"{entry.path}: does not match the manifest after a fresh re-fetch: expected "
            f"{entry.size} bytes with sha256 {entry.sha256}, got {got[0]} bytes with sha256 "
            f"{got[1]}")

    @staticmethod
    def _resume_state(entry: ManifestFile, partial: Path) -> _Partial:
        state = _Partial()
        if not partial.is_file():
            return state
        if partial.stat().st_size > entry.size:
            partial.unlink()
            return state
        with open(partial, "rb") as f:
            while block := f.read(1 << 20):
                state.add(block)
        return state

    def _transfer(self, entry: ManifestFile, partial: Path) -> tuple[int, str]:
        """Bring the partial file up to the manifest's size; (bytes, sha256) of what it holds."""
        partial.parent.mkdir(parents=True, exist_ok=True)
        state = self._resume_state(entry, partial)
        self._advance(state.size)
        failures = 0
        fd = os.open(partial, os.O_WRONLY | os.O_CREAT | os.O_APPEND | os.O_NOFOLLOW, 0o644)
        with os.fdopen(fd, "ab") as out:
            while state.size < entry.size:  # an empty file needs no transfer at all
                try:
                    self._receive(entry, out, state)
                    if state.size < entry.size:
                        raise TransferFailed(f"the body ended at byte {state.size}")
                except TransferFailed as exc:
                    failures += 1
                    if failures > self.retries:
                        raise DownloadError(
                            f"{entry.path}: transfer failed {failures} times, stopped at byte "
                            f"{state.size} of {entry.size} ({exc}); the partial file stays in "
                            f"{partial} and the next run resumes from it") from None
                    time.sleep(BACKOFF_S * failures)
            out.flush()
            os.fsync(out.fileno())
        return state.size, state.digest.hexdigest()

    def _receive(self, entry: ManifestFile, out: BinaryIO, state: _Partial) -> None:
        """One request from the state's offset; the state follows every byte written, so a
        break leaves it matching the file."""
        with self.source.stream(entry.path, state.size) as (start, chunks):
            if start != state.size:  # the server ignored Range: start the file over
                out.truncate(0)
                self._advance(-state.size)
                state.reset()
            for chunk in chunks:
                if self.stop.is_set():
                    raise Stopped(entry.path)
                if state.size == 0 and _looks_like_html(chunk, entry):
                    start = printable(chunk[:60].decode("utf-8", "replace"))
                    raise NotTheFile(f"{entry.path}: the source sent an HTML page, not this "
                                      f"file ({start}...); not kept")
                out.write(chunk)
                out.flush()
                state.add(chunk)
                self._advance(len(chunk))
                with self.lock:
                    self.bytes += len(chunk)
                if state.size > entry.size:  # more than the manifest says: verification fails
                    break
