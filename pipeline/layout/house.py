"""One house from one description: knobs, floor plan, doors and windows, walls, furniture, then
validity checks; a failed attempt is retried with a new sub-seed, and a house that never passes is
rejected with its reason."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Point as ShapelyPoint
from shapely.ops import unary_union

from pipeline.config import LayoutParams
from pipeline.geometry import object_footprint, room_polygon
from pipeline.grid import compute_grid, grid_rejection
from pipeline.layout.body import Body
from pipeline.layout.effects import make_lighting
from pipeline.layout.floorplan import (
    FloorPlan,
    PlanError,
    Segment,
    make_floor_plan,
    segments,
)
from pipeline.layout.furnish import furnish
from pipeline.layout.knobs import LayoutKnobs, map_attributes
from pipeline.layout.matching import Matcher, with_opening_models
from pipeline.layout.openings import place_openings
from pipeline.layout.planner.plan import Planner
from pipeline.layout.realised import realised_attributes
from pipeline.layout.walls import make_rooms, make_walls
from pipeline.seeding import item_rng, item_seed
from schemas.description import Description
from schemas.house import Door, House, Room
from schemas.rejection import Rejection

STAGE = "layout"
# the door's approach point, where the agent stands to go through: this far past the agent's
# clearance from the wall (layout/place/base.py APPROACH_GAP_M keeps more free in front of a door)
DOOR_STANDING_GAP_M = 0.05


def verify_grid(house: House, body: Body) -> None:
    """The grid stage's own rule (pipeline/grid.py grid_rejection), applied while the house can
    still be redone: every room keeps at least `body.min_room_cells` cells in the one reachable
    component of the house."""
    _, stats = compute_grid(house, body.cell_size_m, body.agent_radius_m, body.agent_height_m,
                            body.step_over_m)
    unusable = grid_rejection(stats, body.min_room_cells)
    if unusable is not None:
        raise HouseInvalid(unusable.reason, unusable.detail)


def house_id_for(index: int) -> str:
    return f"house-{index:06d}"


@dataclass(frozen=True)
class Invalid:
    reason: str  # a stable code
    detail: str


class HouseInvalid(Exception):
    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.invalid = Invalid(reason, detail)


def build_shell(
    description: Description,
    house_id: str,
    split: str,
    knobs: LayoutKnobs,
    catalogue,
    params: LayoutParams,
    rng: np.random.Generator,
    plan: FloorPlan | None = None,
    connect: Callable[[FloorPlan, list[Segment]], list[tuple[str, str]] | None] | None = None,
    light: Callable[[FloorPlan, list[Segment]], dict[str, int]] | None = None,
) -> House:
    """Rooms, walls, doors and windows, no objects yet; `plan`: the planner's floor plan in
    place of the catalogue's; `connect`: the planner's choice of the rooms doors join; `light`:
its most windows per room."""
    scene = catalogue.scene(description.scene_type)
    try:
        plan = plan or make_floor_plan(knobs, list(scene.rooms), params, rng)
        segs = segments(plan)
        features = knobs.effects.plan
        openings = place_openings(plan, segs, params, rng, knobs.effects.windows,
                                  wide_interior="open_plan" in features,
                                  wide_all="wide_doors" in features,
                                  connections=connect(plan, segs) if connect else None,
                                  windows_per_room=light(plan, segs) if light else None)
    except PlanError as exc:
        raise HouseInvalid("floor_plan", str(exc)) from None
    rooms = make_rooms(plan, knobs, catalogue.modifiers, rng)
    lighting = make_lighting(knobs.effects, float(rng.uniform(0.0, 360.0)))
    return House(
        house_id=house_id,
        description_id=description.description_id,
        scene_type=description.scene_type,
        category=catalogue.category_of(description.scene_type),
        split=split,
        description=description.text,
        attributes=description.attributes,
        unmatched_attributes=knobs.unmatched,
        style=knobs.style,
        lighting=lighting,
        rooms=rooms,
        walls=make_walls(segs, rooms, openings, params),
        doors=openings.doors,
        windows=openings.windows,
        objects=[],
    )


def build_house(
    description: Description,
    split: str,
    params: LayoutParams,
    run_seed: int,
    catalogue,
    *,
    house_id: str,
    body: Body,
    grid_check: bool = False,
    matcher: Matcher | None = None,
    planner: Planner | None = None,
) -> tuple[House | None, list[Rejection]]:
    """The house, furnished for the agent `body` (and, with `grid_check`, passing the grid
    stage's rule), with the objects furnish could not place as rejections; or None and the
    house's own rejection after `max_house_attempts` failed attempts."""
    if description.scene_type not in catalogue.scene_types():
        return None, [
            _reject(
                house_id,
                description,
                "unknown_scene_type",
                f"scene type {description.scene_type!r} is not in the catalogue",
            )
        ]
    knobs = map_attributes(description.attributes, description.scene_type, catalogue)
    failures: list[Invalid] = []
    for attempt in range(params.max_house_attempts):
        rng = item_rng(run_seed, STAGE, house_id, attempt)
        try:
            plan, rejected = None, []
            if planner is not None and _model_may_plan_floor(knobs, attempt, params):
                plan, rejected = planner.floor_plan(
                    house_id, description.scene_type, description.text,
                    catalogue.scene(description.scene_type), attempt)
            doors: list[tuple[str, str]] = []  # the pairs of rooms the planner's doors join
            windows: dict[str, int] = {}  # the planner's most windows per room
            connect = light = None
            if planner is not None:
                connect = _door_chooser(planner, house_id, description, attempt, rejected, doors)
                if not knobs.effects.windows.set_by:  # the description says nothing on windows
                    light = _window_chooser(planner, house_id, description, attempt, rejected,
                                            windows)
            house = build_shell(description, house_id, split, knobs, catalogue, params, rng,
                                plan, connect, light)
            planned = None
            if planner is not None:  # layout.planner: llm
                outcome = planner.plan(house, catalogue.scene(description.scene_type),
                                       catalogue.modifiers, attempt, knobs.floor is not None,
                                       knobs.wall_finish is not None, plan is not None, doors,
                                       windows)
                rejected = rejected + outcome.rejections
                source = outcome.house.planner.model_copy(update={"rejected": len(rejected)})
                house = outcome.house.model_copy(update={"planner": source})
                planned = outcome.picks
            objects, unplaced = furnish(house, knobs, catalogue, rng, params, body, matcher,
                                        planned, item_seed(run_seed, STAGE, "look", house_id))
            rejected = rejected + unplaced
            house = house.model_copy(update={"objects": objects})
            if matcher is not None and matcher.openings:
                house = with_opening_models(house, matcher.library, matcher.max_stretch, body)
            house = house.model_copy(
                update={"realised_attributes": realised_attributes(house, knobs, params)})
            check_house(house, params, body)
            if grid_check:
                verify_grid(house, body)
        except HouseInvalid as exc:
            failures.append(exc.invalid)
            continue
        return house, rejected
    detail = "; ".join(f"attempt {i}: {f.reason}: {f.detail}" for i, f in enumerate(failures))
    return None, [_reject(house_id, description, failures[-1].reason, detail)]


def _door_chooser(planner: Planner, house_id: str, description: Description, attempt: int,
                  rejected: list[Rejection], doors: list[tuple[str, str]],
                  ) -> Callable[[FloorPlan, list[Segment]], list[tuple[str, str]] | None]:
    """build_shell's `connect`: asks the planner, keeps its rejections and chosen pairs."""
    def connect(plan: FloorPlan, segs: list[Segment]) -> list[tuple[str, str]] | None:
        found, why = planner.doors(house_id, description, plan, segs, attempt)
        rejected.extend(why)
        doors.extend(found or [])
        return found
    return connect


def _window_chooser(planner: Planner, house_id: str, description: Description, attempt: int,
                    rejected: list[Rejection], windows: dict[str, int],
                    ) -> Callable[[FloorPlan, list[Segment]], dict[str, int]]:
    """build_shell's `light`: asks the planner, keeps its rejections and counts."""
    def light(plan: FloorPlan, segs: list[Segment]) -> dict[str, int]:
        found, why = planner.windows(house_id, description, plan, segs, attempt)
        rejected.extend(why)
        windows.update(found)
        return found
    return light


def _model_may_plan_floor(knobs: LayoutKnobs, attempt: int, params: LayoutParams) -> bool:
    """The model plans the floor unless the description fixes the plan (a room count, an L,
    a storage room: the catalogue's plan realises those), and not on the last of several
    attempts, which falls back to the catalogue's plan."""
    fixed = knobs.n_rooms is not None or {"l_shape", "storage_room"} & set(knobs.effects.plan)
    return not fixed and (attempt < params.max_house_attempts - 1
                          or params.max_house_attempts == 1)


def _reject(house_id: str, description: Description, reason: str, detail: str) -> Rejection:
    return Rejection(
        stage=STAGE,
        item_id=house_id,
        house_id=house_id,
        reason=reason,
        detail=detail,
        related_id=description.description_id,
    )


# --- validity --------------------------------------------------------------------------------


def check_house(house: House, params: LayoutParams, body: Body) -> None:
    """Raise HouseInvalid unless the rooms are connected through doors, a door leads outside,
    and every room keeps free floor (for the agent `body`) joining all its doors."""
    if not any(d.room1 is None for d in house.doors):
        raise HouseInvalid("no_exterior_door", "no door leads outside")
    unreached = sorted(set(r.id for r in house.rooms) - connected_rooms(house))
    if unreached:
        raise HouseInvalid("rooms_disconnected", f"no door path to {', '.join(unreached)}")
    blockers = [o for o in house.objects
                if o.position.y - o.size.y / 2 < body.agent_height_m]
    obstacles = unary_union([object_footprint(o).buffer(body.agent_radius_m, 4)
                             for o in blockers])
    for room in house.rooms:
        _check_room(room, house.doors, obstacles, params, body)


def connected_rooms(house: House) -> set[str]:
    """Rooms reachable through doors from the first room."""
    if not house.rooms:
        return set()
    links: dict[str, set[str]] = {r.id: set() for r in house.rooms}
    for d in house.doors:
        if d.room1 is not None:
            links[d.room0].add(d.room1)
            links[d.room1].add(d.room0)
    seen = {house.rooms[0].id}
    queue = deque(seen)
    while queue:
        for nxt in links[queue.popleft()] - seen:
            seen.add(nxt)
            queue.append(nxt)
    return seen


def free_floor(room: Room, obstacles, params: LayoutParams, body: Body):
    """Where the agent's centre may stand in the room: the floor shrunk by the walls' half
    thickness and the agent's radius, minus the obstacles grown by the radius."""
    polygon = room_polygon(room)
    inset = params.wall_thickness_m / 2 + body.agent_radius_m - 1e-6
    return polygon.buffer(-inset, join_style="mitre").difference(obstacles)


def approach_point(door: Door, room: Room, params: LayoutParams, body: Body) -> ShapelyPoint:
    """A point just inside `room` in front of the door, where the agent stands to go through."""
    polygon = room_polygon(room)
    depth = params.wall_thickness_m / 2 + body.agent_radius_m + DOOR_STANDING_GAP_M
    x, z = door.position.x, door.position.z
    for dx, dz in ((0, 1), (0, -1), (1, 0), (-1, 0)):
        p = ShapelyPoint(x + dx * depth, z + dz * depth)
        if polygon.contains(p):
            return p
    raise HouseInvalid("door_misplaced", f"{door.id} is not on a wall of {room.id}")


def _check_room(room: Room, doors: list[Door], obstacles, params: LayoutParams,
                body: Body) -> None:
    free = free_floor(room, obstacles, params, body)
    parts = list(getattr(free, "geoms", [free]))
    mine = [d for d in doors if room.id in (d.room0, d.room1)]
    if not mine:
        raise HouseInvalid("room_without_door", f"{room.id} has no door")
    homes = set()
    for door in mine:
        p = approach_point(door, room, params, body)
        home = [i for i, part in enumerate(parts) if part.intersects(p)]
        if not home:
            raise HouseInvalid("door_blocked", f"{door.id} is blocked inside {room.id}")
        homes.add(home[0])
    if len(homes) > 1:
        raise HouseInvalid("room_split", f"objects cut {room.id} between its doors")
    cells = grid_cells_in(parts[homes.pop()], body.cell_size_m)
    if cells < body.min_room_cells:
        raise HouseInvalid("room_blocked", f"{room.id} has {cells} free cells near its doors")


def grid_cells_in(area, cell_m: float) -> int:
    """How many grid points (multiples of `cell_m`) lie in the area, boundary included."""
    if area.is_empty:
        return 0
    x0, z0, x1, z1 = area.bounds
    xs = np.arange(np.ceil(x0 / cell_m - 1e-9), np.floor(x1 / cell_m + 1e-9) + 1) * cell_m
    zs = np.arange(np.ceil(z0 / cell_m - 1e-9), np.floor(z1 / cell_m + 1e-9) + 1) * cell_m
    if len(xs) == 0 or len(zs) == 0:
        return 0
    gx, gz = np.meshgrid(xs, zs)
    return int(shapely.intersects_xy(area, gx.ravel(), gz.ravel()).sum())
