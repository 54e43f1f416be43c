"""Goal and start: the Done view of a target among the candidate poses, and a start cell."""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from pipeline.episodes.base import Goal
from pipeline.episodes.goal_cells import goal_poses
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.sight import mask_extent, rect_clear_of_edges
from pipeline.episodes.view_rules import GoalSearch, GoalView
from pipeline.sim.camera import Frame
from pipeline.sim.raster.render import Rect
from schemas.episode import Pose
from schemas.house import HouseObject


@dataclass
class GoalCandidate:
    order: int
    cell: tuple[int, int]
    heading: int
    pose: Pose
    bound: GoalView | None  # an upper bound of its view (its silhouette), None: not known
    rect: Rect | None  # holds all the target's pixels in the frame (None: render whole)
    whole: int  # the target's whole silhouette in pixels (0: unknown or not yet drawn)
    refined: bool = True  # False: cut by the frame, its share bound still 1 (not yet drawn)


def candidate_bound(house_sim: HouseSim, target: HouseObject, pose: Pose, min_pixels: int = 0,
                    clearance: int = 1) -> tuple[GoalView | None, Rect | None, int, bool]:
    """The best view the pose can give from its silhouette in the frame (pixels, inside or
    cut, and clear of every edge by `clearance` pixels or not; a share of 1, or for a
    silhouette inside the frame its exact bound), the rectangle
    holding the target's pixels, the whole silhouette's pixels when known and whether the
    bound is final (a cut silhouette's share is refined by `refine_bound` when needed);
    (None, None, 0, True) without a silhouette pass (TinyRenderer). A silhouette the
    target's box shows has fewer than `min_pixels` is not drawn: its view is empty, like
    the view of any silhouette under `min_pixels`, which the search never draws."""
    extent = house_sim.target_extent(target.id, pose, min_pixels)
    if extent is None:
        return None, None, 0, True
    in_frame, rect = extent
    if rect is None or in_frame == 0:
        return GoalView(0, 0.0, False), None, 0, True
    height, width = house_sim.camera.height, house_sim.camera.width
    inside = rect_clear_of_edges(rect, height, width, 1)
    clear = rect_clear_of_edges(rect, height, width, clearance)
    side = min(rect[1] - rect[0], rect[3] - rect[2])
    view = GoalView(in_frame, 1.0, inside, 0, side, top_cut=rect[0] <= 0, clear=clear)
    return view, rect, in_frame if inside else 0, inside


def refine_bound(house_sim: HouseSim, target: HouseObject, c: GoalCandidate) -> None:
    """A cut candidate's share bound from the whole silhouette (the frame widened at the same
    focal length): its pixels in the frame over the whole's; 0 when the silhouette reaches
    past even the widened frame (never seen whole from there)."""
    whole, beyond = house_sim.camera.whole_silhouette(target.id, c.pose)
    pixels = c.bound.pixels
    c.whole = 0 if beyond else max(whole, pixels)
    c.bound = replace(c.bound, share=pixels / c.whole if c.whole else 0.0, inside=False,
                      edges=0, clear=False)
    c.refined = True


def find_goal(house_sim: HouseSim, target: HouseObject, n_candidates: int,
              rules: GoalSearch) -> tuple[Goal | None, GoalView | None]:
    """The Done view: of the candidate poses (the `n_candidates` reachable cells nearest the
    target, each facing its quantised bearing), the one `rules.key` ranks first among those
    `rules` accepts: the target wholly inside the frame first, then the largest share of its
    silhouette shown (its pixels in the frame over its silhouette drawn alone, unoccluded and
    in a frame widened at the same focal length so the frame's edges cut nothing: so both
    occlusion and the frame's edges lower it), then the most pixels, then the nearer cell.
    Also returns the best view any candidate gave (by share, then pixels), for a rejection's
    detail.

    A candidate is rendered only when it can win: its silhouette bounds its view (pixels,
    share; insideness is exact), candidates are taken best bound first, and once the best
    view ranks before the next bound, none of the rest can beat it. A cut silhouette's share
    bound starts at 1 and is drawn (`refine_bound`) only when that candidate comes up. A
    candidate's frame is drawn only inside its silhouette's rectangle (the counts and edges
    are the whole frame's); the chosen one is rendered whole once, for its rgb."""
    grid = house_sim.grid
    rules = replace(rules, min_pixels=max(rules.min_pixels, house_sim.sim.min_visible_pixels))
    candidates = []
    every = goal_poses(grid, target, house_sim.sim.visibility_distance_m, n_candidates,
                       rules.min_distance)
    admitted = {cell: rules.admits(target, grid.position_of(*cell)) for cell, _ in every}
    poses = [(cell, heading) for cell, heading in every if admitted[cell]]
    house_sim.camera.prefetch_distances(target.id, [grid.position_of(*c) for c, _ in poses])
    for order, ((i, j), heading) in enumerate(poses):
        pose = house_sim.pose_of(i, j, heading)
        bound, rect, whole, refined = candidate_bound(house_sim, target, pose, rules.min_pixels,
                                                      rules.clearance)
        candidates.append(GoalCandidate(order, (i, j), heading, pose, bound, rect, whole,
                                        refined))
    bounded = all(c.bound is not None for c in candidates)
    queue = [(rules.key(c.bound, c.order) if bounded else (c.order,), c.order, c)
             for c in candidates]
    heapq.heapify(queue)
    best: tuple[tuple[int, int, int, int], GoalCandidate, GoalView, Frame | None] | None = None
    views: list[GoalView] = []
    unrendered: list[GoalCandidate] = []
    while queue:
        bound_key, _, c = heapq.heappop(queue)
        if bounded:
            if best is not None and best[0] <= bound_key:
                break  # taken best bound first: no candidate left can beat the best
            if not rules.accepts(c.bound):
                unrendered.append(c)
                continue
            if not c.refined:
                refine_bound(house_sim, target, c)
                heapq.heappush(queue, (rules.key(c.bound, c.order), c.order, c))
                continue
        frame, view = candidate_view(house_sim, target, c, rules.clearance)
        if (rules.measures_frame() and rules.accepts(view)
                and (best is None or rules.key(view, c.order) < best[0])):
            frame, view = contrast_view(house_sim, target, c, view)
        views.append(view)
        if rules.accepts(view) and (best is None or rules.key(view, c.order) < best[0]):
            best = (rules.key(view, c.order), c, view, frame)
    if best is None:
        return None, rejection_view(house_sim, target, rules, views, unrendered)
    _, c, view, frame = best
    if frame is None and not rules.measures_frame():  # the metrics' contrast, of this view alone
        frame, view = contrast_view(house_sim, target, c, view, counted=False)
    if frame is None:  # drawn whole only when its Done step is stored
        frame = house_sim.done_frame(c.pose)
    return Goal(c.cell, c.heading, frame, view.pixels, view.edges, view.share,
                view.contrast), view


def rejection_view(house_sim: HouseSim, target: HouseObject, rules: GoalSearch,
                   views: list[GoalView], unrendered: list[GoalCandidate]) -> GoalView | None:
    """For a rejection's detail, when no candidate was accepted: of the views drawn whose
    only fault is their ground (accepted with a full contrast and lightness), the best by
    contrast; failing any, `best_seen` of every candidate's view, the candidates the search
    left undrawn included (`undrawn_views`). Only a view the search drew can be dull: the
    others' contrast is never measured."""
    dull = [v for v in views if not rules.accepts(v)
            and rules.accepts(replace(v, contrast=1.0, lightness=100.0))]
    if dull:
        return max(dull, key=lambda v: (v.contrast, v.share, v.pixels))
    return best_seen(views + undrawn_views(house_sim, target, rules, views, unrendered),
                     rules.min_pixels)


def _seen_rank(view: GoalView) -> tuple[bool, float, int]:
    return view.inside, view.share, view.pixels


def undrawn_views(house_sim: HouseSim, target: HouseObject, rules: GoalSearch,
                  views: Sequence[GoalView], undrawn: Sequence[GoalCandidate]
                  ) -> list[GoalView]:
    """The views of the undrawn candidates showing `rules.min_pixels` by their silhouette
    that `best_seen` could pick, in `undrawn`'s order. They are drawn best bound first
    (insideness exact, share and pixels at most the bound's), each only while its bound
    reaches the best view showing `min_pixels` so far: one whose bound ranks below that
    can be neither `best_seen`'s pick nor tied with it, so the pick is the one drawing them
    all would give."""
    large = [_seen_rank(v) for v in views if v.pixels >= rules.min_pixels]
    best = max(large) if large else None
    queue = [(_bound_order(c), k, c) for k, c in enumerate(undrawn)
             if c.bound.pixels >= rules.min_pixels]
    heapq.heapify(queue)
    drawn: dict[int, GoalView] = {}
    while queue:
        _, k, c = heapq.heappop(queue)
        if best is not None and _seen_rank(c.bound) < best:
            break  # taken best bound first: no candidate left can reach the best
        if not c.refined:
            refine_bound(house_sim, target, c)
            heapq.heappush(queue, (_bound_order(c), k, c))
            continue
        view = candidate_view(house_sim, target, c, rules.clearance)[1]
        drawn[k] = view
        if view.pixels >= rules.min_pixels and (best is None or _seen_rank(view) > best):
            best = _seen_rank(view)
    return [drawn[k] for k in sorted(drawn)]


def _bound_order(c: GoalCandidate) -> tuple[int, float, int]:
    inside, share, pixels = _seen_rank(c.bound)
    return -int(inside), -share, -pixels


def best_seen(views: Sequence[GoalView], min_pixels: int) -> GoalView | None:
    """Of the views that show `min_pixels`, the largest share (then pixels); failing any,
    the most pixels."""
    if not views:
        return None
    large = [v for v in views if v.pixels >= min_pixels]
    if large:
        return max(large, key=_seen_rank)
    return max(views, key=lambda v: (v.pixels, v.share))


def candidate_view(house_sim: HouseSim, target: HouseObject, c: GoalCandidate,
                   clearance: int = 1) -> tuple[Frame | None, GoalView]:
    """The candidate's frame (None when drawn only inside its rectangle) and view (clear:
    inside, `clearance` pixels from each edge of the frame)."""
    if c.rect is None and c.bound is not None:  # an empty silhouette: nothing to draw
        return None, GoalView(0, 0.0, False)
    if c.rect is None:  # no silhouette pass: the whole frame, the share from the frame alone
        frame, pixels, edges = house_sim.target_view(target.id, c.pose)
        body = house_sim.world.object_to_body[target.id]
        side, top_cut, clear = mask_extent(frame, body, clearance)
        return frame, GoalView(pixels, 1.0 if edges == 0 else 0.0, edges == 0, edges, side,
                               top_cut=top_cut, clear=edges == 0 and clear)
    pixels, edges = house_sim.target_count(target.id, c.pose, c.rect)
    share = min(1.0, pixels / c.whole) if c.whole else 0.0
    return None, GoalView(pixels, share, c.bound.inside, edges, c.bound.side,
                          top_cut=c.bound.top_cut, clear=c.bound.clear)


def contrast_view(house_sim: HouseSim, target: HouseObject, c: GoalCandidate, view: GoalView,
                  counted: bool = True) -> tuple[Frame | None, GoalView]:
    """The view with the target's `outline_contrast` in the candidate's frame (counted as a
    frame rendered unless its view was), measured only for a view that would win, since it
    needs the shaded frame; and that frame when it was drawn whole (`HouseSim.contrast`)."""
    house_sim.frames_rendered += counted
    frame, contrast, lightness = house_sim.contrast(target.id, c.pose, c.rect)
    return frame, replace(view, contrast=contrast, lightness=lightness)


def sample_start_cell(starts: np.ndarray, rng: np.random.Generator) -> tuple[int, int]:
    row = starts[int(rng.integers(len(starts)))]
    return int(row[0]), int(row[1])
