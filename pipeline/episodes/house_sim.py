"""One house's simulator handles: the frames and counts the goal search and the replay ask for."""

from __future__ import annotations

import numpy as np

from pipeline.episodes.sight import (
    CONTRAST_BAND_PX,
    CONTRAST_WINDOW_PX,
    mean_lightness,
    outline_contrast,
)
from pipeline.grid import ReachableGrid
from pipeline.sim.camera import Camera, Frame, pose_key
from pipeline.sim.raster.render import Rect
from pipeline.sim.world import World
from schemas.episode import Pose

# outline_contrast reads the frame this far round the target's pixels (its crop)
CONTRAST_REACH_PX = CONTRAST_BAND_PX + CONTRAST_WINDOW_PX
# a contrast whose part of the frame is more than this share of it draws the whole frame, which
# a Done step then stores (drawing the part and later the whole would cost more)
WHOLE_FRAME_SHARE = 0.5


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

    def contrast(self, object_id: str, pose: Pose, rect: Rect | None
                 ) -> tuple[Frame | None, float, float]:
        """The target's `outline_contrast` and `mean_lightness` in the pose's frame, and that
        frame when it was drawn whole for them. `rect` holds all the target's pixels (None:
        unknown): the frame is then drawn and shaded only round it, as far as the contrast's
        windows reach (the same values), unless that is most of the frame, which is then
        drawn whole and given back for a Done step to store."""
        body = self.world.object_to_body[object_id]
        part = None if rect is None else grown(rect, CONTRAST_REACH_PX, self.camera.height,
                                               self.camera.width)
        if part is None or area(part) > WHOLE_FRAME_SHARE * self.camera.height * self.camera.width:
            frame = self.camera.render(pose, with_segmentation=True)
            return (frame, *_contrast_and_lightness(frame, body))
        return (None, *_contrast_and_lightness(self.camera.render_part(pose, part), body))

    def done_frame(self, pose: Pose) -> Frame:
        """The pose's whole frame, drawn and shaded when its rgb is first read: a Done frame
        whose step is never stored (no start, every attempt rejected) is never drawn."""
        return Frame(pose=pose_key(pose), shade=lambda: self.camera.render(pose).rgb)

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


def grown(rect: Rect, margin: int, height: int, width: int) -> Rect:
    """The rectangle `margin` pixels wider on every side, cut to the (height, width) frame."""
    r0, r1, c0, c1 = rect
    return max(r0 - margin, 0), min(r1 + margin, height), max(c0 - margin, 0), min(
        c1 + margin, width)


def area(rect: Rect) -> int:
    return (rect[1] - rect[0]) * (rect[3] - rect[2])


def edges_touched(mask: np.ndarray, rect: Rect, height: int, width: int) -> int:
    """How many of the (height, width) frame's four edges the object's mask touches: `mask`
    covers the frame's pixels `rect` (rows, columns; the whole frame, or its silhouette's
    rectangle, outside which it has none)."""
    r0, r1, c0, c1 = rect
    return sum(on_edge and bool(side.any()) for on_edge, side in (
        (r0 == 0, mask[0]), (r1 == height, mask[-1]), (c0 == 0, mask[:, 0]),
        (c1 == width, mask[:, -1])))


def _contrast_and_lightness(frame: Frame, body: int) -> tuple[float, float]:
    mask = frame.segmentation == body
    return outline_contrast(frame.rgb, mask), mean_lightness(frame.rgb, mask)
