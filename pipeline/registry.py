"""The names of the pluggable parts (eval agents, language-model backends, renderers,
execution backends) and the registries their implementations join.

The names live here, below everything, so that pipeline/config.py derives its `Literal`s from
them without importing an implementation; the implementations register under those names in
their own modules (pipeline/evaluate/agents.py, pipeline/describe/backend.py; pipeline/execution.py
keys its BACKENDS by them), and a registration under a name not listed here is refused at
import. tests/runtime/test_registry.py holds every name registered.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Generic, TypeVar

T = TypeVar("T")

AGENT_NAMES = ("oracle", "random", "forward", "openai")  # `eval.agents`, `divscene eval`
LLM_BACKEND_NAMES = ("offline", "openai")  # `describe.llm.backend`, `layout.llm`, `eval.llm`
EXECUTION_BACKEND_NAMES = ("local", "ray")  # `execution.backend` (pipeline/execution.py)


@dataclass(frozen=True)
class Renderer:
    """How a `sim.renderer` draws: pybullet (needs its scene) or the project's rasteriser."""

    name: str
    pybullet: bool  # drawn by pybullet's getCameraImage (the world builds its pybullet scene)
    textures: bool  # can draw the floor and wall textures (`sim.shading: textured`)
    hardware: bool = False  # pybullet's EGL plugin when it loads, else TinyRenderer


RENDERERS: dict[str, Renderer] = {
    "tiny": Renderer("tiny", pybullet=True, textures=False),
    "egl": Renderer("egl", pybullet=True, textures=False, hardware=True),
    "raster": Renderer("raster", pybullet=False, textures=True),  # pipeline/sim/raster/
}
RENDERER_NAMES = tuple(RENDERERS)


class Registry(Generic[T]):
    """Implementations of one kind under the names fixed for it; `get` of another name raises
    ValueError naming the choices."""

    def __init__(self, kind: str, names: tuple[str, ...]) -> None:
        self.kind = kind
        self.names = names
        self._entries: dict[str, T] = {}

    def register(self, name: str) -> Callable[[T], T]:
        if name not in self.names:
            raise ValueError(f"{self.kind} {name!r} is not one of pipeline/registry.py's "
                             f"names ({', '.join(self.names)})")

        def add(entry: T) -> T:
            self._entries[name] = entry
            return entry

        return add

    def get(self, name: str) -> T:
        if name not in self._entries:
            raise ValueError(f"unknown {self.kind} {name!r}; choose one of "
                             f"{', '.join(self.names)}")
        return self._entries[name]

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(n for n in self.names if n in self._entries)


def renderer(name: str) -> Renderer:
    """The renderer `sim.renderer` names (params validation allows no other)."""
    return RENDERERS[name]
