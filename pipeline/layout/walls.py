"""Rooms and walls of a house from its floor plan: finishes, colours and openings. Their
geometry (the slabs, holes and floors every mesh is built from) is pipeline/scene/walls.py."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from pipeline.config import LayoutParams
from pipeline.layout.floorplan import FloorPlan, Segment
from pipeline.layout.knobs import LayoutKnobs
from pipeline.layout.openings import Openings
from pipeline.paths import PROMPTS_DIR
from schemas.house import RGB, Point, Room, Wall

FINISHES_FILE = PROMPTS_DIR / "layout" / "finishes.yaml"


@dataclass(frozen=True)
class Finishes:
    floor_materials: frozenset[str]
    default_floors: tuple[str, ...]
    room_floors: dict[str, tuple[str, ...]]
    neutral_walls: tuple[str, ...]
    described_wall_share: float
    wall_finish: str


@lru_cache(maxsize=4)
def load_finishes(path: Path = FINISHES_FILE) -> Finishes:
    try:
        data = yaml.safe_load(path.read_text())
        return Finishes(
            floor_materials=frozenset(data["floor_materials"]),
            default_floors=tuple(data["default_floors"]),
            room_floors={k: tuple(v) for k, v in data["room_floors"].items()},
            neutral_walls=tuple(data["neutral_walls"]),
            described_wall_share=float(data["described_wall_share"]),
            wall_finish=str(data["wall_finish"]),
        )
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the finishes: {exc}") from None
    except KeyError as exc:
        raise ValueError(f"{path}: missing key {exc.args[0]!r}") from None


def _pick(names: list[str] | tuple[str, ...], rng: np.random.Generator) -> str:
    return names[int(rng.integers(len(names)))]


def _rgb(rgb: tuple[float, float, float]) -> RGB:
    return (round(float(rgb[0]), 4), round(float(rgb[1]), 4), round(float(rgb[2]), 4))


def make_rooms(
    plan: FloorPlan, knobs: LayoutKnobs, modifiers, rng: np.random.Generator
) -> list[Room]:
    """Room records with floor and wall finishes from the description (its materials, colours
    and style), the room type, or neutral defaults. `modifiers` is the catalogue's pools."""
    fin = load_finishes()
    style = modifiers.styles.get(knobs.style) if knobs.style else None
    style_materials = list(style.materials) if style else []
    style_colors = list(style.colors) if style else []
    floors = [m for m in [*knobs.materials, *style_materials] if m in fin.floor_materials]
    colors = list(knobs.colors) or style_colors
    rooms = []
    finish = knobs.wall_finish or fin.wall_finish
    for room in plan.rooms:
        by_type = _room_floor(room.room_type, fin)
        floor = _pick(by_type or floors or list(fin.default_floors), rng)
        if knobs.floor is not None:  # the description's flooring covers every room
            floor = knobs.floor
        use_described = colors and rng.random() < fin.described_wall_share
        color = _pick(colors if use_described else list(fin.neutral_walls), rng)
        rooms.append(
            Room(
                id=room.id,
                room_type=room.room_type,
                floor_polygon=[Point(x=x, z=z) for x, z in room.polygon_m()],
                floor_material=floor,
                floor_rgb=_rgb(modifiers.rgb_of(floor)),
                wall_material=f"{color} {finish}",
                wall_rgb=_rgb(modifiers.rgb_of(color)),
            )
        )
    return rooms


def _room_floor(room_type: str, fin: Finishes) -> list[str]:
    words = set(re.findall(r"[a-z]+", room_type.lower()))
    for key in sorted(fin.room_floors):
        if key in words:
            return list(fin.room_floors[key])
    return []


def make_walls(
    segs: list[Segment], rooms: list[Room], openings: Openings, params: LayoutParams
) -> list[Wall]:
    by_id = {r.id: r for r in rooms}
    walls = []
    for seg in segs:
        room = by_id[seg.room_id]
        holes = sorted(openings.by_wall.get(seg.id, []), key=lambda o: (o.offset_m, o.id))
        walls.append(
            Wall(
                id=seg.id,
                room_id=seg.room_id,
                start=Point(x=seg.start_m[0], z=seg.start_m[1]),
                end=Point(x=seg.end_m[0], z=seg.end_m[1]),
                height_m=params.wall_height_m,
                thickness_m=params.wall_thickness_m,
                exterior=seg.neighbor is None,
                neighbor_room_id=seg.neighbor,
                material=room.wall_material,
                rgb=room.wall_rgb,
                openings=holes,
            )
        )
    return walls
