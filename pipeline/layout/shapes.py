"""The rules of each mesh kind (prompts/layout/shapes.yaml), read and checked in this one place:
the material families naming draws from, which kinds keep their front clear or have a front to
face, and the height a kind hangs at on a wall."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import get_args

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from pipeline.paths import PROMPTS_DIR
from schemas.catalogue import Shape

SHAPES_FILE = PROMPTS_DIR / "layout" / "shapes.yaml"


class ShapeRule(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    families: tuple[str, ...] = Field(min_length=1)
    front: bool = False
    faced: bool = False
    hang_m: float | tuple[float, float] | None = None


class ShapesFile(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    default_hang_m: float = Field(gt=0)
    shapes: dict[str, ShapeRule]


@dataclass(frozen=True)
class ShapeRules:
    families: dict[str, tuple[str, ...]]  # kind -> material families, preferred first
    front: frozenset[str]  # kinds kept clear in front
    faced: frozenset[str]  # kinds with a front to face (front ones included)
    hang_m: dict[str, float | tuple[float, float]]  # kind -> wall centre height or range
    default_hang_m: float

    def hang_height(self, shape: str, rng: np.random.Generator) -> float:
        """Centre height (m) of the kind on a wall; a range draws from `rng`."""
        hang = self.hang_m.get(shape, self.default_hang_m)
        if isinstance(hang, tuple):
            return float(rng.uniform(*hang))
        return hang


@lru_cache(maxsize=4)
def load_shape_rules(path: Path = SHAPES_FILE) -> ShapeRules:
    try:
        raw = ShapesFile.model_validate(yaml.safe_load(path.read_text()))
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the shape rules: {exc}") from None
    except ValidationError as exc:
        err = exc.errors()[0]
        where = ".".join(str(p) for p in err["loc"])
        raise ValueError(f"{path}: {where}: {err['msg']}") from None
    known = set(get_args(Shape))
    if set(raw.shapes) != known:
        missing, unknown = sorted(known - set(raw.shapes)), sorted(set(raw.shapes) - known)
        raise ValueError(f"{path}: shapes must be the catalogue's mesh kinds exactly; "
                         f"missing {missing}, unknown {unknown}")
    return ShapeRules(
        families={k: r.families for k, r in raw.shapes.items()},
        front=frozenset(k for k, r in raw.shapes.items() if r.front),
        faced=frozenset(k for k, r in raw.shapes.items() if r.front or r.faced),
        hang_m={k: r.hang_m for k, r in raw.shapes.items() if r.hang_m is not None},
        default_hang_m=raw.default_hang_m)
