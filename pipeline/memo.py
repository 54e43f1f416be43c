"""A per-process memo with a bound: values built once per key and kept for the process (library
models' derived meshes, colours and textures, which stand in many houses), emptied whole when it
reaches its limit, so a long run's memory stays bounded whatever it meets."""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Generic, TypeVar

K = TypeVar("K", bound=Hashable)
V = TypeVar("V")


class BoundedMemo(Generic[K, V]):
    def __init__(self, limit: int) -> None:
        self.limit = limit
        self._values: dict[K, V] = {}

    def get(self, key: K, build: Callable[[], V]) -> V:
        """The value for `key`, built by `build()` the first time it is asked for."""
        if key in self._values:
            return self._values[key]
        if len(self._values) >= self.limit:
            self._values.clear()
        value = self._values[key] = build()
        return value

    def __len__(self) -> int:
        return len(self._values)
