"""A house's triangles for the raster renderer, collected once per house: the faces of the
World's bodies in pybullet's frame, shaded, never-facing ones dropped, coplanar faces on one
exact plane, and what the textured shading needs per face."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from pipeline.memo import BoundedMemo
from pipeline.scene.textures import Outside, TextureCatalogue, finish_image, tile_size
from pipeline.sim.scene_kernels import (
    chunk_radii,
    first_of_plane,
    flat_colours,
    gather_faces,
    surface_faces,
)
from pipeline.sim.shading import Atlas, OutsideLook, Pyramid, SunLight, pyramid_of, uv_maps
from pipeline.sim.world import KIND_ORDER, LOOK_KEY, SceneMeshLike, World, WorldError, face_order

BACKGROUND_RGB = (255, 255, 255)
# TinyRenderer's value when a model has no specular map (scene_kernels.flat_colours squares)
SPECULAR_EXPONENT = 2.0
UNTEXTURED_DENSITY = 1e6  # texels per metre given to faces without a texture


@dataclass(frozen=True)
class Lighting:
    direction: tuple[float, float, float]  # towards the light, pybullet frame
    ambient: float
    diffuse: float
    specular: float


@dataclass(frozen=True)
class TexturedLook:
    """How `sim.shading: textured` draws: the light, the outside, the floors' catalogue."""

    sun: SunLight
    outside: Outside | None
    catalogue: TextureCatalogue | None


@dataclass(frozen=True)
class SceneTriangles:
    """A house's triangles in pybullet's frame, grouped by body (contiguous runs)."""

    corners: np.ndarray  # (n, 3, 3) float64
    normals: np.ndarray  # (n, 3) unit face normals
    offsets: np.ndarray  # (n,) plane offsets: a point q is on the face's plane when n.q = offset
    rgb: np.ndarray  # (n + 1, 3) uint8 shaded colour per face; the last row is the background
    body: np.ndarray  # (n + 1,) int32 body id per face; the last entry is -1 (background)
    chunk_start: np.ndarray  # (k,) first triangle of each body's run
    chunk_size: np.ndarray  # (k,)
    chunk_centre: np.ndarray  # (k, 3) bounding-sphere centres
    chunk_radius: np.ndarray  # (k,)
    surfaces: Surfaces | None = None  # textured shading only

    @property
    def n(self) -> int:
        return len(self.corners)


def shade(rgba: np.ndarray, normals: np.ndarray, lighting: Lighting) -> np.ndarray:
    """TinyRenderer's colour of flat faces: (n, 3) uint8 from (n, 4) rgba in [0, 1]. Compiled
    (scene_kernels.flat_colours); `shade_reference` (pipeline/reference/raster.py) is
    the numpy."""
    light = np.asarray(lighting.direction, dtype=np.float64)
    light = light / np.linalg.norm(light)
    out = np.empty((len(rgba), 3), dtype=np.uint8)
    flat_colours(np.ascontiguousarray(rgba, dtype=np.float64),
                 np.ascontiguousarray(normals, dtype=np.float64), light,
                 float(lighting.ambient), float(lighting.diffuse), float(lighting.specular), out)
    return out


def _ordered_bodies(world: World,
                    meshes: Sequence[SceneMeshLike]) -> list[tuple[int, SceneMeshLike]]:
    """(body id, mesh) pairs. World creates bodies in KIND_ORDER (stable) on a fresh client, so
    body k is the k-th mesh in that order; the world's own maps confirm every pairing."""
    pairs = []
    for body, mesh in enumerate(sorted(meshes, key=lambda m: KIND_ORDER.get(m.kind, 3))):
        where = f"house {world.house.house_id}: {mesh.kind} mesh {mesh.id!r}"
        known = (world.body_to_object.get(body) if mesh.kind == "object"
                 else world.structure_bodies.get(body))
        if known != mesh.id:
            raise WorldError(f"{where}: the world's body {body} is {known!r}; "
                             "the raster renderer needs the meshes the world was built from")
        pairs.append((body, mesh))
    if len(pairs) != len(world.body_to_object) + len(world.structure_bodies):
        raise WorldError(f"house {world.house.house_id}: the world has bodies with no mesh")
    return pairs


def never_facing(normals: np.ndarray, offsets: np.ndarray, eye_height: float,
                 xy_min: np.ndarray, xy_max: np.ndarray) -> np.ndarray:
    """Faces that no eye at `eye_height` over the box [xy_min, xy_max] sees from the front."""
    best = (normals[:, 2] * eye_height
            + np.maximum(normals[:, 0] * xy_min[0], normals[:, 0] * xy_max[0])
            + np.maximum(normals[:, 1] * xy_min[1], normals[:, 1] * xy_max[1]))
    return best <= offsets


def snap_planes(normals: np.ndarray, offsets: np.ndarray,
                decimals: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """Faces on the same plane (to `decimals`) share one exact plane. Depth comes from the
    plane, so coplanar faces tie exactly and the later one wins, as in TinyRenderer, instead
    of rounding picking a winner pixel by pixel. Each face takes the first face of its plane
    (scene_kernels.first_of_plane; pipeline/reference/raster.py
    `snap_planes_reference` is the numpy reference)."""
    chosen = first_of_plane(np.ascontiguousarray(normals, dtype=np.float64),
                            np.ascontiguousarray(offsets, dtype=np.float64),
                            float(10.0 ** decimals))
    return normals[chosen], offsets[chosen]


@dataclass(frozen=True)
class Surfaces:
    """What the textured shading needs per triangle (the last row: the background)."""

    lit: np.ndarray  # (n + 1, 3) float32: face colour or texture multiplier (0-1), times light
    texture: np.ndarray  # (n + 1,) int32 atlas index, 0 (one white texel) for a face colour
    uv: np.ndarray  # (n + 1, 2, 4) float64 point on the plane -> texture coordinates
    density: np.ndarray  # (n + 1,) level-0 texels per metre on the face
    atlas: Atlas
    outside: OutsideLook | None


@dataclass
class _Collected:
    """Every face of the house's bodies, body after body, each body's in `shape_faces`' order
    (uv, texture and multiplier only for the textured shading)."""

    corners: np.ndarray  # (n, 3, 3) pybullet frame
    normals: np.ndarray  # (n, 3) unit, zero for a degenerate face
    offsets: np.ndarray  # (n,) normal . corner 0
    nonzero: np.ndarray  # (n,) bool: the normal is not zero
    rgba: np.ndarray  # (n, 4) float64 in [0, 1]
    bodies: np.ndarray  # (n,) int32
    uv: np.ndarray | None = None  # (n, 3, 2) corner uv, zero without a texture
    texture: np.ndarray | None = None  # (n,) int64 image key, -1 none
    multiplier: np.ndarray | None = None  # (n, 3)
    images: dict = field(default_factory=dict)  # id(image) or look -> (key, pyramid)


def mesh_texture(mesh) -> tuple[object, np.ndarray, np.ndarray] | None:
    """(image, per-vertex uv, rgb multiplier in [0, 1]) of a textured trimesh, else None."""
    visual = mesh.visual
    if visual.kind != "texture" or getattr(visual, "uv", None) is None:
        return None
    material = visual.material
    image = getattr(material, "baseColorTexture", None)
    factor = getattr(material, "baseColorFactor", None)
    if image is None:
        image = getattr(material, "image", None)
        factor = getattr(material, "diffuse", None)
    if image is None or len(visual.uv) != len(mesh.vertices):
        return None
    rgb = np.ones(3) if factor is None else np.asarray(factor, dtype=np.float64)[:3]
    if rgb.max() > 1.0:  # trimesh keeps colours as uint8
        rgb = rgb / 255.0
    return image, np.asarray(visual.uv, dtype=np.float64), rgb


MAX_LOOK_PYRAMIDS = 4096
_LOOK_PYRAMIDS: BoundedMemo[tuple, Pyramid] = BoundedMemo(MAX_LOOK_PYRAMIDS)  # look -> pyramid


def _image_pyramid(image: object, look: tuple | None) -> Pyramid:
    """The image's mip pyramid; built once per process for a library model's look
    (pipeline/scene/meshes.py LOOK_KEY: the same look, the same texture)."""
    def build() -> Pyramid:
        return pyramid_of(np.asarray(image.convert("RGB") if hasattr(image, "convert")
                                     else image))

    return build() if look is None else _LOOK_PYRAMIDS.get(look, build)


def _textures(body_meshes: list[tuple[int, SceneMeshLike]], images: dict
              ) -> list[tuple[int, np.ndarray, np.ndarray] | None]:
    """Per mesh (image key, per-vertex uv, rgb multiplier) or None; `images` gets each image's
    (key, pyramid), keys in order of first use."""
    out = []
    for _, mesh in body_meshes:
        tex = mesh_texture(mesh.mesh)
        if tex is None:
            out.append(None)
            continue
        image, vertex_uv, rgb = tex
        look = mesh.mesh.metadata.get(LOOK_KEY)  # copies of one model share one texture
        image_key = id(image) if look is None else look
        if image_key not in images:
            images[image_key] = (len(images), _image_pyramid(image, look))
        out.append((images[image_key][0], vertex_uv, rgb))
    return out


def _collect(world: World, meshes: Sequence[SceneMeshLike], textured: bool) -> _Collected:
    """The faces gathered by one compiled pass over all meshes (scene_kernels.gather_faces)
    from each mesh's pose-free `face_order`; `collect_reference`
    (pipeline/reference/raster.py) is the numpy reference."""
    body_meshes = _ordered_bodies(world, meshes)
    images: dict = {}
    textures = _textures(body_meshes, images) if textured else None
    orders = [face_order(mesh.mesh) for _, mesh in body_meshes]
    vertices = [np.asarray(mesh.mesh.vertices, dtype=np.float64) for _, mesh in body_meshes]
    counts = np.array([len(o.faces) for o in orders], dtype=np.int64)
    starts = np.cumsum([0] + [len(v) for v in vertices[:-1]], dtype=np.int64)
    faces = (np.concatenate([o.faces for o in orders]).astype(np.int64, copy=False)
             + np.repeat(starts, counts)[:, None])
    rgba = np.concatenate([o.palette[o.colour] for o in orders])
    n = len(faces)
    corners = np.empty((n, 3, 3))
    normals = np.empty((n, 3))
    offsets = np.empty(n)
    nonzero = np.empty(n, dtype=np.bool_)
    uv = np.zeros((n if textured else 0, 3, 2))
    vertex_uv = (np.concatenate([np.zeros((len(v), 2)) if t is None else t[1]
                                 for v, t in zip(vertices, textures, strict=True)])
                 if textures is not None else np.zeros((0, 2)))
    gather_faces(np.concatenate(vertices), vertex_uv, faces, corners, normals, offsets, nonzero,
                 uv)
    got = _Collected(corners=corners, normals=normals, offsets=offsets, nonzero=nonzero,
                     rgba=rgba, bodies=np.repeat(np.array([b for b, _ in body_meshes],
                                                          dtype=np.int32), counts),
                     images=images)
    if textures is None:
        return got
    got.uv = uv
    got.texture = np.repeat(np.array([-1 if t is None else t[0] for t in textures],
                                     dtype=np.int64), counts)
    got.multiplier = np.repeat(np.array([np.zeros(3) if t is None else t[2] for t in textures],
                                        dtype=np.float64).reshape(-1, 3), counts, axis=0)
    plain = got.texture < 0
    got.multiplier[plain] = rgba[plain, :3]
    return got


def _surfaces(got: _Collected, keep: np.ndarray, tri: np.ndarray, normal: np.ndarray,
              sun: SunLight, outside: Outside | None,
              catalogue: TextureCatalogue | None) -> Surfaces:
    # texture 0 is one white texel: faces without a texture sample it (one path for all)
    pyramids = [pyramid_of(np.full((1, 1, 3), 255, dtype=np.uint8))]
    pyramids += [p for _, p in sorted(got.images.values(), key=lambda kp: kp[0])]
    sizes = np.array([[p.widths[0], p.heights[0]] for p in pyramids], dtype=float)
    faces = _surface_faces(got, keep, tri, normal, sizes, sun)
    look = None
    if outside is not None:
        ground, tile, density = -1, (1.0, 1.0), 1.0
        if catalogue is not None:
            image = finish_image(catalogue, outside.ground, outside.ground_rgb)
            ground = len(pyramids)
            pyramids.append(pyramid_of(np.asarray(image)))
            tile = tile_size(outside.ground, catalogue)
            density = max(image.width / tile[0], image.height / tile[1])
        look = OutsideLook.of(outside, sun, ground, tile, density)
    return Surfaces(lit=faces[0], texture=faces[1], uv=faces[2], density=faces[3],
                    atlas=Atlas.of(pyramids), outside=look)


def _surface_faces(got: _Collected, keep: np.ndarray, tri: np.ndarray, normal: np.ndarray,
                   sizes: np.ndarray, sun: SunLight
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Surfaces' (lit, texture, uv, density) of the kept faces, the background's row last
    (texture sizes (k, 2): each atlas texture's level 0). Compiled
    (scene_kernels.surface_faces); `surface_faces_reference`
    (pipeline/reference/raster.py) is the numpy."""
    maps, valid = uv_maps(tri, got.uv[keep])
    n = len(maps)
    lit = np.empty((n + 1, 3), dtype=np.float32)
    texture = np.empty(n + 1, dtype=np.int32)
    uv = np.empty((n + 1, 2, 4))
    density = np.empty(n + 1)
    surface_faces(np.flatnonzero(keep), got.texture, valid, maps, got.multiplier, got.rgba,
                  np.ascontiguousarray(sizes, dtype=np.float64),
                  np.ascontiguousarray(normal, dtype=np.float64), sun.unit_direction(),
                  np.asarray(sun.ambient, dtype=np.float64),
                  np.asarray(sun.sun, dtype=np.float64), UNTEXTURED_DENSITY, lit, texture, uv,
                  density)
    return lit, texture, uv, density


def scene_triangles(world: World, lighting: Lighting,
                    meshes: Sequence[SceneMeshLike] | None = None,
                    textured: TexturedLook | None = None) -> SceneTriangles:
    """The triangles of the world's bodies, shaded, with never-facing ones dropped; with
    `textured`, also what the textured shading needs (`SceneTriangles.surfaces`)."""
    if meshes is None:
        meshes = world.meshes
    got = _collect(world, meshes, textured is not None)
    tri, normal, offset = got.corners, got.normals, got.offsets
    # the eye can stand anywhere over the house's floor plan
    # (the reductions of whole columns: over two axes of a strided view numpy takes 30x longer)
    xs, ys = tri[:, :, 0].reshape(-1), tri[:, :, 1].reshape(-1)
    lo, hi = np.array([xs.min(), ys.min()]), np.array([xs.max(), ys.max()])
    keep = ~never_facing(normal, offset, world.sim.eye_height_m, lo, hi)
    keep &= got.nonzero
    tri, normal, offset = tri[keep], normal[keep], offset[keep]
    colour = shade(got.rgba[keep], normal, lighting)
    normal, offset = snap_planes(normal, offset)
    surfaces = None
    if textured is not None:
        surfaces = _surfaces(got, keep, tri, normal, textured.sun, textured.outside,
                             textured.catalogue)
    body = got.bodies[keep]
    starts = np.flatnonzero(np.r_[True, body[1:] != body[:-1]])
    sizes = np.diff(np.r_[starts, len(body)])
    # each body's bounding sphere: the centre of its box, the farthest corner's distance
    points = tri.reshape(-1, 3)
    centres = (np.minimum.reduceat(points, 3 * starts) + np.maximum.reduceat(points, 3 * starts)
               ) / 2.0 if len(starts) else np.zeros((0, 3))
    radii = np.empty(len(starts))
    chunk_radii(points, starts, centres, radii)  # reference.raster.chunk_radii_reference
    return SceneTriangles(
        corners=tri, normals=normal, offsets=offset,
        rgb=np.vstack([colour, np.array(BACKGROUND_RGB, dtype=np.uint8)]),
        body=np.r_[body, np.int32(-1)].astype(np.int32),
        chunk_start=starts, chunk_size=sizes,
        chunk_centre=np.array(centres).reshape(-1, 3), chunk_radius=np.array(radii),
        surfaces=surfaces,
    )
