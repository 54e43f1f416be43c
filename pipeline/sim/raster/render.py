"""The raster renderer (`sim.renderer: raster`): a frame's z-buffer, mask and shading from a
house's triangles (`pipeline.sim.raster.scene`), per frame."""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence

import numpy as np

from pipeline.sim.kernels import (
    clip_and_project,
    cover_chunks,
    depth_planes,
    draw_triangles,
    face_coefficients,
    mark_textured_faces,
    shade_faces,
    shade_outside,
    split_keys,
    visible_facing,
)
from pipeline.sim.raster.frame import (
    BodyBoxes,
    CameraCache,
    FrameCamera,
    Rect,
    frustum_planes,
    screen_bounds,
)
from pipeline.sim.raster.scene import Lighting, SceneTriangles, TexturedLook, scene_triangles
from pipeline.sim.shading import FLOOR_SKY_LIGHT, MIN_COS, SKY_LIGHT_HEIGHT_M, SKY_SPAN
from pipeline.sim.world import SceneMeshLike, World, WorldError

# TinyRenderer drops triangles whose doubled screen area is below this (degenerate).
MIN_DOUBLE_AREA = 1e-2
# z-buffer keys: 1/w in fixed point (DEPTH_SCALE per unit) above INDEX_BITS of triangle index
INDEX_BITS = 24
INDEX_MASK = (1 << INDEX_BITS) - 1
DEPTH_SCALE = float(1 << 32)
# 1/w <= 20 on a face (near plane 0.05 m), but its plane extrapolated to column 0 of the row
# can be far larger for a face seen nearly edge-on: bound only what would overflow int64
MAX_FIXED = float(1 << 61)
INT64_MIN = -(1 << 63)  # no fragment is dropped as beyond far
COEFFICIENTS = 10  # per face and frame, for the textured shading


class Rasterizer:
    """Renders a World's frames from view and projection matrices; build once per world.
    `meshes`: those to draw (default: the ones the world was built from, `world.meshes`)."""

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
        self._body_chunk_index = {body: np.asarray(chunks, dtype=np.int64)
                                  for body, chunks in self._body_chunks.items()}
        self._cameras = CameraCache()
        self._covered: np.ndarray | None = None  # silhouettes' pixel flags, all zero between
        self._boxes = BodyBoxes(self.scene.corners, self.scene.chunk_start, self.scene.chunk_size,
                                self._body_chunk_index)

    def camera(self, view: Sequence[float], projection: Sequence[float]) -> FrameCamera:
        return self._cameras.get(view, projection)

    def render(self, view: Sequence[float], projection: Sequence[float],
               with_segmentation: bool = False) -> tuple[np.ndarray, np.ndarray | None]:
        """(rgb (H, W, 3) uint8, body-id mask (H, W) int32 or None)."""
        shade, mask = self.render_lazy(view, projection, with_segmentation)
        return shade(), mask

    def render_lazy(self, view: Sequence[float], projection: Sequence[float],
                    with_segmentation: bool = False, rect: Rect | None = None
                    ) -> tuple[Callable[[], np.ndarray], np.ndarray | None]:
        """(a function that shades the frame's rgb, the mask): the z-buffer is resolved now,
        the textured shading only when the rgb is asked for (visibility needs only the mask).
        The same bytes whenever it is called. With `rect`, only those pixels, drawn and
        shaded there alone: the whole frame's rgb and mask cut to the rectangle."""
        camera = self.camera(view, projection)
        zbuf = self._fill_and_draw(camera, rect=rect).ravel()  # a rectangle's: a copy
        shape = (self.height, self.width) if rect is None else (rect[1] - rect[0],
                                                                 rect[3] - rect[2])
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
        return (lambda: self._shade(winner, depth, camera, rect).reshape(*shape, 3)), mask

    # -- per frame -----------------------------------------------------------------------

    def _shade(self, winner: np.ndarray, depth: np.ndarray, camera: FrameCamera,
               rect: Rect | None = None) -> np.ndarray:
        """(H W, 3) uint8 colours (of the pixels `rect`, when given): textures and light per
        pixel, the outside where no face is.

        A pixel's point is eye + w e', e' its ray (eye-space z = -1) turned to the world, w
        its depth, which the z-buffer holds as 1/w; a face's texture coordinates are affine
        on its plane, so uv = (M eye + m) + w (M e'), and M e' is affine in the pixel's ndc:
        per frame, each visible textured face gets those coefficients (`_face_coefficients`),
        per pixel it is a few multiply-adds."""
        s, surf = self.scene, self.scene.surfaces
        self._ray_lengths(camera)
        ndc_x, ndc_y, e_len = (_cut(a, rect, self.width) for a in (
            self._ndc_x, self._ndc_y, self._e_len))
        shown = np.zeros(s.n + 1, dtype=bool)
        mark_textured_faces(winner, surf.texture, shown)
        self._face_coefficients(camera, np.flatnonzero(shown))
        r, fx, fy = camera.view[:3, :3], camera.projection[0, 0], camera.projection[1, 1]
        atlas = surf.atlas
        out = np.zeros((len(winner), 3), dtype=np.uint8)  # black: no outside, no face
        shade_faces(winner, depth, s.n, surf.texture, self._coef, surf.lit, ndc_x,
                    ndc_y, e_len, np.float32(r[0, 2] / fx),
                    np.float32(r[1, 2] / fy), np.float32(r[2, 2]), np.float32(camera.eye[2]),
                    np.float32(DEPTH_SCALE), np.float32(MIN_COS), np.float32(FLOOR_SKY_LIGHT),
                    np.float32((1.0 - FLOOR_SKY_LIGHT) / SKY_LIGHT_HEIGHT_M),
                    np.float32(SKY_LIGHT_HEIGHT_M), atlas.texels,
                    atlas.depth, atlas.offsets, atlas.widths, atlas.heights, atlas.widths_f,
                    atlas.heights_f, atlas.last_level, out)
        look = surf.outside
        if look is not None:  # shading.outside_colours, pixel by pixel
            shade_outside(winner, s.n, ndc_x, ndc_y, e_len,
                          r.astype(np.float32), np.float32(fx), np.float32(fy), camera.eye,
                          look.horizon, look.zenith, look.ground_rgb, look.ground_light,
                          float(look.haze_m), look.ground_texture, float(look.ground_tile[0]),
                          float(look.ground_tile[1]), float(look.ground_density),
                          float(self._pixel_angle(camera)), np.float32(SKY_SPAN),
                          np.float32(MIN_COS), atlas.texels,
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
        `kernels.face_coefficients`; its numpy twin is
        `face_coefficients_reference` (pipeline/reference/raster.py)."""
        s, surf = self.scene, self.scene.surfaces
        face_coefficients(idx, surf.uv, s.normals, s.offsets, surf.density,
                          np.ascontiguousarray(camera.eye, dtype=np.float64),
                          np.ascontiguousarray(camera.view[:3, :3]),
                          float(camera.projection[0, 0]), float(camera.projection[1, 1]),
                          float(self._pixel_angle(camera)), self._coef)

    def silhouette(self, view: Sequence[float], projection: Sequence[float],
                   body: int) -> np.ndarray:
        """(H, W) bool: the pixels the body would cover were nothing in front of it, drawn
        from its own triangles by the same rules (so a superset of its pixels in the
        frame's mask: a bound for the goal search, at a fraction of a frame's cost)."""
        camera = self.camera(view, projection)
        chunks = self._body_chunks.get(body)
        if chunks is None:
            return np.zeros((self.height, self.width), dtype=bool)
        winner = self._resolve(camera, chunks)
        return (winner != self.scene.n).reshape(self.height, self.width)

    def silhouette_extent(self, view: Sequence[float], projection: Sequence[float],
                          body: int, at_least: int = 0) -> tuple[int, Rect | None]:
        """The silhouette's pixel count and bounding rectangle (None when it is empty): the
        body's pixels in the frame lie inside it, so `body_mask` there tells them all. With no
        z-buffer (`kernels.cover_chunks`; `silhouette_extent_reference` counts the mask).
        With `at_least`, a silhouette that cannot have that many pixels (its box's projection,
        `BodyBoxes.bound`, bounds it below) is given as (0, None) without drawing it."""
        chunks = self._body_chunk_index.get(body)
        if chunks is None:
            return 0, None
        camera = self.camera(view, projection)
        if at_least > 0 and 0 <= self._boxes.bound(camera, body, self.width,
                                                    self.height) < at_least:
            return 0, None
        if self._covered is None:
            self._covered = np.zeros(self.width * self.height, dtype=np.uint8)
        count, r0, r1, c0, c1 = _cover(self.scene, camera, chunks, self.width, self.height,
                                       self._facing, self._covered)
        if not count:
            return 0, None
        return int(count), (int(r0), int(r1), int(c0), int(c1))

    def box_bound(self, view: Sequence[float], projection: Sequence[float], body: int) -> int:
        """At least the body's silhouette pixels (`silhouette_extent`'s count), from the
        box of its triangles alone (`kernels.box_samples`); -1 when the box reaches behind
        the near plane (no bound)."""
        return self._boxes.bound(self.camera(view, projection), body, self.width, self.height)

    def body_mask(self, view: Sequence[float], projection: Sequence[float], body: int,
                  rect: Rect) -> np.ndarray:
        """(rows, columns) bool of `rect`: where the frame's mask holds the body, drawn only
        inside the rectangle (a scissor). A pixel's winner depends only on the fragments at
        that pixel, so this is the whole frame's mask cut to the rectangle."""
        camera = self.camera(view, projection)
        winner = self._resolve(camera, rect=rect)
        return self.scene.body[winner] == body

    def _visible_triangles(self, camera: FrameCamera, only: list[int] | None = None,
                           rect: Rect | None = None) -> np.ndarray:
        """Indices of the front-facing triangles of the bodies that reach into the frustum
        (of the body chunks `only`, when given; the frustum of the pixels `rect` and a
        margin, when given)."""
        s = self.scene
        planes = frustum_planes(camera, rect, self.width, self.height)
        chunks = self._all_chunks if only is None else np.asarray(only, np.int64)
        n = visible_facing(s.chunk_start, s.chunk_size, chunks, s.chunk_centre, s.chunk_radius,
                           planes, s.normals, s.offsets,
                           np.ascontiguousarray(camera.eye, dtype=np.float64), self._facing)
        return self._facing[:n]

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
            screen_bounds(rect, self.height))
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
        depth_planes(idx, s.normals, s.offsets, camera.rotation, camera.shift,
                     float(camera.projection[0, 0]),
                     float(camera.projection[1, 1]), w, h, DEPTH_SCALE, MAX_FIXED, INDEX_BITS,
                     step, plane_b, plane_c)
        far_key = INT64_MIN
        if beyond_far:  # TinyRenderer drops fragments beyond far
            far_key = _far_key(camera.far)
        draw_triangles(sx, sy, step, plane_b, plane_c, idx, w, h, y_lo, y_hi, x_lo, x_hi,
                       np.int64(far_key), DEPTH_SCALE, MAX_FIXED, INDEX_BITS, zbuf)


def _cover(s: SceneTriangles, camera: FrameCamera, chunks: np.ndarray, width: int, height: int,
           facing: np.ndarray, covered: np.ndarray) -> tuple[int, int, int, int, int]:
    """kernels.cover_chunks of the chunks on a (width, height) screen: (pixels, rectangle)."""
    return cover_chunks(
        s.chunk_start, s.chunk_size, chunks, s.chunk_centre, s.chunk_radius, camera.frustum,
        s.normals, s.offsets, camera.eye, s.corners, camera.mvp, camera.rotation, camera.shift,
        float(camera.projection[0, 0]), float(camera.projection[1, 1]), width, height,
        MIN_DOUBLE_AREA, DEPTH_SCALE, MAX_FIXED, INDEX_BITS, np.int64(_far_key(camera.far)),
        np.int64(s.n), facing, covered)


def _cut(values: np.ndarray, rect: Rect | None, width: int) -> np.ndarray:
    """A per-pixel array of the frame (flat, row-major) cut to the pixels `rect`, flat."""
    if rect is None:
        return values
    return values.reshape(-1, width)[rect[0]:rect[1], rect[2]:rect[3]].ravel()


@functools.lru_cache(maxsize=64)
def _far_key(far: float) -> int:
    """The least key a fragment keeps when a corner lies beyond far (TinyRenderer), per
    projection (a camera's frames share it)."""
    return int(_fixed(np.array([1.0 / far]))[0]) << INDEX_BITS


def _fixed(values: np.ndarray) -> np.ndarray:
    """1/w values (or their steps per column) as fixed-point integers."""
    scaled = np.clip(np.asarray(values) * DEPTH_SCALE, -MAX_FIXED, MAX_FIXED)
    return np.rint(scaled).astype(np.int64)
