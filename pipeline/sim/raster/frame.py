"""One frame's camera from pybullet's matrices, `dot`, a matrix product with the same bits
on every machine, `BodyBoxes`, the boxes that bound a body's silhouette, and a scissor's
frustum (`frustum_planes`)."""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from pipeline.sim.kernels import box_samples, camera_products, scissor_planes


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

    @cached_property
    def _products(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(mvp, eye, frustum) in one compiled pass (kernels.camera_products; the numpy is
        `camera_products_reference` in pipeline/reference/raster.py), read-only: shared by
        the frame's passes."""
        mvp, eye, frustum = np.empty((4, 4)), np.empty(3), np.empty((6, 4))
        camera_products(np.ascontiguousarray(self.view), np.ascontiguousarray(self.projection),
                        mvp, eye, frustum)
        for array in (mvp, eye, frustum):
            array.flags.writeable = False
        return mvp, eye, frustum

    @property
    def mvp(self) -> np.ndarray:
        return self._products[0]

    @property
    def eye(self) -> np.ndarray:
        return self._products[1]

    @property
    def frustum(self) -> np.ndarray:
        """(6, 4) unit planes of the frame's frustum: a point p is inside where
        planes[:, :3] . p + planes[:, 3] >= 0."""
        return self._products[2]

    @cached_property
    def rotation(self) -> np.ndarray:
        """The view's rotation, contiguous (what the compiled passes take)."""
        return np.ascontiguousarray(self.view[:3, :3])

    @cached_property
    def shift(self) -> np.ndarray:
        return np.ascontiguousarray(self.view[:3, 3])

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


MAX_CAMERAS = 4096  # (view, projection) pairs a cache keeps


class CameraCache:
    """Frame cameras kept per (view, projection): the goal search asks for several passes
    from one pose (silhouette, its whole, the count, the frame); the same values each time."""

    def __init__(self) -> None:
        self._cameras: dict[tuple, FrameCamera] = {}

    def get(self, view: Sequence[float], projection: Sequence[float]) -> FrameCamera:
        key = (tuple(view), tuple(projection))
        camera = self._cameras.get(key)
        if camera is None:
            if len(self._cameras) >= MAX_CAMERAS:
                self._cameras.clear()
            camera = self._cameras[key] = FrameCamera.from_pybullet(view, projection)
        return camera


class BodyBoxes:
    """Each body's box of its triangles (built on first use), and the least number of pixels its
    silhouette can have in a frame: the box projected (`kernels.box_samples`), -1 when the box
    reaches behind the near plane (no bound)."""

    def __init__(self, corners: np.ndarray, chunk_start: np.ndarray, chunk_size: np.ndarray,
                 body_chunks: dict[int, np.ndarray]) -> None:
        self._corners, self._start, self._size = corners, chunk_start, chunk_size
        self._body_chunks = body_chunks
        self._boxes: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def box(self, body: int) -> tuple[np.ndarray, np.ndarray]:
        box = self._boxes.get(body)
        if box is None:
            points = np.concatenate([
                self._corners[self._start[k]:self._start[k] + self._size[k]].reshape(-1, 3)
                for k in self._body_chunks[body]])
            box = self._boxes[body] = (points.min(axis=0), points.max(axis=0))
        return box

    def bound(self, camera: FrameCamera, body: int, width: int, height: int) -> int:
        lo, hi = self.box(body)
        return int(box_samples(lo, hi, camera.mvp, width, height))


# A scissor's frustum reaches this many pixels past its rectangle: the chunk test is exact
# in real arithmetic, the margin covers rounding at the rectangle's edges.
SCISSOR_MARGIN_PX = 1.0

# (first row, end row, first column, end column) of output pixels, ends excluded
Rect = tuple[int, int, int, int]


def frustum_planes(camera: FrameCamera, rect: Rect | None, width: int,
                   height: int) -> np.ndarray:
    """(6, 4) unit planes of the frame's frustum (of the pixels `rect` and a margin,
    when given; compiled, `kernels.scissor_planes`): a point p is inside where
    planes[:, :3] . p + planes[:, 3] >= 0."""
    if rect is None:
        return camera.frustum
    planes = np.empty((6, 4))
    scissor_planes(camera.mvp, scissor_ndc(rect, width, height), planes)
    return planes


def scissor_ndc(rect: Rect, width: int, height: int) -> np.ndarray:
    """(x_lo, x_hi, y_lo, y_hi): the ndc bounds of the rectangle's samples and a margin
    (x = W/2 (ndc + 1), row = H - 1 - y)."""
    (x_lo, x_hi), (y_lo, y_hi) = screen_bounds(rect, height)
    return np.array([2.0 * v / size - 1.0 for v, size in (
        (x_lo - SCISSOR_MARGIN_PX, width), (x_hi + SCISSOR_MARGIN_PX, width),
        (y_lo - SCISSOR_MARGIN_PX, height), (y_hi + SCISSOR_MARGIN_PX, height))])


def screen_bounds(rect: Rect, height: int) -> tuple[tuple[int, int], tuple[int, int]]:
    """((first, last) screen column, (first, last) screen row) of the output pixels
    `rect`, both ends included."""
    r0, r1, c0, c1 = rect
    return (c0, c1 - 1), (height - r1, height - 1 - r0)
