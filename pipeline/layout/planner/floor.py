"""Step 1, the floor plan: the model's rooms as rectangles on the 0.25 m lattice, each checked
(type of the scene, on the lattice, sides within bounds, no overlap, joined to the others by a
wall long enough for a door); the rooms that pass make the plan, or the catalogue's plan stands
when none does."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, ValidationError
from shapely.geometry import box

from pipeline.config import LayoutParams
from pipeline.layout.floorplan import GRID_M, FloorPlan, PlanRoom, Rect, _clashes, rectangle
from pipeline.layout.planner.answers import one_line

MIN_SHARED_WALL_M = 1.5  # a door (1 m) and its frame need this much of a shared wall


class FloorRoom(BaseModel):
    model_config = ConfigDict(extra="ignore", str_strip_whitespace=True)
    type: str
    rect: tuple[float, float, float, float]


class FloorAnswer(BaseModel):
    model_config = ConfigDict(extra="ignore")
    rooms: list[object]


def check_floor_plan(raw: list[object], room_types: list[str], params: LayoutParams,
                     reject) -> FloorPlan | None:
    """The plan of the rooms that pass, None when none does; `reject(item, reason, detail)`
    records each room that does not."""
    kept: list[tuple[str, Rect]] = []
    for i, entry in enumerate(raw):
        tag = str(i)
        if len(kept) >= params.max_rooms:
            reject(tag, "too_many_rooms", f"room {i}: more than layout.max_rooms="
                   f"{params.max_rooms}")
            continue
        try:
            room = FloorRoom.model_validate(entry)
        except ValidationError as exc:
            reject(tag, "invalid_item", f"room {i}: {one_line(exc)}")
            continue
        rect = _rect(tag, i, room, room_types, params, reject)
        if rect is None:
            continue
        clash = next((j for j, (_, r) in enumerate(kept) if _clashes(r, rect)), None)
        if clash is not None:
            reject(tag, "overlap", f"room {i} ({room.type}) overlaps or nearly touches "
                   f"accepted room {clash}")
            continue
        kept.append((room.type.lower(), rect))
    kept = _joined(kept, reject)
    if not kept:
        return None
    x0 = min(r.x0 for _, r in kept)
    z0 = min(r.z0 for _, r in kept)
    rooms = []
    for i, (t, r) in enumerate(kept):
        shape = rectangle(r.x1 - r.x0, r.z1 - r.z0).shift(r.x0 - x0, r.z0 - z0)
        rooms.append(PlanRoom(f"room-{i}", t, shape))
    return FloorPlan(tuple(rooms))


def _rect(tag: str, i: int, room: FloorRoom, room_types: list[str], params: LayoutParams,
          reject) -> Rect | None:
    if room.type.lower() not in room_types:
        reject(tag, "unknown_room_type",
               f"room {i}: {room.type!r} is not one of {', '.join(room_types)}")
        return None
    units = [v / GRID_M for v in room.rect]
    if any(abs(u - round(u)) > 1e-6 for u in units):
        reject(tag, "off_lattice", f"room {i}: {list(room.rect)} is not on the {GRID_M} m "
               f"lattice")
        return None
    x0, z0, x1, z1 = (int(round(u)) for u in units)
    sides = ((x1 - x0) * GRID_M, (z1 - z0) * GRID_M)
    if not all(params.min_side_m <= s <= params.max_side_m for s in sides):
        reject(tag, "size_out_of_bounds", f"room {i}: sides {sides[0]:g} x {sides[1]:g} m "
               f"outside {params.min_side_m:g}-{params.max_side_m:g} m")
        return None
    return Rect(x0, z0, x1, z1)


def _joined(kept: list[tuple[str, Rect]], reject) -> list[tuple[str, Rect]]:
    """The rooms joined to the first through walls at least MIN_SHARED_WALL_M long."""
    if not kept:
        return kept
    boxes = [box(r.x0 * GRID_M, r.z0 * GRID_M, r.x1 * GRID_M, r.z1 * GRID_M) for _, r in kept]
    seen, todo = {0}, [0]
    while todo:
        a = todo.pop()
        for b in range(len(kept)):
            if b not in seen and boxes[a].boundary.intersection(boxes[b].boundary).length \
                    >= MIN_SHARED_WALL_M - 1e-9:
                seen.add(b)
                todo.append(b)
    for j in range(len(kept)):
        if j not in seen:
            reject(f"joined-{j}", "unconnected", f"accepted room {j} ({kept[j][0]}) shares no "
                   f"wall of {MIN_SHARED_WALL_M} m with the rooms joined to the first")
    return [k for j, k in enumerate(kept) if j in seen]

