"""The planner's bounds and vocabularies (prompts/layout/planner/bounds.yaml), and how a
model-named object finds its catalogue counterpart and its procedural shape."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import yaml

from pipeline.paths import PROMPTS_DIR
from schemas.catalogue import CatalogueObject, SceneCatalogue

PLANNER_DIR = PROMPTS_DIR / "layout" / "planner"
BOUNDS_FILE = PLANNER_DIR / "bounds.yaml"


@dataclass(frozen=True)
class Bounds:
    min_side_cm: float
    max_side_cm: float
    catalogue_factor: float
    max_count: int
    max_objects_per_room: int
    max_name_chars: int
    shapes: dict[str, str]
    default_shape: str
    wall_materials: tuple[str, ...]
    where: dict[str, str]
    relations: dict[str, str]
    max_windows_per_room: int


@cache
def load_bounds(path: Path = BOUNDS_FILE) -> Bounds:
    try:
        d = yaml.safe_load(path.read_text())
        return Bounds(
            min_side_cm=float(d["min_side_cm"]), max_side_cm=float(d["max_side_cm"]),
            catalogue_factor=float(d["catalogue_factor"]), max_count=int(d["max_count"]),
            max_objects_per_room=int(d["max_objects_per_room"]),
            max_name_chars=int(d["max_name_chars"]),
            shapes={str(k): str(v) for k, v in d["shapes"].items()},
            default_shape=str(d["default_shape"]),
            wall_materials=tuple(str(m) for m in d["wall_materials"]),
            where={str(k): str(v) for k, v in d["where"].items()},
            relations={str(k): str(v) for k, v in d["relations"].items()},
            max_windows_per_room=int(d["max_windows_per_room"]),
        )
    except (OSError, yaml.YAMLError, KeyError, TypeError, AttributeError, ValueError) as exc:
        raise ValueError(f"{path}: cannot read the planner's bounds: {exc}") from None


def words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9]+", text.lower())


def shape_of(name: str, bounds: Bounds) -> str:
    """The shape kind of the last word of the name that names one ("table lamp": lamp)."""
    kinds = [bounds.shapes[w] for w in words(name) if w in bounds.shapes]
    return kinds[-1] if kinds else bounds.default_shape


def catalogue_entry(name: str, scene: SceneCatalogue) -> CatalogueObject | None:
    """The scene's catalogue object whose type ends the name, word for word ("oak dining
    table" -> "dining table", else "table"), the longest such type; None when none does."""
    have = words(name)
    best: CatalogueObject | None = None
    for entry in scene.objects:
        t = words(entry.type)
        if t and have[-len(t):] == t and (best is None or len(t) > len(words(best.type))):
            best = entry
    return best
