"""Step 2: each room's floor and wall materials, checked against the finishes."""

from __future__ import annotations

from pipeline.layout.planner.answers import MaterialsAnswer, RoomMaterials
from pipeline.layout.planner.run import Run
from pipeline.layout.walls import load_finishes


def materials(run: Run, keep_floor: bool, keep_walls: bool) -> None:
    fin = load_finishes()
    text = run.fill("materials", rooms=run.room_lines(False),
                    floor_materials=", ".join(sorted(fin.floor_materials)),
                    wall_materials=", ".join(run.b.wall_materials))
    raw = run.entries("materials", text, MaterialsAnswer, "rooms")
    seen: set[str] = set()
    for i, entry in enumerate(raw or []):
        item = run.room_of("materials", i, entry, RoomMaterials, seen)
        if not isinstance(item, RoomMaterials):
            continue
        floor = _finish(run, item.room, "floor", item.floor.lower(),
                        fin.floor_materials, keep_floor)
        wall = _finish(run, item.room, "wall", item.wall.lower(),
                       frozenset(run.b.wall_materials), keep_walls)
        run.finishes[item.room] = (floor, wall)
    if raw is not None:
        run.missing("materials", seen)


def _finish(run: Run, room: str, part: str, value: str, allowed: frozenset[str],
            keep: bool) -> str | None:
    if keep:
        run.reject("materials", f"{room}/{part}", "contradicts_description",
                   f"{part} {value!r} for {room}: the description names the {part}", room)
        return None
    if value not in allowed:
        run.reject("materials", f"{room}/{part}", "unknown_material",
                   f"{part} {value!r} for {room} is not one of the allowed materials", room)
        return None
    return value
