"""The numpy references of pipeline/sim/shading.py's compiled uv maps
(scene_kernels.uv_maps_into) and mip pyramids (scene_kernels.mip_texels)."""

from __future__ import annotations

import numpy as np

from pipeline.scene.textures import mip_levels
from pipeline.sim.shading import Pyramid
from pipeline.sim.world import cross


def uv_maps_reference(corners: np.ndarray, uv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`uv_maps` in numpy."""
    a = corners[:, 1] - corners[:, 0]
    b = corners[:, 2] - corners[:, 0]
    c = cross(a, b)
    bc, ca = cross(b, c), cross(c, a)
    det = a[:, 0] * bc[:, 0] + a[:, 1] * bc[:, 1] + a[:, 2] * bc[:, 2]
    valid = np.abs(det) > 1e-18
    det = np.where(valid, det, 1.0)
    d1 = uv[:, 1] - uv[:, 0]
    d2 = uv[:, 2] - uv[:, 0]
    linear = d1[:, :, None] * bc[:, None, :] + d2[:, :, None] * ca[:, None, :]
    linear = linear / det[:, None, None]
    p0 = corners[:, 0]
    shift = uv[:, 0] - (linear[:, :, 0] * p0[:, None, 0] + linear[:, :, 1] * p0[:, None, 1]
                        + linear[:, :, 2] * p0[:, None, 2])
    maps = np.concatenate([linear, shift[:, :, None]], axis=2)
    maps[~valid] = 0.0
    return maps, valid


def pyramid_reference(image: np.ndarray) -> Pyramid:
    """The pyramid from `mip_levels` (numpy), level by level: what `_pyramid` gives."""
    levels = mip_levels(np.ascontiguousarray(image[..., :3], dtype=np.uint8))
    sizes = np.array([lv.shape[0] * lv.shape[1] for lv in levels], dtype=np.int64)
    return Pyramid(
        texels=np.concatenate([lv.reshape(-1, 3) for lv in levels]),
        offsets=np.cumsum(sizes) - sizes,
        widths=np.array([lv.shape[1] for lv in levels], dtype=np.int64),
        heights=np.array([lv.shape[0] for lv in levels], dtype=np.int64),
    )
