"""The geometry of a house's walls and floors (the one definition of it).

Wall geometry (the one definition; pipeline/scene/house.py builds every mesh through here): a
wall is a slab `height_m` tall along its line from `start` to `end`. An exterior wall is
`thickness_m` thick, centred on the line and stretched by half the thickness at both ends so
corners close. A wall shared by two rooms is two half-slabs, one per room, each `thickness_m / 2`
thick on its own room's side, so each room's side shows its own colour. Door and window openings
are cut out of the slab with manifold3d booleans. Floors are slabs `FLOOR_THICKNESS_M` thick with
their top at y = 0.
"""

from __future__ import annotations

import manifold3d
import numpy as np
import trimesh

from pipeline.geometry import room_polygon
from schemas.house import RGB, Room, Wall

FLOOR_THICKNESS_M = 0.05
CUT_SLACK_M = 0.01  # openings are cut a little past the slab so no sliver faces remain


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
