"""Floor plans: one to `max_rooms` rectangular or L-shaped rooms on a 0.25 m grid, packed side by
side so that each room shares a door-wide wall with an earlier one.

Everything here works in integer grid units (GRID_M each), so touching, overlap and shared
segments are exact; metres appear only at the boundary (`polygon_m`, `Segment.start_m`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from pipeline.config import LayoutParams
from pipeline.layout.effects import load_storage_room, storage_room_type
from pipeline.layout.knobs import LayoutKnobs, load_vocabulary

GRID_M = 0.25
# Shared walls are at least this long (grid units), so a single door fits clear of the corners.
MIN_SHARED_UNITS = 8
MIN_GAP_UNITS = 12  # rooms do not face each other across a narrower strip of outside
CANDIDATE_SLACK = 1.15  # keep placements whose bounding box is within 15% of the most compact
AREA_SIGMA = 0.35  # spread of room areas (log scale)

Cell = tuple[int, int]


class PlanError(RuntimeError):
    """No floor plan satisfies the constraints with this random draw."""


@dataclass(frozen=True)
class Rect:
    x0: int
    z0: int
    x1: int
    z1: int

    def shift(self, dx: int, dz: int) -> Rect:
        return Rect(self.x0 + dx, self.z0 + dz, self.x1 + dx, self.z1 + dz)

    def overlaps(self, other: Rect) -> bool:
        return (
            self.x0 < other.x1 and other.x0 < self.x1 and self.z0 < other.z1 and other.z0 < self.z1
        )


@dataclass(frozen=True)
class Shape:
    """A room outline in grid units: its polygon (counter-clockwise in x-z) and the rectangles
    it is the union of (one, or two for an L)."""

    polygon: tuple[Cell, ...]
    rects: tuple[Rect, ...]

    def shift(self, dx: int, dz: int) -> Shape:
        return Shape(
            tuple((x + dx, z + dz) for x, z in self.polygon),
            tuple(r.shift(dx, dz) for r in self.rects),
        )

    def edges(self) -> list[tuple[Cell, Cell]]:
        n = len(self.polygon)
        return [(self.polygon[i], self.polygon[(i + 1) % n]) for i in range(n)]

    def area_units(self) -> int:
        return sum((r.x1 - r.x0) * (r.z1 - r.z0) for r in self.rects)

    def bbox(self) -> Rect:
        return Rect(
            min(r.x0 for r in self.rects),
            min(r.z0 for r in self.rects),
            max(r.x1 for r in self.rects),
            max(r.z1 for r in self.rects),
        )


@dataclass(frozen=True)
class PlanRoom:
    id: str
    room_type: str
    shape: Shape

    def polygon_m(self) -> list[tuple[float, float]]:
        return [(x * GRID_M, z * GRID_M) for x, z in self.shape.polygon]

    def area_m2(self) -> float:
        return self.shape.area_units() * GRID_M * GRID_M


@dataclass(frozen=True)
class FloorPlan:
    rooms: tuple[PlanRoom, ...]


@dataclass(frozen=True)
class Segment:
    """A piece of one room's edge with a single neighbour (another room, or None: outside).
    Segments run in the room's counter-clockwise order, so the room lies on their left."""

    id: str  # the wall id: "wall-<room index>-<segment index in the room>"
    room_id: str
    edge: int  # index of the polygon edge it lies on
    start: Cell
    end: Cell
    neighbor: str | None

    @property
    def start_m(self) -> tuple[float, float]:
        return (self.start[0] * GRID_M, self.start[1] * GRID_M)

    @property
    def end_m(self) -> tuple[float, float]:
        return (self.end[0] * GRID_M, self.end[1] * GRID_M)

    @property
    def length_m(self) -> float:
        return _length(self.start, self.end) * GRID_M


# --- room counts and sizes -------------------------------------------------------------------


def room_count(knobs: LayoutKnobs, params: LayoutParams, rng: np.random.Generator) -> int:
    """The description's count if it gives one, else 1 + a truncated Poisson whose mean matches
    `mean_rooms`."""
    if knobs.n_rooms is not None:
        return max(1, min(params.max_rooms, knobs.n_rooms))
    if "open_plan" in knobs.effects.plan:
        return 1  # an open plan is one room (a counted plan keeps its rooms, with wide doors)
    probs = room_count_distribution(params.mean_rooms, params.max_rooms)
    return 1 + int(rng.choice(len(probs), p=probs))


def room_count_distribution(mean_rooms: float, max_rooms: int) -> np.ndarray:
    """P(n_rooms = 1 + k) for k = 0..max_rooms-1: a Poisson truncated at max_rooms - 1 whose
    mean is mean_rooms - 1 (or as close as the truncation allows)."""
    target = min(mean_rooms, max_rooms) - 1
    k = np.arange(max_rooms)
    if max_rooms == 1 or target <= 0:
        return np.eye(max_rooms)[0]

    def pmf(lam: float) -> np.ndarray:
        logp = k * math.log(lam) - lam - np.array([math.lgamma(i + 1) for i in k])
        p = np.exp(logp - logp.max())
        return p / p.sum()

    lo, hi = 1e-6, 100.0
    for _ in range(100):
        mid = (lo + hi) / 2
        if float(pmf(mid) @ k) < target:
            lo = mid
        else:
            hi = mid
    return pmf((lo + hi) / 2)


def room_area_m2(knobs: LayoutKnobs, params: LayoutParams, rng: np.random.Generator) -> float:
    """A log-normal area around the mean room size, scaled by the size knob."""
    factors = load_vocabulary().room_size_factors
    mean = params.mean_room_m2 * factors[knobs.room_size or "medium"]
    mu = math.log(mean) - AREA_SIGMA**2 / 2
    lo, hi = params.min_side_m**2, params.max_side_m**2
    return float(np.clip(rng.lognormal(mu, AREA_SIGMA), lo, hi))


# --- room shapes -----------------------------------------------------------------------------


def _units(metres: float) -> int:
    return int(round(metres / GRID_M))


def rectangle(w: int, d: int) -> Shape:
    return Shape(((0, 0), (w, 0), (w, d), (0, d)), (Rect(0, 0, w, d),))


def l_shape(w: int, d: int, nw: int, nd: int, corner: int) -> Shape:
    """A w x d rectangle with an nw x nd notch cut from one corner (0: north-east, then
    counter-clockwise: north-west, south-west, south-east)."""
    base = Shape(
        ((0, 0), (w, 0), (w, d - nd), (w - nw, d - nd), (w - nw, d), (0, d)),
        (Rect(0, 0, w, d - nd), Rect(0, d - nd, w - nw, d)),
    )
    for _ in range(corner):
        base = _rotate(base)
    return base


def _rotate(shape: Shape) -> Shape:
    """90 degrees counter-clockwise, moved back to the positive quadrant."""
    pts = [(-z, x) for x, z in shape.polygon]
    rects = [Rect(-r.z1, r.x0, -r.z0, r.x1) for r in shape.rects]
    dx = -min(x for x, _ in pts)
    return Shape(tuple((x + dx, z) for x, z in pts), tuple(r.shift(dx, 0) for r in rects))


def room_shape(area_m2: float, params: LayoutParams, rng: np.random.Generator,
               want_l: bool = False) -> Shape:
    """A rectangle or (when it is big enough, with probability l_shape_fraction, or always with
    `want_l`) an L of about `area_m2`, every side within [min_side_m, max_side_m], corners on
    the grid."""
    lo, hi = _units(params.min_side_m), _units(params.max_side_m)
    area = area_m2 / GRID_M**2
    if want_l:  # an L needs room for its notch
        area = max(area, 3 * lo * lo)
    can_l = 2 * lo <= hi and area >= 3 * lo * lo
    if can_l and (rng.random() < params.l_shape_fraction or want_l):
        return _random_l(area, lo, hi, rng)
    ratio = rng.uniform(1.0, 1.7)
    w = int(np.clip(round(math.sqrt(area * ratio)), lo, hi))
    d = int(np.clip(round(area / w), lo, hi))
    if rng.random() < 0.5:
        w, d = d, w
    return rectangle(w, d)


def _random_l(area: float, lo: int, hi: int, rng: np.random.Generator) -> Shape:
    notch_frac = rng.uniform(0.15, 0.3)
    outer = area / (1 - notch_frac)
    ratio = rng.uniform(1.0, 1.4)
    w = int(np.clip(round(math.sqrt(outer * ratio)), 2 * lo, hi))
    d = int(np.clip(round(outer / w), 2 * lo, hi))
    nw = int(rng.integers(lo, w - lo + 1))
    nd = int(np.clip(round(notch_frac * w * d / nw), lo, d - lo))
    return l_shape(w, d, nw, nd, int(rng.integers(4)))


# --- packing rooms ---------------------------------------------------------------------------


def _length(a: Cell, b: Cell) -> int:
    return abs(b[0] - a[0]) + abs(b[1] - a[1])


def _direction(a: Cell, b: Cell) -> Cell:
    return ((b[0] > a[0]) - (b[0] < a[0]), (b[1] > a[1]) - (b[1] < a[1]))


def _placements(placed: list[Shape], new: Shape) -> list[Shape]:
    """Every position of `new` where one of its edges lies on an edge of a placed room, running
    the other way, overlapping it by at least MIN_SHARED_UNITS, and it overlaps no room."""
    found: dict[tuple[int, int], Shape] = {}
    for room in placed:
        for a, b in room.edges():
            da = _direction(a, b)
            for c, d in new.edges():
                if _direction(c, d) != (-da[0], -da[1]):
                    continue
                for shift in _slides(a, b, c, d):
                    if shift in found:
                        continue
                    cand = new.shift(*shift)
                    if not any(_clashes(r, q) for o in placed for q in o.rects for r in cand.rects):
                        found[shift] = cand
    return [found[k] for k in sorted(found)]


def _clashes(a: Rect, b: Rect) -> bool:
    """Overlapping, or facing each other across a gap narrower than MIN_GAP_UNITS (a sliver of
    outside no room could fill)."""
    gap_x = max(a.x0 - b.x1, b.x0 - a.x1)
    gap_z = max(a.z0 - b.z1, b.z0 - a.z1)
    if gap_x < 0 and gap_z < 0:
        return True
    return (gap_z < 0 and 0 < gap_x < MIN_GAP_UNITS) or (gap_x < 0 and 0 < gap_z < MIN_GAP_UNITS)


def _slides(a: Cell, b: Cell, c: Cell, d: Cell) -> list[tuple[int, int]]:
    """Shifts that put edge c-d on the line of edge a-b with at least MIN_SHARED_UNITS overlap."""
    horizontal = a[1] == b[1]
    axis = 0 if horizontal else 1
    lo_ab, hi_ab = sorted((a[axis], b[axis]))
    lo_cd, hi_cd = sorted((c[axis], d[axis]))
    perp = (a[1] - c[1]) if horizontal else (a[0] - c[0])
    shifts = []
    for s in range(lo_ab - hi_cd + MIN_SHARED_UNITS, hi_ab - lo_cd - MIN_SHARED_UNITS + 1):
        overlap = min(hi_ab, hi_cd + s) - max(lo_ab, lo_cd + s)
        if overlap >= MIN_SHARED_UNITS:
            shifts.append((s, perp) if horizontal else (perp, s))
    return shifts


def _compactness(placed: list[Shape], cand: Shape) -> int:
    boxes = [s.bbox() for s in placed] + [cand.bbox()]
    w = max(b.x1 for b in boxes) - min(b.x0 for b in boxes)
    d = max(b.z1 for b in boxes) - min(b.z0 for b in boxes)
    return w * d + (w - d) ** 2 // 4  # prefer compact, squarish houses


def _place(placed: list[Shape], new: Shape, rng: np.random.Generator) -> Shape | None:
    cands = [c for shape in (new, _rotate(new)) for c in _placements(placed, shape)]
    if not cands:
        return None
    scores = np.array([_compactness(placed, c) for c in cands])
    good = np.flatnonzero(scores <= scores.min() * CANDIDATE_SLACK)
    return cands[int(rng.choice(good))]


def room_types_for(n_rooms: int, types: list[str], rng: np.random.Generator) -> list[str]:
    """The main room first, then the scene type's other room types, shuffled, cycled."""
    others = list(types[1:])
    if not others:
        return [types[0]] * n_rooms
    order = [others[i] for i in rng.permutation(len(others))]
    return [types[0]] + [order[i % len(order)] for i in range(n_rooms - 1)]


def make_floor_plan(
    knobs: LayoutKnobs, room_types: list[str], params: LayoutParams, rng: np.random.Generator
) -> FloorPlan:
    """Rooms packed one by one against earlier ones; raises PlanError if one does not fit."""
    if params.min_side_m > params.max_side_m:
        raise PlanError(f"min_side_m {params.min_side_m} exceeds max_side_m {params.max_side_m}")
    n = room_count(knobs, params, rng)
    storage = "storage_room" in knobs.effects.plan and params.max_rooms >= 2
    if storage:
        n = max(n, 2)
    types = room_types_for(n, room_types, rng)
    if storage:
        # the attached storage room is the last, smallest room, next to the others
        types[-1] = storage_room_type(room_types)
    # the main room (the scene type itself) is the largest
    areas = sorted((room_area_m2(knobs, params, rng) for _ in range(n)), reverse=True)
    if storage:
        areas[-1] = max(params.min_side_m**2, areas[-1] * load_storage_room().area_share)
    want_l = "l_shape" in knobs.effects.plan
    shapes: list[Shape] = []
    for i, area in enumerate(areas):
        shape = room_shape(area, params, rng, want_l=want_l and i == 0)
        if i > 0:
            placed = _place(shapes, shape, rng)
            if placed is None:
                raise PlanError(f"room {i} of {n} found no place next to the others")
            shape = placed
        shapes.append(shape)
    bbox = Shape((), tuple(s.bbox() for s in shapes)).bbox()
    shapes = [s.shift(-bbox.x0, -bbox.z0) for s in shapes]
    pairs = zip(types, shapes, strict=True)
    return FloorPlan(tuple(PlanRoom(f"room-{i}", t, s) for i, (t, s) in enumerate(pairs)))


# --- wall segments ---------------------------------------------------------------------------


def segments(plan: FloorPlan) -> list[Segment]:
    """Each room edge cut where its neighbour changes: the pieces shared with another room
    (identical end points on both sides, reversed) and the pieces facing outside."""
    out: list[Segment] = []
    for r, room in enumerate(plan.rooms):
        pieces = [
            s
            for k, (a, b) in enumerate(room.shape.edges())
            for s in _split_edge(room, k, a, b, plan)
        ]
        out.extend(replace(s, id=f"wall-{r}-{i}") for i, s in enumerate(pieces))
    return out


def _split_edge(room: PlanRoom, k: int, a: Cell, b: Cell, plan: FloorPlan) -> list[Segment]:
    da = _direction(a, b)
    axis = 0 if a[1] == b[1] else 1
    sign = da[axis]
    t_a, t_b = a[axis], b[axis]
    shared: list[tuple[int, int, str]] = []  # (t0, t1) along the edge's direction
    for other in plan.rooms:
        if other.id == room.id:
            continue
        for c, d in other.shape.edges():
            if _direction(c, d) != (-da[0], -da[1]) or c[1 - axis] != a[1 - axis]:
                continue
            lo = max(min(t_a, t_b), min(c[axis], d[axis]))
            hi = min(max(t_a, t_b), max(c[axis], d[axis]))
            if hi > lo:
                shared.append((lo, hi, other.id) if sign > 0 else (hi, lo, other.id))
    shared.sort(key=lambda s: s[0] * sign)
    pieces: list[tuple[int, int, str | None]] = []
    cursor = t_a
    for t0, t1, other_id in shared:
        if (t0 - cursor) * sign > 0:
            pieces.append((cursor, t0, None))
        pieces.append((t0, t1, other_id))
        cursor = t1
    if (t_b - cursor) * sign > 0:
        pieces.append((cursor, t_b, None))

    def point(t: int) -> Cell:
        return (t, a[1]) if axis == 0 else (a[0], t)

    return [Segment("", room.id, k, point(t0), point(t1), nb) for t0, t1, nb in pieces]
