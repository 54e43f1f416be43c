"""Step 5: each room's objects (names, sizes in cm, counts, what stands on what), checked
against the bounds and the catalogue."""

from __future__ import annotations

from dataclasses import dataclass, field

from pydantic import ValidationError

from pipeline.geometry import room_polygon
from pipeline.layout.planner.answers import ObjectsAnswer, PlannedObject, RoomObjects, one_line
from pipeline.layout.planner.rules import catalogue_entry
from pipeline.layout.planner.run import Run
from schemas.catalogue import CatalogueObject, Relation
from schemas.house import Room


@dataclass
class Draft:
    """One model-named object of a room, checked, before its constraint."""

    name: str
    size_cm: tuple[float, float, float]
    count: int
    on: str  # "floor", "wall" or the name of the floor object it stands on
    match: CatalogueObject | None
    where: str | None = None  # the solver's placement, from the constraint
    relation: Relation | None = None
    holds: list[str] = field(default_factory=list)


def objects(run: Run) -> dict[str, list[Draft]]:
    raw = run.entries("objects", run.fill("objects", rooms=run.room_lines(True)),
                       ObjectsAnswer, "rooms")
    seen: set[str] = set()
    drafts: dict[str, list[Draft]] = {}
    for i, entry in enumerate(raw or []):
        item = run.room_of("objects", i, entry, RoomObjects, seen)
        if isinstance(item, RoomObjects):
            kept = _room_objects(run, item)
            if kept:
                drafts[item.room] = kept
            else:
                run.reject("objects", item.room, "room_empty",
                           f"no object of {item.room} passed; the catalogue furnishes it",
                           item.room)
    if raw is not None:
        run.missing("objects", seen)
    return drafts


def _room_objects(run: Run, item: RoomObjects) -> list[Draft]:
    room = run.rooms[item.room]
    span_cm = _span_cm(room)
    drafts: dict[str, Draft] = {}
    for j, raw in enumerate(item.objects):
        tag = f"{room.id}/{j}"
        if j >= run.b.max_objects_per_room:
            run.reject("objects", tag, "too_many_objects",
                       f"{room.id} lists more than {run.b.max_objects_per_room}", room.id)
            continue
        try:
            obj = PlannedObject.model_validate(raw)
        except ValidationError as exc:
            run.reject("objects", tag, "invalid_object", one_line(exc), room.id)
            continue
        draft = _draft(run, tag, room, obj, span_cm, drafts)
        if draft is not None:
            drafts[draft.name] = draft
    return _supported(run, room, list(drafts.values()))


def _draft(run: Run, tag: str, room: Room, obj: PlannedObject, span_cm: float,
           have: dict[str, Draft]) -> Draft | None:
    name = " ".join(obj.name.lower().split())
    if len(name) > run.b.max_name_chars:
        run.reject("objects", tag, "name_too_long", f"{name[:60]!r}...", room.id)
        return None
    if name in have:
        run.reject("objects", tag, "duplicate_object", f"{name!r} twice in {room.id}",
                   room.id)
        return None
    on = _support(obj.on)
    if on is None:
        run.reject("objects", tag, "unknown_support",
                   f"{name!r} on {obj.on!r}: need floor, wall or 'on top of <object>'",
                   room.id)
        return None
    match = catalogue_entry(name, run.scene)
    size = _size(run, tag, room, name, obj.size_cm, match, span_cm)
    if size is None:
        return None
    count = obj.count
    if count > run.b.max_count:
        run.reject("objects", tag, "count_over_bound",
                   f"{name!r} x{count}: repaired to {run.b.max_count}", room.id)
        count = run.b.max_count
    return Draft(name, size, count, on, match)


def _size(run: Run, tag: str, room: Room, name: str, size: tuple[float, float, float],
          match: CatalogueObject | None, span_cm: float) -> tuple[float, float, float] | None:
    w, h, d = size
    lo, hi = run.b.min_side_cm, min(run.b.max_side_cm, span_cm)
    why = None
    if not all(lo <= s <= hi for s in (w, d)) or not lo <= h <= run.b.max_side_cm:
        why = f"{w:g} x {h:g} x {d:g} cm is outside {lo:g}-{hi:g} cm"
    elif match is not None and not _near_range(size, match, run.b.catalogue_factor):
        why = (f"{w:g} x {h:g} x {d:g} cm is not within {run.b.catalogue_factor:g}x of "
               f"a {match.type}'s size")
    if why is None:
        return (float(w), float(h), float(d))
    if match is None:
        run.reject("objects", tag, "size_out_of_bounds", f"{name!r}: {why}", room.id)
        return None
    s = match.size_cm
    mid = tuple(round((a + b) / 2, 1) for a, b in (s.width, s.height, s.depth))
    run.reject("objects", tag, "size_out_of_bounds",
               f"{name!r}: {why}; repaired to the catalogue's {match.type} size", room.id)
    return mid  # type: ignore[return-value]


def _supported(run: Run, room: Room, drafts: list[Draft]) -> list[Draft]:
    """Objects on top of another need that one on the floor of the room (one level)."""
    floor = {d.name: d for d in drafts if d.on == "floor"}
    kept = []
    for d in drafts:
        if d.on in ("floor", "wall"):
            kept.append(d)
        elif d.on in floor:
            floor[d.on].holds.append(d.name)
            kept.append(d)
        else:
            run.reject("objects", f"{room.id}/{d.name}", "unknown_support",
                       f"{d.name!r} on {d.on!r}: no such floor object in {room.id}",
                       room.id)
    return kept


def _support(on: str) -> str | None:
    text = " ".join(on.lower().split())
    if text in ("floor", "wall"):
        return text
    for prefix in ("on top of ", "on "):
        if text.startswith(prefix) and len(text) > len(prefix):
            rest = text[len(prefix):]
            return rest[4:] if rest.startswith("the ") else rest
    return None


def _near_range(size: tuple[float, float, float], entry: CatalogueObject, k: float) -> bool:
    s = entry.size_cm
    return all(lo / k <= v <= hi * k
               for v, (lo, hi) in zip(size, (s.width, s.height, s.depth), strict=True))


def _span_cm(room: Room) -> float:
    x0, z0, x1, z1 = room_polygon(room).bounds
    return max(x1 - x0, z1 - z0) * 100
