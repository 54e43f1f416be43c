"""A body's whole silhouette: its pixels were the frame not cut by the frame's edges.

The Done view's ranking (issue 23) compares the share of the target's own silhouette a goal
candidate's frame shows with the silhouette the frame would show were it `scale` times as
wide and high at the same focal length (the frame's pixels are that wider frame's middle
block, sample for sample). The wider frames are drawn by a copy of the frame's `Rasterizer`
sharing its triangles (silhouettes only), kept per rasteriser and scale.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence

import numpy as np

from pipeline.sim.raster.frame import CameraCache
from pipeline.sim.raster.render import Rasterizer

# the wider frame's width and height in frames (at 90 degrees of view: 143 degrees across)
WHOLE_SILHOUETTE_SCALE = 3


class WholeSilhouettes:
    """`count` of one rasteriser's bodies; build once per rasteriser."""

    def __init__(self, raster: Rasterizer) -> None:
        self._raster = raster
        self._wide: dict[int, Rasterizer] = {}

    def count(self, view: Sequence[float], projection: Sequence[float], body: int,
              scale: int = WHOLE_SILHOUETTE_SCALE) -> tuple[int, bool]:
        """The body's silhouette pixels in the frame `scale` times as wide and high, and
        whether it reaches that wider frame's edge (then the count is only a lower bound)."""
        proj = list(projection)
        proj[0], proj[5] = proj[0] / scale, proj[5] / scale  # same pixels, `scale` x the frame
        wide = self._widened(scale)
        count, rect = wide.silhouette_extent(view, proj, body)
        if rect is None:
            return 0, False
        # a pixel on an edge of the wider frame exactly when the rectangle reaches that edge
        r0, r1, c0, c1 = rect
        return count, r0 == 0 or c0 == 0 or r1 == wide.height or c1 == wide.width

    def _widened(self, scale: int) -> Rasterizer:
        """A rasteriser of the frame's triangles drawing `scale` x wider and higher frames
        (silhouettes only: it shares the scene, not the frame's z-buffer)."""
        wide = self._wide.get(scale)
        if wide is None:
            wide = copy.copy(self._raster)
            wide.width, wide.height = self._raster.width * scale, self._raster.height * scale
            wide._zbuffer = np.empty(wide.width * wide.height, dtype=np.int64)
            wide._covered = None  # its own pixel flags, of its size
            wide._cameras = CameraCache()
            self._wide[scale] = wide
        return wide
