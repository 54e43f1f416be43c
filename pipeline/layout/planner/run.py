"""One house's planning run: the answers so far, the planner's record and the rejections,
with what every step shares (filling a template, asking, checking a room's item)."""

from __future__ import annotations

from string import Template
from typing import Protocol

from pydantic import BaseModel, ValidationError

from pipeline.geometry import room_polygon
from pipeline.layout.planner.answers import AnswerError, one_line
from pipeline.layout.planner.rules import Bounds
from pipeline.llm.base import LLMBackend
from schemas.catalogue import SceneCatalogue
from schemas.house import House, PlannerSource
from schemas.rejection import Rejection


class Planner(Protocol):
    """What a run uses of its Planner (pipeline/layout/planner/plan.py), named here so the
    steps do not import the module that imports them."""

    bounds: Bounds
    backend: LLMBackend
    templates: dict[str, Template]

    def ask(self, house_id: str, step: str, attempt: int, text: str,
            model: type[BaseModel]) -> BaseModel: ...


STAGE = "layout"


class Run:
    """One house's planning: the answers so far, the record, the rejections."""

    def __init__(self, planner: Planner, house: House, scene: SceneCatalogue, modifiers,
                 attempt: int) -> None:
        self.p, self.house, self.scene, self.modifiers = planner, house, scene, modifiers
        self.attempt = attempt
        self.b = planner.bounds
        self.rooms = {r.id: r for r in house.rooms}
        self.rejections: list[Rejection] = []
        self.source = PlannerSource(model=planner.backend.model)
        self.finishes: dict[str, tuple[str | None, str | None]] = {}

    def reject(self, step: str, item: str, reason: str, detail: str, room: str | None = None,
               ) -> None:
        self.rejections.append(rejection(self.house.house_id, step, item, reason, detail, room))

    def fill(self, template: str, **extra: str) -> str:
        return self.p.templates[template].substitute(
            scene_type=self.house.scene_type, description=self.house.description, **extra)

    def entries(self, step: str, text: str, model: type[BaseModel], key: str) -> list | None:
        try:
            answer = self.p.ask(self.house.house_id, step, self.attempt, text, model)
        except AnswerError as exc:
            self.reject(step, "answer", "unusable_answer",
                        f"{exc}; the catalogue plans the whole step")
            return None
        return list(getattr(answer, key))

    def room_of(self, step: str, i: int, raw: object, model: type[BaseModel],
                 seen: set[str]) -> BaseModel | None:
        try:
            item = model.model_validate(raw)
        except ValidationError as exc:
            self.reject(step, str(i), "invalid_item", f"item {i}: {one_line(exc)}")
            return None
        room = item.room
        if room not in self.rooms:
            self.reject(step, str(i), "unknown_room",
                        f"room {room!r} is not in the house ({', '.join(self.rooms)})")
            return None
        if room in seen:
            self.reject(step, str(i), "duplicate_room", f"room {room} answered twice", room)
            return None
        seen.add(room)
        return item

    def missing(self, step: str, seen: set[str]) -> None:
        for rid in self.rooms:
            if rid not in seen:
                self.reject(step, rid, "room_missing",
                            f"the answer has no {rid}; the catalogue's choice stands", rid)

    def room_lines(self, sizes: bool) -> str:
        lines = []
        for r in self.house.rooms:
            x0, z0, x1, z1 = room_polygon(r).bounds
            area = room_polygon(r).area
            extent = f"{round((x1 - x0) * 100)} x {round((z1 - z0) * 100)} cm" if sizes \
                else f"{area:.1f} m2"
            lines.append(f"- {r.id}: {r.room_type}, {extent}")
        return "\n".join(lines)


def rejection(house_id: str, step: str, item: str, reason: str, detail: str,
               room: str | None) -> Rejection:
    return Rejection(stage=STAGE, item_id=f"{house_id}/planner/{step}/{item}",
                     house_id=house_id, reason=f"planner_{reason}", detail=f"{step}: {detail}",
                     related_id=room)
