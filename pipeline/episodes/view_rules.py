"""What the goal search learns of a candidate pose (`GoalView`) and the rules a Done view
must pass (`GoalSearch`)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from pipeline.episodes.sight import face_share, view_side
from schemas.house import HouseObject


@dataclass(frozen=True)
class GoalView:
    """What the goal search learns of one candidate pose: the target's pixels in its frame,
    their share of the target's whole silhouette (drawn alone, unoccluded, uncut by the
    frame's edges), whether that silhouette lies wholly inside the frame, how many of the
    frame's edges the target's pixels touch, and the shorter side (pixels) of the rectangle
    its silhouette covers in the frame; the share of its outline seen as an edge against
    what lies round it (`outline_contrast`; 1 until measured, which only a view that would
    win is); and whether its silhouette reaches the frame's top edge (its top cut off)."""

    pixels: int
    share: float
    inside: bool
    edges: int = 0
    side: int = 0
    contrast: float = 1.0
    top_cut: bool = False
    lightness: float = 100.0  # its pixels' mean CIELab L* (100 until measured, with contrast)
    clear: bool = False  # inside, and its silhouette `GoalSearch.clearance` clear of each edge


@dataclass(frozen=True)
class GoalSearch:
    """The Done view's rules: at least `min_pixels` target pixels and `min_share` of its
    silhouette; with `min_side`, a silhouette at least that many pixels high and wide in the
    frame; with `min_face`, only poses that see at least that share of the target's widest
    side (`face_share`: no flat thing seen edge-on); with `min_contrast`, a frame in which at
    least that share of the target's outline stands out from what lies round it
    (`outline_contrast`: no dark slab on a dark shelf); with `top_in_frame`, a silhouette
    clear of the frame's top edge (a refrigerator's top shown), sought only from cells at
    least `min_distance` from it (`top_distance`: the nearer ones cannot show it); with
    `sides`, only poses seeing the target from those of its sides (`view_side`: a model that
    reads from its front only); a target darker than `dark_lightness` (`mean_lightness`)
    shown on at least `dark_min_pixels` (a dark radio on a dark desk is a blot)."""

    min_pixels: int
    min_share: float
    whole_in_frame: bool = False  # only views with the target wholly inside the frame
    min_side: int = 0
    min_face: float = 0.0
    min_contrast: float = 0.0
    top_in_frame: bool = False
    sides: Sequence[str] | None = None
    min_distance: float = 0.0  # goal cells at least this far (floor distance) from its box
    dark_lightness: float = 0.0  # a view of the target darker than this (mean L*) ...
    dark_min_pixels: int = 0  # ... shows at least this many of its pixels
    clearance: int = 1  # pixels from each edge of a silhouette a view ranks `clear` with
    clear_required: bool = False  # only `clear` views (with `whole_in_frame`)

    def key(self, view: GoalView, order: int) -> tuple[int, int, int, int]:
        """The least wins: wholly inside the frame (first those `clearance` pixels clear of
        every edge: a bottle touching the frame's side reads as cut off), then the share of
        the silhouette shown (in steps of `SHARE_STEP`), then the most pixels, then the
        nearer candidate."""
        return (0 if view.clear else 1 if view.inside else 2, -share_step(view.share),
                -view.pixels, order)

    def accepts(self, view: GoalView) -> bool:
        return (view.pixels >= self.min_pixels and view.share >= self.min_share
                and (view.inside or not self.whole_in_frame)
                and (view.clear or not (self.whole_in_frame and self.clear_required))
                and view.side >= self.min_side
                and view.contrast >= self.min_contrast
                and not (self.top_in_frame and view.top_cut)
                and not (view.lightness < self.dark_lightness
                         and view.pixels < self.dark_min_pixels))

    def measures_frame(self) -> bool:
        """Whether a view that would win is judged on its whole frame (contrast, lightness)."""
        return self.min_contrast > 0 or self.dark_min_pixels > 0

    def admits(self, target: HouseObject, from_xz: Sequence[float]) -> bool:
        """Whether a goal cell at `from_xz` may show the target: not edge-on, and from a
        side its model reads from."""
        return (face_share(target, from_xz) >= self.min_face
                and (self.sides is None or view_side(target, from_xz) in self.sides))


SHARE_STEP = 0.05  # shares of the silhouette within one step count as equal; pixels decide


def share_step(share: float) -> int:
    return int(math.floor(share / SHARE_STEP + 1e-9))
