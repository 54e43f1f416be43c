"""The `local` execution backend: per-item work in this process (one worker) or in a process
pool, results in input order."""

from __future__ import annotations

import multiprocessing
import os
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ProcessPoolExecutor
from typing import TypeVar

from pipeline.config import ExecutionParams

T = TypeVar("T")
U = TypeVar("U")

IN_FLIGHT_PER_WORKER = 4


def resolve_workers(workers: int) -> int:
    return workers if workers > 0 else (os.cpu_count() or 1)


def map_ordered_local(fn: Callable[[T], U], items: list[T], execution: ExecutionParams
                      ) -> Iterator[U]:
    workers = min(resolve_workers(execution.workers), max(1, len(items)))
    if workers == 1:
        return map(fn, items)
    return _pool_map(fn, items, workers)


def _pool_map(fn: Callable[[T], U], items: list[T], workers: int) -> Iterator[U]:
    context = multiprocessing.get_context("forkserver")
    in_flight: deque[Future[U]] = deque()
    pending = iter(items)
    with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        for item in pending:
            in_flight.append(pool.submit(fn, item))
            if len(in_flight) >= workers * IN_FLIGHT_PER_WORKER:
                break
        while in_flight:
            result = in_flight.popleft().result()
            nxt = next(pending, _DONE)
            if nxt is not _DONE:
                in_flight.append(pool.submit(fn, nxt))
            yield result


_DONE = object()
