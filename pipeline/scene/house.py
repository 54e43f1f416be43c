"""A house's geometry as coloured meshes: the single source every consumer (the simulator's
collision world, the renderer, the GLB export) builds from."""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import trimesh

from pipeline.scene.library import (
    door_frame_mesh,
    library_root,
    open_library,
    opening_mesh,
)
from pipeline.scene.meshes import LOOK_KEY, object_mesh
from pipeline.scene.surfaces import textured_floor, textured_wall
from pipeline.scene.textures import TextureCatalogue
from pipeline.scene.walls import floor_mesh, wall_mesh
from schemas.house import Door, House, HouseObject


@dataclass(frozen=True)
class SceneMesh:
    kind: Literal["floor", "wall", "object"]
    id: str  # the room id (floor), wall id or object id
    mesh: trimesh.Trimesh  # world frame (x east, y up, z north, metres), face or vertex colours


def object_pose(obj: HouseObject) -> np.ndarray:
    """4x4 transform from the object's own frame (centred, front toward +z) to the world: yaw
    turns clockwise seen from above, so 90 degrees takes +z (north) to +x (east)."""
    pose = trimesh.transformations.rotation_matrix(np.radians(obj.yaw_deg), [0.0, 1.0, 0.0])
    pose[:3, 3] = [obj.position.x, obj.position.y, obj.position.z]
    return pose


def house_meshes(house: House, assets_dir: str | None = None,
                 textures: TextureCatalogue | None = None) -> list[SceneMesh]:
    """Floors, walls (with their door and window holes) and objects, in that order.
    `assets_dir`: the asset library objects with an `asset_id` are drawn from (none given: a
    house that has such objects is refused with one line). With a texture catalogue
    (sim.textures_dir) floors and walls carry their finishes' textures
    (pipeline/scene/surfaces.py), else their flat colours."""
    floors = [(room, floor_mesh(room)) for room in house.rooms]
    walls = [(wall, wall_mesh(wall)) for wall in house.walls]
    if textures is not None:
        floors = [(room, textured_floor(mesh, room, textures)) for room, mesh in floors]
        walls = [(wall, textured_wall(mesh, wall, textures)) for wall, mesh in walls]
    out = [SceneMesh("floor", room.id, mesh) for room, mesh in floors]
    out += [SceneMesh("wall", wall.id, mesh) for wall, mesh in walls]
    out += opening_meshes(house, assets_dir)
    out += [SceneMesh("object", o.id, object_mesh(o, assets_dir)) for o in house.objects]
    return out


def opening_meshes(house: House, assets_dir: str | None = None) -> list[SceneMesh]:
    """The library door frames and windows of the openings that have one (`asset_id`), as
    structure meshes named "<wall id>/<door or window id>": a frame around its door's hole
    (its passage is the hole), a window inside its hole."""
    wanted = [o for o in (*house.doors, *house.windows) if o.asset_id]
    if not wanted:
        return []
    root = library_root(f"house {house.house_id}", wanted[0].asset_id, assets_dir)
    library = open_library(root)
    if library is None:
        raise FileNotFoundError(f"house {house.house_id}: openings drawn with library models, "
                                f"but {root} has no asset index (run the assets stage)")
    walls = {w.id: w for w in house.walls}
    out = []
    for o in wanted:
        wall = walls[o.wall0 if isinstance(o, Door) else o.wall_id]
        along = (wall.end.x - wall.start.x, wall.end.z - wall.start.z)
        norm = math.hypot(*along)
        direction = (along[0] / norm, along[1] / norm)
        if isinstance(o, Door):
            passage = library.passage(o.asset_id)
            if passage is None:
                raise ValueError(f"house {house.house_id}: {o.id}'s model {o.asset_id} is not "
                                 "a door frame (no clear passage)")
            mesh = door_frame_mesh(library.load(o.asset_id), passage, o.width_m, o.height_m,
                                   wall.thickness_m, (o.position.x, 0.0, o.position.z),
                                   direction)
        else:
            mesh = opening_mesh(library.load(o.asset_id), o.width_m, o.top_m - o.sill_m,
                                wall.thickness_m, (o.position.x, o.sill_m, o.position.z),
                                direction)
        out.append(SceneMesh("wall", f"{wall.id}/{o.id}", mesh))
    return out


# The house frame (x east, y up, z north) is left-handed, as AI2-THOR's Unity frame is; glTF is
# right-handed, so the export negates z (as Unity's glTF exporters do) and viewers show the house
# as the top-down map does, not mirrored.
GLTF_FROM_HOUSE = np.diag([1.0, 1.0, -1.0, 1.0])


def house_scene(house: House, assets_dir: str | None = None) -> trimesh.Scene:
    """The house in glTF's frame (z negated), one node per floor, wall and object."""
    scene = trimesh.Scene()
    for item in house_meshes(house, assets_dir):
        mesh = item.mesh.copy()
        mesh.metadata.pop(LOOK_KEY, None)  # the renderers' cache key holds a local path
        mesh.apply_transform(GLTF_FROM_HOUSE)
        scene.add_geometry(mesh, node_name=f"{item.kind}:{item.id}", geom_name=item.id)
    return scene


def house_glb(house: House, assets_dir: str | None = None) -> bytes:
    """The whole house as a binary glTF that any viewer opens."""
    buffer = io.BytesIO()
    house_scene(house, assets_dir).export(buffer, file_type="glb")
    return buffer.getvalue()
