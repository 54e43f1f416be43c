"""A vectorised numpy z-buffer rasteriser that draws a World's frames as TinyRenderer does.

`sim.renderer: raster` renders with this instead of pybullet's TinyRenderer. It takes the same
view and projection matrices (pybullet's column-major 16-tuples) and reproduces TinyRenderer's
rules, so frames and segmentation masks agree pixel for pixel up to rounding at triangle edges:
- sample points are the integer screen coordinates x = W/2 (ndc_x + 1), y = H/2 (ndc_y + 1),
  a sample on an edge is inside, and output row r is screen row H - 1 - r;
- triangles facing away from the eye are culled, triangles are clipped at the near plane and
  fragments beyond the far plane dropped; the nearest fragment wins, and of faces on one
  plane (an object's overlapping parts, wall ends) the later one, where TinyRenderer z-fights;
- flat shading: each face keeps one colour, ambient + diffuse + specular (exponent 2, the
  reflected light's vertical component, as TinyRenderer computes it), truncated to integers;
- the mask holds body ids (`World.body_to_object` and `World.structure_bodies`), -1 where no
  surface is hit, which is white in the image.

Per house, the triangles are collected once from the same parts the World gives pybullet
(`pipeline.sim.world.shape_faces`: `shape_parts`' faces, in order), grouped by body, with
triangles that can face the eye from no agent position (undersides below eye height, tops
above it) dropped. Per frame: bodies outside the view frustum are skipped, the rest are culled
per triangle, and every covered
(row, triangle) pair becomes a horizontal span of pixels; every fragment keeps the larger of
its 64-bit key (1/w in fixed point above, triangle index below) and the z-buffer's, with 1/w
taken from the face's plane, so that coplanar faces tie exactly. The per-fragment and per-pixel
loops are compiled (`pipeline/sim/kernels.py`, numba); the per-triangle work stays numpy.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from pipeline.memo import BoundedMemo
from pipeline.sim.coords import to_pybullet_faces
from pipeline.sim.kernels import (
    clip_and_project,
    coverage_extent,
    depth_planes,
    draw_triangles,
    face_coefficients,
    facing_triangles,
    mark_textured_faces,
    shade_faces,
    shade_outside,
    split_keys,
    visible_facing,
)
from pipeline.sim.scene_kernels import (
    first_of_plane,
    flat_colours,
    gather_faces,
    surface_faces,
)
from pipeline.sim.shading import (
    FLOOR_SKY_LIGHT,
    MIN_COS,
    SKY_LIGHT_HEIGHT_M,
    SKY_SPAN,
    Atlas,
    OutsideLook,
    Pyramid,
    SunLight,
    pyramid_of,
    uv_maps,
)
from pipeline.sim.textures import Outside, TextureCatalogue, finish_image, tile_size
from pipeline.sim.world import (
    KIND_ORDER,
    LOOK_KEY,
    SceneMeshLike,
    World,
    WorldError,
    face_order,
    shape_faces,
)

# TinyRenderer drops triangles whose doubled screen area is below this (degenerate).
MIN_DOUBLE_AREA = 1e-2
BACKGROUND_RGB = (255, 255, 255)
# TinyRenderer's value when a model has no specular map (scene_kernels.flat_colours squares)
SPECULAR_EXPONENT = 2.0
# z-buffer keys: 1/w in fixed point (DEPTH_SCALE per unit) above INDEX_BITS of triangle index
INDEX_BITS = 24
INDEX_MASK = (1 << INDEX_BITS) - 1
DEPTH_SCALE = float(1 << 32)
# 1/w <= 20 on a face (near plane 0.05 m), but its plane extrapolated to column 0 of the row
# can be far larger for a face seen nearly edge-on: bound only what would overflow int64
MAX_FIXED = float(1 << 61)
INT64_MIN = -(1 << 63)  # no fragment is dropped as beyond far
UNTEXTURED_DENSITY = 1e6  # texels per metre given to faces without a texture
COEFFICIENTS = 10  # per face and frame, for the textured shading
# A scissor's frustum reaches this many pixels past its rectangle: the chunk test is exact
# in real arithmetic, the margin covers rounding at the rectangle's edges.
SCISSOR_MARGIN_PX = 1.0

# (first row, end row, first column, end column) of output pixels, ends excluded
Rect = tuple[int, int, int, int]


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


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a @ b, (n, k) by (k, m) or (k,), as element-wise products summed in index order: the
    same bits on every machine (BLAS picks per CPU how to sum, with or without fused
    multiply-adds)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if b.ndim == 1:
        out = a[..., 0] * b[0]
        for k in range(1, len(b)):
            out = out + a[..., k] * b[k]
        return out
    out = a[..., 0, None] * b[0]
    for k in range(1, len(b)):
        out = out + a[..., k, None] * b[k]
    return out


def shade(rgba: np.ndarray, normals: np.ndarray, lighting: Lighting) -> np.ndarray:
    """TinyRenderer's colour of flat faces: (n, 3) uint8 from (n, 4) rgba in [0, 1]. Compiled
    (scene_kernels.flat_colours); `shade_reference` is the numpy."""
    light = np.asarray(lighting.direction, dtype=np.float64)
    light = light / np.linalg.norm(light)
    out = np.empty((len(rgba), 3), dtype=np.uint8)
    flat_colours(np.ascontiguousarray(rgba, dtype=np.float64),
                 np.ascontiguousarray(normals, dtype=np.float64), light,
                 float(lighting.ambient), float(lighting.diffuse), float(lighting.specular), out)
    return out


def shade_reference(rgba: np.ndarray, normals: np.ndarray, lighting: Lighting) -> np.ndarray:
    """`shade` in numpy."""
    light = np.asarray(lighting.direction, dtype=np.float64)
    light = light / np.linalg.norm(light)
    cos = dot(normals, light)
    reflected = normals * (2.0 * cos)[:, None] - light
    length = np.linalg.norm(reflected, axis=1)
    up = np.divide(reflected[:, 2], length, out=np.zeros_like(length), where=length > 0)
    specular = np.maximum(up, 0.0) ** SPECULAR_EXPONENT
    diffuse = np.maximum(cos, 0.0)
    base = np.floor(np.asarray(rgba, dtype=np.float64)[:, :3] * 255.0)  # uchar *= float
    lit = lighting.diffuse * diffuse + lighting.specular * specular
    colour = lighting.ambient * base + lit[:, None] * base
    return np.minimum(np.floor(colour.astype(np.float32)), 255).astype(np.uint8)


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
    (scene_kernels.first_of_plane; `snap_planes_reference` is the numpy reference)."""
    chosen = first_of_plane(np.ascontiguousarray(normals, dtype=np.float64),
                            np.ascontiguousarray(offsets, dtype=np.float64),
                            float(10.0 ** decimals))
    return normals[chosen], offsets[chosen]


def snap_planes_reference(normals: np.ndarray, offsets: np.ndarray,
                          decimals: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """`snap_planes` in numpy."""
    planes = np.round(np.c_[normals, offsets], decimals)
    # each face takes the first face of its group of equal rows (np.unique(axis=0)'s
    # return_index, by a stable lexsort: a third of its time)
    order = np.lexsort(planes.T[::-1])
    sorted_planes = planes[order]
    new = np.r_[True, (sorted_planes[1:] != sorted_planes[:-1]).any(axis=1)]
    chosen = np.empty(len(planes), dtype=np.int64)
    chosen[order] = np.repeat(order[new], np.diff(np.r_[np.flatnonzero(new), len(planes)]))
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
    (pipeline/layout/meshes.py LOOK_KEY: the same look, the same texture)."""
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
    from each mesh's pose-free `face_order`; `_collect_reference` is the numpy reference."""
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


def _collect_reference(world: World, meshes: Sequence[SceneMeshLike],
                       textured: bool) -> _Collected:
    """`_collect` from `shape_faces`, mesh by mesh in numpy."""
    corners, normals, rgba, bodies, uvs, texture, multiplier = [], [], [], [], [], [], []
    body_meshes = _ordered_bodies(world, meshes)
    images: dict = {}
    textures = _textures(body_meshes, images) if textured else [None] * len(body_meshes)
    for (body, mesh), tex in zip(body_meshes, textures, strict=True):
        faces = shape_faces(mesh.mesh)
        n = len(faces.source)
        corners.append(faces.corners)
        normals.append(faces.normals)
        rgba.append(faces.rgba)
        bodies.append(np.full(n, body, dtype=np.int32))
        if tex is None:
            uvs.append(np.zeros((n, 3, 2)))
            texture.append(np.full(n, -1, dtype=np.int64))
            multiplier.append(faces.rgba[:, :3])
        else:
            key, vertex_uv, rgb = tex
            uvs.append(vertex_uv[to_pybullet_faces(mesh.mesh.faces)][faces.source])
            texture.append(np.full(n, key, dtype=np.int64))
            multiplier.append(np.tile(rgb, (n, 1)))
    tri, normal = np.concatenate(corners), np.concatenate(normals)
    first = tri[:, 0]
    offset = normal[:, 0] * first[:, 0] + normal[:, 1] * first[:, 1] + normal[:, 2] * first[:, 2]
    got = _Collected(corners=tri, normals=normal, offsets=offset,
                     nonzero=np.linalg.norm(normal, axis=1) > 0, rgba=np.concatenate(rgba),
                     bodies=np.concatenate(bodies), images=images)
    if textured:
        got.uv, got.texture = np.concatenate(uvs), np.concatenate(texture)
        got.multiplier = np.concatenate(multiplier)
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
    (scene_kernels.surface_faces); `_surface_faces_reference` is the numpy."""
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


def _surface_faces_reference(got: _Collected, keep: np.ndarray, tri: np.ndarray,
                             normal: np.ndarray, sizes: np.ndarray, sun: SunLight
                             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    texture = got.texture[keep] + 1
    maps, valid = uv_maps(tri, got.uv[keep])
    rgb = got.multiplier[keep]
    rgba = got.rgba[keep]
    untextured = (texture == 0) | ~valid
    # a face whose texture cannot be mapped keeps its mesh colour
    rgb[untextured] = rgba[untextured, :3]
    texture[untextured] = 0
    maps[untextured] = 0.0
    scale = sizes[texture]
    du = np.sqrt((maps[:, 0, :3] ** 2).sum(axis=1)) * scale[:, 0]
    dv = np.sqrt((maps[:, 1, :3] ** 2).sum(axis=1)) * scale[:, 1]
    zero = np.zeros((1, 3))
    return (np.vstack([rgb * sun.of_normals(normal), zero]).astype(np.float32),
            np.r_[texture, 0].astype(np.int32), np.concatenate([maps, np.zeros((1, 2, 4))]),
            # untextured: a footprint far above one texel, so the sampler takes its nearest
            # path
            np.r_[np.where(untextured, UNTEXTURED_DENSITY, np.maximum(du, dv)),
                  UNTEXTURED_DENSITY])


def scene_triangles(world: World, lighting: Lighting,
                    meshes: Sequence[SceneMeshLike] | None = None,
                    textured: TexturedLook | None = None) -> SceneTriangles:
    """The triangles of the world's bodies, shaded, with never-facing ones dropped; with
    `textured`, also what the textured shading needs (`SceneTriangles.surfaces`)."""
    if meshes is None:
        from pipeline.layout.scene import house_meshes

        meshes = house_meshes(world.house)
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
    d = points - np.repeat(centres, 3 * sizes, axis=0)
    radii = (np.maximum.reduceat(np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]),
                                 3 * starts) if len(starts) else np.zeros(0))
    return SceneTriangles(
        corners=tri, normals=normal, offsets=offset,
        rgb=np.vstack([colour, np.array(BACKGROUND_RGB, dtype=np.uint8)]),
        body=np.r_[body, np.int32(-1)].astype(np.int32),
        chunk_start=starts, chunk_size=sizes,
        chunk_centre=np.array(centres).reshape(-1, 3), chunk_radius=np.array(radii),
        surfaces=surfaces,
    )


def _matrix(values: Sequence[float]) -> np.ndarray:
    """pybullet's column-major 16-tuple as a 4x4 matrix acting on column vectors."""
    return np.asarray(values, dtype=np.float64).reshape(4, 4).T


@functools.lru_cache(maxsize=64)
def _projection(projection: tuple[float, ...]) -> np.ndarray:
    """pybullet's projection as a 4x4 matrix, checked (once per projection: a camera's
    frames share one); read-only, as it is shared."""
    proj = _matrix(projection)
    symmetric = proj[[0, 0, 1, 1], [1, 2, 0, 2]]
    if np.any(symmetric != 0) or not np.array_equal(proj[3], [0.0, 0.0, -1.0, 0.0]):
        raise ValueError("the raster renderer takes a symmetric perspective projection "
                         f"(pybullet's computeProjectionMatrixFOV), got {proj.tolist()}")
    proj.flags.writeable = False
    return proj


@dataclass(frozen=True)
class FrameCamera:
    """One frame's camera: pybullet's matrices as 4x4 arrays, and what follows from them."""

    view: np.ndarray
    projection: np.ndarray

    @classmethod
    def from_pybullet(cls, view: Sequence[float], projection: Sequence[float]) -> FrameCamera:
        return cls(view=_matrix(view), projection=_projection(tuple(projection)))

    @cached_property  # read several times a frame; the same product each time
    def mvp(self) -> np.ndarray:
        return dot(self.projection, self.view)

    @cached_property
    def eye(self) -> np.ndarray:
        rotation, shift = self.view[:3, :3], self.view[:3, 3]
        return -dot(rotation.T, shift)

    @property
    def far(self) -> float:
        """As TinyRenderer reads it off the matrix."""
        return float(self.projection[2, 3] / (self.projection[2, 2] + 1.0))

    def inverse_depth_planes(self, normals: np.ndarray, offsets: np.ndarray, width: int,
                             height: int) -> np.ndarray:
        """(m, 3) coefficients (a, b, c) of 1/w = a x + b y + c over the screen for faces on
        the planes n.q = offset. From the plane alone, so coplanar faces get the same."""
        rotation, shift = self.view[:3, :3], self.view[:3, 3]
        n_eye = dot(normals, rotation.T)
        d_eye = offsets + dot(n_eye, shift)  # < 0 for a plane that faces the eye
        fx, fy = self.projection[0, 0], self.projection[1, 1]
        # the ray through ndc (u, v) is w (u / fx, v / fy, -1); u = 2 x / width - 1
        a = 2.0 * n_eye[:, 0] / (fx * width * d_eye)
        b = 2.0 * n_eye[:, 1] / (fy * height * d_eye)
        c = -(n_eye[:, 0] / fx + n_eye[:, 1] / fy + n_eye[:, 2]) / d_eye
        return np.stack([a, b, c], axis=1)


class Rasterizer:
    """Renders a World's frames from view and projection matrices; build once per world.
    `meshes`: those the world was built from, when they are not `house_meshes(house)`."""

    def __init__(self, world: World, lighting: Lighting,
                 meshes: Sequence[SceneMeshLike] | None = None,
                 textured: TexturedLook | None = None) -> None:
        self.width, self.height = world.sim.width, world.sim.height
        self.scene = scene_triangles(world, lighting, meshes, textured)
        if self.scene.n >= 1 << INDEX_BITS:
            raise WorldError(f"house {world.house.house_id}: {self.scene.n} triangles, the "
                             f"raster renderer takes fewer than {1 << INDEX_BITS}")
        self._zbuffer = np.empty(self.width * self.height, dtype=np.int64)
        self._facing = np.empty(self.scene.n, dtype=np.int64)  # a frame's facing triangles
        # every output pixel's sample point in ndc (row 0 is the top: screen row H - 1)
        cols, rows = np.meshgrid(np.arange(self.width), np.arange(self.height))
        self._ndc_x = (2.0 * cols / self.width - 1.0).reshape(-1).astype(np.float32)
        self._ndc_y = (2.0 * (self.height - 1 - rows) / self.height - 1.0).reshape(-1).astype(
            np.float32)
        if self.scene.surfaces is not None:
            self._coef = np.zeros((self.scene.n + 1, COEFFICIENTS), dtype=np.float32)
        self._e_len_of: tuple[float, float] | None = None
        self._all_chunks = np.arange(len(self.scene.chunk_start), dtype=np.int64)
        self._body_chunks: dict[int, list[int]] = {}
        for k, first in enumerate(self.scene.chunk_start):
            self._body_chunks.setdefault(int(self.scene.body[first]), []).append(k)

    def render(self, view: Sequence[float], projection: Sequence[float],
               with_segmentation: bool = False) -> tuple[np.ndarray, np.ndarray | None]:
        """(rgb (H, W, 3) uint8, body-id mask (H, W) int32 or None)."""
        shade, mask = self.render_lazy(view, projection, with_segmentation)
        return shade(), mask

    def render_lazy(self, view: Sequence[float], projection: Sequence[float],
                    with_segmentation: bool = False
                    ) -> tuple[Callable[[], np.ndarray], np.ndarray | None]:
        """(a function that shades the frame's rgb, the mask): the z-buffer is resolved now,
        the textured shading only when the rgb is asked for (visibility needs only the mask).
        The same bytes whenever it is called."""
        camera = FrameCamera.from_pybullet(view, projection)
        zbuf = self._fill_and_draw(camera)
        shape = (self.height, self.width)
        pixels = len(zbuf)
        textured = self.scene.surfaces is not None
        winner = np.empty(pixels, dtype=np.int64)
        # the depth is kept for the shading, as the z-buffer is reused by the next frame
        depth = np.empty(pixels if textured else 0, dtype=np.int64)
        mask = np.empty(pixels if with_segmentation else 0, dtype=np.int32)
        split_keys(zbuf, INDEX_BITS, self.scene.body, winner, depth, mask)
        mask = mask.reshape(shape) if with_segmentation else None
        if not textured:
            rgb = np.take(self.scene.rgb, winner, axis=0).reshape(*shape, 3)
            return (lambda: rgb), mask
        return (lambda: self._shade(winner, depth, camera).reshape(*shape, 3)), mask

    # -- per frame -----------------------------------------------------------------------

    def _shade(self, winner: np.ndarray, depth: np.ndarray, camera: FrameCamera) -> np.ndarray:
        """(H W, 3) uint8 colours: textures and light per pixel, the outside where no face is.

        A pixel's point is eye + w e', e' its ray (eye-space z = -1) turned to the world, w
        its depth, which the z-buffer holds as 1/w; a face's texture coordinates are affine
        on its plane, so uv = (M eye + m) + w (M e'), and M e' is affine in the pixel's ndc:
        per frame, each visible textured face gets those coefficients (`_face_coefficients`),
        per pixel it is a few multiply-adds."""
        s, surf = self.scene, self.scene.surfaces
        self._ray_lengths(camera)
        shown = np.zeros(s.n + 1, dtype=bool)
        mark_textured_faces(winner, surf.texture, shown)
        self._face_coefficients(camera, np.flatnonzero(shown))
        r, fx, fy = camera.view[:3, :3], camera.projection[0, 0], camera.projection[1, 1]
        atlas = surf.atlas
        out = np.zeros((len(winner), 3), dtype=np.uint8)  # black: no outside, no face
        shade_faces(winner, depth, s.n, surf.texture, self._coef, surf.lit, self._ndc_x,
                    self._ndc_y, self._e_len, np.float32(r[0, 2] / fx),
                    np.float32(r[1, 2] / fy), np.float32(r[2, 2]), np.float32(camera.eye[2]),
                    np.float32(DEPTH_SCALE), np.float32(MIN_COS), np.float32(FLOOR_SKY_LIGHT),
                    np.float32((1.0 - FLOOR_SKY_LIGHT) / SKY_LIGHT_HEIGHT_M),
                    np.float32(SKY_LIGHT_HEIGHT_M), atlas.texels.view(np.uint8).reshape(-1, 4),
                    atlas.depth, atlas.offsets, atlas.widths, atlas.heights, atlas.widths_f,
                    atlas.heights_f, atlas.last_level, out)
        look = surf.outside
        if look is not None:  # shading.outside_colours, pixel by pixel
            shade_outside(winner, s.n, self._ndc_x, self._ndc_y, self._e_len,
                          r.astype(np.float32), np.float32(fx), np.float32(fy), camera.eye,
                          look.horizon, look.zenith, look.ground_rgb, look.ground_light,
                          float(look.haze_m), look.ground_texture, float(look.ground_tile[0]),
                          float(look.ground_tile[1]), float(look.ground_density),
                          float(self._pixel_angle(camera)), np.float32(SKY_SPAN),
                          np.float32(MIN_COS), atlas.texels.view(np.uint8).reshape(-1, 4),
                          atlas.depth, atlas.offsets, atlas.widths, atlas.heights,
                          atlas.widths_f, atlas.heights_f, atlas.last_level, out)
        return out

    def _ray_lengths(self, camera: FrameCamera) -> None:
        """|e| per pixel, e = (x / fx, y / fy, -1) (the same for every frame of a camera)."""
        key = (float(camera.projection[0, 0]), float(camera.projection[1, 1]))
        if self._e_len_of != key:
            ex = self._ndc_x / np.float32(key[0])
            ey = self._ndc_y / np.float32(key[1])
            self._e_len = np.sqrt(ex * ex + ey * ey + np.float32(1.0))
            self._e_len_of = key

    def _pixel_angle(self, camera: FrameCamera) -> float:
        return 2.0 / (camera.projection[0, 0] * self.width)

    def rays(self, pixels: np.ndarray, camera: FrameCamera) -> np.ndarray:
        """(p, 3) float32 world directions of the pixels' rays (eye-space z = -1), as
        `kernels.shade_outside` computes them (the numpy reference its tests use)."""
        r = camera.view[:3, :3]
        ex = self._ndc_x[pixels] / np.float32(camera.projection[0, 0])
        ey = self._ndc_y[pixels] / np.float32(camera.projection[1, 1])
        return np.stack([np.float32(r[0, j]) * ex + np.float32(r[1, j]) * ey
                         - np.float32(r[2, j]) for j in range(3)], axis=1)

    def _face_coefficients(self, camera: FrameCamera, idx: np.ndarray) -> None:
        """Rows of `_coef` for the faces `idx` (those shown in this frame), by
        `kernels.face_coefficients`; `_face_coefficients_reference` is its numpy twin."""
        s, surf = self.scene, self.scene.surfaces
        face_coefficients(idx, surf.uv, s.normals, s.offsets, surf.density,
                          np.ascontiguousarray(camera.eye, dtype=np.float64),
                          np.ascontiguousarray(camera.view[:3, :3]),
                          float(camera.projection[0, 0]), float(camera.projection[1, 1]),
                          float(self._pixel_angle(camera)), self._coef)

    def _face_coefficients_reference(self, camera: FrameCamera, idx: np.ndarray) -> np.ndarray:
        """The rows of `_coef` for the faces `idx`: (A_u, A_v, the u and v rays' ndc
        coefficients (3 each), the plane's distance from the eye, footprint scale)."""
        s, surf = self.scene, self.scene.surfaces
        m = surf.uv[idx]  # (k, 2, 4)
        r = camera.view[:3, :3]
        eye = camera.eye
        fx, fy = camera.projection[0, 0], camera.projection[1, 1]
        out = np.empty((len(idx), COEFFICIENTS))
        for row in range(2):
            mk = m[:, row]
            out[:, row] = mk[:, 0] * eye[0] + mk[:, 1] * eye[1] + mk[:, 2] * eye[2] + mk[:, 3]
            # M e' = (M R^T) e, e = (x / fx, y / fy, -1)
            q = [mk[:, 0] * r[j, 0] + mk[:, 1] * r[j, 1] + mk[:, 2] * r[j, 2] for j in range(3)]
            out[:, 2 + 3 * row] = q[0] / fx
            out[:, 3 + 3 * row] = q[1] / fy
            out[:, 4 + 3 * row] = -q[2]
        n = s.normals[idx]
        out[:, 8] = n[:, 0] * eye[0] + n[:, 1] * eye[1] + n[:, 2] * eye[2] - s.offsets[idx]
        out[:, 9] = surf.density[idx] * self._pixel_angle(camera)
        return out.astype(np.float32)

    def silhouette(self, view: Sequence[float], projection: Sequence[float],
                   body: int) -> np.ndarray:
        """(H, W) bool: the pixels the body would cover were nothing in front of it, drawn
        from its own triangles by the same rules (so a superset of its pixels in the
        frame's mask: a bound for the goal search, at a fraction of a frame's cost)."""
        camera = FrameCamera.from_pybullet(view, projection)
        chunks = self._body_chunks.get(body)
        if chunks is None:
            return np.zeros((self.height, self.width), dtype=bool)
        winner = self._resolve(camera, chunks)
        return (winner != self.scene.n).reshape(self.height, self.width)

    def silhouette_extent(self, view: Sequence[float], projection: Sequence[float],
                          body: int) -> tuple[int, Rect | None]:
        """The silhouette's pixel count and bounding rectangle (None when it is empty): the
        body's pixels in the frame lie inside it, so `body_mask` there tells them all."""
        camera = FrameCamera.from_pybullet(view, projection)
        chunks = self._body_chunks.get(body)
        if chunks is None:
            return 0, None
        self._fill_and_draw(camera, chunks)  # the silhouette's z-buffer, read in one pass
        count, r0, r1, c0, c1 = coverage_extent(self._zbuffer, self.scene.n,
                                                np.int64(INDEX_MASK), self.width)
        if not count:
            return 0, None
        return int(count), (int(r0), int(r1), int(c0), int(c1))

    def silhouette_extent_reference(self, view: Sequence[float], projection: Sequence[float],
                                    body: int) -> tuple[int, Rect | None]:
        """`silhouette_extent` from the silhouette's mask in numpy."""
        silhouette = self.silhouette(view, projection, body)
        rows = np.flatnonzero(silhouette.any(axis=1))
        if not len(rows):
            return 0, None
        cols = np.flatnonzero(silhouette.any(axis=0))
        rect = (int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1)
        return int(np.count_nonzero(silhouette)), rect

    def body_mask(self, view: Sequence[float], projection: Sequence[float], body: int,
                  rect: Rect) -> np.ndarray:
        """(rows, columns) bool of `rect`: where the frame's mask holds the body, drawn only
        inside the rectangle (a scissor). A pixel's winner depends only on the fragments at
        that pixel, so this is the whole frame's mask cut to the rectangle."""
        camera = FrameCamera.from_pybullet(view, projection)
        winner = self._resolve(camera, rect=rect)
        return self.scene.body[winner] == body

    def _visible_triangles(self, camera: FrameCamera, only: list[int] | None = None,
                           rect: Rect | None = None) -> np.ndarray:
        """Indices of the front-facing triangles of the bodies that reach into the frustum
        (of the body chunks `only`, when given; the frustum of the pixels `rect` and a
        margin, when given)."""
        s = self.scene
        planes = self._frustum_planes(camera, rect)
        chunks = self._all_chunks if only is None else np.asarray(only, np.int64)
        n = visible_facing(s.chunk_start, s.chunk_size, chunks, s.chunk_centre, s.chunk_radius,
                           planes, s.normals, s.offsets,
                           np.ascontiguousarray(camera.eye, dtype=np.float64), self._facing)
        return self._facing[:n]

    def _frustum_planes(self, camera: FrameCamera, rect: Rect | None) -> np.ndarray:
        """(6, 4) unit planes of the frame's frustum (of the pixels `rect` and a margin,
        when given): a point p is inside where planes[:, :3] . p + planes[:, 3] >= 0."""
        mvp = camera.mvp
        if rect is None:
            planes = np.stack([mvp[3] + mvp[0], mvp[3] - mvp[0], mvp[3] + mvp[1],
                               mvp[3] - mvp[1], mvp[3] + mvp[2], mvp[3] - mvp[2]])
        else:  # ndc bounds of the rectangle's samples (x = W/2 (ndc + 1), row = H - 1 - y)
            (x_lo, x_hi), (y_lo, y_hi) = self._screen_bounds(rect)
            ndc = [2.0 * v / size - 1.0 for v, size in (
                (x_lo - SCISSOR_MARGIN_PX, self.width), (x_hi + SCISSOR_MARGIN_PX, self.width),
                (y_lo - SCISSOR_MARGIN_PX, self.height),
                (y_hi + SCISSOR_MARGIN_PX, self.height))]
            planes = np.stack([mvp[0] - ndc[0] * mvp[3], ndc[1] * mvp[3] - mvp[0],
                               mvp[1] - ndc[2] * mvp[3], ndc[3] * mvp[3] - mvp[1],
                               mvp[3] + mvp[2], mvp[3] - mvp[2]])
        planes /= np.linalg.norm(planes[:, :3], axis=1, keepdims=True)
        return planes

    def _visible_triangles_reference(self, camera: FrameCamera, only: list[int] | None = None,
                                     rect: Rect | None = None) -> np.ndarray:
        """`_visible_triangles` with the chunks' frustum test in numpy."""
        s = self.scene
        planes = self._frustum_planes(camera, rect)
        chunks = np.arange(len(s.chunk_start)) if only is None else np.asarray(only, np.int64)
        dist = dot(s.chunk_centre[chunks], planes[:, :3].T) + planes[:, 3]
        chunks = chunks[np.all(dist >= -s.chunk_radius[chunks][:, None], axis=1)]
        out = np.empty(s.n, dtype=np.int64)
        n = facing_triangles(s.chunk_start, s.chunk_size, chunks, s.normals, s.offsets,
                             np.ascontiguousarray(camera.eye, dtype=np.float64), out)
        return out[:n]

    def _screen_bounds(self, rect: Rect) -> tuple[tuple[int, int], tuple[int, int]]:
        """((first, last) screen column, (first, last) screen row) of the output pixels
        `rect`, both ends included."""
        r0, r1, c0, c1 = rect
        return (c0, c1 - 1), (self.height - r1, self.height - 1 - r0)

    def _resolve(self, camera: FrameCamera, only: list[int] | None = None,
                 rect: Rect | None = None) -> np.ndarray:
        """The winning triangle per output pixel (scene.n where nothing is drawn); of the
        body chunks `only`, when given; of the pixels `rect` alone ((rows, columns)), when
        given."""
        view = self._fill_and_draw(camera, only, rect)
        return view & INDEX_MASK

    def _fill_and_draw(self, camera: FrameCamera, only: list[int] | None = None,
                       rect: Rect | None = None) -> np.ndarray:
        """`_resolve`'s z-buffer (its `rect` part, when given), keys and not yet indices."""
        s = self.scene
        idx = self._visible_triangles(camera, only, rect)
        zbuf = self._zbuffer
        if rect is None:
            zbuf.fill(s.n)  # depth 0 behind everything, the background's index
            view = zbuf
        else:
            view = zbuf.reshape(self.height, self.width)[rect[0]:rect[1], rect[2]:rect[3]]
            view.fill(s.n)
        if len(idx):
            self._draw(idx.astype(np.int64), camera, zbuf, rect)
        return view

    def _draw(self, idx: np.ndarray, camera: FrameCamera, zbuf: np.ndarray,
              rect: Rect | None = None) -> None:
        """Transform, cut, project and scan the triangles: every fragment's key (fixed-point
        1/w above, triangle index below) where it beats the z-buffer's (inside `rect` alone,
        when given)."""
        w, h = self.width, self.height
        (x_lo, x_hi), (y_lo, y_hi) = ((0, w - 1), (0, h - 1)) if rect is None else (
            self._screen_bounds(rect))
        sx = np.empty((2 * len(idx), 3))
        sy = np.empty((2 * len(idx), 3))
        kept = np.empty(2 * len(idx), dtype=np.int64)
        n, beyond_far = clip_and_project(self.scene.corners, idx, camera.mvp, w, h,
                                         MIN_DOUBLE_AREA, sx, sy, kept)
        if not n:
            return
        sx, sy, idx = sx[:n], sy[:n], kept[:n]
        s = self.scene
        step, plane_b, plane_c = np.empty(n, dtype=np.int64), np.empty(n), np.empty(n)
        depth_planes(idx, s.normals, s.offsets, np.ascontiguousarray(camera.view[:3, :3]),
                     np.ascontiguousarray(camera.view[:3, 3]), float(camera.projection[0, 0]),
                     float(camera.projection[1, 1]), w, h, DEPTH_SCALE, MAX_FIXED, INDEX_BITS,
                     step, plane_b, plane_c)
        far_key = INT64_MIN
        if beyond_far:  # TinyRenderer drops fragments beyond far
            far_key = int(_fixed(np.array([1.0 / camera.far]))[0]) << INDEX_BITS
        draw_triangles(sx, sy, step, plane_b, plane_c, idx, w, h, y_lo, y_hi, x_lo, x_hi,
                       np.int64(far_key), DEPTH_SCALE, MAX_FIXED, INDEX_BITS, zbuf)


def _fixed(values: np.ndarray) -> np.ndarray:
    """1/w values (or their steps per column) as fixed-point integers."""
    scaled = np.clip(np.asarray(values) * DEPTH_SCALE, -MAX_FIXED, MAX_FIXED)
    return np.rint(scaled).astype(np.int64)
