"""One house's simulator handles: the frames and counts the goal search and the replay ask for."""

from __future__ import annotations

import numpy as np

from pipeline.grid import ReachableGrid
from pipeline.sim.camera import Camera, Frame
from pipeline.sim.raster.render import Rect
from pipeline.sim.world import World
from schemas.episode import Pose


class HouseSim:
    """One house's simulator handles, with a count of the frames rendered."""

    def __init__(self, world: World, grid: ReachableGrid, camera: Camera) -> None:
        self.world = world
        self.grid = grid
        self.camera = camera
        self.sim = world.sim
        self.frames_rendered = 0
        self._distances: dict[tuple[str, float, float], float] = {}

    def pose_of(self, i: int, j: int, heading: int) -> Pose:
        x, z = self.grid.position_of(i, j)
        return Pose(x=x, z=z, rotation=heading)

    def in_range(self, object_id: str, pose: Pose) -> bool:
        key = (object_id, pose.x, pose.z)  # the turns at a cell ask again
        distance = self._distances.get(key)
        if distance is None:
            distance = self._distances[key] = self.camera.distance(object_id, pose.x, pose.z)
        return distance <= self.sim.visibility_distance_m

    def target_view(self, object_id: str, pose: Pose) -> tuple[Frame, int, int]:
        """The frame (its rgb shaded when first read), the target's pixel count and how many of
        the frame's four edges the target touches; (frame, 0, 0) when the target is out of range
        (then it cannot be visible)."""
        near = self.in_range(object_id, pose)
        frame = self.camera.render(pose, with_segmentation=near)
        self.frames_rendered += 1
        if not near:
            return frame, 0, 0
        mask = frame.segmentation == self.world.object_to_body[object_id]
        height, width = mask.shape
        return frame, int(mask.sum()), edges_touched(mask, (0, height, 0, width), height, width)

    def target_extent(self, object_id: str, pose: Pose, at_least: int = 0
                      ) -> tuple[int, Rect | None] | None:
        """At least the target's pixel count in the pose's frame and a rectangle holding
        all its pixels, from its silhouette alone ((0, None) out of range, where it cannot
        be visible, when the silhouette is empty, or when the target's box shows that it
        has fewer than `at_least` pixels); None when the renderer has no silhouette
        pass."""
        if not self.in_range(object_id, pose):
            return 0, None
        return self.camera.silhouette_extent(object_id, pose, at_least)

    def target_count(self, object_id: str, pose: Pose, rect: Rect) -> tuple[int, int]:
        """`target_view`'s pixel count and cut edges, from the frame drawn only inside
        `rect`, which must hold all the target's pixels (`target_extent`'s): the same
        numbers at a fraction of a frame's cost. Counted as a frame rendered (one view)."""
        self.frames_rendered += 1
        mask = self.camera.object_mask(object_id, pose, rect)
        return int(np.count_nonzero(mask)), edges_touched(mask, rect, self.camera.height,
                                                          self.camera.width)

    def observe(self, object_id: str, pose: Pose, with_segmentation: bool = False
                ) -> tuple[Frame, bool, int | None]:
        """The frame (its rgb shaded when first read: a replay that stops at this step never
        shades it), whether the target is visible in it and its pixel count. The
        segmentation is rendered when the target is in range (else it cannot be visible and
        the count is None) or when asked for (`Camera.is_visible` then reads it)."""
        near = self.in_range(object_id, pose)
        frame = self.camera.render(pose, with_segmentation=near or with_segmentation)
        self.frames_rendered += 1
        if not near:
            return frame, False, None
        # Camera.is_visible's rule (in range, at least sim.min_visible_pixels), from one count
        pixels = int(np.count_nonzero(frame.segmentation == self.world.object_to_body[object_id]))
        return frame, pixels >= self.sim.min_visible_pixels, pixels


def edges_touched(mask: np.ndarray, rect: Rect, height: int, width: int) -> int:
    """How many of the (height, width) frame's four edges the object's mask touches: `mask`
    covers the frame's pixels `rect` (rows, columns; the whole frame, or its silhouette's
    rectangle, outside which it has none)."""
    r0, r1, c0, c1 = rect
    return sum(on_edge and bool(side.any()) for on_edge, side in (
        (r0 == 0, mask[0]), (r1 == height, mask[-1]), (c0 == 0, mask[:, 0]),
        (c1 == width, mask[:, -1])))
