"""Step 6: the placement constraints of the floor objects (where, and the relation to
another), the catalogue's where the model gives none."""

from __future__ import annotations

from pydantic import ValidationError

from pipeline.layout.planner.answers import Constraint, ConstraintsAnswer, one_line
from pipeline.layout.planner.objects import Draft
from pipeline.layout.planner.run import Run
from schemas.catalogue import Relation


def constraints(run: Run, drafts: dict[str, list[Draft]]) -> None:
    lines = [f"- {rid} ({run.rooms[rid].room_type}): "
             + ", ".join(d.name for d in ds if d.on == "floor")
             for rid, ds in drafts.items()]
    text = run.fill("constraints", objects="\n".join(lines),
                    relations=", ".join(run.b.relations))
    raw = run.entries("constraints", text, ConstraintsAnswer, "constraints")
    by_name = {(rid, d.name): d for rid, ds in drafts.items() for d in ds if d.on == "floor"}
    for i, entry in enumerate(raw or []):
        _constraint(run, i, entry, by_name)
    for (rid, name), d in sorted(by_name.items()):
        key = f"{rid}/{name}"
        if d.where is None:
            d.where = d.match.placement if d.match is not None and \
                d.match.placement.startswith("floor") else "floor_wall"
            if d.relation is None and d.match is not None and d.match.relation is not None \
                    and (rid, d.match.relation.of) in by_name:
                d.relation = d.match.relation
            run.source.constraints_fallback.append(key)
        else:
            run.source.constraints_model.append(key)


def _constraint(run: Run, i: int, raw: object, by_name: dict[tuple[str, str], Draft]) -> None:
    try:
        c = Constraint.model_validate(raw)
    except ValidationError as exc:
        run.reject("constraints", str(i), "invalid_item", one_line(exc))
        return
    name = " ".join(c.object.lower().split())
    draft = by_name.get((c.room, name))
    if draft is None:
        run.reject("constraints", str(i), "unknown_object",
                   f"{name!r} is no floor object of {c.room!r}", c.room)
        return
    where = run.b.where.get(c.where.lower())
    if where is None:
        run.reject("constraints", str(i), "unknown_constraint",
                   f"{name!r}: where {c.where!r} is not one of {', '.join(run.b.where)}",
                   c.room)
        return
    if c.relation:
        kind = run.b.relations.get(c.relation.lower())
        other = " ".join((c.of or "").lower().split())
        if kind is None:
            run.reject("constraints", str(i), "unknown_constraint",
                       f"{name!r}: relation {c.relation!r} is not one of "
                       f"{', '.join(run.b.relations)}", c.room)
            return
        if other == name or (c.room, other) not in by_name:
            run.reject("constraints", str(i), "unknown_object",
                       f"{name!r} {c.relation} {other!r}: no such other floor object in "
                       f"{c.room}", c.room)
            return
        draft.relation = Relation(kind=kind, of=other)  # type: ignore[arg-type]
    draft.where = where
