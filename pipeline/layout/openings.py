"""Doors and windows: interior doors on a random spanning tree of the rooms' shared walls (plus a
few extra), at least one door to the outside, windows on exterior walls only. Openings keep clear
of wall ends and of each other. Hole polygons are in the wall's local frame (x along the wall from
its start, y up), as AI2-THOR has them."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pipeline.config import LayoutParams
from pipeline.layout.effects import TALL_RATIO, WindowPlan
from pipeline.layout.floorplan import FloorPlan, PlanError, Segment
from schemas.house import Box2, Door, Vec3, WallOpening, Window

MARGIN_M = 0.3  # from a wall's ends and between two openings
SINGLE_DOOR_M = 1.0
DOUBLE_DOOR_M = 2.0
DOOR_HEIGHT_M = 2.1
DOUBLE_DOOR_P = 0.25
EXTRA_DOOR_P = 0.2  # for each pair of adjacent rooms the spanning tree left without a door
WINDOW_EVERY_M = 2.5  # up to one window try per this much exterior wall
MANY_WINDOWS_EVERY_M = 1.6  # "many windows": one try per this much exterior wall, always
MIN_WINDOW_M = 0.4  # narrowest window, and the least height between sill and top
TOP_GAP_M = 0.2  # openings end at least this far below the top of the wall


@dataclass
class Openings:
    doors: list[Door] = field(default_factory=list)
    windows: list[Window] = field(default_factory=list)
    by_wall: dict[str, list[WallOpening]] = field(default_factory=dict)
    _taken: dict[str, list[tuple[float, float]]] = field(default_factory=dict)

    def add(self, seg: Segment, opening: WallOpening) -> None:
        self.by_wall.setdefault(seg.id, []).append(opening)
        self._taken.setdefault(seg.id, []).append(
            (opening.offset_m, opening.offset_m + opening.width_m)
        )

    def is_free(self, seg: Segment, offset: float, width: float) -> bool:
        lo, hi = offset - MARGIN_M, offset + width + MARGIN_M
        return all(hi <= a or lo >= b for a, b in self._taken.get(seg.id, []))


def _r(x: float) -> float:
    return round(float(x), 4)


def _axes(seg: Segment) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The segment's start, unit direction and left (room-side) normal, in x-z metres."""
    start = np.array(seg.start_m)
    d = np.array(seg.end_m) - start
    d = d / np.linalg.norm(d)
    return start, d, np.array([-d[1], d[0]])


def _fits(seg: Segment, width: float) -> bool:
    return seg.length_m >= width + 2 * MARGIN_M


def _random_offset(seg: Segment, width: float, rng: np.random.Generator) -> float:
    """An offset on the 5 cm grid with the opening clear of both ends of the wall."""
    lo, hi = MARGIN_M, seg.length_m - MARGIN_M - width
    steps = int(np.floor((hi - lo) / 0.05 + 1e-9))
    return _r(lo + 0.05 * int(rng.integers(0, steps + 1)))


def _door_width(seg: Segment, rng: np.random.Generator, wide: bool = False) -> float:
    """A double door where `wide` asks for it and the wall takes it, else sometimes."""
    double = rng.random() < DOUBLE_DOOR_P
    if _fits(seg, DOUBLE_DOOR_M) and (double or wide):
        return DOUBLE_DOOR_M
    return SINGLE_DOOR_M


def _clearance(seg: Segment, offset: float, width: float, depth: float) -> list[Box2]:
    start, d, n = _axes(seg)
    p0, p1 = start + d * offset, start + d * (offset + width)
    boxes = []
    for side in (n, -n):
        pts = np.array([p0, p1, p0 + side * depth, p1 + side * depth])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        boxes.append(Box2(min_x=_r(lo[0]), min_z=_r(lo[1]), max_x=_r(hi[0]), max_z=_r(hi[1])))
    return boxes


def _make_door(
    index: int,
    seg: Segment,
    partner: Segment | None,
    width: float,
    offset: float,
    params: LayoutParams,
) -> tuple[Door, list[tuple[Segment, WallOpening]]]:
    height = min(DOOR_HEIGHT_M, params.wall_height_m - TOP_GAP_M)
    door_id = f"door-{index}"
    start, d, _ = _axes(seg)
    centre = start + d * (offset + width / 2)
    door = Door(
        id=door_id,
        kind="double" if width >= DOUBLE_DOOR_M else "single",
        room0=seg.room_id,
        room1=partner.room_id if partner else None,
        wall0=seg.id,
        wall1=partner.id if partner else None,
        width_m=width,
        height_m=_r(height),
        position=Vec3(x=_r(centre[0]), y=0.0, z=_r(centre[1])),
        hole_polygon=[
            Vec3(x=offset, y=0.0, z=0.0),
            Vec3(x=_r(offset + width), y=_r(height), z=0.0),
        ],
        clearance_boxes=_clearance(seg, offset, width, params.door_clearance_m),
    )
    holes = [
        (
            seg,
            WallOpening(
                id=door_id,
                kind="door",
                offset_m=offset,
                width_m=width,
                bottom_m=0.0,
                top_m=_r(height),
            ),
        )
    ]
    if partner is not None:
        back = _r(seg.length_m - offset - width)
        holes.append(
            (
                partner,
                WallOpening(
                    id=door_id,
                    kind="door",
                    offset_m=back,
                    width_m=width,
                    bottom_m=0.0,
                    top_m=_r(height),
                ),
            )
        )
    return door, holes


def _partners(segs: list[Segment]) -> dict[str, Segment]:
    """Each shared segment's twin on the neighbouring room (same ends, reversed)."""
    by_ends = {(s.room_id, s.start, s.end): s for s in segs}
    out = {}
    for s in segs:
        if s.neighbor is not None:
            twin = by_ends.get((s.neighbor, s.end, s.start))
            if twin is None:
                raise PlanError(f"wall {s.id} has no twin in {s.neighbor}")
            out[s.id] = twin
    return out


def _door_pairs(plan: FloorPlan, segs: list[Segment]) -> dict[tuple[str, str], Segment]:
    """For each pair of rooms that can take a door, the longest shared segment (seen from the
    lower-numbered room)."""
    order = {r.id: i for i, r in enumerate(plan.rooms)}
    best: dict[tuple[str, str], Segment] = {}
    for s in segs:
        if s.neighbor is None or order[s.room_id] > order[s.neighbor] or not _fits(s, 1.0):
            continue
        key = (s.room_id, s.neighbor)
        if key not in best or s.length_m > best[key].length_m:
            best[key] = s
    return best


def _tree_and_extras(
    plan: FloorPlan, pairs: dict[tuple[str, str], Segment], rng: np.random.Generator
) -> list[tuple[str, str]]:
    """Random Kruskal: the pairs of a spanning tree, then each other pair with EXTRA_DOOR_P."""
    parent = {r.id: r.id for r in plan.rooms}

    def root(x: str) -> str:
        while parent[x] != x:
            x = parent[x]
        return x

    keys = sorted(pairs)
    chosen = []
    for i in rng.permutation(len(keys)):
        a, b = keys[i]
        if root(a) != root(b):
            parent[root(a)] = root(b)
            chosen.append(keys[i])
        elif rng.random() < EXTRA_DOOR_P:
            chosen.append(keys[i])
    if len({root(r.id) for r in plan.rooms}) > 1:
        raise PlanError("the rooms' shared walls are too short to connect them all by doors")
    return sorted(chosen)


def door_pairs(plan: FloorPlan, segs: list[Segment]) -> list[tuple[str, str]]:
    """The pairs of rooms (lower-numbered first) whose shared wall takes a door."""
    return sorted(_door_pairs(plan, segs))


def _completed(plan: FloorPlan, pairs: dict[tuple[str, str], Segment],
               connections: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """The given pairs, then the first other pairs that join rooms still apart."""
    parent = {r.id: r.id for r in plan.rooms}

    def root(x: str) -> str:
        while parent[x] != x:
            x = parent[x]
        return x

    chosen = sorted(set(connections))
    for a, b in chosen:
        parent[root(a)] = root(b)
    for a, b in sorted(pairs):
        if root(a) != root(b):
            parent[root(a)] = root(b)
            chosen.append((a, b))
    if len({root(r.id) for r in plan.rooms}) > 1:
        raise PlanError("the rooms' shared walls are too short to connect them all by doors")
    return sorted(chosen)


def place_openings(
    plan: FloorPlan,
    segs: list[Segment],
    params: LayoutParams,
    rng: np.random.Generator,
    windows: WindowPlan | None = None,
    wide_interior: bool = False,
    wide_all: bool = False,
    connections: list[tuple[str, str]] | None = None,
    windows_per_room: dict[str, int] | None = None,
) -> Openings:
    """Doors (double width between rooms with `wide_interior`, everywhere with `wide_all`, where
    the wall takes one) and windows as `windows` plans them. `connections`: the pairs of rooms
    (keys of `door_pairs`) the layout planner joined, in place of the random tree; the rooms
    they leave apart are joined as the tree would. `windows_per_room`: the most windows the
    planner wants in a room (0: none); rooms it leaves out follow `windows`."""
    out = Openings()
    partners = _partners(segs)
    pairs = _door_pairs(plan, segs)
    chosen = _tree_and_extras(plan, pairs, rng) if connections is None else \
        _completed(plan, pairs, connections)
    for key in chosen:
        seg = pairs[key]
        width = _door_width(seg, rng, wide_interior or wide_all)
        _add_door(out, seg, partners[seg.id], width, _random_offset(seg, width, rng), params)
    _exterior_door(out, plan, segs, params, rng, wide_all)
    _windows(out, segs, params, rng, windows or WindowPlan(), windows_per_room or {})
    return out


def _add_door(
    out: Openings,
    seg: Segment,
    partner: Segment | None,
    width: float,
    offset: float,
    params: LayoutParams,
) -> None:
    door, holes = _make_door(len(out.doors), seg, partner, width, offset, params)
    out.doors.append(door)
    for s, hole in holes:
        out.add(s, hole)


def _exterior_door(
    out: Openings,
    plan: FloorPlan,
    segs: list[Segment],
    params: LayoutParams,
    rng: np.random.Generator,
    wide: bool = False,
) -> None:
    """One door to the outside, in the main room if it has an exterior wall long enough."""
    outside = [s for s in segs if s.neighbor is None and _fits(s, SINGLE_DOOR_M)]
    main = [s for s in outside if s.room_id == plan.rooms[0].id]
    pool = main or outside
    if not pool:
        raise PlanError("no exterior wall is long enough for an entrance door")
    seg = pool[int(rng.integers(len(pool)))]
    width = _door_width(seg, rng, wide)
    _add_door(out, seg, None, width, _random_offset(seg, width, rng), params)


def _on_grid(lo: float, hi: float, rng: np.random.Generator) -> float:
    """A value of [lo, hi] on the 5 cm grid."""
    steps = int(np.floor((hi - lo) / 0.05 + 1e-9))
    return _r(lo + 0.05 * int(rng.integers(0, steps + 1)))


def window_frame(plan: WindowPlan, params: LayoutParams,
                 rng: np.random.Generator) -> tuple[float, float]:
    """The house's window sill and top (all its windows share them), drawn from the plan's
    ranges, the top kept TOP_GAP_M under the wall top and MIN_WINDOW_M over the sill."""
    top = min(_on_grid(*plan.top, rng), params.wall_height_m - TOP_GAP_M)
    sill = min(_on_grid(*plan.sill, rng), top - MIN_WINDOW_M)
    return _r(max(sill, 0.0)), _r(top)


def _window_tries(plan: WindowPlan, seg: Segment, rng: np.random.Generator) -> int:
    if plan.count == "many":
        return max(1, int(seg.length_m // MANY_WINDOWS_EVERY_M))
    return int(rng.integers(0, 1 + int(seg.length_m // WINDOW_EVERY_M) + 1))


def _windows(
    out: Openings,
    segs: list[Segment],
    params: LayoutParams,
    rng: np.random.Generator,
    plan: WindowPlan,
    per_room: dict[str, int] | None = None,
) -> None:
    """Windows on the exterior walls: none, exactly one, at most one per room ("few"), the
    usual density, or one per MANY_WINDOWS_EVERY_M of wall ("many"); at most `per_room[r]`
    in room r."""
    per_room = per_room or {}
    if plan.count == "none":
        return
    sill, top = window_frame(plan, params, rng)
    outside = [s for s in segs if s.neighbor is None and _fits(s, max(MIN_WINDOW_M, plan.width[0]))]
    if plan.count == "one":
        outside = [outside[int(rng.integers(len(outside)))]] if outside else []
    lit: set[str] = set()
    placed: dict[str, int] = {}
    for seg in outside:
        tries = 1 if plan.count == "one" else _window_tries(plan, seg, rng)
        for _ in range(tries):
            if plan.count in ("one", "few") and seg.room_id in lit:
                break
            cap = per_room.get(seg.room_id)
            if cap is not None and placed.get(seg.room_id, 0) >= cap:
                break
            width, win_top = _window_size(plan, seg, sill, top, rng)
            offset = _random_offset(seg, width, rng)
            if out.is_free(seg, offset, width):
                _add_window(out, seg, width, offset, sill, win_top)
                lit.add(seg.room_id)
                placed[seg.room_id] = placed.get(seg.room_id, 0) + 1


def _window_size(plan: WindowPlan, seg: Segment, sill: float, top: float,
                 rng: np.random.Generator) -> tuple[float, float]:
    """A window's width (and top: a "square" window is as high as it is wide)."""
    hi = max(plan.width[0], min(plan.width[1], seg.length_m - 2 * MARGIN_M))
    width = max(MIN_WINDOW_M, _r(round(rng.uniform(plan.width[0], hi) / 0.05) * 0.05))
    if plan.proportion == "tall":
        width = max(MIN_WINDOW_M, min(width, _r(np.floor((top - sill) / TALL_RATIO / 0.05) * 0.05)))
    if plan.proportion == "square":
        top = min(top, _r(sill + width))
        width = min(width, _r(top - sill))
    return _r(width), _r(top)


def _add_window(
    out: Openings, seg: Segment, width: float, offset: float, sill: float, top: float
) -> None:
    window_id = f"window-{len(out.windows)}"
    start, d, _ = _axes(seg)
    centre = start + d * (offset + width / 2)
    out.windows.append(
        Window(
            id=window_id,
            room_id=seg.room_id,
            wall_id=seg.id,
            width_m=width,
            sill_m=_r(sill),
            top_m=_r(top),
            position=Vec3(x=_r(centre[0]), y=_r((sill + top) / 2), z=_r(centre[1])),
            hole_polygon=[
                Vec3(x=offset, y=_r(sill), z=0.0),
                Vec3(x=_r(offset + width), y=_r(top), z=0.0),
            ],
        )
    )
    out.add(
        seg,
        WallOpening(
            id=window_id,
            kind="window",
            offset_m=offset,
            width_m=width,
            bottom_m=_r(sill),
            top_m=_r(top),
        ),
    )
