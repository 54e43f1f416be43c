"""The `local` execution backend: per-item work in this process (one worker) or in a process
pool, results in input order. Items are read from their iterator as work is handed out, at most
`look_ahead(workers)` ahead of the results taken, so a stream of any length is held a few items
at a time."""

from __future__ import annotations

import multiprocessing
import os
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future, ProcessPoolExecutor
from itertools import chain, islice
from typing import TypeVar

from pipeline.config import ExecutionParams

T = TypeVar("T")
U = TypeVar("U")

IN_FLIGHT_PER_WORKER = 4


def resolve_workers(workers: int) -> int:
    return workers if workers > 0 else (os.cpu_count() or 1)


def look_ahead(workers: int) -> int:
    """Items in flight at most: submitted or running, their results not yet taken."""
    return workers * IN_FLIGHT_PER_WORKER


def map_ordered_local(fn: Callable[[T], U], items: Iterable[T], execution: ExecutionParams
                      ) -> Iterator[U]:
    workers = resolve_workers(execution.workers)
    items = iter(items)
    if workers == 1:
        return map(fn, items)
    head = list(islice(items, 2))
    if len(head) < 2:  # nothing to share: no pool to start
        return map(fn, head)
    return _pool_map(fn, chain(head, items), workers)


def _pool_map(fn: Callable[[T], U], items: Iterator[T], workers: int) -> Iterator[U]:
    context = multiprocessing.get_context("forkserver")
    in_flight: deque[Future[U]] = deque()
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context)
    try:
        for item in islice(items, look_ahead(workers)):
            in_flight.append(pool.submit(fn, item))
        while in_flight:
            result = in_flight.popleft().result()  # a task's error: its own exception here
            nxt = next(items, _DONE)
            if nxt is not _DONE:
                in_flight.append(pool.submit(fn, nxt))
            yield result
    finally:  # done, failed or closed early: what was not started is dropped, not run
        pool.shutdown(wait=True, cancel_futures=True)


_DONE = object()
