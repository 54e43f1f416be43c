"""The numpy references of the raster renderer's compiled steps (pipeline/sim/raster/,
pipeline/sim/scene_kernels.py): used by the tests and benchmarks that check the compiled
steps give the same bits, never by a stage."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from pipeline.sim.coords import to_pybullet_faces
from pipeline.sim.kernels import facing_triangles
from pipeline.sim.raster.frame import CameraCache, FrameCamera, dot, scissor_ndc
from pipeline.sim.raster.render import COEFFICIENTS, Rasterizer, Rect
from pipeline.sim.raster.scene import (
    SPECULAR_EXPONENT,
    UNTEXTURED_DENSITY,
    Lighting,
    _Collected,
    _ordered_bodies,
    _textures,
)
from pipeline.sim.shading import SunLight, uv_maps
from pipeline.sim.world import SceneMeshLike, World, shape_faces


def shade_reference(rgba: np.ndarray, normals: np.ndarray, lighting: Lighting) -> np.ndarray:
    """`scene.shade` in numpy."""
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


def chunk_radii_reference(points: np.ndarray, starts: np.ndarray, sizes: np.ndarray,
                          centres: np.ndarray) -> np.ndarray:
    """`scene_kernels.chunk_radii`'s numpy: each chunk's largest distance of a point from
    its centre."""
    if not len(starts):
        return np.zeros(0)
    d = points - np.repeat(centres, 3 * sizes, axis=0)
    return np.maximum.reduceat(np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]),
                               3 * starts)


def snap_planes_reference(normals: np.ndarray, offsets: np.ndarray,
                          decimals: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """`scene.snap_planes` in numpy."""
    planes = np.round(np.c_[normals, offsets], decimals)
    # each face takes the first face of its group of equal rows (np.unique(axis=0)'s
    # return_index, by a stable lexsort: a third of its time)
    order = np.lexsort(planes.T[::-1])
    sorted_planes = planes[order]
    new = np.r_[True, (sorted_planes[1:] != sorted_planes[:-1]).any(axis=1)]
    chosen = np.empty(len(planes), dtype=np.int64)
    chosen[order] = np.repeat(order[new], np.diff(np.r_[np.flatnonzero(new), len(planes)]))
    return normals[chosen], offsets[chosen]


def collect_reference(world: World, meshes: Sequence[SceneMeshLike],
                       textured: bool) -> _Collected:
    """`scene._collect` from `shape_faces`, mesh by mesh in numpy."""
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


def surface_faces_reference(got: _Collected, keep: np.ndarray, tri: np.ndarray,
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


def face_coefficients_reference(raster: Rasterizer, camera: FrameCamera,
                                idx: np.ndarray) -> np.ndarray:
    """The rows of `_coef` for the faces `idx`: (A_u, A_v, the u and v rays' ndc
    coefficients (3 each), the plane's distance from the eye, footprint scale)."""
    s, surf = raster.scene, raster.scene.surfaces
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
    out[:, 9] = surf.density[idx] * raster._pixel_angle(camera)
    return out.astype(np.float32)


def silhouette_extent_reference(raster: Rasterizer, view: Sequence[float],
                                projection: Sequence[float],
                                body: int) -> tuple[int, Rect | None]:
    """`Rasterizer.silhouette_extent` from the silhouette's mask in numpy."""
    silhouette = raster.silhouette(view, projection, body)
    rows = np.flatnonzero(silhouette.any(axis=1))
    if not len(rows):
        return 0, None
    cols = np.flatnonzero(silhouette.any(axis=0))
    rect = (int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1)
    return int(np.count_nonzero(silhouette)), rect


def visible_triangles_reference(raster: Rasterizer, camera: FrameCamera,
                                only: list[int] | None = None,
                                rect: Rect | None = None) -> np.ndarray:
    """`Rasterizer._visible_triangles` with the chunks' frustum test in numpy."""
    s = raster.scene
    planes = frustum_planes_reference(camera, rect, raster.width, raster.height)
    chunks = np.arange(len(s.chunk_start)) if only is None else np.asarray(only, np.int64)
    dist = dot(s.chunk_centre[chunks], planes[:, :3].T) + planes[:, 3]
    chunks = chunks[np.all(dist >= -s.chunk_radius[chunks][:, None], axis=1)]
    out = np.empty(s.n, dtype=np.int64)
    n = facing_triangles(s.chunk_start, s.chunk_size, chunks, s.normals, s.offsets,
                         np.ascontiguousarray(camera.eye, dtype=np.float64), out)
    return out[:n]


def frustum_planes_reference(camera: FrameCamera, rect: Rect | None, width: int,
                             height: int) -> np.ndarray:
    """`raster.frame.frustum_planes` in numpy (kernels.scissor_planes)."""
    if rect is None:
        return camera_products_reference(camera)[2]
    mvp = camera.mvp
    ndc = scissor_ndc(rect, width, height)
    planes = np.stack([mvp[0] - ndc[0] * mvp[3], ndc[1] * mvp[3] - mvp[0],
                       mvp[1] - ndc[2] * mvp[3], ndc[3] * mvp[3] - mvp[1],
                       mvp[3] + mvp[2], mvp[3] - mvp[2]])
    planes /= np.linalg.norm(planes[:, :3], axis=1, keepdims=True)
    return planes


def camera_products_reference(camera: FrameCamera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`FrameCamera`'s (mvp, eye, frustum planes) in numpy (kernels.camera_products)."""
    mvp = dot(camera.projection, camera.view)
    rotation, shift = camera.view[:3, :3], camera.view[:3, 3]
    planes = np.stack([mvp[3] + mvp[0], mvp[3] - mvp[0], mvp[3] + mvp[1], mvp[3] - mvp[1],
                       mvp[3] + mvp[2], mvp[3] - mvp[2]])
    planes /= np.linalg.norm(planes[:, :3], axis=1, keepdims=True)
    return mvp, -dot(rotation.T, shift), planes


def whole_silhouette_reference(raster: Rasterizer, view: Sequence[float],
                               projection: Sequence[float], body: int,
                               scale: int) -> tuple[int, bool]:
    """`WholeSilhouettes.count` from the z-buffered mask of a rasteriser `scale` times as
    wide and high at the same focal length, in numpy."""
    import copy

    wide = copy.copy(raster)
    wide.width, wide.height = raster.width * scale, raster.height * scale
    wide._zbuffer = np.empty(wide.width * wide.height, dtype=np.int64)
    wide._cameras = CameraCache()
    proj = list(projection)
    proj[0], proj[5] = proj[0] / scale, proj[5] / scale
    covered = wide.silhouette(view, proj, body)
    touches = bool(covered[0].any() or covered[-1].any() or covered[:, 0].any()
                   or covered[:, -1].any())
    return int(np.count_nonzero(covered)), touches


def _all3(flags: np.ndarray) -> np.ndarray:
    return flags[:, 0] & flags[:, 1] & flags[:, 2]


def _clip_near_reference(clip: np.ndarray, index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangles (m, 3, 4) in clip space cut at the near plane (z + w >= 0) as TinyRenderer
    cuts them: the whole ones, then those with one corner in front (one smaller triangle),
    then the first and then the second halves of those with two (the quad in two)."""
    d = clip[..., 2] + clip[..., 3]
    inside = (clip[..., 3] > 0) & (d > 0)
    n_in = inside.sum(axis=1)
    out_tris, out_index = [clip[n_in == 3]], [index[n_in == 3]]
    for n_keep in (1, 2):
        sel = np.flatnonzero(n_in == n_keep)
        tris, dist, ins = clip[sel], d[sel], inside[sel]
        # each triangle turned so that its odd corner (the lone one in front or behind) is first
        odd = np.argmax(ins if n_keep == 1 else ~ins, axis=1)
        order = (odd[:, None] + np.arange(3)) % 3
        tris = np.take_along_axis(tris, order[:, :, None], axis=1)
        dist = np.take_along_axis(dist, order, axis=1)
        a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
        da, db, dc = dist[:, :1], dist[:, 1:2], dist[:, 2:]
        ab = (a * db - b * da) / (db - da)  # where the edge a-b crosses the plane
        ac = (a * dc - c * da) / (dc - da)
        if n_keep == 1:
            out_tris.append(np.stack([a, ab, ac], axis=1))
            out_index.append(index[sel])
        else:
            out_tris += [np.stack([ab, b, c], axis=1), np.stack([ab, c, ac], axis=1)]
            out_index += [index[sel], index[sel]]
    return np.concatenate(out_tris), np.concatenate(out_index)


def clip_and_project_reference(corners: np.ndarray, source: np.ndarray, mvp: np.ndarray,
                               width: int, height: int, min_area: float
                               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, bool]:
    """`kernels.clip_and_project` in numpy (the formulation it was compiled from): (sx, sy,
    source index of each kept triangle, whether a kept corner lies beyond far)."""
    c = corners[source]
    clip = (c[..., 0, None] * mvp[:, 0] + c[..., 1, None] * mvp[:, 1]
            + c[..., 2, None] * mvp[:, 2] + mvp[:, 3])  # (m, 3, 4), summed in index order
    x, y, z, w = clip[..., 0], clip[..., 1], clip[..., 2], clip[..., 3]
    outside = (_all3(x < -w) | _all3(x > w) | _all3(y < -w) | _all3(y > w)
               | _all3(z < -w) | _all3(z > w))
    clip, index = _clip_near_reference(clip[~outside], source[~outside])
    inv_w = 1.0 / clip[..., 3]
    sx = (clip[..., 0] * inv_w + 1.0) * (width / 2.0)
    sy = (clip[..., 1] * inv_w + 1.0) * (height / 2.0)
    area = ((sx[:, 1] - sx[:, 0]) * (sy[:, 2] - sy[:, 0])
            - (sx[:, 2] - sx[:, 0]) * (sy[:, 1] - sy[:, 0]))
    lo_y, hi_y = sy.min(axis=1), sy.max(axis=1)
    lo_x, hi_x = sx.min(axis=1), sx.max(axis=1)
    keep = ((np.abs(area) > min_area) & (np.ceil(lo_y) <= np.minimum(hi_y, height - 1))
            & (np.ceil(lo_x) <= np.minimum(hi_x, width - 1)))
    beyond = bool((clip[keep][..., 2] > clip[keep][..., 3]).any())
    return sx[keep], sy[keep], index[keep], beyond


def box_samples_reference(lo: np.ndarray, hi: np.ndarray, mvp: np.ndarray, width: int,
                          height: int) -> int:
    """`kernels.box_samples` in numpy: the samples of the rectangle around the box's corners'
    projections, widened and clipped to the screen; -1 when a corner is not in front."""
    from pipeline.sim.kernels import BOX_MARGIN_PX, BOX_NEAR_MARGIN

    corners = np.array([[(hi if k & bit else lo)[axis] for axis, bit in enumerate((1, 2, 4))]
                        for k in range(8)])
    clip = (corners[:, 0, None] * mvp[:, 0] + corners[:, 1, None] * mvp[:, 1]
            + corners[:, 2, None] * mvp[:, 2] + mvp[:, 3])
    if not ((clip[:, 3] > BOX_NEAR_MARGIN) & (clip[:, 2] + clip[:, 3] > BOX_NEAR_MARGIN)).all():
        return -1
    sx = (clip[:, 0] / clip[:, 3] + 1.0) * (width / 2.0)
    sy = (clip[:, 1] / clip[:, 3] + 1.0) * (height / 2.0)
    c0 = max(np.floor(sx.min() - BOX_MARGIN_PX), 0.0)
    c1 = min(np.ceil(sx.max() + BOX_MARGIN_PX), width - 1.0)
    r0 = max(np.floor(sy.min() - BOX_MARGIN_PX), 0.0)
    r1 = min(np.ceil(sy.max() + BOX_MARGIN_PX), height - 1.0)
    if c1 < c0 or r1 < r0:
        return 0
    return int(c1 - c0 + 1) * int(r1 - r0 + 1)
