"""The `ray` execution backend: per-item work as Ray tasks, results in input order.

With `execution.ray_address`, the run joins that cluster, whose worker nodes may share no disk
with the driver: the repository's code and `prompts/` go to them as Ray's `working_dir` (the
cluster needs the same Python and packages), and the files the tasks read by path (the `files`
a stage names: the asset library, the texture catalogue) through the object store
(pipeline/ray_files.py). Items and results travel as task arguments and return values; only the
driver writes outputs. Without an address, the run starts a local Ray of `execution.workers`
CPUs, once per process, and shuts it down at exit (the same disk: nothing is shipped).

Each task returns its result pickled by the worker, exactly as the process pool does, so the
driver gets the same objects (writable arrays included) and writes the same bytes. A task whose
worker or node dies is run again elsewhere (MAX_RETRIES); a task that raises is not, and the
stage gets its own exception.
"""

from __future__ import annotations

import atexit
import logging
import os
import pickle
import socket
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from functools import partial
from itertools import chain, islice
from pathlib import Path
from typing import Any, TypeVar
from urllib.parse import urlsplit

from pipeline.config import REPO_ROOT, ExecutionParams, ParamsError
from pipeline.local_backend import resolve_workers
from pipeline.ray_files import Shipped, digest_of, materialise, pack, relocate, wanted

T = TypeVar("T")
U = TypeVar("U")

IN_FLIGHT_PER_CPU = 4
MAX_RETRIES = 3  # runs of a task whose worker process or node died, before the stage stops
CONNECT_TIMEOUT_S = 10.0  # for the head to accept a connection, before Ray is asked to join
GCS_PORT = 6379  # `ray start --head`'s default port; ray:// (Ray Client) defaults to 10001
CLIENT_PORT = 10001
# Not shipped to a cluster: outputs, caches, the venv, history and what no task imports.
UPLOAD_EXCLUDES = [".venv", "artifacts", ".cache", ".git", ".dvc", "__pycache__", "*.pyc",
                   "tests", "bench", "*.tmp"]

_started_here = False
_task: Any = None  # the remote form of _call_pickled, made once per process
_packed: dict[tuple, Shipped] = {}  # the driver's shipped files, by path and file stats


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
    if execution.ray_address:
        check_reachable(execution.ray_address)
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
        raise RayBackendError(f"{what}: {' '.join(str(exc).split())}") from None
    return ray


def check_reachable(address: str) -> None:
    """One line, at once, when nothing listens at the head's address (Ray itself retries for
    minutes and logs from C++ meanwhile). `auto` is left to Ray; an address without a port
    means Ray's default one."""
    if address == "auto":
        return
    parts = urlsplit(address if "://" in address else f"//{address}")
    default = CLIENT_PORT if parts.scheme == "ray" else GCS_PORT
    try:
        host, port = parts.hostname, parts.port or default
    except ValueError:
        host, port = None, None
    if not host:
        raise RayBackendError("execution.ray_address: expected host:port, ray://host:port or "
                              "auto")
    try:
        socket.create_connection((host, port), timeout=CONNECT_TIMEOUT_S).close()
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise RayBackendError(f"execution.ray_address: no Ray head answers at {host}:{port} "
                              f"({reason}); start one with `ray start --head` or fix the "
                              "address") from None


def shutdown() -> None:
    """Stop the local Ray this process started (a cluster joined by address is left running)."""
    global _started_here
    if _started_here:
        _ray().shutdown()
        _started_here = False


def _call_pickled(fn: Callable[[T], U], shipped: list[Shipped], item: T) -> bytes:
    if shipped:  # this node's copies stand in for the driver's paths, in fn and in the item
        import ray

        where = {s.path: materialise(s, ray.get) for s in shipped}
        fn, item = relocate(fn, where), relocate(item, where)
    return pickle.dumps(fn(item), protocol=pickle.HIGHEST_PROTOCOL)


def ship(ray: Any, paths: Sequence[str]) -> list[Shipped]:
    """The driver's files at `paths`, in the object store (packed once per process while they
    stay the same)."""
    shipped = []
    for path in paths:
        key = (path, _stats(Path(path)))
        if key not in _packed:
            if not os.path.exists(path):
                _packed[key] = Shipped(path, "", None)
            else:
                data = pack(Path(path))
                _packed[key] = Shipped(path, digest_of(data), ray.put(data),
                                       os.path.isfile(path))
        shipped.append(_packed[key])
    return shipped


def _stats(path: Path) -> tuple:
    if not path.exists():
        return ()
    files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
    return tuple((str(f), f.stat().st_size, f.stat().st_mtime_ns) for f in files)


def require_importable(fn: Callable) -> None:
    """Per-item work defined in `__main__` (a stage module under `python -m`) would reach a
    worker by value and its results would not unpickle: refused with the name of the fix."""
    func = fn
    while isinstance(func, partial):
        func = func.func
    if getattr(func, "__module__", None) == "__main__":
        raise RayBackendError(f"execution.backend ray: {getattr(func, '__qualname__', func)} "
                              "is defined in __main__; per-item work and its result types must "
                              "live in an importable module (pipeline/...)")


def map_ordered_ray(fn: Callable[[T], U], items: Iterable[T], execution: ExecutionParams,
                    files: Sequence[str | os.PathLike | None] = ()) -> Iterator[U]:
    """fn over items as Ray tasks, at most IN_FLIGHT_PER_CPU per cluster CPU in flight (items
    are read from their iterator only as tasks are submitted), results yielded in input order.
    `files`: paths fn's arguments name that its tasks read, shipped to a joined cluster.
    A task's exception is raised here as the original exception type. No items: Ray is not
    started."""
    items = iter(items)
    first = next(items, _DONE)
    if first is _DONE:
        return
    require_importable(fn)
    ray = ensure_ray(execution)
    global _task
    if _task is None:
        _task = ray.remote(max_retries=MAX_RETRIES, retry_exceptions=False)(_call_pickled)
    task = _task
    fn_ref = ray.put(fn)  # shipped once, not with every task
    shipped = ship(ray, wanted(files)) if execution.ray_address else []
    limit = max(1, int(ray.cluster_resources().get("CPU", 1))) * IN_FLIGHT_PER_CPU
    in_flight: deque = deque()
    try:
        for item in islice(chain([first], items), limit):
            in_flight.append(task.remote(fn_ref, shipped, item))
        while in_flight:
            ref = in_flight.popleft()
            nxt = next(items, _DONE)
            if nxt is not _DONE:
                in_flight.append(task.remote(fn_ref, shipped, nxt))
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
    except ray.exceptions.RayError as exc:  # lost beyond its retries: a node, a worker, an object
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        raise RayBackendError(f"execution.backend ray: a task failed in Ray, not in its own "
                              f"code, after up to {MAX_RETRIES} retries ({type(exc).__name__}: "
                              f"{first})") from None


_DONE = object()
