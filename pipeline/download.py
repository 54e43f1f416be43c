"""`divscene download`: fetch a published dataset by its manifest, in parallel, resumably, verified.

SOURCE is a dataset root: a local directory, an http(s):// URL (fetched with httpx, resumed with
Range requests) or any other fsspec URL (resumed by seeking). The manifest is fetched first and
every path in it is checked before anything is written. Each file is written to
`DEST/.partial/<path>`, synced and renamed into place only once its size and sha256 match the
manifest, so no file ever sits under its final name half-written. A partial file left by an
interrupted run is resumed; a file that fails verification is fetched once more from scratch,
then the download fails naming it.

One run at a time per DEST (a lock file, `DEST/.download.lock`; a second run fails with one
line). The bytes are verified by reading the file back, not from what the transfer saw, before
the rename. Nothing is written through a symlink inside DEST (a `DEST/.partial` or a directory
of the dataset that is a symlink stops the run), and a body that is an HTML page where the
manifest names another file (a login or error page) is named as such and deleted, not kept as
a partial to resume. A download of some configs only rewrites the card's front matter to the
configs and splits it fetched, so `datasets.load_dataset(DEST, config)` loads them, and the
manifest written to DEST lists exactly what is there.
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import re
import signal
import threading
import time
import unicodedata
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO
from urllib.parse import quote

import httpx
import yaml
from rich.progress import (
    BarColumn,
    DownloadColumn,
    Progress,
    TextColumn,
    TimeRemainingColumn,
    TransferSpeedColumn,
)

from pipeline.io import write_bytes, write_json
from pipeline.llm.redact import strip_escapes
from pipeline.publish.manifest import (
    LOCK_NAME,
    MANIFEST_NAME,
    PARTIAL_DIR,
    Manifest,
    ManifestError,
    ManifestFile,
    parse_manifest,
    sha256_file,
)

CHUNK = 1 << 16
DEFAULT_WORKERS = 4
RETRIES = 3  # failed transfers per file, each resuming where the last stopped
BACKOFF_S = 0.2
MAX_MANIFEST_BYTES = 64 << 20  # the full-scale manifest is ~2 MB; an endless one stops here
STOP_WAIT_S = 3.0  # after Ctrl-C, how long running transfers get to reach their next chunk
POLL_S = 0.25  # the main thread wakes this often while transfers run, to see a Ctrl-C
CARD_NAME = "README.md"
_HTML_STARTS = (b"<!doctype html", b"<html", b"<head", b"<body")
_HTML_SUFFIXES = (".html", ".htm", ".md", ".txt")

# Credentials a user may type into a source URL: user info, an OpenAI-style key or a parameter
# named like a key. The server may need them, so they are used as typed, but masked in messages.
_URL_USERINFO = re.compile(r"(?<=://)[^/\s@]+@")
_URL_KEY_PARAM = re.compile(
    r"((?:api[_-]?key|apikey|key|token|access[_-]?token|auth|authorization|secret|password"
    r"|passwd|pwd|sig|signature|bearer)=)[^&#;/\s]+", re.IGNORECASE)
_OPENAI_KEY = re.compile(r"sk-[A-Za-z0-9_\-]{8,}")


def mask_url_credentials(text: str) -> str:
    """`text` with what looks like credentials inside a URL replaced by ***: `user:key@`, a
    key-named parameter's value and an OpenAI-style key."""
    text = _URL_USERINFO.sub("***@", text)
    text = _URL_KEY_PARAM.sub(lambda m: m.group(1) + "***", text)
    return _OPENAI_KEY.sub("***", text)


class DownloadError(RuntimeError):
    """The download cannot complete; the message names the file and what went wrong."""


class _NotTheFile(DownloadError):
    """The source sent something that is plainly not the file (an HTML page)."""


class _TransferFailed(Exception):
    """A transfer broke off (connection dropped, short body); worth resuming."""


class _Stopped(Exception):
    """The run was interrupted: the transfer stops at the chunk it is on, its partial kept."""


class DownloadInterrupted(DownloadError):
    """Ctrl-C: the transfers stopped, the partial files stay for the next run to resume."""


@dataclass
class DownloadReport:
    files: int  # files the selection holds
    fetched: int  # files transferred this time
    skipped: int  # files already in DEST and verified
    bytes: int  # bytes transferred this time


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


class HttpSource:
    def __init__(self, base: str, timeout_s: float) -> None:
        self.base = base.rstrip("/") + "/"
        self.client = httpx.Client(timeout=timeout_s, follow_redirects=True)

    def url(self, path: str) -> str:
        return self.base + quote(path)

    def read(self, path: str, limit: int) -> bytes:
        """The whole body, at most `limit` bytes (more is an error, read no further)."""
        url = self.url(path)
        chunks, size = [], 0
        try:
            with self.client.stream("GET", url) as response:
                if response.status_code != 200:
                    raise DownloadError(f"{url}: HTTP {response.status_code}")
                for chunk in response.iter_bytes():
                    size += len(chunk)
                    if size > limit:
                        raise DownloadError(f"{url}: larger than {limit:,} bytes; not a "
                                            "manifest this tool reads")
                    chunks.append(chunk)
        except httpx.HTTPError as exc:
            raise DownloadError(f"{url}: {exc}") from None
        return b"".join(chunks)

    @contextmanager
    def stream(self, path: str, offset: int) -> Iterator[tuple[int, Iterator[bytes]]]:
        """(offset the body starts at, chunks): the offset asked for, or 0 if Range was ignored."""
        url = self.url(path)
        # Raw bytes as they arrive (no decoding, no buffering): a break keeps what came through.
        headers = {"Accept-Encoding": "identity"}
        if offset:
            headers["Range"] = f"bytes={offset}-"
        try:
            with self.client.stream("GET", url, headers=headers) as response:
                start = self._start(response, url, offset)
                yield start, self._chunks(response)
        except httpx.TransportError as exc:
            raise _TransferFailed(f"{type(exc).__name__}: {exc}") from None

    @staticmethod
    def _start(response: httpx.Response, url: str, offset: int) -> int:
        if response.status_code == 200:
            return 0
        if response.status_code == 206:
            expected = f"bytes {offset}-"
            if not response.headers.get("content-range", "").startswith(expected):
                raise DownloadError(f"{url}: asked for bytes {offset}- but got Content-Range "
                                    f"{response.headers.get('content-range')!r}")
            return offset
        raise DownloadError(f"{url}: HTTP {response.status_code}")

    @staticmethod
    def _chunks(response: httpx.Response) -> Iterator[bytes]:
        try:
            yield from response.iter_raw()
        except httpx.TransportError as exc:
            raise _TransferFailed(f"{type(exc).__name__}: {exc}") from None

    def close(self) -> None:
        self.client.close()


class FsspecSource:
    def __init__(self, url: str) -> None:
        import fsspec

        if "://" not in url and not Path(url).is_dir():
            raise DownloadError(f"{url}: no such directory")
        self.fs, root = fsspec.core.url_to_fs(url)
        self.root = root.rstrip("/")
        self.display = url.rstrip("/")

    def _full(self, path: str) -> str:
        return f"{self.root}/{path}"

    def read(self, path: str, limit: int) -> bytes:
        try:
            with self.fs.open(self._full(path), "rb") as f:
                data = f.read(limit + 1)
        except FileNotFoundError:
            raise DownloadError(f"{self.display}/{path}: not found") from None
        except OSError as exc:
            raise DownloadError(f"{self.display}/{path}: {exc}") from None
        if len(data) > limit:
            raise DownloadError(f"{self.display}/{path}: larger than {limit:,} bytes; not a "
                                "manifest this tool reads")
        return data

    @contextmanager
    def stream(self, path: str, offset: int) -> Iterator[tuple[int, Iterator[bytes]]]:
        try:
            f = self.fs.open(self._full(path), "rb")
        except FileNotFoundError:
            raise DownloadError(f"{self.display}/{path}: not found") from None
        except OSError as exc:
            raise _TransferFailed(str(exc)) from None
        with f:
            f.seek(offset)
            yield offset, self._chunks(f)

    @staticmethod
    def _chunks(f: BinaryIO) -> Iterator[bytes]:
        while True:
            try:
                block = f.read(CHUNK)
            except OSError as exc:
                raise _TransferFailed(str(exc)) from None
            if not block:
                return
            yield block

    def close(self) -> None:
        pass


Source = HttpSource | FsspecSource


def open_source(source: str, timeout_s: float = 60.0) -> Source:
    if source.startswith(("http://", "https://")):
        return HttpSource(source, timeout_s)
    return FsspecSource(source)


def select(files: list[ManifestFile], configs: list[str] | None, splits: list[str] | None
           ) -> list[ManifestFile]:
    """The files a --config/--split selection keeps; files outside any config are always kept."""
    known_configs = sorted({c for f in files for c in f.configs})
    known_splits = sorted({f.split for f in files if f.split})
    wanted_splits = list(splits) if splits else None  # one spelling (schemas/vocab.py)
    for name, wanted, known in [("--config", configs, known_configs),
                                ("--split", wanted_splits, known_splits)]:
        for value in wanted or []:
            if value not in known:
                raise DownloadError(f"{name} {value!r}: not in the manifest "
                                    f"(it has: {', '.join(known) or 'none'})")
    kept = [f for f in files if f.config is None or (
        (not configs or set(f.configs) & set(configs))
        and (not wanted_splits or f.split in wanted_splits))]
    return [_for_configs(f, configs) for f in kept]


def _for_configs(entry: ManifestFile, configs: list[str] | None) -> ManifestFile:
    """A file shared by several configs, named for the selected ones only (the partial card
    and manifest then list only those)."""
    if not configs or not entry.shared_with:
        return entry
    names = [c for c in entry.configs if c in configs]
    return entry.model_copy(update={"config": names[0], "shared_with": names[1:] or None})


def _check_inside(dest: Path, files: list[ManifestFile]) -> None:
    root = dest.resolve()
    for entry in files:
        target = (dest / entry.path).resolve()
        if not target.is_relative_to(root):
            raise DownloadError(f"manifest path {entry.path!r} resolves outside {dest}: refusing")


def _refuse_symlinks(dest: Path, path: Path) -> None:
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
    _refuse_symlinks(dest, path)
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


def _looks_like_html(first: bytes, entry: ManifestFile) -> bool:
    return not entry.path.lower().endswith(_HTML_SUFFIXES) \
        and first.lstrip()[:16].lower().startswith(_HTML_STARTS)


def _matches(path: Path, entry: ManifestFile) -> bool:
    return path.is_file() and path.stat().st_size == entry.size \
        and sha256_file(path) == entry.sha256


class _Fetcher:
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
            raise _Stopped(entry.path)
        final = self.dest / entry.path
        if _matches(final, entry):
            self._advance(entry.size)
            with self.lock:
                self.skipped += 1
            return
        partial = self.dest / PARTIAL_DIR / entry.path
        _refuse_symlinks(self.dest, partial)
        _refuse_symlinks(self.dest, final)
        got = (0, "")
        for attempt in range(2):
            if attempt:  # the bytes did not verify: once more from scratch
                partial.unlink(missing_ok=True)
            try:
                self._transfer(entry, partial)
            except _NotTheFile:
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
                        raise _TransferFailed(f"the body ended at byte {state.size}")
                except _TransferFailed as exc:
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
                    raise _Stopped(entry.path)
                if state.size == 0 and _looks_like_html(chunk, entry):
                    start = _printable(chunk[:60].decode("utf-8", "replace"))
                    raise _NotTheFile(f"{entry.path}: the source sent an HTML page, not this "
                                      f"file ({start}...); not kept")
                out.write(chunk)
                out.flush()
                state.add(chunk)
                self._advance(len(chunk))
                with self.lock:
                    self.bytes += len(chunk)
                if state.size > entry.size:  # more than the manifest says: verification fails
                    break


def _progress(enabled: bool) -> Progress:
    return Progress(
        TextColumn("[bold]{task.description}"), BarColumn(), DownloadColumn(),
        TransferSpeedColumn(), TimeRemainingColumn(),
        disable=not enabled or os.environ.get("DIVSCENE_NO_PROGRESS") == "1",
    )


def _remove_empty_dirs(root: Path) -> None:
    if not root.is_dir():
        return
    for path in sorted((p for p in root.rglob("*") if p.is_dir()), reverse=True):
        if not any(path.iterdir()):
            path.rmdir()
    if not any(root.iterdir()):
        root.rmdir()


def _printable(text: str) -> str:
    """One line without control characters (a server's terminal escapes are not printed)."""
    text = strip_escapes(text)
    return " ".join("".join(c for c in text if unicodedata.category(c) != "Cc").split())


def _run_all(fetcher: _Fetcher, files: list[ManifestFile], dest: Path, workers: int) -> None:
    pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="download",
                              initializer=_leave_ctrl_c_to_the_main_thread)
    futures: list[Future] = []
    errors = []
    try:
        futures.extend(pool.submit(fetcher.fetch, f) for f in files)
        for future in futures:
            while not wait([future], timeout=POLL_S).done:  # the main thread stays awake
                pass
            if not future.cancelled() and future.exception() is not None:
                errors.append(future.exception())
                for other in futures:  # stop starting new files; running ones finish
                    other.cancel()
    except KeyboardInterrupt:
        _stop(fetcher, pool, futures)
        raise DownloadInterrupted(
            f"interrupted (Ctrl-C): {fetcher.fetched + fetcher.skipped} of {len(files)} files "
            f"complete; partial files kept in {dest / PARTIAL_DIR}; rerun the same command to "
            "resume") from None
    finally:
        pool.shutdown(wait=False, cancel_futures=True)
    pool.shutdown(wait=True)
    if errors:
        more = f" (and {len(errors) - 1} more failed)" if len(errors) > 1 else ""
        raise DownloadError(f"{errors[0]}{more}") from None


def download(source: str, dest: Path | str, configs: list[str] | None = None,
             splits: list[str] | None = None, workers: int = DEFAULT_WORKERS,
             show_progress: bool = True, retries: int = RETRIES,
             timeout_s: float = 60.0) -> DownloadReport:
    """Fetch the dataset at `source` into `dest`, verifying every file against the manifest."""
    if workers < 1:
        raise DownloadError(f"--workers must be at least 1, got {workers}")
    dest = Path(dest)
    if dest.exists() and not dest.is_dir():
        raise DownloadError(f"{dest}: exists and is not a directory")
    src = open_source(str(source), timeout_s)
    try:
        raw = src.read(MANIFEST_NAME, MAX_MANIFEST_BYTES)
        try:
            manifest = parse_manifest(raw, f"{str(source).rstrip('/')}/{MANIFEST_NAME}")
        except ManifestError as exc:
            raise DownloadError(str(exc)) from None
        files = select(manifest.files, configs, splits)
        _check_inside(dest, files)
        dest.mkdir(parents=True, exist_ok=True)
        with dest_lock(dest):
            with _progress(show_progress) as progress:
                task = progress.add_task("download", total=sum(f.size for f in files))
                fetcher = _Fetcher(src, dest, progress, task, retries)
                _run_all(fetcher, files, dest, workers)
            _refuse_symlinks(dest, dest / MANIFEST_NAME)
            if len(files) == len(manifest.files):
                write_bytes(dest / MANIFEST_NAME, raw, fsync=True)
            else:
                _write_partial_manifest(dest, manifest, files)
            _remove_empty_dirs(dest / PARTIAL_DIR)
    finally:
        src.close()
    return DownloadReport(files=len(files), fetched=fetcher.fetched, skipped=fetcher.skipped,
                          bytes=fetcher.bytes)


def _leave_ctrl_c_to_the_main_thread() -> None:
    """A transfer thread blocks SIGINT, so the kernel delivers Ctrl-C to the main thread (a
    signal a worker took would wait, unseen, until the file it waits on finished)."""
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})


def _stop(fetcher: _Fetcher, pool: ThreadPoolExecutor, futures: list[Future]) -> None:
    """Ctrl-C: nothing new starts, running transfers stop at their next chunk (their partial
    files flushed and kept), given at most STOP_WAIT_S to get there."""
    fetcher.stop.set()
    pool.shutdown(wait=False, cancel_futures=True)
    wait(futures, timeout=STOP_WAIT_S)


def transfers_running() -> bool:
    """Whether a transfer thread is still blocked (a stalled server after Ctrl-C)."""
    return any(t.name.startswith("download") and t.is_alive() for t in threading.enumerate())


def _card_for(card: str, files: list[ManifestFile]) -> str:
    """The card with its front matter's `configs` (and `dataset_info`) cut to what was fetched."""
    if not card.startswith("---\n") or "\n---\n" not in card[4:]:
        return card
    head, body = card[4:].split("\n---\n", 1)
    try:
        meta = yaml.safe_load(head) or {}
    except yaml.YAMLError as exc:
        raise DownloadError(f"{CARD_NAME}: its front matter is not YAML "
                            f"({_printable(str(exc))[:200]})") from None
    _check_card(meta)
    fetched = {(c, f.split) for f in files for c in f.configs}
    kept = []
    for entry in meta.get("configs", []):
        data_files = [d for d in entry.get("data_files", [])
                      if (entry.get("config_name"), d.get("split")) in fetched]
        if data_files:
            kept.append({**entry, "data_files": data_files})
    meta["configs"] = kept
    if isinstance(meta.get("dataset_info"), list):
        names = {e["config_name"] for e in kept}
        meta["dataset_info"] = [d for d in meta["dataset_info"] if d.get("config_name") in names]
        for info in meta["dataset_info"]:
            if isinstance(info.get("splits"), list):
                info["splits"] = [s for s in info["splits"]
                                  if (info["config_name"], s.get("name")) in fetched]
    header = yaml.safe_dump(meta, sort_keys=False, allow_unicode=True, width=1000)
    return f"---\n{header}---\n{body}"


def _check_card(meta: object) -> None:
    """The front matter's shape the cut relies on, else one line naming what is wrong."""
    if not isinstance(meta, dict):
        raise DownloadError(f"{CARD_NAME}: its front matter is not a mapping")
    configs = meta.get("configs", [])
    if not isinstance(configs, list):
        raise DownloadError(f"{CARD_NAME}: front matter `configs` must be a list, got "
                            f"{type(configs).__name__}")
    for i, entry in enumerate(configs):
        if not isinstance(entry, dict) or not isinstance(entry.get("data_files", []), list) \
                or not all(isinstance(d, dict) for d in entry.get("data_files", [])):
            raise DownloadError(f"{CARD_NAME}: front matter configs[{i}] must be a mapping "
                                "with a list `data_files` of mappings")
    info = meta.get("dataset_info")
    if isinstance(info, list) and not all(isinstance(d, dict) for d in info):
        raise DownloadError(f"{CARD_NAME}: front matter dataset_info must be a list of mappings")


def _write_partial_manifest(dest: Path, manifest: Manifest, files: list[ManifestFile]) -> None:
    """A card naming only the fetched configs and a manifest of exactly the files in DEST."""
    entries = []
    for entry in files:
        if entry.path == CARD_NAME and (dest / CARD_NAME).is_file():
            card = _card_for((dest / CARD_NAME).read_text(encoding="utf-8"), files)
            write_bytes(dest / CARD_NAME, card.encode("utf-8"), fsync=True)
            path = dest / CARD_NAME
            entry = entry.model_copy(update={"size": path.stat().st_size,
                                             "sha256": sha256_file(path)})
        entries.append(entry)
    subset = manifest.model_copy(update={"files": entries})
    write_json(dest / MANIFEST_NAME, subset.model_dump(mode="json", exclude_none=True))


def verify_tree(dest: Path | str) -> list[str]:
    """Problems with a downloaded tree against its own manifest.json; empty when it verifies."""
    dest = Path(dest)
    manifest = parse_manifest((dest / MANIFEST_NAME).read_bytes(), str(dest / MANIFEST_NAME))
    problems = []
    for entry in manifest.files:
        path = dest / entry.path
        if not path.is_file():
            problems.append(f"{entry.path}: missing")
        elif not _matches(path, entry):
            problems.append(f"{entry.path}: size or sha256 differs from the manifest")
    return problems
