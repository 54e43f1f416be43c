"""Rooms, walls and their geometry.

Wall geometry (the one definition; pipeline/layout/scene.py builds every mesh through here): a
wall is a slab `height_m` tall along its line from `start` to `end`. An exterior wall is
`thickness_m` thick, centred on the line and stretched by half the thickness at both ends so
corners close. A wall shared by two rooms is two half-slabs, one per room, each `thickness_m / 2`
thick on its own room's side, so each room's side shows its own colour. Door and window openings
are cut out of the slab with manifold3d booleans. Floors are slabs `FLOOR_THICKNESS_M` thick with
their top at y = 0.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import manifold3d
import numpy as np
import trimesh
import yaml

from pipeline.config import LayoutParams
from pipeline.geometry import room_polygon
from pipeline.layout.floorplan import FloorPlan, Segment
from pipeline.layout.knobs import LayoutKnobs
from pipeline.layout.openings import Openings
from pipeline.paths import PROMPTS_DIR
from schemas.house import RGB, Point, Room, Wall

FINISHES_FILE = PROMPTS_DIR / "layout" / "finishes.yaml"
FLOOR_THICKNESS_M = 0.05
CUT_SLACK_M = 0.01  # openings are cut a little past the slab so no sliver faces remain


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


# --- geometry --------------------------------------------------------------------------------


def wall_length(wall: Wall) -> float:
    return float(np.hypot(wall.end.x - wall.start.x, wall.end.z - wall.start.z))


def wall_frame(wall: Wall) -> np.ndarray:
    """4x4 transform from the wall's local frame (x along the wall, y up, z toward its room)
    to the world."""
    d = np.array([wall.end.x - wall.start.x, wall.end.z - wall.start.z])
    d = d / np.linalg.norm(d)
    n = np.array([-d[1], d[0]])  # the room is on the left of the wall's direction
    frame = np.eye(4)
    frame[:3, 0] = [d[0], 0.0, d[1]]
    frame[:3, 1] = [0.0, 1.0, 0.0]
    frame[:3, 2] = [n[0], 0.0, n[1]]
    frame[:3, 3] = [wall.start.x, 0.0, wall.start.z]
    return frame


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float]) -> manifold3d.Manifold:
    size = tuple(float(h - lo_) for lo_, h in zip(lo, hi, strict=True))
    return manifold3d.Manifold.cube(size).translate(tuple(float(v) for v in lo))


def wall_solid(wall: Wall) -> manifold3d.Manifold:
    """The wall slab minus its openings, in the wall's local frame."""
    length, t = wall_length(wall), wall.thickness_m
    if wall.exterior:
        solid = _box((-t / 2, 0.0, -t / 2), (length + t / 2, wall.height_m, t / 2))
    else:
        solid = _box((0.0, 0.0, 0.0), (length, wall.height_m, t / 2))
    for hole in wall.openings:
        bottom = hole.bottom_m - CUT_SLACK_M if hole.bottom_m <= 0 else hole.bottom_m
        solid = solid - _box(
            (hole.offset_m, bottom, -t), (hole.offset_m + hole.width_m, hole.top_m, t)
        )
    return solid


def _to_trimesh(solid: manifold3d.Manifold) -> trimesh.Trimesh:
    mesh = solid.to_mesh()
    verts = np.asarray(mesh.vert_properties)[:, :3].astype(np.float64)
    return trimesh.Trimesh(verts, np.asarray(mesh.tri_verts), process=False)


def _paint(mesh: trimesh.Trimesh, rgb: RGB) -> trimesh.Trimesh:
    color = np.array([*(int(round(c * 255)) for c in rgb), 255], dtype=np.uint8)
    mesh.visual = trimesh.visual.ColorVisuals(
        mesh, face_colors=np.tile(color, (len(mesh.faces), 1))
    )
    return mesh


def wall_mesh(wall: Wall) -> trimesh.Trimesh:
    """The wall with its holes, in world coordinates, coloured."""
    mesh = _to_trimesh(wall_solid(wall))
    mesh.apply_transform(wall_frame(wall))
    return _paint(mesh, wall.rgb)


def floor_mesh(room: Room) -> trimesh.Trimesh:
    polygon = room_polygon(room)
    mesh = trimesh.creation.extrude_polygon(polygon, FLOOR_THICKNESS_M)
    # extrude_polygon builds (x, z_floor, up); map to the world's (x, y up, z)
    to_world = np.array(
        [[1, 0, 0, 0], [0, 0, 1, -FLOOR_THICKNESS_M], [0, 1, 0, 0], [0, 0, 0, 1]], dtype=float
    )
    mesh.apply_transform(to_world)
    return _paint(mesh, room.floor_rgb)
