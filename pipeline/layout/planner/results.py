"""The run's results: the picks the furnishing draws from, and the house with the model's
materials and the planner's record."""

from __future__ import annotations

from pipeline.layout.planner.objects import Draft
from pipeline.layout.planner.rules import shape_of
from pipeline.layout.planner.run import Run
from pipeline.layout.select import Pick
from pipeline.layout.walls import load_finishes
from schemas.catalogue import CatalogueObject, SizeRangeCm
from schemas.house import House, Room


def picks(run: Run, drafts: dict[str, list[Draft]]) -> dict[str, list[Pick]]:
    out = {}
    for rid, ds in drafts.items():
        out[rid] = [Pick(_entry(run, run.rooms[rid], d), d.count) for d in ds]
        run.source.objects_model.append(rid)
    run.source.objects_fallback.extend(r for r in run.rooms if r not in drafts)
    return out


def _entry(run: Run, room: Room, d: Draft) -> CatalogueObject:
    w, h, dd = d.size_cm
    placement = {"floor": d.where or "floor_wall", "wall": "wall"}.get(d.on, "on_surface")
    m = d.match
    return CatalogueObject(
        type=d.name,
        size_cm=SizeRangeCm(width=(w, w), height=(h, h), depth=(dd, dd)),
        placement=placement,  # type: ignore[arg-type]
        shape=m.shape if m is not None else shape_of(d.name, run.b),  # type: ignore[arg-type]
        quantity=(d.count, d.count),
        holds=sorted(d.holds),
        relation=d.relation,
        rooms=[room.room_type],
        colors=list(m.colors) if m is not None else [],
        materials=list(m.materials) if m is not None else [],
    )


def finish(run: Run) -> House:
    rooms, walls = [], []
    for room in run.house.rooms:
        floor, wall = run.finishes.get(room.id, (None, None))
        update: dict = {}
        if floor is not None:
            update["floor_material"] = floor
            update["floor_rgb"] = _rgb(run.modifiers.rgb_of(floor))
        if wall is not None:
            update["wall_material"] = f"{_wall_colour(room.wall_material)} {wall}".strip()
        (run.source.materials_model if update else run.source.materials_fallback).append(
          room.id)
        rooms.append(room.model_copy(update=update))
    by_id = {r.id: r for r in rooms}
    for w in run.house.walls:
        walls.append(w.model_copy(update={"material": by_id[w.room_id].wall_material}))
    run.source.rejected = len(run.rejections)
    return run.house.model_copy(update={"rooms": rooms, "walls": walls,
                                        "planner": run.source})


def _wall_colour(material: str) -> str:
    """The colour in front of the catalogue's wall material ("cream painted plaster")."""
    finish = load_finishes().wall_finish
    return material[: -len(finish)].strip() if material.endswith(finish) else ""


def _rgb(rgb: tuple[float, float, float]) -> tuple[float, float, float]:
    return (round(float(rgb[0]), 4), round(float(rgb[1]), 4), round(float(rgb[2]), 4))
