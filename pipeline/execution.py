"""Run per-item work on the backend `execution.backend` names; results come back in input order,
so outputs do not depend on the number of workers or the backend.

Items stream: a backend reads its iterator only as it hands out work, a bounded number of items
ahead of the results taken (a few per worker), so a stage passes a generator over a file of any
size and never chunks by hand."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator, Sequence, Sized
from typing import TypeVar

from pipeline.config import ExecutionParams
from pipeline.local_backend import map_ordered_local
from pipeline.local_backend import reusing_workers as reusing_workers  # for the stages
from pipeline.progress import track
from pipeline.ray_backend import map_ordered_ray

T = TypeVar("T")
U = TypeVar("U")

Files = Sequence[str | os.PathLike | None]
Backend = Callable[[Callable[[T], U], Iterable[T], ExecutionParams, Files], Iterator[U]]
# Every backend: fn over an iterable of items, read lazily with bounded look-ahead, yielding
# results in input order; `files` are the paths fn's arguments name that it reads (a backend
# whose workers share no disk with this process carries them there).
BACKENDS: dict[str, Backend] = {"local": map_ordered_local, "ray": map_ordered_ray}
# `reusing_workers()`: the local backend's maps inside it share one pool (the Ray backend
# is not affected)


def map_ordered(
    fn: Callable[[T], U],
    items: Iterable[T],
    execution: ExecutionParams | None = None,
    description: str = "items",
    total: int | None = None,
    files: Files = (),
) -> Iterator[U]:
    """fn over items, in order, with a progress bar (of `total` items, when given or when items
    has a length). fn must be a picklable top-level callable (a function or functools.partial
    of one, defined in an importable module, not a stage run as `__main__`) when more than one
    worker is used. `files`: the folders and files fn reads by the paths its arguments hold
    (the asset library, the textures), which a Ray cluster's workers get a copy of."""
    execution = execution or ExecutionParams()
    if total is None and isinstance(items, Sized):
        total = len(items)
    backend = BACKENDS[execution.backend]
    yield from track(backend(fn, items, execution, files), description, total)
