"""Floor and wall textures on the house meshes, in world space so a tile has its real size.

Each face gets its own three vertices (so faces of a corner do not share texture coordinates)
and texture coordinates from the world point projected on the plane of the face's dominant
axis: floors and ceilings (x, z), walls along their length and height. The material is the
finish image of prompts/render/textures.yaml, recoloured to the surface's stated colour.
"""

from __future__ import annotations

import numpy as np
import trimesh
from PIL import Image

from pipeline.scene.textures import Finish, TextureCatalogue, finish_image, load_finishes, tile_size
from schemas.house import Room, Wall


def world_uv(vertices: np.ndarray, faces: np.ndarray,
             tile: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """(unmerged vertices (3 n, 3), uv (3 n, 2)): face k uses vertices 3k, 3k + 1, 3k + 2."""
    corners = vertices[faces]  # (n, 3, 3)
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    axis = np.argmax(np.abs(normal), axis=1)  # 0: faces east/west, 1: up/down, 2: north/south
    # (u, v) axes per dominant axis: x -> (z, y), y -> (x, z), z -> (x, y)
    u_axis = np.array([2, 0, 0])[axis]
    v_axis = np.array([1, 2, 1])[axis]
    u = np.take_along_axis(corners, u_axis[:, None, None].repeat(3, 1), axis=2)[..., 0]
    v = np.take_along_axis(corners, v_axis[:, None, None].repeat(3, 1), axis=2)[..., 0]
    uv = np.stack([u / tile[0], v / tile[1]], axis=-1).reshape(-1, 2)
    return corners.reshape(-1, 3), uv


def textured(mesh: trimesh.Trimesh, image: Image.Image,
             tile: tuple[float, float]) -> trimesh.Trimesh:
    vertices, uv = world_uv(np.asarray(mesh.vertices), np.asarray(mesh.faces), tile)
    faces = np.arange(len(vertices)).reshape(-1, 3)
    material = trimesh.visual.material.SimpleMaterial(image=image, diffuse=[255, 255, 255, 255])
    visual = trimesh.visual.TextureVisuals(uv=uv, material=material)
    return trimesh.Trimesh(vertices, faces, visual=visual, process=False)


def _apply(mesh: trimesh.Trimesh, finish: Finish, rgb, catalogue: TextureCatalogue):
    image = finish_image(catalogue, finish, tuple(float(c) for c in rgb))
    return textured(mesh, image, tile_size(finish, catalogue))


def textured_floor(mesh: trimesh.Trimesh, room: Room,
                   catalogue: TextureCatalogue) -> trimesh.Trimesh:
    return _apply(mesh, load_finishes().floor(room.floor_material), room.floor_rgb, catalogue)


def textured_wall(mesh: trimesh.Trimesh, wall: Wall,
                  catalogue: TextureCatalogue) -> trimesh.Trimesh:
    return _apply(mesh, load_finishes().wall(wall.material), wall.rgb, catalogue)
