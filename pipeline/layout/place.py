"""Constraint-based placement in the spirit of Holodeck: each object is solved by scoring a set
of candidate poses (a grid, wall slots, corners, slots around its relation's target) under hard
constraints, best first.

Hard constraints: inside the room's walls; no 2D footprint overlap (all yaws are multiples of 90
degrees, so footprints are axis-aligned boxes and the tests are vectorised over candidates); door
clearance boxes kept free; tall objects not in front of windows; fronts of cabinets, shelves and
the like kept clear; the floor coverage limit; and the free floor (for an agent of
the Body's radius, with PATH_MARGIN_M to spare) staying one piece that reaches every door, checked
with shapely for the chosen pose. Soft constraints, scored: the catalogue relation (around, near,
far_from, in_front_of, facing, beside, aligned), the placement kind (against a wall, in a corner,
in the middle), spreading out, and a seeded jitter.

Order: floor objects (relation targets first, named and large ones early), then wall objects
(on the walls' inner faces, clear of doors, windows and tall furniture), then small objects on
the surfaces that hold them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry import Polygon, box
from shapely.geometry.polygon import orient

from pipeline.geometry import room_polygon
from pipeline.layout.body import Body
from pipeline.layout.matching import Match
from pipeline.layout.shapes import load_shape_rules
from pipeline.scene.library import AXES, UnitSurface
from pipeline.scene.meshes import Surface, support_surfaces
from schemas.catalogue import CatalogueObject
from schemas.house import RGB, House, HouseObject, Room, Vec3

PATH_MARGIN_M = 0.05  # passages stay at least 2 * (radius + margin) wide
APPROACH_GAP_M = 0.1  # door approach points: this far past the agent's clearance from the wall
GAP_M = 0.03  # between floor footprints
WALL_GAP_M = 0.01  # between a floor object's back and the wall
HANG_GAP_M = 0.002  # between a wall object's back and the wall
SMALL_GAP_M = 0.01  # between small objects, and from a surface's edge
FRONT_CLEAR_M = 0.35  # kept free in front of cabinets, shelves, counters ...
WINDOW_DEPTH_M = 0.5  # tall objects stay this far from a window's wall
WINDOW_SPAN_MARGIN_M = 0.1
DOOR_SPAN_MARGIN_M = 0.1  # wall objects stay this far from a door's frame
MIDDLE_MARGIN_M = 0.4  # "in the middle": this far from every wall
MIN_PART_M2 = 0.0625  # free-floor pieces smaller than one grid cell do not count
CONNECT_TRIES = 8
STEP_MAX_M, STEP_MIN_M = 0.25, 0.1
WALL_STEP_M = 0.1
CEILING_GAP_M = 0.05
MIN_HANG_BOTTOM_M = 0.3
TALL_SUPPORT_M = 1.8  # small objects prefer surfaces below this
MAX_SURFACES_TRIED = 8
SMALL_GRID = 9  # candidate positions per axis on a surface
NEAR_M, FAR_M = 1.5, 1.5  # near: footprint gap <= 1.5 m (centres >= 0.5 m apart); far: >= 1.5 m
NEAR_MIN_CENTRES_M = 0.5
ADJACENT_M = 0.35  # around / beside: footprints this close
FRONT_REACH_M = 1.2  # in_front_of: at most this far in front
FACING_REACH_M = 5.0
ALIGN_TOL_M = 0.02
EPS = 1e-9

W_RELATION, W_KIND, W_SPREAD, W_JITTER = 100.0, 10.0, 1.0, 0.6
W_BALANCE = 3.0  # per object already related to the same target
W_CENTRE = 0.5
W_SQUARE = 2.0  # a coffee table in front of a sofa lies along it
W_FRONT = 2.0  # for objects one faces: open floor ahead of the front
FRONT_REACH_SCORE_M = 2.0


@dataclass
class Item:
    """One object to place: the catalogue entry with its drawn size and look."""

    id: str
    entry: CatalogueObject
    size: tuple[float, float, float]  # width, height, depth (m)
    min_size: tuple[float, float, float]  # the catalogue's smallest, tried when size fails
    name: str
    material: str
    rgb: RGB
    named: bool = False
    front_clear: float = 0.0  # floor kept free in front (beyond the shape's default)
    match: Match | None = None  # the library model drawn instead of the procedural shape
    model_surfaces: tuple[UnitSurface, ...] | None = None  # the model's, when it holds things
    under_window: bool = False  # a window seat: only against a wall, centred under a window

    def front_depth(self) -> float:
        default = FRONT_CLEAR_M if self.entry.shape in load_shape_rules().front else 0.0
        return max(default, self.front_clear)


@dataclass(frozen=True)
class Failure:
    reason: str
    detail: str


@dataclass
class Edge:
    """A wall's inner face: `horizontal` edges run along x at z = line, others along z."""

    horizontal: bool
    line: float
    lo: float
    hi: float
    normal: tuple[int, int]  # into the room
    yaw: int  # facing into the room
    lo_convex: bool
    hi_convex: bool
    blocked: list[tuple[float, float]] = field(default_factory=list)  # doors, windows


@dataclass
class RoomSpace:
    room: Room
    usable: Polygon  # the floor inside the walls' inner faces
    is_rect: bool
    notches: np.ndarray | None  # (k, 4) rectangles of the bounds outside the floor
    bounds: tuple[float, float, float, float]
    area: float  # of the floor polygon (what coverage is measured against)
    edges: list[Edge]
    keep_free: np.ndarray  # (k, 4) door clearance boxes
    windows: np.ndarray  # (k, 4) zones in front of windows
    window_sills: np.ndarray  # (k,)
    walkable: Polygon  # where the agent's centre may be with no objects
    approach: list[ShapelyPoint]  # one per door of the room
    ceiling: float
    step: float
    body: Body


# ----- the room's geometry ------------------------------------------------------------------


def is_flat(entry: CatalogueObject, step_over_m: float) -> bool:
    """Rugs and mats: walked over, so they do not count toward the floor coverage limit (they
    still may not overlap other objects, and still count as obstacles for connectivity)."""
    return entry.placement != "on_surface" and entry.size_cm.height[1] / 100 <= step_over_m


def _polygon(room: Room) -> Polygon:
    poly = room_polygon(room)
    if not poly.is_valid or poly.area <= 0:
        raise ValueError(f"room {room.id}: floor_polygon is not a valid polygon")
    return orient(poly, 1.0)


def _edges(usable: Polygon, room_id: str) -> list[Edge]:
    pts = np.array(usable.exterior.coords[:-1])
    keep = []
    n = len(pts)
    for i in range(n):  # drop collinear and repeated vertices
        a, b, c = pts[i - 1], pts[i], pts[(i + 1) % n]
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if abs(cross) > 1e-9:
            keep.append(b)
    pts = np.array(keep)
    n = len(pts)
    dirs = [pts[(i + 1) % n] - pts[i] for i in range(n)]
    edges = []
    for i in range(n):
        a, d = pts[i], dirs[i]
        if abs(d[0]) > 1e-9 and abs(d[1]) > 1e-9:
            raise ValueError(f"room {room_id}: floor_polygon edge {i} is not axis-aligned")
        horizontal = abs(d[0]) > abs(d[1])
        sign = np.sign(d[0] if horizontal else d[1])
        normal = (0, int(sign)) if horizontal else (int(-sign), 0)  # left of d: CCW interior
        yaw = {(0, 1): 0, (1, 0): 90, (0, -1): 180, (-1, 0): 270}[normal]
        before = _cross(dirs[i - 1], d) > 0
        after = _cross(d, dirs[(i + 1) % n]) > 0
        u0 = a[0] if horizontal else a[1]
        u1 = u0 + (d[0] if horizontal else d[1])
        lo_convex, hi_convex = (before, after) if u1 > u0 else (after, before)
        edges.append(Edge(horizontal=horizontal, line=float(a[1] if horizontal else a[0]),
                          lo=float(min(u0, u1)), hi=float(max(u0, u1)), normal=normal, yaw=yaw,
                          lo_convex=lo_convex, hi_convex=hi_convex))
    return edges


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def _edge_at(edges: list[Edge], x: float, z: float, tol: float) -> tuple[Edge, float] | None:
    """The edge a door or window at (x, z) sits on, and its position along it."""
    best = None
    for e in edges:
        u, v = (x, z) if e.horizontal else (z, x)
        dist = abs(v - e.line)
        if dist <= tol and e.lo - tol <= u <= e.hi + tol and (best is None or dist < best[2]):
            best = (e, u, dist)
    return (best[0], best[1]) if best else None


def _edge_box(e: Edge, u0: float, u1: float, depth: float, offset: float = 0.0) -> np.ndarray:
    """The floor box along edge e from u0 to u1, from `offset` to `offset + depth` inside."""
    n = e.normal[1] if e.horizontal else e.normal[0]
    v0, v1 = sorted((e.line + n * offset, e.line + n * (offset + depth)))
    if e.horizontal:
        return np.array([u0, v0, u1, v1])
    return np.array([v0, u0, v1, u1])


def room_space(house: House, room: Room, wall_height_m: float, body: Body) -> RoomSpace:
    poly = _polygon(room)
    walls = [w for w in house.walls if w.room_id == room.id]
    inset = max((w.thickness_m for w in walls), default=0.0) / 2  # walls.py: inner face at t/2
    usable = orient(poly.buffer(-inset, join_style="mitre"), 1.0) if inset > 0 else poly
    if usable.is_empty or usable.geom_type != "Polygon":
        raise ValueError(f"room {room.id}: no floor left inside its walls")
    edges = _edges(usable, room.id)
    tol = inset + 0.06
    keep_free, approach = _doors(house, room, poly, edges, inset, tol, body.agent_radius_m)
    windows, sills = _windows(house, room, edges, tol)
    bx = usable.bounds
    side = max(bx[2] - bx[0], bx[3] - bx[1])
    walkable = usable.buffer(-body.agent_radius_m, join_style="mitre")
    return RoomSpace(
        room=room, usable=usable, is_rect=abs(usable.area - box(*bx).area) < 1e-9,
        notches=_notches(usable),
        bounds=bx, area=float(poly.area), edges=edges,
        keep_free=np.array(keep_free, float).reshape(-1, 4),
        windows=np.array(windows, float).reshape(-1, 4), window_sills=np.array(sills, float),
        walkable=walkable, approach=approach,
        ceiling=min((w.height_m for w in walls), default=wall_height_m),
        step=float(np.clip(side / 20, STEP_MIN_M, STEP_MAX_M)), body=body,
    )


def _doors(house: House, room: Room, poly: Polygon, edges: list[Edge], inset: float,
           tol: float, agent_radius_m: float) -> tuple[list[np.ndarray], list[ShapelyPoint]]:
    keep_free: list[np.ndarray] = []
    approach: list[ShapelyPoint] = []
    depth = inset + agent_radius_m + APPROACH_GAP_M
    for door in house.doors:
        if room.id not in (door.room0, door.room1):
            continue
        for b in door.clearance_boxes:
            clip = box(b.min_x, b.min_z, b.max_x, b.max_z).intersection(poly)
            if clip.area > 0:
                keep_free.append(np.array(clip.bounds))
        hit = _edge_at(edges, door.position.x, door.position.z, tol)
        if hit is None:
            raise ValueError(f"room {room.id}: door {door.id} is not on any of its walls")
        e, u = hit
        half = door.width_m / 2
        keep_free.append(_edge_box(e, u - half, u + half, 1.0))
        e.blocked.append((u - half - DOOR_SPAN_MARGIN_M, u + half + DOOR_SPAN_MARGIN_M))
        x, z = door.position.x, door.position.z
        approach.append(ShapelyPoint(x + e.normal[0] * depth, z + e.normal[1] * depth))
    return keep_free, approach


def _windows(house: House, room: Room, edges: list[Edge],
             tol: float) -> tuple[list[np.ndarray], list[float]]:
    zones, sills = [], []
    for win in house.windows:
        if win.room_id != room.id:
            continue
        hit = _edge_at(edges, win.position.x, win.position.z, tol)
        if hit is None:
            continue  # a window on another room's side of a wall
        e, u = hit
        half = win.width_m / 2 + WINDOW_SPAN_MARGIN_M
        zones.append(_edge_box(e, u - half, u + half, WINDOW_DEPTH_M))
        sills.append(win.sill_m)
        e.blocked.append((u - half, u + half))
    return zones, sills


# ----- vectorised box tests -----------------------------------------------------------------


def footprint_dims(w: float, d: float, yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    turned = (yaw % 180) == 90
    return np.where(turned, d, w), np.where(turned, w, d)


def _boxes(cx: np.ndarray, cz: np.ndarray, fx: np.ndarray, fz: np.ndarray) -> np.ndarray:
    return np.stack([cx - fx / 2, cz - fz / 2, cx + fx / 2, cz + fz / 2], axis=1)


def _overlap(a: np.ndarray, b: np.ndarray, gap: float) -> np.ndarray:
    """(N, M): boxes a[i] and b[j] are closer than `gap` (touching at exactly `gap` is fine)."""
    if len(a) == 0 or len(b) == 0:
        return np.zeros((len(a), len(b)), bool)
    g = gap - EPS
    return ((a[:, None, 0] < b[None, :, 2] + g) & (a[:, None, 2] > b[None, :, 0] - g)
            & (a[:, None, 1] < b[None, :, 3] + g) & (a[:, None, 3] > b[None, :, 1] - g))


def _gap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, M) distances between boxes (0 when they overlap)."""
    dx = np.maximum(np.maximum(b[None, :, 0] - a[:, None, 2], a[:, None, 0] - b[None, :, 2]), 0)
    dz = np.maximum(np.maximum(b[None, :, 1] - a[:, None, 3], a[:, None, 1] - b[None, :, 3]), 0)
    return np.hypot(dx, dz)


def _inside(space: RoomSpace, boxes: np.ndarray) -> np.ndarray:
    if len(boxes) == 0:
        return np.zeros(0, bool)
    x0, z0, x1, z1 = space.bounds
    ok = ((boxes[:, 0] >= x0 - EPS) & (boxes[:, 1] >= z0 - EPS) & (boxes[:, 2] <= x1 + EPS)
          & (boxes[:, 3] <= z1 + EPS))
    if space.is_rect or not ok.any():
        return ok
    if space.notches is not None:  # inside the bounds and clear of the cut-out rectangles
        return ok & ~_overlap(boxes, space.notches, -10 * EPS).any(axis=1)
    idx = np.flatnonzero(ok)
    shapes = shapely.box(*(boxes[idx] + np.array([EPS, EPS, -EPS, -EPS])).T)
    ok[idx] = shapely.contains(space.usable, shapes)
    return ok


def _notches(usable: Polygon) -> np.ndarray | None:
    """The bounding box minus the floor as rectangles (an L-shape has one), or None when a
    piece is not a rectangle."""
    rest = box(*usable.bounds).difference(usable)
    pieces = list(getattr(rest, "geoms", [rest])) if not rest.is_empty else []
    if any(abs(p.area - box(*p.bounds).area) > 1e-9 for p in pieces):
        return None
    return np.array([p.bounds for p in pieces], float).reshape(-1, 4)


def _front_dir(yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    rad = np.radians(yaw)
    return np.round(np.sin(rad)).astype(int), np.round(np.cos(rad)).astype(int)


def _front_zone(boxes: np.ndarray, yaw: np.ndarray, depth: float) -> np.ndarray:
    fx, fz = _front_dir(yaw)
    out = boxes.copy()
    out[:, 0] = np.where(fx == 1, boxes[:, 2], np.where(fx == -1, boxes[:, 0] - depth,
                                                          boxes[:, 0]))
    out[:, 2] = np.where(fx == 1, boxes[:, 2] + depth, np.where(fx == -1, boxes[:, 0],
                                                                 boxes[:, 2]))
    out[:, 1] = np.where(fz == 1, boxes[:, 3], np.where(fz == -1, boxes[:, 1] - depth,
                                                          boxes[:, 1]))
    out[:, 3] = np.where(fz == 1, boxes[:, 3] + depth, np.where(fz == -1, boxes[:, 1],
                                                                 boxes[:, 3]))
    return out


def _touches_walls(space: RoomSpace, boxes: np.ndarray, tol: float) -> np.ndarray:
    """(N, 4): box side x-min, x-max, z-min, z-max lies on a wall face (within tol)."""
    out = np.zeros((len(boxes), 4), bool)
    for e in space.edges:
        if e.horizontal:
            along = (boxes[:, 0] < e.hi - EPS) & (boxes[:, 2] > e.lo + EPS)
            side, coord = (2, boxes[:, 1]) if e.normal[1] == 1 else (3, boxes[:, 3])
        else:
            along = (boxes[:, 1] < e.hi - EPS) & (boxes[:, 3] > e.lo + EPS)
            side, coord = (0, boxes[:, 0]) if e.normal[0] == 1 else (1, boxes[:, 2])
        out[:, side] |= along & (np.abs(coord - e.line) <= tol)
    return out


# by yaw // 90: which box side (x-min, x-max, z-min, z-max) is the back, and the two sides
BACK_SIDE = np.array([2, 0, 3, 1])
LEFT_RIGHT = np.array([(0, 1), (2, 3), (0, 1), (2, 3)])


# ----- the state of one room ------------------------------------------------------------------


@dataclass
class Placed:
    obj: HouseObject
    entry: CatalogueObject
    box: np.ndarray  # (4,) world footprint
    y0: float
    y1: float
    surfaces: list[Surface] = field(default_factory=list)  # where small objects may stand


@dataclass
class RoomState:
    space: RoomSpace
    max_coverage: float
    placed: list[Placed] = field(default_factory=list)
    coverage_m2: float = 0.0
    # where the agent's centre may still be, with and without the path margin (shapely)
    free: tuple[object, object] | None = None
    fronts: list[tuple[np.ndarray, int]] = field(default_factory=list)  # (zone, owner index)
    related: dict[str, int] = field(default_factory=dict)  # target id -> objects related
    surface_use: dict[tuple[str, float], float] = field(default_factory=dict)  # m2 taken

    _boxes: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    _heights: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    def add(self, placed: Placed) -> None:
        self.placed.append(placed)
        self._boxes = np.vstack([self._boxes, placed.box[None, :]])
        self._heights = np.vstack([self._heights, [[placed.y0, placed.y1]]])

    def boxes(self, idx: list[int] | None = None) -> np.ndarray:
        """(n, 4) footprints of all placed objects, or of those at `idx`."""
        return self._boxes if idx is None else self._boxes[np.asarray(idx, int)]

    def heights(self) -> np.ndarray:
        return self._heights

    def floor_idx(self) -> list[int]:
        return [i for i, p in enumerate(self.placed) if p.obj.support == "floor"]

    def of_type(self, obj_type: str) -> list[int]:
        return [i for i, p in enumerate(self.placed) if p.entry.type == obj_type
                and p.obj.support in ("floor", "wall")]


def new_state(space: RoomSpace, max_coverage: float) -> RoomState:
    return RoomState(space=space, max_coverage=max_coverage)


def _grown(b: np.ndarray, r: float) -> Polygon:
    return box(b[0] - r, b[1] - r, b[2] + r, b[3] + r)


def _connected(space: RoomSpace, strict: object, loose: object) -> bool:
    """The strict free floor (obstacles grown by radius + margin) is one piece reaching every
    door, and the loose one (grown by the radius only) has no piece apart from it: no pocket
    the agent fits in but cannot reach."""
    parts = [g for g in getattr(strict, "geoms", [strict]) if g.area > MIN_PART_M2]
    if len(parts) != 1 or not all(parts[0].intersects(p) for p in space.approach):
        return False
    pieces = [g for g in getattr(loose, "geoms", [loose]) if g.area > MIN_PART_M2]
    return all(g.intersects(parts[0]) for g in pieces)


def _keeps_floor(state: RoomState, b: np.ndarray) -> tuple[bool, tuple[object, object]]:
    """Whether the free floor stays connected (see _connected) with a new obstacle at
    footprint b; and the free floor with it, (strict, loose)."""
    space = state.space
    strict, loose = state.free or (space.walkable, space.walkable)
    radius = space.body.agent_radius_m
    grown = _grown(b, radius + PATH_MARGIN_M)
    after = (strict.difference(grown), loose.difference(_grown(b, radius)))
    # an obstacle strictly inside the free floor only punches a hole in it
    if shapely.contains_properly(strict, grown) and not any(grown.intersects(p)
                                                            for p in space.approach):
        return True, after
    return _connected(space, *after), after


def _commit(state: RoomState, item: Item, entry: CatalogueObject, b: np.ndarray, yaw: int,
            y0: float, size: tuple[float, float, float], support: str,
            free: tuple[object, object] | None = None) -> HouseObject:
    w, h, d = size
    obj = HouseObject(
        id=item.id, object_type=entry.type, name=item.name, room_id=state.space.room.id,
        position=Vec3(x=_r((b[0] + b[2]) / 2), y=_r(y0 + h / 2), z=_r((b[1] + b[3]) / 2)),
        yaw_deg=int(yaw) % 360, size=Vec3(x=_r(w), y=_r(h), z=_r(d)), support=support,
        placement=entry.placement, shape=entry.shape, material=item.material, rgb=item.rgb,
        asset_id=item.match.asset_id if item.match else None,
        asset_library=item.match.library if item.match else None,
        match_score=item.match.score if item.match else None,
        asset_axes=item.match.axes if item.match and item.match.axes != AXES else None)
    surfaces = support_surfaces(obj, item.model_surfaces) if entry.holds else []
    state.add(Placed(obj=obj, entry=entry, box=b, y0=y0, y1=y0 + h, surfaces=surfaces))
    if free is not None:
        state.free = free
    if support == "floor" and not is_flat(entry, state.space.body.step_over_m):
        state.coverage_m2 += w * d
        if item.front_depth() > 0:
            zone = _front_zone(b[None, :], np.array([yaw]), item.front_depth())[0]
            state.fronts.append((zone, len(state.placed) - 1))
    return obj


def _r(v: float) -> float:
    return round(float(v), 5)


# ----- candidates ---------------------------------------------------------------------------


@dataclass
class Cands:
    cx: np.ndarray
    cz: np.ndarray
    yaw: np.ndarray

    @staticmethod
    def concat(parts: list[Cands]) -> Cands:
        parts = [p for p in parts if len(p.cx)]
        if not parts:
            return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
        return Cands(np.concatenate([p.cx for p in parts]), np.concatenate([p.cz for p in parts]),
                     np.concatenate([p.yaw for p in parts]).astype(int))


def _slots(lo: float, hi: float, step: float) -> np.ndarray:
    if hi < lo - EPS:
        return np.zeros(0)
    if hi - lo < step:
        return np.array([(lo + hi) / 2]) if hi - lo > EPS else np.array([lo])
    return np.unique(np.concatenate([np.arange(lo, hi + EPS, step), [hi]]))


def _edge_cands(space: RoomSpace, w: float, d: float, corners_only: bool,
                gap: float = WALL_GAP_M, step: float | None = None) -> Cands:
    """Backs against wall faces, fronts into the room; corner slots where the corner is
    convex."""
    step = step or space.step
    xs, zs, yaws = [], [], []
    for e in space.edges:
        lo, hi = e.lo + w / 2, e.hi - w / 2
        if corners_only:
            us = np.array([u for u, ok in ((lo, e.lo_convex), (hi, e.hi_convex))
                           if ok and hi >= lo], float)
        else:
            us = _slots(lo, hi, step)
        n = e.normal[1] if e.horizontal else e.normal[0]
        vs = np.full(len(us), e.line + n * (gap + d / 2))
        xs.append(us if e.horizontal else vs)
        zs.append(vs if e.horizontal else us)
        yaws.append(np.full(len(us), e.yaw, int))
    if not xs:
        return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
    return Cands(np.concatenate(xs), np.concatenate(zs), np.concatenate(yaws))


def _grid_cands(space: RoomSpace) -> Cands:
    x0, z0, x1, z1 = space.bounds
    s = space.step
    xs = np.arange(x0 + s / 2, x1, s)
    zs = np.arange(z0 + s / 2, z1, s)
    gx, gz = np.meshgrid(xs, zs)
    gx, gz = gx.ravel(), gz.ravel()
    yaws = np.repeat(np.array([0, 90, 180, 270]), len(gx))
    return Cands(np.tile(gx, 4), np.tile(gz, 4), yaws)


def _to_world(t: Placed, lx: np.ndarray, lz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = math.radians(t.obj.yaw_deg)
    c, s = round(math.cos(a)), round(math.sin(a))
    return t.obj.position.x + lx * c + lz * s, t.obj.position.z - lx * s + lz * c


def _relation_cands(kind: str, targets: list[Placed], w: float, d: float,
                    space: RoomSpace) -> Cands:
    parts = []
    for t in targets:
        if kind == "around":
            parts.append(_around(t, w, d))
        elif kind == "beside":
            parts.append(_beside(t, w, d))
        elif kind == "in_front_of":
            parts.append(_in_front(t, w, d))
        elif kind == "aligned":
            parts.append(_aligned(t, space))
    return Cands.concat(parts)


def _around(t: Placed, w: float, d: float) -> Cands:
    """Slots along each side of the target, each facing it (chairs around a table)."""
    b = t.box
    xs, zs, yaws = [], [], []
    g = GAP_M + 0.02
    for side_yaw, fixed in ((180, b[3] + g), (0, b[1] - g), (270, b[2] + g), (90, b[0] - g)):
        fx, fz = (w, d) if side_yaw in (0, 180) else (d, w)
        along_lo, along_hi, half_along, half_out = (
            (b[0], b[2], fx / 2, fz / 2) if side_yaw in (0, 180) else (b[1], b[3], fz / 2,
                                                                        fx / 2))
        length = along_hi - along_lo
        n = max(1, int((length + 0.1) // (2 * half_along + 0.1)))
        centres = along_lo + length * (np.arange(n) + 0.5) / n
        out = fixed + half_out if side_yaw in (180, 270) else fixed - half_out
        for u in centres:
            if side_yaw in (0, 180):
                xs.append(u)
                zs.append(out)
            else:
                xs.append(out)
                zs.append(u)
            yaws.append(side_yaw)
    return Cands(np.array(xs), np.array(zs), np.array(yaws, int))


def _target_dims(t: Placed) -> tuple[float, float]:
    return t.obj.size.x, t.obj.size.z


def _beside(t: Placed, w: float, d: float) -> Cands:
    tw, td = _target_dims(t)
    g = GAP_M + 0.02
    lx = np.array([-(tw / 2 + g + w / 2), tw / 2 + g + w / 2] * 2)
    lz = np.array([-td / 2 + d / 2] * 2 + [td / 2 - d / 2] * 2)
    cx, cz = _to_world(t, lx, lz)
    return Cands(cx, cz, np.full(len(cx), t.obj.yaw_deg, int))


def _in_front(t: Placed, w: float, d: float) -> Cands:
    tw, td = _target_dims(t)
    gaps = np.array([0.05, 0.25, 0.45, 0.7, 1.0])
    offsets = np.array([0.0, -tw / 4, tw / 4])
    lx, lz, yaws = [], [], []
    for yaw in (t.obj.yaw_deg + 180, t.obj.yaw_deg):
        for g in gaps:
            for o in offsets:
                lx.append(o)
                lz.append(td / 2 + GAP_M + g + d / 2)
                yaws.append(yaw % 360)
    cx, cz = _to_world(t, np.array(lx), np.array(lz))
    return Cands(cx, cz, np.array(yaws, int))


def _aligned(t: Placed, space: RoomSpace) -> Cands:
    x0, z0, x1, z1 = space.bounds
    s = space.step
    px, pz = t.obj.position.x, t.obj.position.z
    along_x = np.arange(x0 + s / 2, x1, s)
    along_z = np.arange(z0 + s / 2, z1, s)
    cx = np.concatenate([along_x, np.full(len(along_z), px)])
    cz = np.concatenate([np.full(len(along_x), pz), along_z])
    yaw = np.full(len(cx), t.obj.yaw_deg, int)
    return Cands(np.concatenate([cx, cx]), np.concatenate([cz, cz]),
                 np.concatenate([yaw, (yaw + 180) % 360]))


# ----- relations as tests over candidates -----------------------------------------------------


def _faces(boxes: np.ndarray, yaw: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The ray from each box's centre along its front hits target box t."""
    fx, fz = _front_dir(yaw)
    cx, cz = (boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2
    within_x = (cx >= t[0] - EPS) & (cx <= t[2] + EPS)
    within_z = (cz >= t[1] - EPS) & (cz <= t[3] + EPS)
    return (((fz == 1) & (t[1] >= cz) & within_x) | ((fz == -1) & (t[3] <= cz) & within_x)
            | ((fx == 1) & (t[0] >= cx) & within_z) | ((fx == -1) & (t[2] <= cx) & within_z))


def relation_holds(kind: str, boxes: np.ndarray, yaw: np.ndarray, t: Placed) -> np.ndarray:
    """(N,) whether each candidate pose satisfies `kind` relative to target t."""
    gap = _gap(boxes, t.box[None, :])[:, 0]
    cx, cz = (boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2
    tx, tz = t.obj.position.x, t.obj.position.z
    if kind == "near":
        return (gap <= NEAR_M) & (np.hypot(cx - tx, cz - tz) >= NEAR_MIN_CENTRES_M)
    if kind == "far_from":
        return gap >= FAR_M
    if kind == "around":
        return (gap <= ADJACENT_M) & _faces(boxes, yaw, t.box)
    if kind == "facing":
        return (gap <= FACING_REACH_M) & _faces(boxes, yaw, t.box)
    if kind == "aligned":
        same = (yaw % 180) == (t.obj.yaw_deg % 180)
        return same & ((np.abs(cx - tx) <= ALIGN_TOL_M) | (np.abs(cz - tz) <= ALIGN_TOL_M))
    # in the target's frame: lx to its right, lz to its front
    a = math.radians(t.obj.yaw_deg)
    c, s = round(math.cos(a)), round(math.sin(a))
    lx = (cx - tx) * c - (cz - tz) * s
    lz = (cx - tx) * s + (cz - tz) * c
    tw, td = _target_dims(t)
    # the candidate's extent along the target's depth axis
    ext_z = boxes[:, 3] - boxes[:, 1] if t.obj.yaw_deg % 180 == 0 else boxes[:, 2] - boxes[:, 0]
    if kind == "in_front_of":
        return (lz - ext_z / 2 >= td / 2 - 0.01) & (np.abs(lx) <= tw / 2) & (gap <= FRONT_REACH_M)
    if kind == "beside":
        return ((yaw % 360) == t.obj.yaw_deg) & (np.abs(lx) >= tw / 2) & (gap <= ADJACENT_M) \
            & (np.abs(lz) <= td / 2 + 0.05)
    raise ValueError(f"relation.kind: unknown relation {kind!r}")


# ----- floor objects ------------------------------------------------------------------------


def place_floor(state: RoomState, item: Item, rng: np.random.Generator) -> HouseObject | Failure:
    space = state.space
    limit = state.max_coverage * space.area
    sizes = [item.size] if item.min_size == item.size else [item.size, item.min_size]
    failure = Failure("unplaceable", f"{item.entry.type}: no free floor position fits it")
    for size in sizes:
        w, _, d = size
        flat = is_flat(item.entry, space.body.step_over_m)
        if not flat and state.coverage_m2 + w * d > limit + EPS:
            failure = Failure("coverage_limit",
                              f"{item.entry.type}: the room's floor is {state.coverage_m2:.1f} of "
                              f"{limit:.1f} m2 covered; {w * d:.2f} m2 more would pass the limit")
            continue
        result = _solve_floor(state, item, size, rng)
        if isinstance(result, HouseObject):
            return result
        failure = result
    return failure


def _solve_floor(state: RoomState, item: Item, size: tuple[float, float, float],
                 rng: np.random.Generator) -> HouseObject | Failure:
    entry = item.entry
    w, h, d = size
    if item.under_window:
        cands = _under_window(state.space, _edge_cands(state.space, w, d, False, step=0.05), h)
        if len(cands.cx) == 0:
            return Failure("no_window", f"{entry.type}: no window in the room has its sill "
                           f"above {h:.2f} m and wall to sit against")
        result = _best_floor(state, item, size, cands, [], rng)
        if isinstance(result, HouseObject):
            return result
        return Failure("blocks_path" if result else "unplaceable",
                       f"{entry.type}: no free floor under a window")
    targets = _targets(state, entry)
    rel = [_relation_cands(entry.relation.kind, targets, w, d, state.space)] if targets else []
    primary = {"floor_wall": lambda: _edge_cands(state.space, w, d, False),
               "floor_corner": lambda: _edge_cands(state.space, w, d, True),
               "floor_middle": lambda: _grid_cands(state.space)}[entry.placement]
    fallback = (lambda: _edge_cands(state.space, w, d, False)) \
        if entry.placement != "floor_wall" else None
    blocked_path = False
    for cands in (Cands.concat([*rel, primary()]), fallback() if fallback else None):
        if cands is None or len(cands.cx) == 0:
            continue
        result = _best_floor(state, item, size, cands, targets, rng)
        if isinstance(result, HouseObject):
            return result
        blocked_path = blocked_path or result
    if blocked_path:
        return Failure("blocks_path", f"{entry.type}: every free position would cut the free "
                       "floor off a door")
    return Failure("unplaceable", f"{entry.type}: no free floor position fits it")


def _under_window(space: RoomSpace, cands: Cands, h: float) -> Cands:
    """The candidates whose centre lies in the zone in front of a window with its sill above
    `h` (the zones run the window's width along the wall, WINDOW_DEPTH_M into the room)."""
    m = WINDOW_SPAN_MARGIN_M  # the zones run this much past the window on each side
    zones = space.windows[space.window_sills > h + 0.02] + np.array([m, m, -m, -m])
    if len(zones) == 0 or len(cands.cx) == 0:
        return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
    inside = ((cands.cx[:, None] > zones[None, :, 0]) & (cands.cx[:, None] < zones[None, :, 2])
              & (cands.cz[:, None] > zones[None, :, 1]) & (cands.cz[:, None] < zones[None, :, 3]))
    keep = inside.any(axis=1)
    return Cands(cands.cx[keep], cands.cz[keep], cands.yaw[keep])


def _targets(state: RoomState, entry: CatalogueObject) -> list[Placed]:
    if entry.relation is None:
        return []
    return [state.placed[i] for i in state.of_type(entry.relation.of)]


def _best_floor(state: RoomState, item: Item, size: tuple[float, float, float], cands: Cands,
                targets: list[Placed], rng: np.random.Generator) -> HouseObject | bool:
    """The best valid pose that keeps the floor connected; else whether any valid pose was
    turned down for the path (True) or none was valid (False)."""
    entry = item.entry
    w, h, d = size
    fx, fz = footprint_dims(w, d, cands.yaw)
    boxes = _boxes(cands.cx, cands.cz, fx, fz)
    ok = _floor_valid(state, item, h, boxes, cands.yaw, targets)
    if not ok.any():
        return False
    idx = np.flatnonzero(ok)
    boxes, yaw = boxes[idx], cands.yaw[idx]
    score, rel_by_target = _floor_score(state, entry, boxes, yaw, targets, rng)
    tried: list[np.ndarray] = []
    for k in np.argsort(-score, kind="stable"):
        if len(tried) >= CONNECT_TRIES:
            break
        b = boxes[k]
        if any(np.hypot(*((b[:2] + b[2:]) / 2 - (t[:2] + t[2:]) / 2)) < 0.5 for t in tried):
            continue
        keeps, merged = _keeps_floor(state, b)
        if not keeps:
            tried.append(b)
            continue
        if rel_by_target is not None and rel_by_target[k].any():
            best = min(np.flatnonzero(rel_by_target[k]),
                       key=lambda j: state.related.get(targets[j].obj.id, 0))
            tid = targets[best].obj.id
            state.related[tid] = state.related.get(tid, 0) + 1
        return _commit(state, item, entry, b, int(yaw[k]), 0.0, size, "floor", merged)
    return True


def _floor_valid(state: RoomState, item: Item, h: float, boxes: np.ndarray,
                 yaw: np.ndarray, targets: list[Placed]) -> np.ndarray:
    space = state.space
    floor = state.floor_idx()
    target_ids = {t.obj.id for t in targets}
    # everything the footprint must stay off, as one array: other footprints grown by the gap,
    # door clearance, windows (for tall objects), fronts kept clear (except the target's)
    blocks = [state.boxes(floor) + np.array([-GAP_M, -GAP_M, GAP_M, GAP_M]), space.keep_free]
    tall = space.window_sills < h + 0.02
    if tall.any():
        blocks.append(space.windows[tall])
    blocks += [z[None, :] for z, owner in state.fronts
               if state.placed[owner].obj.id not in target_ids]
    ok = _inside(space, boxes)
    idx = np.flatnonzero(ok)
    ok[idx] = ~_overlap(boxes[idx], np.vstack(blocks), 0.0).any(axis=1)
    if item.front_depth() > 0 and ok.any():
        idx = np.flatnonzero(ok)
        zone = _front_zone(boxes[idx], yaw[idx], item.front_depth())
        blockers = [i for i in floor if state.placed[i].obj.id not in target_ids]
        ok[idx] = _inside(space, zone) & ~_overlap(zone, state.boxes(blockers), 0.0).any(axis=1)
    return ok


def _floor_score(state: RoomState, entry: CatalogueObject, boxes: np.ndarray, yaw: np.ndarray,
                 targets: list[Placed],
                 rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray | None]:
    space = state.space
    n = len(boxes)
    score = rng.uniform(0, W_JITTER, n)
    rel_by_target = None
    if targets:
        rel_by_target = np.stack([relation_holds(entry.relation.kind, boxes, yaw, t)
                                  for t in targets], axis=1)
        counts = np.array([state.related.get(t.obj.id, 0) for t in targets], float)
        sat_cost = np.where(rel_by_target, counts[None, :], np.inf).min(axis=1)
        holds = np.isfinite(sat_cost)
        score += W_RELATION * holds - W_BALANCE * np.where(holds, sat_cost, 0)
        if entry.relation.kind in ("in_front_of", "beside"):  # square to the target
            axes = np.array([t.obj.yaw_deg % 180 for t in targets])
            square = rel_by_target & ((yaw % 180)[:, None] == axes[None, :])
            score += W_SQUARE * square.any(axis=1)
    touch = _touches_walls(space, boxes, WALL_GAP_M + 0.005)
    quarter = (yaw % 360) // 90
    back = touch[np.arange(n), BACK_SIDE[quarter]]
    if entry.placement == "floor_wall":
        score += W_KIND * back
    elif entry.placement == "floor_corner":
        lr = LEFT_RIGHT[quarter]
        side = touch[np.arange(n), lr[:, 0]] | touch[np.arange(n), lr[:, 1]]
        score += W_KIND * (back & side) + 0.5 * W_KIND * back
    else:
        m = MIDDLE_MARGIN_M
        score += W_KIND * _inside(space, boxes + np.array([-m, -m, m, m]))
        cx, cz = (boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2
        c = space.usable.centroid
        x0, z0, x1, z1 = space.bounds
        score -= W_CENTRE * np.hypot(cx - c.x, cz - c.y) / max(np.hypot(x1 - x0, z1 - z0), 1)
    others = state.boxes(state.floor_idx())
    if len(others):
        score += W_SPREAD * np.minimum(_gap(boxes, others).min(axis=1), 1.5)
    if entry.shape in load_shape_rules().faced:
        score += W_FRONT * _front_space(space, boxes, yaw, others) / FRONT_REACH_SCORE_M
    return score, rel_by_target


def _front_space(space: RoomSpace, b: np.ndarray, yaw: np.ndarray,
                 others: np.ndarray) -> np.ndarray:
    """(N,) free floor straight ahead of each box's front, up to FRONT_REACH_SCORE_M."""
    fx, fz = _front_dir(yaw)
    x0, z0, x1, z1 = space.bounds
    walls = np.where(fx == 1, x1 - b[:, 2], np.where(fx == -1, b[:, 0] - x0,
                     np.where(fz == 1, z1 - b[:, 3], b[:, 1] - z0)))
    obst = others if space.notches is None else np.vstack([others, space.notches])
    free = np.minimum(walls, FRONT_REACH_SCORE_M)
    if len(obst) == 0:
        return free
    o = obst[None, :, :]
    along_x = (fx != 0)[:, None]
    front = np.where(fx == 1, b[:, 2], np.where(fx == -1, -b[:, 0],
                     np.where(fz == 1, b[:, 3], -b[:, 1])))[:, None]
    near = np.where(along_x, np.where(fx[:, None] == 1, o[..., 0], -o[..., 2]),
                    np.where(fz[:, None] == 1, o[..., 1], -o[..., 3]))
    lat_lo = np.where(along_x[:, 0], b[:, 1], b[:, 0])[:, None]
    lat_hi = np.where(along_x[:, 0], b[:, 3], b[:, 2])[:, None]
    o_lo = np.where(along_x, o[..., 1], o[..., 0])
    o_hi = np.where(along_x, o[..., 3], o[..., 2])
    ahead = (o_lo < lat_hi) & (o_hi > lat_lo) & (near >= front - 1e-6)
    dist = np.where(ahead, near - front, np.inf).min(axis=1)
    return np.minimum(free, dist)


# ----- wall objects -------------------------------------------------------------------------


def hang_height(shape: str, rng: np.random.Generator) -> float:
    """The kind's wall centre height (prompts/layout/shapes.yaml hang_m)."""
    return load_shape_rules().hang_height(shape, rng)


def place_wall(state: RoomState, item: Item, rng: np.random.Generator) -> HouseObject | Failure:
    space, entry = state.space, item.entry
    w, h, d = item.size
    top_limit = space.ceiling - CEILING_GAP_M
    if h + MIN_HANG_BOTTOM_M > top_limit:
        return Failure("no_wall_space", f"{entry.type}: {h:.2f} m tall, too tall to hang")
    centre = float(np.clip(hang_height(entry.shape, rng), MIN_HANG_BOTTOM_M + h / 2,
                           top_limit - h / 2))
    levels = [centre] + [float(np.clip(centre + dy, MIN_HANG_BOTTOM_M + h / 2,
                                       top_limit - h / 2)) for dy in (0.3, -0.3)]
    cands = _edge_cands(space, w, d, False, gap=HANG_GAP_M, step=WALL_STEP_M)
    if len(cands.cx) == 0:
        return Failure("no_wall_space", f"{entry.type}: {w:.2f} m wide, wider than every wall")
    fx, fz = footprint_dims(w, d, cands.yaw)
    boxes = _boxes(cands.cx, cands.cz, fx, fz)
    ok = _inside(space, boxes) & ~_on_openings(space, boxes, cands.yaw)
    ok &= ~_overlap(boxes, space.keep_free, 0.0).any(axis=1)
    targets = _targets(state, entry)
    best: tuple[float, int, int, object] | None = None
    for li, y_mid in enumerate(levels):
        y0 = y_mid - h / 2
        valid = ok & ~_overlap3(state, boxes, y0, y0 + h)
        if not valid.any():
            continue
        score = _wall_score(state, entry, boxes, cands.yaw, targets, rng) - 2.0 * li
        score = np.where(valid, score, -np.inf)
        for k in np.argsort(-score, kind="stable")[:CONNECT_TRIES]:
            if not np.isfinite(score[k]):
                break
            if best is not None and score[k] <= best[0]:
                break
            if y0 >= state.space.body.agent_height_m:
                best = (float(score[k]), int(k), li, None)
                break
            keeps, merged = _keeps_floor(state, boxes[k])
            if keeps:
                best = (float(score[k]), int(k), li, merged)
                break
    if best is None:
        return Failure("no_wall_space", f"{entry.type}: no free wall stretch clear of doors, "
                       "windows and furniture")
    _, k, li, merged = best
    y0 = levels[li] - h / 2
    return _commit(state, item, entry, boxes[k], int(cands.yaw[k]), y0, item.size, "wall",
                   merged)


def _on_openings(space: RoomSpace, boxes: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """Boxes whose span along their wall meets a door or window there."""
    out = np.zeros(len(boxes), bool)
    for e in space.edges:
        if not e.blocked:
            continue
        on = (yaw == e.yaw) & _touches_walls_edge(e, boxes)
        u0, u1 = (boxes[:, 0], boxes[:, 2]) if e.horizontal else (boxes[:, 1], boxes[:, 3])
        for lo, hi in e.blocked:
            out |= on & (u0 < hi) & (u1 > lo)
    return out


def _touches_walls_edge(e: Edge, boxes: np.ndarray) -> np.ndarray:
    if e.horizontal:
        coord = boxes[:, 1] if e.normal[1] == 1 else boxes[:, 3]
        along = (boxes[:, 0] < e.hi) & (boxes[:, 2] > e.lo)
    else:
        coord = boxes[:, 0] if e.normal[0] == 1 else boxes[:, 2]
        along = (boxes[:, 1] < e.hi) & (boxes[:, 3] > e.lo)
    return along & (np.abs(coord - e.line) <= 0.05)


def _overlap3(state: RoomState, boxes: np.ndarray, y0: float, y1: float,
              idx: list[int] | None = None) -> np.ndarray:
    """(N,) boxes spanning y0..y1 that meet a placed object (of `idx`, default all) in 3D."""
    idx = list(range(len(state.placed))) if idx is None else list(idx)
    if not idx:
        return np.zeros(len(boxes), bool)
    others = state.boxes(idx)
    ys = state.heights()[idx]
    meet = _overlap(boxes, others, GAP_M) & ((ys[None, :, 0] < y1 + GAP_M - EPS)
                                              & (ys[None, :, 1] > y0 - GAP_M + EPS))
    return meet.any(axis=1)


def _wall_score(state: RoomState, entry: CatalogueObject, boxes: np.ndarray, yaw: np.ndarray,
                targets: list[Placed], rng: np.random.Generator) -> np.ndarray:
    score = rng.uniform(0, W_JITTER, len(boxes))
    hung = [i for i, p in enumerate(state.placed) if p.obj.support == "wall"]
    if hung:
        score += W_SPREAD * np.minimum(_gap(boxes, state.boxes(hung)).min(axis=1), 2.0)
    if targets:
        holds = np.stack([relation_holds(entry.relation.kind, boxes, yaw, t) for t in targets],
                         axis=1).any(axis=1)
        score += W_RELATION * holds
    return score


# ----- small objects ------------------------------------------------------------------------


def place_small(state: RoomState, item: Item, rng: np.random.Generator) -> HouseObject | Failure:
    entry = item.entry
    holders = [i for i, p in enumerate(state.placed)
               if entry.type in p.entry.holds and p.obj.support in ("floor", "wall")]
    surfaces = [(i, f) for i in holders for f in state.placed[i].surfaces]
    if not surfaces:
        return Failure("no_surface", f"{entry.type}: nothing in the room holds it")
    sizes = [item.size] if item.min_size == item.size else [item.size, item.min_size]
    for size in sizes:
        found = _solve_small(state, item, size, surfaces, rng)
        if found is not None:
            return found
    return Failure("no_surface", f"{entry.type}: no room left on the {len(surfaces)} "
                   f"surface(s) of {len(holders)} object(s) that hold it")


def _fits_surface(f: Surface, w: float, h: float, d: float, ceiling: float) -> bool:
    sx, sz = f.x1 - f.x0 - 2 * SMALL_GAP_M, f.z1 - f.z0 - 2 * SMALL_GAP_M
    flat = (w <= sx and d <= sz) or (d <= sx and w <= sz)
    return flat and h <= f.clearance - SMALL_GAP_M and f.y + h <= ceiling


def _small_cands(f: Surface, w: float, d: float, base_yaw: int) -> Cands:
    xs, zs, yaws = [], [], []
    for yaw in (base_yaw % 360, (base_yaw + 90) % 360):
        fx, fz = (w, d) if yaw % 180 == 0 else (d, w)
        lo_x, hi_x = f.x0 + SMALL_GAP_M + fx / 2, f.x1 - SMALL_GAP_M - fx / 2
        lo_z, hi_z = f.z0 + SMALL_GAP_M + fz / 2, f.z1 - SMALL_GAP_M - fz / 2
        if hi_x < lo_x - EPS or hi_z < lo_z - EPS:
            continue
        step = max(0.04, min(fx, fz) / 2)
        nx = int(np.clip((hi_x - lo_x) // step + 1, 1, SMALL_GRID))
        nz = int(np.clip((hi_z - lo_z) // step + 1, 1, SMALL_GRID))
        xs.append(np.tile(np.linspace(lo_x, max(lo_x, hi_x), nx), nz))
        zs.append(np.repeat(np.linspace(lo_z, max(lo_z, hi_z), nz), nx))
        yaws.append(np.full(nx * nz, yaw))
    if not xs:
        return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
    return Cands(np.concatenate(xs), np.concatenate(zs), np.concatenate(yaws).astype(int))


def _surface_key(support_id: str, y: float) -> tuple[str, float]:
    return support_id, round(y, 4)


def _solve_small(state: RoomState, item: Item, size: tuple[float, float, float],
                 surfaces: list[tuple[int, Surface]],
                 rng: np.random.Generator) -> HouseObject | None:
    """The surface that is least used (low ones before high ones) with room for it, then the
    freest spot on it."""
    w, h, d = size
    ceiling = state.space.ceiling - CEILING_GAP_M
    fitting = [(i, f) for i, f in surfaces if _fits_surface(f, w, h, d, ceiling)]
    if not fitting:
        return None
    prefs = []
    for i, f in fitting:
        used = state.surface_use.get(_surface_key(state.placed[i].obj.id, f.y), 0.0)
        area = (f.x1 - f.x0) * (f.z1 - f.z0)
        prefs.append(used / area + (f.y > TALL_SUPPORT_M) + rng.uniform(0, 0.3))
    for k in np.argsort(prefs, kind="stable")[:MAX_SURFACES_TRIED]:
        si, f = fitting[k]
        support = state.placed[si]
        cands = _small_cands(f, w, d, support.obj.yaw_deg)
        if len(cands.cx) == 0:
            continue
        fx, fz = footprint_dims(w, d, cands.yaw)
        boxes = _boxes(cands.cx, cands.cz, fx, fz)
        rect = np.array([[f.x0, f.z0, f.x1, f.z1]])
        ys = state.heights()
        near = [j for j in np.flatnonzero(_overlap(rect, state.boxes(), GAP_M)[0])
                if j != si and ys[j, 0] < f.y + h + GAP_M and ys[j, 1] > f.y - GAP_M]
        valid = ~_overlap3(state, boxes, f.y, f.y + h, near)
        if not valid.any():
            continue
        score = rng.uniform(0, W_JITTER, len(boxes)) + 0.2 * (cands.yaw == support.obj.yaw_deg)
        if near:
            score += W_SPREAD * np.minimum(_gap(boxes, state.boxes(near)).min(axis=1), 0.5)
        score = np.where(valid, score, -np.inf)
        best = int(np.argmax(score))
        key = _surface_key(support.obj.id, f.y)
        state.surface_use[key] = state.surface_use.get(key, 0.0) + w * d
        return _commit(state, item, item.entry, boxes[best], int(cands.yaw[best]), f.y, size,
                       support.obj.id)
    return None
