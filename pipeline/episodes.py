"""Episodes: a target, a goal pose it is visible from, a start, the exact shortest plan, and the
plan replayed in the simulator with one egocentric frame per step.

Per house (one `World`, built once; randomness from `item_rng(seed, "episodes", house_id)`):
- targets are drawn as the DivScene release draws them, uniformly among the eligible objects
  (the box's vertical extent overlaps [target_min_height_m, target_max_height_m]; walls are not
  objects; with a library, drawn with a model: `targets_with_model_only`), types already used
  in the house tried last, and a target the Done view rejects is drawn again among the objects
  of its kind and size (`TargetDraw`), so the episodes keep the pool's shares; each episode
  records the target's
  class, the objects a viewer cannot tell apart from it (its name or library model, connected:
  `alike_classes`, `schemas/episode.py` `TARGET_RULE`), any of which counts as found;
- the goal is, of the `goal_candidates` reachable cells nearest the target's footprint (within
  the visibility distance), the pose (facing the target's bearing quantised to 90 degrees, or
  the other heading within 90 degrees of it: `candidate_headings`)
  whose frame shows the target wholly inside it, then the largest share of its whole
  silhouette, then the most pixels; it must show at least `min_target_pixels` and
  `min_target_share` of its silhouette, else the target is rejected;
- the start is a reachable cell of the target's room `min_steps`..`max_steps` grid steps from
  the goal; the plan is
  `plan_explained_path` (as the DivScene release: every step toward the goal, the agent facing
  its first step, a turn only where the cell ahead is unreachable or the difference on the
  current axis is zero, at most one turn at the goal, and as short as the exact shortest plan
  from that pose), at most `max_actions` actions with Done; the episode is replayed by the
  simulator's `Agent` (every MoveAhead must succeed, the target visible and in range at Done);
  a failure is a `Rejection` and the start is drawn again, up to `max_retries` times. So is a
  start from which the target is already visible and within range (an agent saying Done at
  once would succeed).
"""

from __future__ import annotations

import heapq
import math
import weakref
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import cv2
import numpy as np
import shapely

from pipeline.config import EpisodesParams, Params
from pipeline.geometry import object_footprint
from pipeline.grid import ReachableGrid
from pipeline.paper import action_share_pct
from pipeline.paths import RunAssets
from pipeline.planning import (
    DONE,
    MOVE,
    ExplainedPlanFailure,
    Plan,
    cells_within_steps,
    heading_towards,
    plan_explained_path,
)
from pipeline.png import encode_png
from pipeline.seeding import item_rng
from pipeline.sim.agent import Agent
from pipeline.sim.camera import Camera, Frame
from pipeline.sim.raster.render import Rect
from pipeline.sim.shading import colour_stats
from pipeline.sim.world import World, WorldError
from schemas.base import Image
from schemas.episode import Cell, Episode, Pose, Step
from schemas.grid import GridRecord
from schemas.house import House, HouseObject, HouseRow, Vec3
from schemas.rejection import Rejection
from schemas.vocab import action_table

STAGE = "episodes"
IMAGE_EXTENSIONS = {"png": "png", "jpeg": "jpg"}
class EpisodeError(ValueError):
    """The inputs of the episodes stage do not fit together; the message names the house."""


@dataclass
class HouseEpisodes:
    """Everything one house gives: its episodes, their steps in order, what was dropped."""

    house_id: str
    split: str
    wanted: int
    episodes: list[Episode] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)
    rejections: list[Rejection] = field(default_factory=list)
    frames_rendered: int = 0
    done_target_pixels: list[int] = field(default_factory=list)  # per episode, in order
    done_target_cut: list[bool] = field(default_factory=list)  # touches the frame's edge
    done_target_share: list[float] = field(default_factory=list)  # of its silhouette shown
    # the target pool: objects in the height band, and the classes they fall in
    pool_in_band: int = 0
    pool_classes: int = 0
    # per step frame: (distinct colours, pure-white share), for the metrics
    frame_colours: list[tuple[int, float]] = field(default_factory=list)
    library_targets: int = 0  # episodes whose target is drawn with a library model


@dataclass(frozen=True, eq=False)
class Goal:
    cell: tuple[int, int]
    heading: int
    rgb: np.ndarray  # the frame the target was seen in: the Done step's frame, not re-rendered
    target_pixels: int = 0
    cut_edges: int = 0  # how many of the frame's four edges the target touches
    target_share: float = 0.0  # of the target's whole silhouette, the share the frame shows

    @property
    def cut_at_edge(self) -> bool:
        return self.cut_edges > 0


class ReplayFailure(Exception):
    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail


# ---------------------------------------------------------------------------------------------
# Targets


def object_overlaps_heights(obj: HouseObject, low: float, high: float) -> bool:
    """Whether the object's vertical extent [bottom, top] overlaps [low, high]."""
    bottom = obj.position.y - obj.size.y / 2.0
    top = obj.position.y + obj.size.y / 2.0
    return bottom <= high and top >= low


def alike_classes(house: House) -> dict[str, tuple[str, ...]]:
    """Each object's class, by id: the sorted ids of the house's objects a viewer cannot tell
    apart from it, those sharing its display name or its library model, connected (the union
    of both relations; schemas/episode.py `TARGET_RULE`)."""
    parent = {o.id: o.id for o in house.objects}

    def root(i: str) -> str:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    first: dict[tuple[str, str], str] = {}
    for o in sorted(house.objects, key=lambda o: o.id):
        keys = [("name", o.name)] + ([("model", o.asset_id)] if o.asset_id is not None else [])
        for key in keys:
            if key in first:
                parent[root(o.id)] = root(first[key])
            else:
                first[key] = o.id
    members: dict[str, list[str]] = {}
    for i in sorted(parent):
        members.setdefault(root(i), []).append(i)
    return {i: tuple(members[root(i)]) for i in parent}


def target_candidates(house: House, params: EpisodesParams,
                      models_only: bool = False) -> list[HouseObject]:
    """The house's objects that can be targets, by id: the release's rule (not a wall, and
    walls and floors are not objects; the box's vertical extent overlaps
    [target_min_height_m, target_max_height_m]); with `models_only`, of those only the ones
    drawn with a library model (every object of the release is a model; a procedural
    stand-in box is not a target a viewer can name), unless none is (a house built without
    a library)."""
    low, high = params.target_min_height_m, params.target_max_height_m
    band = sorted((o for o in house.objects if object_overlaps_heights(o, low, high)),
                  key=lambda o: o.id)
    modelled = [o for o in band if o.asset_id is not None]
    return modelled if models_only and modelled else band


SMALL_TARGET_M = 0.3  # a target whose box's largest side is under this is small (its stratum)
Stratum = tuple[str, bool]  # (floor / on top / wall, small)


def target_stratum(obj: HouseObject) -> Stratum:
    """The object's kind (what it stands on: the floor, a wall, or on top of another object)
    and whether it is small: the draw keeps the pool's shares of these."""
    kind = obj.support if obj.support in ("floor", "wall") else "on top"
    return kind, max(obj.size.x, obj.size.y, obj.size.z) < SMALL_TARGET_M


def target_order(candidates: Sequence[HouseObject],
                 rng: np.random.Generator) -> list[HouseObject]:
    """The candidates in a seeded uniform order (the release draws a target uniformly among the
    eligible objects, whatever its kind or size)."""
    ordered = sorted(candidates, key=lambda o: o.id)
    return [ordered[k] for k in rng.permutation(len(ordered))]


def next_target(order: Sequence[HouseObject], used_types: set[str], tried: set[str],
                stratum: Stratum | None = None) -> HouseObject | None:
    """The first untried object of a type not used in the house yet; failing that, of a used
    type (the release tries used types last); else None. Of `stratum` alone, when given."""
    for allow_used in (False, True):
        for obj in order:
            if ((obj.name in used_types) == allow_used and obj.id not in tried
                    and (stratum is None or target_stratum(obj) == stratum)):
                return obj
    return None


def stratum_counts(candidates: Iterable[HouseObject]) -> dict[Stratum, int]:
    """How many of the candidates each stratum holds."""
    return dict(Counter(target_stratum(o) for o in candidates))


class TargetDraw:
    """A house's targets, drawn so that the episodes keep the pool's shares of kind and size
    (`target_stratum`) whatever the Done view rejects and whatever types repeat: a stratum is
    drawn with probability proportional to `weights` (the pool's counts: the build's, or
    without them the house's own, which is the release's uniform draw) among the strata with
    untried objects, then its objects are tried in a seeded uniform order, types not yet used
    in the house first, until one gives an episode; a stratum none of whose objects does is
    counted (`exhausted`) and the draw is made again among the strata left."""

    def __init__(self, candidates: Sequence[HouseObject], rng: np.random.Generator,
                 weights: dict[Stratum, float] | None = None) -> None:
        self.order = target_order(candidates, rng)
        self.rng = rng
        self.weights = weights if weights is not None else stratum_counts(candidates)
        self.used_types: set[str] = set()
        self.tried: set[str] = set()
        self.stratum: Stratum | None = None  # kept until one of its objects gives an episode
        self.exhausted: list[Stratum] = []

    def next(self) -> HouseObject | None:
        """The next target to try; None when every object was tried."""
        while True:
            if self.stratum is None:
                self.stratum = self._draw_stratum()
                if self.stratum is None:
                    return None
            target = next_target(self.order, self.used_types, self.tried, self.stratum)
            if target is not None:
                self.tried.add(target.id)
                return target
            self.exhausted.append(self.stratum)
            self.stratum = None

    def _draw_stratum(self) -> Stratum | None:
        left = sorted({target_stratum(o) for o in self.order if o.id not in self.tried})
        if not left:
            return None
        w = np.array([float(self.weights.get(s, 0)) for s in left])
        if w.sum() <= 0:  # strata the weights do not know: the house's own counts
            w = np.array([float(sum(target_stratum(o) == s for o in self.order)) for s in left])
        return left[int(self.rng.choice(len(left), p=w / w.sum()))]

    def gave_episode(self, target: HouseObject) -> None:
        self.used_types.add(target.name)
        self.stratum = None


# ---------------------------------------------------------------------------------------------
# Goal, start, plan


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

    def target_extent(self, object_id: str, pose: Pose) -> tuple[int, Rect | None] | None:
        """At least the target's pixel count in the pose's frame and a rectangle holding
        all its pixels, from its silhouette alone ((0, None) out of range, where it cannot
        be visible, or when the silhouette is empty); None when the renderer has no
        silhouette pass."""
        if not self.in_range(object_id, pose):
            return 0, None
        return self.camera.silhouette_extent(object_id, pose)

    def target_count(self, object_id: str, pose: Pose, rect: Rect) -> tuple[int, int]:
        """`target_view`'s pixel count and cut edges, from the frame drawn only inside
        `rect`, which must hold all the target's pixels (`target_extent`'s): the same
        numbers at a fraction of a frame's cost. Counted as a frame rendered (one view)."""
        self.frames_rendered += 1
        mask = self.camera.object_mask(object_id, pose, rect)
        return int(np.count_nonzero(mask)), edges_touched(mask, rect, self.camera.height,
                                                          self.camera.width)

    def observe(self, object_id: str, pose: Pose) -> tuple[np.ndarray, bool, int | None]:
        """The frame's RGB, whether the target is visible in it and its pixel count. The
        segmentation is rendered only when the target is in range (else it cannot be visible
        and the count is None)."""
        near = self.in_range(object_id, pose)
        frame = self.camera.render(pose, with_segmentation=near)
        self.frames_rendered += 1
        if not near:
            return frame.rgb, False, None
        # Camera.is_visible's rule (in range, at least sim.min_visible_pixels), from one count
        pixels = int(np.count_nonzero(frame.segmentation == self.world.object_to_body[object_id]))
        return frame.rgb, pixels >= self.sim.min_visible_pixels, pixels


def edges_touched(mask: np.ndarray, rect: Rect, height: int, width: int) -> int:
    """How many of the (height, width) frame's four edges the object's mask touches: `mask`
    covers the frame's pixels `rect` (rows, columns; the whole frame, or its silhouette's
    rectangle, outside which it has none)."""
    r0, r1, c0, c1 = rect
    return sum(on_edge and bool(side.any()) for on_edge, side in (
        (r0 == 0, mask[0]), (r1 == height, mask[-1]), (c0 == 0, mask[:, 0]),
        (c1 == width, mask[:, -1])))


_CELL_POINTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _cell_points(grid: ReachableGrid) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The grid's reachable cells, their centres' x and z and those as shapely points: made
    once per grid (every target of a house asks for them), the same values each time."""
    got = _CELL_POINTS.get(grid)
    if got is None:
        cells = grid.cells()
        xs = grid.origin_x + cells[:, 0] * grid.cell_size
        zs = grid.origin_z + cells[:, 1] * grid.cell_size
        got = (cells, xs, zs, shapely.points(xs, zs))
        _CELL_POINTS[grid] = got
    return got


def goal_candidate_cells(
    grid: ReachableGrid, target: HouseObject, max_distance: float, n: int
) -> list[tuple[int, int]]:
    """Up to n reachable cells nearest the target's footprint, within max_distance.

    Cells in the target's own room come first: the nearest cells to a picture on a wall are
    often on the wall's other side. Then nearest first; ties go to the cell nearer the target's
    centre (it faces the target more squarely), then by (i, j). Distances are rounded to 0.1 mm
    so float noise does not decide ties."""
    cells, xs, zs, points = _cell_points(grid)
    if len(cells) == 0:
        return []
    distance = np.round(shapely.distance(points, object_footprint(target)), 4)
    to_centre = np.round(np.hypot(xs - target.position.x, zs - target.position.z), 4)
    other_room = grid.room_of[cells[:, 0], cells[:, 1]] != target.room_id
    keep = np.flatnonzero(distance <= max_distance)
    order = np.lexsort((cells[keep, 1], cells[keep, 0], to_centre[keep], distance[keep],
                        other_room[keep]))
    return [(int(cells[k, 0]), int(cells[k, 1])) for k in keep[order][:n]]


@dataclass(frozen=True)
class GoalView:
    """What the goal search learns of one candidate pose: the target's pixels in its frame,
    their share of the target's whole silhouette (drawn alone, unoccluded, uncut by the
    frame's edges), whether that silhouette lies wholly inside the frame, and how many of the
    frame's edges the target's pixels touch."""

    pixels: int
    share: float
    inside: bool
    edges: int = 0


@dataclass(frozen=True)
class GoalSearch:
    """The Done view's rules: at least `min_pixels` target pixels and `min_share` of its
    silhouette."""

    min_pixels: int
    min_share: float
    whole_in_frame: bool = False  # only views with the target wholly inside the frame

    def key(self, view: GoalView, order: int) -> tuple[int, int, int, int]:
        """The least wins: wholly inside the frame, then the share of the silhouette shown
        (in steps of `SHARE_STEP`), then the most pixels, then the nearer candidate."""
        return (0 if view.inside else 1, -share_step(view.share), -view.pixels, order)

    def accepts(self, view: GoalView) -> bool:
        return (view.pixels >= self.min_pixels and view.share >= self.min_share
                and (view.inside or not self.whole_in_frame))


SHARE_STEP = 0.05  # shares of the silhouette within one step count as equal; pixels decide


def share_step(share: float) -> int:
    return int(math.floor(share / SHARE_STEP + 1e-9))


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


def candidate_bound(house_sim: HouseSim, target: HouseObject, pose: Pose
                    ) -> tuple[GoalView | None, Rect | None, int, bool]:
    """The best view the pose can give from its silhouette in the frame (pixels, inside or
    cut; a share of 1, or for a silhouette inside the frame its exact bound), the rectangle
    holding the target's pixels, the whole silhouette's pixels when known and whether the
    bound is final (a cut silhouette's share is refined by `refine_bound` when needed);
    (None, None, 0, True) without a silhouette pass (TinyRenderer)."""
    extent = house_sim.target_extent(target.id, pose)
    if extent is None:
        return None, None, 0, True
    in_frame, rect = extent
    if rect is None or in_frame == 0:
        return GoalView(0, 0.0, False), None, 0, True
    height, width = house_sim.camera.height, house_sim.camera.width
    inside = rect[0] > 0 and rect[1] < height and rect[2] > 0 and rect[3] < width
    return GoalView(in_frame, 1.0, inside), rect, in_frame if inside else 0, inside


def refine_bound(house_sim: HouseSim, target: HouseObject, c: GoalCandidate) -> None:
    """A cut candidate's share bound from the whole silhouette (the frame widened at the same
    focal length): its pixels in the frame over the whole's; 0 when the silhouette reaches
    past even the widened frame (never seen whole from there)."""
    whole, beyond = house_sim.camera.whole_silhouette(target.id, c.pose)
    pixels = c.bound.pixels
    c.whole = 0 if beyond else max(whole, pixels)
    c.bound = GoalView(pixels, pixels / c.whole if c.whole else 0.0, False)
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
    target_xz = (target.position.x, target.position.z)
    rules = GoalSearch(max(rules.min_pixels, house_sim.sim.min_visible_pixels), rules.min_share,
                       rules.whole_in_frame)
    candidates = []
    poses = [((i, j), heading) for i, j in goal_candidate_cells(
        grid, target, house_sim.sim.visibility_distance_m, n_candidates)
        for heading in candidate_headings(grid.position_of(i, j), target_xz)]
    for order, ((i, j), heading) in enumerate(poses):
        pose = house_sim.pose_of(i, j, heading)
        bound, rect, whole, refined = candidate_bound(house_sim, target, pose)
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
        frame, view = candidate_view(house_sim, target, c)
        views.append(view)
        if rules.accepts(view) and (best is None or rules.key(view, c.order) < best[0]):
            best = (rules.key(view, c.order), c, view, frame)
    if best is None:  # for the rejection's detail: the best view of any candidate
        for c in unrendered:
            if c.bound.pixels >= rules.min_pixels:
                if not c.refined:
                    refine_bound(house_sim, target, c)
                views.append(candidate_view(house_sim, target, c)[1])
        return None, best_seen(views, rules.min_pixels)
    _, c, view, frame = best
    if frame is None:  # the same frame, whole; a view already counted in frames_rendered
        frame = house_sim.camera.render(c.pose)
    return Goal(c.cell, c.heading, frame.rgb, view.pixels, view.edges, view.share), view


def candidate_headings(from_xz: Sequence[float], to_xz: Sequence[float]) -> list[int]:
    """The headings a goal cell may face the target with: the bearing quantised to 90
    degrees, then the other heading within 90 degrees of the bearing (off the axes; a target
    off-centre is sometimes seen whole only so), nearest first."""
    first = heading_towards(from_xz, to_xz)
    dx, dz = float(to_xz[0]) - float(from_xz[0]), float(to_xz[1]) - float(from_xz[1])
    if dx == 0.0 or dz == 0.0:
        return [first]
    if first in (0, 180):
        return [first, 90 if dx > 0 else 270]
    return [first, 0 if dz > 0 else 180]


def best_seen(views: Sequence[GoalView], min_pixels: int) -> GoalView | None:
    """Of the views that show `min_pixels`, the largest share (then pixels); failing any,
    the most pixels."""
    if not views:
        return None
    large = [v for v in views if v.pixels >= min_pixels]
    if large:
        return max(large, key=lambda v: (v.inside, v.share, v.pixels))
    return max(views, key=lambda v: (v.pixels, v.share))


def candidate_view(house_sim: HouseSim, target: HouseObject, c: GoalCandidate
                   ) -> tuple[Frame | None, GoalView]:
    """The candidate's frame (None when drawn only inside its rectangle) and view."""
    if c.rect is None and c.bound is not None:  # an empty silhouette: nothing to draw
        return None, GoalView(0, 0.0, False)
    if c.rect is None:  # no silhouette pass: the whole frame, the share from the frame alone
        frame, pixels, edges = house_sim.target_view(target.id, c.pose)
        return frame, GoalView(pixels, 1.0 if edges == 0 else 0.0, edges == 0, edges)
    pixels, edges = house_sim.target_count(target.id, c.pose, c.rect)
    share = min(1.0, pixels / c.whole) if c.whole else 0.0
    return None, GoalView(pixels, share, c.bound.inside, edges)


def sample_start_cell(starts: np.ndarray, rng: np.random.Generator) -> tuple[int, int]:
    row = starts[int(rng.integers(len(starts)))]
    return int(row[0]), int(row[1])


# ---------------------------------------------------------------------------------------------
# Replay and frames


def encode_frame(rgb: np.ndarray, image_format: str, jpeg_quality: int) -> bytes:
    """An RGB frame as PNG (pipeline/png.py: libdeflate, no row filter) or JPEG (OpenCV) bytes;
    the same frame always gives the same bytes."""
    if image_format == "png":
        return encode_png(rgb)
    if image_format != "jpeg":
        raise ValueError(f"episodes.image_format: must be png or jpeg, got {image_format!r}")
    ok, data = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR),
                            [cv2.IMWRITE_JPEG_QUALITY, jpeg_quality])
    if not ok:
        raise RuntimeError(f"cv2.imencode failed for a {rgb.shape} frame as {image_format}")
    return data.tobytes()


def check_moves(house_sim: HouseSim, start: Pose, actions: Sequence[str], goal: Goal) -> None:
    """Replay the actions with the simulator's agent, no frames: every MoveAhead must succeed
    and the agent must end on the goal pose."""
    agent = Agent(house_sim.world, house_sim.grid, start, house_sim.camera)
    for n, action in enumerate(actions):
        result = agent.step(action)
        if action == MOVE and not result.success:
            raise ReplayFailure("replay_move_failed", f"MoveAhead at step {n} from "
                                f"({result.pose.x}, {result.pose.z}) was blocked")
    end = house_sim.grid.cell_of(agent.pose.x, agent.pose.z)
    if end != goal.cell or agent.pose.rotation != goal.heading:
        raise ReplayFailure("replay_wrong_goal", f"ended at {end} facing {agent.pose.rotation}, "
                            f"planned {goal.cell} facing {goal.heading}")


def record_steps(
    house_sim: HouseSim, house: House, episode_id: str, target: HouseObject, start: Pose,
    actions: Sequence[str], goal: Goal, params: EpisodesParams, alike: Sequence[str] = (),
) -> tuple[list[Step], list[tuple[int, float]]]:
    """Replay with frames: one Step per action, with the frame the agent saw before acting;
    and each stored frame's (distinct colours, pure-white share).

    At Done on the goal pose the frame is the one `find_goal` saw the target in from that very
    pose (same world, same camera), so it is not rendered twice."""
    agent = Agent(house_sim.world, house_sim.grid, start, house_sim.camera)
    extension = IMAGE_EXTENSIONS[params.image_format]
    steps, colours = [], []
    for n, action in enumerate(actions):
        pose = agent.pose
        at_goal = agent.cell == goal.cell and agent.rotation == goal.heading
        if action == DONE and at_goal:
            rgb, visible, pixels = goal.rgb, True, goal.target_pixels
        else:
            rgb, visible, pixels = house_sim.observe(target.id, pose)
        if n == 0 and action != DONE:
            # An agent that said Done at once would succeed (on any object of the target's
            # class): not a navigation episode.
            seen = [target.id] if visible else [
                i for i in alike if i != target.id and house_sim.camera.is_visible(i, pose)]
            if seen:
                raise ReplayFailure("start_sees_target", f"{seen[0]} of target {target.id}'s "
                                    f"class is already visible and within range at the start "
                                    f"({pose.x}, {pose.z}) facing {pose.rotation}")
        if action == DONE and not visible:
            raise ReplayFailure("replay_not_visible", f"target {target.id} is not visible or not "
                                f"within range at Done from ({pose.x}, {pose.z}) facing "
                                f"{pose.rotation}")
        result = agent.step(action)
        if action == MOVE and not result.success:
            raise ReplayFailure("replay_move_failed", f"MoveAhead at step {n} was blocked")
        image = Image(bytes=encode_frame(rgb, params.image_format, params.jpeg_quality),
                      path=f"{episode_id}/{n:03d}.{extension}")
        colours.append(stored_colour_stats(rgb, image.bytes, params.image_format))
        steps.append(Step(
            episode_id=episode_id, house_id=house.house_id, split=house.split, step=n,
            x=pose.x, z=pose.z, rotation=pose.rotation, action=action,
            action_success=result.success, target_visible=visible, image=image,
            target_pixels=pixels,
        ))
    return steps, colours


# ---------------------------------------------------------------------------------------------
# One target, one house


def _rejection(item_id: str, house: House, reason: str, detail: str,
               related_id: str | None = None) -> Rejection:
    return Rejection(stage=STAGE, item_id=item_id, house_id=house.house_id, reason=reason,
                     detail=detail, related_id=related_id)


def make_episode(house: House, episode_id: str, target: HouseObject, start: Pose, goal: Pose,
                 plan: Plan, alike: Sequence[str]) -> Episode:
    return Episode(
        episode_id=episode_id, house_id=house.house_id, scene_type=house.scene_type,
        category=house.category, split=house.split, target_object_id=target.id,
        target_object_ids=sorted(alike),
        target_type=target.name, target_base_type=target.object_type,
        target_position=Vec3(x=target.position.x, y=target.position.y, z=target.position.z),
        start=start, goal=goal, actions=list(plan.actions),
        path=[Cell(i=i, j=j) for i, j in plan.cells], shortest_path_length_m=plan.length_m,
        n_actions=len(plan.actions),
    )


def episode_for_target(
    house_sim: HouseSim, house: House, episode_id: str, target: HouseObject,
    params: EpisodesParams, rng: np.random.Generator, alike: Sequence[str],
) -> tuple[Episode | None, list[Step], list[tuple[int, float]], list[Rejection],
           Goal | None]:
    """An episode toward this target and its steps with their frames' colour stats, or None
    with the rejections that explain why; and the goal chosen, if any."""
    target_ref = f"{house.house_id}/{target.id}"
    goal, seen = find_goal(house_sim, target, params.goal_candidates,
                           GoalSearch(params.min_target_pixels, params.min_target_share,
                                      params.whole_target_in_frame))
    if goal is None:
        reason, detail = no_goal_detail(house_sim, target, params, seen)
        return None, [], [], [_rejection(target_ref, house, reason, detail, episode_id)], None
    starts = start_cells(house_sim.grid, goal.cell, target.room_id, params)
    if len(starts) == 0:
        detail = (f"no reachable cell of the target's room {target.room_id} "
                  f"{params.min_steps}-{params.max_steps} steps from the goal {goal.cell}")
        return None, [], [], [_rejection(target_ref, house, "no_start", detail, episode_id)], goal
    reachable = house_sim.grid.reachable
    goal_pose = house_sim.pose_of(*goal.cell, goal.heading)
    rejections = []
    for attempt in range(params.max_retries + 1):
        start_cell = sample_start_cell(starts, rng)
        attempt_id = f"{target_ref}/try{attempt}"  # several targets may try one episode slot
        try:
            plan = plan_explained_path(reachable, start_cell, goal.cell, goal.heading,
                                       house_sim.grid.cell_size, rng)
        except ExplainedPlanFailure as failure:
            rejections.append(_rejection(attempt_id, house, failure.reason, failure.detail,
                                         episode_id))
            continue
        if len(plan.actions) > params.max_actions:
            rejections.append(_rejection(
                attempt_id, house, "too_many_actions", f"{len(plan.actions)} actions from "
                f"{start_cell} (episodes.max_actions: {params.max_actions})", episode_id))
            continue
        start = house_sim.pose_of(*plan.poses[0])
        try:
            check_moves(house_sim, start, plan.actions, goal)
            steps, colours = record_steps(house_sim, house, episode_id, target, start,
                                          plan.actions, goal, params, alike)
        except ReplayFailure as failure:
            rejections.append(_rejection(attempt_id, house, failure.reason, failure.detail,
                                         episode_id))
            continue
        episode = make_episode(house, episode_id, target, start, goal_pose, plan, alike)
        return episode, steps, colours, rejections, goal
    return None, [], [], rejections, goal


def start_cells(grid: ReachableGrid, goal_cell: tuple[int, int], room_id: str,
                params: EpisodesParams) -> np.ndarray:
    """The reachable cells of the target's room `min_steps`..`max_steps` grid steps from the
    goal (the release samples every start in the target's room), sorted by (i, j)."""
    cells = cells_within_steps(grid.reachable, goal_cell, params.min_steps, params.max_steps)
    if len(cells) == 0:
        return cells
    return cells[grid.room_of[cells[:, 0], cells[:, 1]] == room_id]


def no_goal_detail(house_sim: HouseSim, target: HouseObject, params: EpisodesParams,
                   seen: GoalView | None) -> tuple[str, str]:
    """The reason and detail of a target no candidate pose shows well enough: too few pixels
    (`no_visible_goal`), or never enough of its silhouette (`target_partly_visible`)."""
    n_cells = len(goal_candidate_cells(house_sim.grid, target,
                                       house_sim.sim.visibility_distance_m,
                                       params.goal_candidates))
    where = (f"{target.name!r}: none of the {n_cells} nearest reachable cells within "
             f"{house_sim.sim.visibility_distance_m} m")
    if seen is None or seen.pixels < params.min_target_pixels:
        most = 0 if seen is None else seen.pixels
        return "no_visible_goal", (f"{where} shows {params.min_target_pixels} of its pixels "
                                   f"(the most any showed: {most})")
    if seen.share >= params.min_target_share and not seen.inside:
        return "target_cut_by_frame", (
            f"{where} shows it wholly inside the frame on {params.min_target_pixels} pixels "
            f"and {params.min_target_share:.0%} of its silhouette (the best: "
            f"{seen.share:.0%} on {seen.pixels}, cut by the frame's edge)")
    return "target_partly_visible", (
        f"{where} shows {params.min_target_share:.0%} of its silhouette on "
        f"{params.min_target_pixels} pixels (the best: {seen.share:.0%} on {seen.pixels})")


def episodes_wanted(split: str, params: EpisodesParams) -> int:
    return params.per_train_house if split == "train" else params.per_eval_house


def stored_colour_stats(rgb: np.ndarray, image: bytes, image_format: str) -> tuple[int, float]:
    """(distinct colours, pure-white share) of a frame as stored: a PNG holds the rgb's very
    pixels (lossless), a JPEG is decoded (channel order matters to neither)."""
    if image_format == "png":
        return colour_stats(rgb)
    return colour_stats(cv2.imdecode(np.frombuffer(image, dtype=np.uint8), cv2.IMREAD_COLOR))


def house_episodes(house: House, grid: ReachableGrid, params: Params,
                   world: World | None = None, assets: RunAssets | None = None,
                   stratum_weights: dict[Stratum, float] | None = None) -> HouseEpisodes:
    """All episodes of one house (the world is built here unless one is passed in); targets
    drawn by `TargetDraw` with `stratum_weights` (None: the house's own pool)."""
    ep = params.episodes
    rng = item_rng(params.seed, STAGE, house.house_id)
    result = HouseEpisodes(house.house_id, house.split, episodes_wanted(house.split, ep))
    own_world = world is None
    world = world if world is not None else World(house, params.sim, assets=assets)
    try:
        house_sim = HouseSim(world, grid, Camera(world))
        models_only = targets_models_only(params)
        candidates = target_candidates(house, ep, models_only)
        classes = alike_classes(house)
        result.pool_in_band = len(candidates)
        result.pool_classes = len({classes[o.id] for o in candidates})
        draw = TargetDraw(candidates, rng, stratum_weights)
        while len(result.episodes) < result.wanted:
            target = draw.next()
            if target is None:
                break
            episode_id = f"{house.house_id}-ep{len(result.episodes)}"
            episode, steps, colours, rejections, goal = episode_for_target(
                house_sim, house, episode_id, target, ep, rng, classes[target.id])
            result.rejections += rejections
            if episode is not None and goal is not None:
                result.episodes.append(episode)
                result.steps += steps
                result.frame_colours += colours
                result.done_target_pixels.append(goal.target_pixels)
                result.done_target_cut.append(goal.cut_at_edge)
                result.done_target_share.append(goal.target_share)
                result.library_targets += target.asset_id is not None
                draw.gave_episode(target)
        result.frames_rendered = house_sim.frames_rendered
    finally:
        if own_world:
            world.close()
    result.rejections += [stratum_rejection(house, k, s, draw)
                          for k, s in enumerate(draw.exhausted)]
    for k in range(len(result.episodes), result.wanted):
        result.rejections.append(_rejection(
            f"{house.house_id}-ep{k}", house, "no_target",
            f"all {len(draw.tried)} candidate targets were tried; {len(result.episodes)} of "
            f"{result.wanted} episodes made"))
    return result


def targets_models_only(params: Params) -> bool:
    """Whether targets are drawn only among objects drawn with a library model
    (`episodes.targets_with_model_only`; a house without any draws among all)."""
    return params.episodes.targets_with_model_only


def stratum_rejection(house: House, k: int, stratum: Stratum, draw: TargetDraw) -> Rejection:
    """The count of a stratum none of whose objects gave an episode (the draw was redone),
    the house's k-th."""
    kind, small = stratum
    size = f"under {SMALL_TARGET_M} m" if small else f"{SMALL_TARGET_M} m or more"
    n = sum(target_stratum(o) == stratum for o in draw.order)
    return _rejection(f"{house.house_id}/stratum{k}", house, "stratum_exhausted",
                      f"none of the {n} targets {kind} {size} left gave an episode; "
                      f"a stratum drawn again")


def build_stratum_weights(houses: Iterable[House], params: Params
                          ) -> tuple[dict[Stratum, int], dict[Stratum, float]]:
    """The build's target pool per stratum (every house's candidates), and the draw's weights
    for `TargetDraw`: fitted so that, a house drawing only among the strata it has, the
    expected episodes per stratum over the build are the pool's shares (`fit_stratum_weights`)."""
    counts: Counter[Stratum] = Counter()
    houses_strata: list[tuple[int, frozenset[Stratum]]] = []
    models_only = targets_models_only(params)
    for house in houses:
        own = stratum_counts(target_candidates(house, params.episodes, models_only))
        counts.update(own)
        houses_strata.append((episodes_wanted(house.split, params.episodes), frozenset(own)))
    return dict(counts), fit_stratum_weights(dict(counts), houses_strata)


def fit_stratum_weights(counts: dict[Stratum, int],
                        houses_strata: Sequence[tuple[int, frozenset[Stratum]]],
                        rounds: int = 200) -> dict[Stratum, float]:
    """Weights w such that sum over houses of wanted * w[s] / (sum of w over the house's strata)
    is the pool's share of s times all episodes wanted (iterative proportional fitting; rounded
    to 1e-9 so that float noise cannot move a draw)."""
    strata = sorted(counts)
    total = sum(counts.values())
    wanted = sum(n for n, _ in houses_strata)
    if not strata or not wanted:
        return {s: float(n) for s, n in counts.items()}
    w = {s: counts[s] / total for s in strata}
    for _ in range(rounds):
        got = dict.fromkeys(strata, 0.0)
        for n, own in houses_strata:
            norm = sum(w[s] for s in own)
            for s in own:
                got[s] += n * w[s] / norm if norm else 0.0
        w = {s: w[s] * (counts[s] / total * wanted) / got[s] if got[s] else w[s] for s in strata}
        norm = sum(w.values())
        w = {s: v / norm for s, v in w.items()}
    return {s: round(v, 9) for s, v in w.items()}


def house_episodes_from_rows(item: tuple[HouseRow, GridRecord], params: Params,
                             assets: RunAssets | None = None,
                             stratum_weights: dict[Stratum, float] | None = None
                             ) -> HouseEpisodes:
    """`house_episodes` of one (houses.parquet row, grids.parquet row) pair: the pool's unit."""
    row, record = item
    if row.house_id != record.house_id:
        raise EpisodeError(f"house {row.house_id}: paired with the grid of {record.house_id}")
    if row.split != record.split:
        raise EpisodeError(f"house {row.house_id}: split {row.split!r} in houses.parquet but "
                           f"{record.split!r} in grids.parquet")
    house = row.house()
    try:
        return house_episodes(house, ReachableGrid.from_record(record), params, assets=assets,
                              stratum_weights=stratum_weights)
    except WorldError as exc:
        result = HouseEpisodes(house.house_id, house.split, episodes_wanted(house.split,
                                                                            params.episodes))
        result.rejections.append(_rejection(house.house_id, house, "world_error", str(exc)))
        return result


# ---------------------------------------------------------------------------------------------
# Metrics


def _stats(values: Sequence[float]) -> dict[str, float]:
    if not values:
        return {"mean": 0.0, "min": 0.0, "max": 0.0}
    return {"mean": round(float(np.mean(values)), 4), "min": round(float(min(values)), 4),
            "max": round(float(max(values)), 4)}


def distribution(values: Sequence[float]) -> dict[str, float]:
    """Mean, min, max and the 10th, 50th and 90th percentiles (numpy's linear rule)."""
    out = _stats(values)
    for name, q in (("p10", 10), ("median", 50), ("p90", 90)):
        out[name] = round(float(np.percentile(values, q)), 4) if values else 0.0
    return out


class MetricsAccumulator:
    """Folds the houses' results into the stage's metrics without keeping the episodes."""

    def __init__(self) -> None:
        self.per_split: Counter[str] = Counter()
        self.houses_per_split: Counter[str] = Counter()
        self.types: set[str] = set()
        self.types_per_split: dict[str, set[str]] = {}
        self.n_actions: list[int] = []
        self.lengths: list[float] = []
        self.turns: list[int] = []
        self.start_steps: list[int] = []
        self.opening_turns = 0
        self.done_pixels: list[int] = []
        self.done_cut = 0
        self.done_share: list[float] = []
        self.pool_in_band = 0
        self.pool_classes = 0
        self.actions: Counter[str] = Counter()
        self.reasons: Counter[str] = Counter()
        self.frames = 0
        self.library_targets = 0
        self.short_houses = 0
        self.houses_skipped = 0
        self.visible_steps = 0
        self.steps = 0
        self.frame_colours: list[int] = []
        self.frame_white: list[float] = []

    def add(self, result: HouseEpisodes) -> None:
        self.houses_per_split[result.split] += 1
        self.short_houses += len(result.episodes) < result.wanted
        self.frames += result.frames_rendered
        for episode in result.episodes:
            self.per_split[episode.split] += 1
            self.types.add(episode.target_type)
            self.types_per_split.setdefault(episode.split, set()).add(episode.target_type)
            self.n_actions.append(episode.n_actions)
            self.lengths.append(episode.shortest_path_length_m)
            self.turns.append(sum(a not in (MOVE, DONE) for a in episode.actions))
            self.start_steps.append(len(episode.path) - 1)
            self.opening_turns += episode.actions[0] not in (MOVE, DONE)
            self.actions.update(episode.actions)
        self.library_targets += result.library_targets
        self.done_pixels += result.done_target_pixels
        self.done_cut += sum(result.done_target_cut)
        self.done_share += result.done_target_share
        self.pool_in_band += result.pool_in_band
        self.pool_classes += result.pool_classes
        self.steps += len(result.steps)
        self.visible_steps += sum(s.target_visible for s in result.steps)
        self.frame_colours += [n for n, _ in result.frame_colours]
        self.frame_white += [w for _, w in result.frame_colours]
        self.add_rejections(result.rejections)

    def add_rejections(self, rejections: Iterable[Rejection]) -> None:
        self.reasons.update(r.reason for r in rejections)

    def metrics(self) -> dict:
        n_episodes = sum(self.per_split.values())
        return {
            "episodes": n_episodes,
            "episodes_per_split": dict(sorted(self.per_split.items())),
            "houses_per_split": dict(sorted(self.houses_per_split.items())),
            "houses_skipped_no_grid": self.houses_skipped,
            "houses_short_of_episodes": self.short_houses,
            "distinct_target_types": len(self.types),
            "targets_with_library_model": self.library_targets,
            "targets_with_library_model_share": round(self.library_targets / n_episodes, 4)
            if n_episodes else 0.0,
            "distinct_target_types_per_split": {
                s: len(t) for s, t in sorted(self.types_per_split.items())},
            "actions_per_episode": _stats(self.n_actions),
            "turns_per_episode": _stats(self.turns),
            "episodes_opening_with_a_turn": self.opening_turns,
            # grid steps from start to goal (the paths are monotone: the Manhattan distance)
            "start_distance_steps": distribution(self.start_steps),
            "done_target_pixels": distribution(self.done_pixels),
            "done_target_cut_at_edge": self.done_cut,
            "done_target_silhouette_share": distribution(self.done_share),
            # objects in the height band (the targets' pool) and the classes they fall in
            "target_pool": {"in_height_band": self.pool_in_band,
                            "classes_in_height_band": self.pool_classes},
            "action_distribution": action_table(self.actions, action_share_pct("before")),
            "shortest_path_length_m": _stats(self.lengths),
            "steps": self.steps,
            "steps_target_visible": self.visible_steps,
            "rejects_by_reason": dict(sorted(self.reasons.items())),
            "frames_rendered": self.frames,
            "frame_colours": self.colour_metrics(),
        }

    def colour_metrics(self) -> dict[str, float]:
        """Of the steps' frames: distinct colours and pure-white pixels (the white void)."""
        if not self.frame_colours:
            return {"frames": 0}
        white = np.asarray(self.frame_white)
        return {
            "frames": len(self.frame_colours),
            "distinct_colours_median": float(np.median(self.frame_colours)),
            "distinct_colours_min": int(min(self.frame_colours)),
            "white_pixels_mean_pct": round(float(white.mean()) * 100, 4),
            "frames_over_1pct_white_pct": round(float((white > 0.01).mean()) * 100, 2),
        }
