"""`download`: the manifest first, then the selected files in parallel (Ctrl-C stops them at
their next chunk, the partial files kept), then the manifest written to DEST; `verify_tree`
checks a downloaded tree against it."""

from __future__ import annotations

import os
import signal
import threading
from concurrent.futures import Future, ThreadPoolExecutor, wait
from pathlib import Path

from rich.progress import (
    BarColumn,
    DownloadColumn,
    Progress,
    TextColumn,
    TimeRemainingColumn,
    TransferSpeedColumn,
)

from pipeline.download.card import write_partial_manifest
from pipeline.download.dest import check_inside, dest_lock, refuse_symlinks, remove_empty_dirs
from pipeline.download.errors import DownloadError, DownloadInterrupted, DownloadReport
from pipeline.download.fetch import RETRIES, Fetcher, matches
from pipeline.download.selection import select
from pipeline.download.sources import open_source
from pipeline.io import write_bytes
from pipeline.manifest import (
    MANIFEST_NAME,
    PARTIAL_DIR,
    ManifestError,
    ManifestFile,
    parse_manifest,
)

DEFAULT_WORKERS = 4


MAX_MANIFEST_BYTES = 64 << 20  # the full-scale manifest is ~2 MB; an endless one stops here


STOP_WAIT_S = 3.0  # after Ctrl-C, how long running transfers get to reach their next chunk


POLL_S = 0.25  # the main thread wakes this often while transfers run, to see a Ctrl-C


def _progress(enabled: bool) -> Progress:
    return Progress(
        TextColumn("[bold]{task.description}"), BarColumn(), DownloadColumn(),
        TransferSpeedColumn(), TimeRemainingColumn(),
        disable=not enabled or os.environ.get("DIVSCENE_NO_PROGRESS") == "1",
    )


def _run_all(fetcher: Fetcher, files: list[ManifestFile], dest: Path, workers: int) -> None:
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
        check_inside(dest, files)
        dest.mkdir(parents=True, exist_ok=True)
        with dest_lock(dest):
            with _progress(show_progress) as progress:
                task = progress.add_task("download", total=sum(f.size for f in files))
                fetcher = Fetcher(src, dest, progress, task, retries)
                _run_all(fetcher, files, dest, workers)
            refuse_symlinks(dest, dest / MANIFEST_NAME)
            if len(files) == len(manifest.files):
                write_bytes(dest / MANIFEST_NAME, raw, fsync=True)
            else:
                write_partial_manifest(dest, manifest, files)
            remove_empty_dirs(dest / PARTIAL_DIR)
    finally:
        src.close()
    return DownloadReport(files=len(files), fetched=fetcher.fetched, skipped=fetcher.skipped,
                          bytes=fetcher.bytes)


def _leave_ctrl_c_to_the_main_thread() -> None:
    """A transfer thread blocks SIGINT, so the kernel delivers Ctrl-C to the main thread (a
    signal a worker took would wait, unseen, until the file it waits on finished)."""
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})


def _stop(fetcher: Fetcher, pool: ThreadPoolExecutor, futures: list[Future]) -> None:
    """Ctrl-C: nothing new starts, running transfers stop at their next chunk (their partial
    files flushed and kept), given at most STOP_WAIT_S to get there."""
    fetcher.stop.set()
    pool.shutdown(wait=False, cancel_futures=True)
    wait(futures, timeout=STOP_WAIT_S)


def transfers_running() -> bool:
    """Whether a transfer thread is still blocked (a stalled server after Ctrl-C)."""
    return any(t.name.startswith("download") and t.is_alive() for t in threading.enumerate())


def verify_tree(dest: Path | str) -> list[str]:
    """Problems with a downloaded tree against its own manifest.json; empty when it verifies."""
    dest = Path(dest)
    manifest = parse_manifest((dest / MANIFEST_NAME).read_bytes(), str(dest / MANIFEST_NAME))
    problems = []
    for entry in manifest.files:
        path = dest / entry.path
        if not path.is_file():
            problems.append(f"{entry.path}: missing")
        elif not matches(path, entry):
            problems.append(f"{entry.path}: size or sha256 differs from the manifest")
    return problems
