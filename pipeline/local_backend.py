"""The `local` execution backend: per-item work in this process (one worker) or in a process
pool, results in input order. Items are read from their iterator as work is handed out, at most
`look_ahead(workers)` ahead of the results taken, so a stream of any length is held a few items
at a time. Work is handed out whenever a worker frees up, not only when the oldest item is
done: a slow item (a 50k-face model, a large house) holds back the results behind it, not the
other workers.

Inside `reusing_workers()`, successive maps on one number of workers share one pool: its
workers keep what they loaded (library models, compiled kernels, textures) from one map to the
next, as the one-worker path keeps it in this process. The episodes stage draws its houses in
waves, a map each: a pool per wave started cold workers five times over."""

from __future__ import annotations

import multiprocessing
import os
import signal
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from itertools import chain, islice
from multiprocessing import forkserver
from typing import TypeVar

from pipeline.config import ExecutionParams

T = TypeVar("T")
U = TypeVar("U")

IN_FLIGHT_PER_WORKER = 8  # submitted items whose results are not taken yet, per worker
BUSY_PER_WORKER = 2  # of those, not done yet: one running and one queued, per worker


def resolve_workers(workers: int) -> int:
    return workers if workers > 0 else (os.cpu_count() or 1)


def look_ahead(workers: int) -> int:
    """Items in flight at most: submitted or running, their results not yet taken."""
    return workers * IN_FLIGHT_PER_WORKER


def map_ordered_local(fn: Callable[[T], U], items: Iterable[T], execution: ExecutionParams,
                      files: Sequence[object] = ()) -> Iterator[U]:
    """`files` is ignored: every worker reads this machine's disk."""
    workers = resolve_workers(execution.workers)
    items = iter(items)
    if workers == 1:
        return map(fn, items)
    head = list(islice(items, 2))
    if len(head) < 2:  # nothing to share: no pool to start
        return map(fn, head)
    return _pool_map(fn, chain(head, items), workers)


def _pool_map(fn: Callable[[T], U], items: Iterator[T], workers: int) -> Iterator[U]:
    pool, kept = _pool_for(workers)
    in_flight: deque[Future[U]] = deque()  # input order
    exhausted = False
    try:
        while True:
            exhausted = exhausted or _hand_out(pool, fn, items, in_flight, workers)
            if not in_flight:
                return
            if in_flight[0].done():
                yield in_flight.popleft().result()  # a task's error: its own exception here
                continue
            running = [f for f in in_flight if not f.done()]
            if exhausted or not _room(len(running), in_flight, workers):
                wait(running, return_when=FIRST_COMPLETED)
            # else a worker freed up since the work was handed out (its items done before
            # `running` was listed): waiting for the rest alone, the oldest, could keep the
            # other workers idle until it is done
    finally:  # every result taken (a caller may close it after the last), or else failed or
        # closed early: then what was not started is dropped, not run
        if not (kept and exhausted and not in_flight):
            _discard(pool, workers)


# the pools `reusing_workers` keeps, by number of workers; None outside it
_kept: dict[int, ProcessPoolExecutor] | None = None


@contextmanager
def reusing_workers() -> Iterator[None]:
    """Maps inside share their pool (one per number of workers), shut down on the way out. A
    map that fails or is closed early shuts its pool down, and the next map starts another.
    Nested, the outermost keeps the pools."""
    global _kept
    if _kept is not None:
        yield
        return
    _kept = {}
    try:
        yield
    finally:
        pools, _kept = _kept, None
        for pool in pools.values():
            pool.shutdown(wait=True, cancel_futures=True)


def _pool_for(workers: int) -> tuple[ProcessPoolExecutor, bool]:
    """A pool of `workers` and whether `reusing_workers` keeps it after the map."""
    if _kept is not None and workers in _kept:
        return _kept[workers], True
    context = multiprocessing.get_context("forkserver")
    _start_forkserver_deaf_to_ctrl_c()
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context,
                               initializer=_leave_ctrl_c_to_the_parent)
    if _kept is None:
        return pool, False
    _kept[workers] = pool
    return pool, True


def _discard(pool: ProcessPoolExecutor, workers: int) -> None:
    if _kept is not None and _kept.get(workers) is pool:
        del _kept[workers]
    pool.shutdown(wait=True, cancel_futures=True)


def _room(busy: int, in_flight: deque[Future], workers: int) -> bool:
    """Whether to submit more: fewer than BUSY_PER_WORKER a worker unfinished (`busy`), the
    results not taken within look_ahead."""
    return busy < BUSY_PER_WORKER * workers and len(in_flight) < look_ahead(workers)


def _hand_out(pool: ProcessPoolExecutor, fn: Callable[[T], U], items: Iterator[T],
              in_flight: deque[Future[U]], workers: int) -> bool:
    """Submit items while `_room` says so; True once the items ran out."""
    busy = sum(not f.done() for f in in_flight)
    while _room(busy, in_flight, workers):
        item = next(items, _DONE)
        if item is _DONE:
            return True
        in_flight.append(pool.submit(fn, item))
        busy += 1
    return False


_DONE = object()


def _start_forkserver_deaf_to_ctrl_c() -> None:
    """Start the fork server (and so every worker, forked from it) with SIGINT blocked: a
    Ctrl-C while a new interpreter imports its site module would end it with a fatal error
    and a traceback. A Ctrl-C meanwhile waits, pending, for the parent to unblock it."""
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        forkserver.ensure_running()
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _leave_ctrl_c_to_the_parent() -> None:
    """A worker ignores SIGINT: Ctrl-C reaches the whole process group, and the parent alone
    stops the run (one line, the pool shut down); workers would print a traceback each."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
