"""The `ray` execution backend: per-item work as Ray tasks, results in input order.

With `execution.ray_address`, the run joins that cluster and ships the repository's code to it
(Ray's `working_dir`; the cluster needs the same Python and packages). Without it, the run
starts a local Ray of `execution.workers` CPUs, once per process, and shuts it down at exit.

Each task returns its result pickled by the worker, exactly as the process pool does, so the
driver gets the same objects (writable arrays included) and writes the same bytes.
"""

from __future__ import annotations

import atexit
import logging
import pickle
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from itertools import chain, islice
from typing import Any, TypeVar

from pipeline.config import REPO_ROOT, ExecutionParams, ParamsError
from pipeline.local_backend import resolve_workers

T = TypeVar("T")
U = TypeVar("U")

IN_FLIGHT_PER_CPU = 4
# Not shipped to a cluster: outputs, caches, the venv, history and what no task imports.
UPLOAD_EXCLUDES = [".venv", "artifacts", ".cache", ".git", ".dvc", "__pycache__", "*.pyc",
                   "tests", "bench", "*.tmp"]

_started_here = False
_task: Any = None  # the remote form of _call_pickled, made once per process


class RayBackendError(ParamsError):
    """execution.backend is ray, but Ray is missing or the cluster cannot be reached (a params
    error, so a stage reports it as one line)."""


def _ray() -> Any:
    try:
        import ray
    except ImportError:
        raise RayBackendError("execution.backend is ray but the ray package is not installed "
                              "(pip install ray)") from None
    return ray


def ensure_ray(execution: ExecutionParams) -> Any:
    """The ray module, connected: to `execution.ray_address`, or to a local Ray started now."""
    ray = _ray()
    if ray.is_initialized():
        return ray
    global _started_here
    quiet = {"include_dashboard": False, "log_to_driver": False, "logging_level": logging.ERROR}
    try:
        if execution.ray_address:
            runtime_env = {"working_dir": str(REPO_ROOT), "excludes": UPLOAD_EXCLUDES}
            ray.init(address=execution.ray_address, runtime_env=runtime_env, **quiet)
        else:
            # "local": a new instance even when RAY_ADDRESS or a `ray start` cluster exists.
            ray.init(address="local", num_cpus=resolve_workers(execution.workers), **quiet)
            _started_here = True
            atexit.register(shutdown)
    except (ConnectionError, RuntimeError, ValueError) as exc:
        what = (f"execution.ray_address: cannot join the Ray cluster at {execution.ray_address}"
                if execution.ray_address else "execution.backend: cannot start a local Ray")
        raise RayBackendError(f"{what}: {exc}") from None
    return ray


def shutdown() -> None:
    """Stop the local Ray this process started (a cluster joined by address is left running)."""
    global _started_here
    if _started_here:
        _ray().shutdown()
        _started_here = False


def _call_pickled(fn: Callable[[T], U], item: T) -> bytes:
    return pickle.dumps(fn(item), protocol=pickle.HIGHEST_PROTOCOL)


def map_ordered_ray(fn: Callable[[T], U], items: Iterable[T], execution: ExecutionParams
                    ) -> Iterator[U]:
    """fn over items as Ray tasks, at most IN_FLIGHT_PER_CPU per cluster CPU in flight (items
    are read from their iterator only as tasks are submitted), results yielded in input order.
    A task's exception is raised here as the original exception type. No items: Ray is not
    started."""
    items = iter(items)
    first = next(items, _DONE)
    if first is _DONE:
        return
    ray = ensure_ray(execution)
    global _task
    if _task is None:
        _task = ray.remote(_call_pickled)
    task = _task
    fn_ref = ray.put(fn)  # shipped once, not with every task
    limit = max(1, int(ray.cluster_resources().get("CPU", 1))) * IN_FLIGHT_PER_CPU
    in_flight: deque = deque()
    try:
        for item in islice(chain([first], items), limit):
            in_flight.append(task.remote(fn_ref, item))
        while in_flight:
            ref = in_flight.popleft()
            nxt = next(items, _DONE)
            if nxt is not _DONE:
                in_flight.append(task.remote(fn_ref, nxt))
            yield pickle.loads(_get(ray, ref))
    finally:
        for ref in in_flight:  # the consumer stopped early or failed: drop what is left
            ray.cancel(ref, force=True)


def _get(ray: Any, ref: Any) -> bytes:
    try:
        return ray.get(ref)
    except ray.exceptions.RayTaskError as exc:
        cause = exc.cause
        if isinstance(cause, BaseException):
            raise cause from exc  # the stage sees its own error; the chain keeps the remote trace
        raise


_DONE = object()
