"""The planner's steps over a house shell (rooms, walls, openings from the catalogue's floor
plan): materials, object selection, constraints. Each step is one chat request; each answer is
checked item by item, and every item it gets wrong becomes a Rejection with its reason while
the catalogue's choice stands in for it."""

from __future__ import annotations

from dataclasses import dataclass, field
from string import Template

from pydantic import BaseModel, ValidationError

from pipeline.config import LayoutParams
from pipeline.geometry import room_polygon
from pipeline.layout.floorplan import FloorPlan, Segment
from pipeline.layout.openings import door_pairs
from pipeline.layout.planner.answers import (
    AnswerError,
    Constraint,
    ConstraintsAnswer,
    DoorPair,
    DoorsAnswer,
    MaterialsAnswer,
    ObjectsAnswer,
    PlannedObject,
    RoomMaterials,
    RoomObjects,
    RoomWindows,
    WindowsAnswer,
    one_line,
    parse_answer,
)
from pipeline.layout.planner.floor import FloorAnswer, check_floor_plan
from pipeline.layout.planner.rules import (
    PLANNER_DIR,
    Bounds,
    catalogue_entry,
    load_bounds,
    shape_of,
)
from pipeline.layout.select import Pick
from pipeline.layout.walls import load_finishes
from pipeline.llm.base import GenerationRequest, LLMBackend, LLMServiceError
from pipeline.seeding import item_seed
from schemas.catalogue import CatalogueObject, Relation, SceneCatalogue, SizeRangeCm
from schemas.house import House, PlannerSource, Room
from schemas.rejection import Rejection

STAGE = "layout"
SYSTEM = "You plan houses step by step for a 3D scene generator. Answer with JSON only."
RECOVERABLE = ("timeout", "HTTP 5", "malformed")  # service errors that fall back, not stop


class PlannerStopped(RuntimeError):
    """The server kept failing: the run stops with this one line."""


@dataclass
class _Draft:
    """One model-named object of a room, checked, before its constraint."""

    name: str
    size_cm: tuple[float, float, float]
    count: int
    on: str  # "floor", "wall" or the name of the floor object it stands on
    match: CatalogueObject | None
    where: str | None = None  # the solver's placement, from the constraint
    relation: Relation | None = None
    holds: list[str] = field(default_factory=list)


@dataclass
class PlanOutcome:
    house: House  # the shell with the model's materials and the planner's record
    picks: dict[str, list[Pick]]  # room id -> the model's objects (rooms it planned)
    rejections: list[Rejection]


class Planner:
    """One per process: the backend, the bounds, and the count of failed answers in a row."""

    def __init__(self, backend: LLMBackend, params: LayoutParams, run_seed: int) -> None:
        self.backend = backend
        self.params = params
        self.run_seed = run_seed
        self.bounds: Bounds = load_bounds()
        self.templates = {s: Template((PLANNER_DIR / f"{s}.txt").read_text())
                          for s in ("floor_plan", "doors", "windows", "materials", "objects",
                                    "constraints")}
        self._failed_in_row = 0

    def floor_plan(self, house_id: str, scene_type: str, description: str,
                   scene: SceneCatalogue, attempt: int) -> tuple[FloorPlan | None,
                                                                 list[Rejection]]:
        """Step 1: the model's plan of the rooms that pass, or None (the catalogue plans)."""
        rejections: list[Rejection] = []

        def reject(item: str, reason: str, detail: str) -> None:
            rejections.append(_rejection(house_id, "floor_plan", item, reason, detail, None))

        lay = self.params
        text = self.templates["floor_plan"].substitute(
            scene_type=scene_type, description=description, max_rooms=lay.max_rooms,
            room_types=", ".join(scene.rooms), min_side=f"{lay.min_side_m:g}",
            max_side=f"{lay.max_side_m:g}")
        try:
            answer = self.ask(house_id, "floor_plan", attempt, text, FloorAnswer)
        except AnswerError as exc:
            reject("answer", "unusable_answer", f"{exc}; the catalogue plans the floor")
            return None, rejections
        plan = check_floor_plan(list(answer.rooms), list(scene.rooms), lay, reject)
        if plan is None:
            reject("answer", "plan_empty", "no room passed; the catalogue plans the floor")
        return plan, rejections

    def doors(self, house_id: str, description, plan: FloorPlan, segs: list[Segment],
              attempt: int) -> tuple[list[tuple[str, str]] | None, list[Rejection]]:
        """Step 3: the pairs of rooms the model joins by doors (each a pair whose wall takes
        one), or None when none passes (the catalogue's random tree)."""
        rejections: list[Rejection] = []

        def reject(item: str, reason: str, detail: str) -> None:
            rejections.append(_rejection(house_id, "doors", item, reason, detail, None))

        if len(plan.rooms) < 2:
            return None, rejections  # nothing to ask: only the entrance
        allowed = door_pairs(plan, segs)
        text = self.templates["doors"].substitute(
            scene_type=description.scene_type, description=description.text,
            rooms="\n".join(f"- {r.id}: {r.room_type}" for r in plan.rooms),
            pairs="\n".join(f"- {a} and {b}" for a, b in allowed))
        try:
            answer = self.ask(house_id, "doors", attempt, text, DoorsAnswer)
        except AnswerError as exc:
            reject("answer", "unusable_answer", f"{exc}; the catalogue places the doors")
            return None, rejections
        order = {r.id: i for i, r in enumerate(plan.rooms)}
        found: list[tuple[str, str]] = []
        for i, raw in enumerate(answer.doors):
            try:
                a, b = DoorPair.model_validate(raw).between
            except ValidationError as exc:
                reject(str(i), "invalid_item", one_line(exc))
                continue
            if a not in order or b not in order:
                reject(str(i), "unknown_room", f"{a!r}-{b!r}: not rooms of the plan")
                continue
            key = (a, b) if order[a] < order[b] else (b, a)
            if key not in allowed:
                reject(str(i), "no_shared_wall", f"{a}-{b} share no wall that takes a door")
            elif key not in found:
                found.append(key)
        return (found or None), rejections

    def windows(self, house_id: str, description, plan: FloorPlan, segs: list[Segment],
                attempt: int) -> tuple[dict[str, int], list[Rejection]]:
        """Step 4: the most windows the model wants per room with outside walls (rooms it
        leaves out, or gets wrong, keep the catalogue's rules)."""
        rejections: list[Rejection] = []

        def reject(item: str, reason: str, detail: str, room: str | None = None) -> None:
            rejections.append(_rejection(house_id, "windows", item, reason, detail, room))

        outside: dict[str, float] = {}
        for s in segs:
            if s.neighbor is None:
                outside[s.room_id] = outside.get(s.room_id, 0.0) + s.length_m
        rooms = "\n".join(f"- {r.id}: {r.room_type}, {outside.get(r.id, 0.0):g} m outside"
                           for r in plan.rooms)
        text = self.templates["windows"].substitute(
            scene_type=description.scene_type, description=description.text, rooms=rooms,
            max_windows=self.bounds.max_windows_per_room)
        try:
            answer = self.ask(house_id, "windows", attempt, text, WindowsAnswer)
        except AnswerError as exc:
            reject("answer", "unusable_answer", f"{exc}; the catalogue places the windows")
            return {}, rejections
        known = {r.id for r in plan.rooms}
        found: dict[str, int] = {}
        for i, raw in enumerate(answer.windows):
            try:
                item = RoomWindows.model_validate(raw)
            except ValidationError as exc:
                reject(str(i), "invalid_item", one_line(exc))
                continue
            if item.room not in known or item.room in found:
                reject(str(i), "unknown_room", f"{item.room!r}: not a room of the plan, or "
                       f"named twice")
                continue
            count = item.count
            if count > 0 and outside.get(item.room, 0.0) == 0.0:
                reject(str(i), "no_exterior_wall", f"{item.room} has no outside wall for "
                       f"{count} window(s)", item.room)
                continue
            if count > self.bounds.max_windows_per_room:
                reject(str(i), "count_over_bound", f"{item.room}: {count} windows, repaired "
                       f"to {self.bounds.max_windows_per_room}", item.room)
                count = self.bounds.max_windows_per_room
            found[item.room] = count
        return found, rejections

    def plan(self, house: House, scene: SceneCatalogue, modifiers, attempt: int,
             keep_floor: bool, keep_walls: bool, plan_from_model: bool = False,
             model_doors: list[tuple[str, str]] | None = None,
             model_windows: dict[str, int] | None = None) -> PlanOutcome:
        """`keep_floor`/`keep_walls`: the description names them, so the model may not change
        them (its choice is rejected as contradicting the description)."""
        run = _Run(self, house, scene, modifiers, attempt)
        run.source.floor_plan_from_model = plan_from_model
        for r in house.rooms:
            (run.source.windows_model if r.id in (model_windows or {}) else
             run.source.windows_fallback).append(r.id)
        for d in house.doors:
            if d.room1 is not None:
                pair = tuple(sorted((d.room0, d.room1)))
                side = run.source.doors_model if pair in (model_doors or []) else \
                    run.source.doors_fallback
                side.append(f"{pair[0]}|{pair[1]}")
        run.materials(keep_floor, keep_walls)
        drafts = run.objects()
        if drafts:
            run.constraints(drafts)
        return PlanOutcome(run.finish(), run.picks(drafts), run.rejections)

    def ask(self, house_id: str, step: str, attempt: int, text: str,
            model: type[BaseModel]) -> BaseModel:
        """The step's answer as `model`; AnswerError when it is unusable (counted: after
        max_consecutive_failures in a row the run stops)."""
        req = GenerationRequest(
            request_id=f"{house_id}/{step}/{attempt}",
            messages=[{"role": "system", "content": SYSTEM}, {"role": "user", "content": text}],
            seed=item_seed(self.run_seed, "layout.planner", house_id, step, attempt))
        try:
            result = self.backend.generate([req])[0]
            answer, error = result.text, result.error
        except LLMServiceError as exc:
            if not str(exc).startswith(RECOVERABLE):
                raise PlannerStopped(f"layout.llm: {exc}") from None
            answer, error = None, str(exc)
        try:
            parsed = parse_answer(answer, model)
        except AnswerError as exc:
            self._failed_in_row += 1
            limit = self.params.llm.max_consecutive_failures
            if self._failed_in_row >= limit:
                raise PlannerStopped(
                    f"layout.llm.max_consecutive_failures: {limit} answers in a row failed, "
                    f"the last: {error or exc}") from None
            raise AnswerError(error or str(exc)) from None
        self._failed_in_row = 0
        return parsed


class _Run:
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

    # --- bookkeeping ---------------------------------------------------------------------

    def reject(self, step: str, item: str, reason: str, detail: str, room: str | None = None,
               ) -> None:
        self.rejections.append(_rejection(self.house.house_id, step, item, reason, detail, room))

    def fill(self, template: str, **extra: str) -> str:
        return self.p.templates[template].substitute(
            scene_type=self.house.scene_type, description=self.house.description, **extra)

    def _entries(self, step: str, text: str, model: type[BaseModel], key: str) -> list | None:
        try:
            answer = self.p.ask(self.house.house_id, step, self.attempt, text, model)
        except AnswerError as exc:
            self.reject(step, "answer", "unusable_answer",
                        f"{exc}; the catalogue plans the whole step")
            return None
        return list(getattr(answer, key))

    def _room_of(self, step: str, i: int, raw: object, model: type[BaseModel],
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

    def _missing(self, step: str, seen: set[str]) -> None:
        for rid in self.rooms:
            if rid not in seen:
                self.reject(step, rid, "room_missing",
                            f"the answer has no {rid}; the catalogue's choice stands", rid)

    # --- step 2: materials -------------------------------------------------------------------

    def materials(self, keep_floor: bool, keep_walls: bool) -> None:
        fin = load_finishes()
        text = self.fill("materials", rooms=self._room_lines(False),
                         floor_materials=", ".join(sorted(fin.floor_materials)),
                         wall_materials=", ".join(self.b.wall_materials))
        raw = self._entries("materials", text, MaterialsAnswer, "rooms")
        seen: set[str] = set()
        for i, entry in enumerate(raw or []):
            item = self._room_of("materials", i, entry, RoomMaterials, seen)
            if not isinstance(item, RoomMaterials):
                continue
            floor = self._finish(item.room, "floor", item.floor.lower(),
                                 fin.floor_materials, keep_floor)
            wall = self._finish(item.room, "wall", item.wall.lower(),
                                frozenset(self.b.wall_materials), keep_walls)
            self.finishes[item.room] = (floor, wall)
        if raw is not None:
            self._missing("materials", seen)

    def _finish(self, room: str, part: str, value: str, allowed: frozenset[str],
                keep: bool) -> str | None:
        if keep:
            self.reject("materials", f"{room}/{part}", "contradicts_description",
                        f"{part} {value!r} for {room}: the description names the {part}", room)
            return None
        if value not in allowed:
            self.reject("materials", f"{room}/{part}", "unknown_material",
                        f"{part} {value!r} for {room} is not one of the allowed materials", room)
            return None
        return value

    # --- step 5: objects ---------------------------------------------------------------------

    def objects(self) -> dict[str, list[_Draft]]:
        raw = self._entries("objects", self.fill("objects", rooms=self._room_lines(True)),
                            ObjectsAnswer, "rooms")
        seen: set[str] = set()
        drafts: dict[str, list[_Draft]] = {}
        for i, entry in enumerate(raw or []):
            item = self._room_of("objects", i, entry, RoomObjects, seen)
            if isinstance(item, RoomObjects):
                kept = self._room_objects(item)
                if kept:
                    drafts[item.room] = kept
                else:
                    self.reject("objects", item.room, "room_empty",
                                f"no object of {item.room} passed; the catalogue furnishes it",
                                item.room)
        if raw is not None:
            self._missing("objects", seen)
        return drafts

    def _room_objects(self, item: RoomObjects) -> list[_Draft]:
        room = self.rooms[item.room]
        span_cm = _span_cm(room)
        drafts: dict[str, _Draft] = {}
        for j, raw in enumerate(item.objects):
            tag = f"{room.id}/{j}"
            if j >= self.b.max_objects_per_room:
                self.reject("objects", tag, "too_many_objects",
                            f"{room.id} lists more than {self.b.max_objects_per_room}", room.id)
                continue
            try:
                obj = PlannedObject.model_validate(raw)
            except ValidationError as exc:
                self.reject("objects", tag, "invalid_object", one_line(exc), room.id)
                continue
            draft = self._draft(tag, room, obj, span_cm, drafts)
            if draft is not None:
                drafts[draft.name] = draft
        return self._supported(room, list(drafts.values()))

    def _draft(self, tag: str, room: Room, obj: PlannedObject, span_cm: float,
               have: dict[str, _Draft]) -> _Draft | None:
        name = " ".join(obj.name.lower().split())
        if len(name) > self.b.max_name_chars:
            self.reject("objects", tag, "name_too_long", f"{name[:60]!r}...", room.id)
            return None
        if name in have:
            self.reject("objects", tag, "duplicate_object", f"{name!r} twice in {room.id}",
                        room.id)
            return None
        on = _support(obj.on)
        if on is None:
            self.reject("objects", tag, "unknown_support",
                        f"{name!r} on {obj.on!r}: need floor, wall or 'on top of <object>'",
                        room.id)
            return None
        match = catalogue_entry(name, self.scene)
        size = self._size(tag, room, name, obj.size_cm, match, span_cm)
        if size is None:
            return None
        count = obj.count
        if count > self.b.max_count:
            self.reject("objects", tag, "count_over_bound",
                        f"{name!r} x{count}: repaired to {self.b.max_count}", room.id)
            count = self.b.max_count
        return _Draft(name, size, count, on, match)

    def _size(self, tag: str, room: Room, name: str, size: tuple[float, float, float],
              match: CatalogueObject | None, span_cm: float) -> tuple[float, float, float] | None:
        w, h, d = size
        lo, hi = self.b.min_side_cm, min(self.b.max_side_cm, span_cm)
        why = None
        if not all(lo <= s <= hi for s in (w, d)) or not lo <= h <= self.b.max_side_cm:
            why = f"{w:g} x {h:g} x {d:g} cm is outside {lo:g}-{hi:g} cm"
        elif match is not None and not _near_range(size, match, self.b.catalogue_factor):
            why = (f"{w:g} x {h:g} x {d:g} cm is not within {self.b.catalogue_factor:g}x of "
                   f"a {match.type}'s size")
        if why is None:
            return (float(w), float(h), float(d))
        if match is None:
            self.reject("objects", tag, "size_out_of_bounds", f"{name!r}: {why}", room.id)
            return None
        s = match.size_cm
        mid = tuple(round((a + b) / 2, 1) for a, b in (s.width, s.height, s.depth))
        self.reject("objects", tag, "size_out_of_bounds",
                    f"{name!r}: {why}; repaired to the catalogue's {match.type} size", room.id)
        return mid  # type: ignore[return-value]

    def _supported(self, room: Room, drafts: list[_Draft]) -> list[_Draft]:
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
                self.reject("objects", f"{room.id}/{d.name}", "unknown_support",
                            f"{d.name!r} on {d.on!r}: no such floor object in {room.id}",
                            room.id)
        return kept

    # --- step 6: constraints -------------------------------------------------------------

    def constraints(self, drafts: dict[str, list[_Draft]]) -> None:
        lines = [f"- {rid} ({self.rooms[rid].room_type}): "
                 + ", ".join(d.name for d in ds if d.on == "floor")
                 for rid, ds in drafts.items()]
        text = self.fill("constraints", objects="\n".join(lines),
                         relations=", ".join(self.b.relations))
        raw = self._entries("constraints", text, ConstraintsAnswer, "constraints")
        by_name = {(rid, d.name): d for rid, ds in drafts.items() for d in ds if d.on == "floor"}
        for i, entry in enumerate(raw or []):
            self._constraint(i, entry, by_name)
        for (rid, name), d in sorted(by_name.items()):
            key = f"{rid}/{name}"
            if d.where is None:
                d.where = d.match.placement if d.match is not None and \
                    d.match.placement.startswith("floor") else "floor_wall"
                if d.relation is None and d.match is not None and d.match.relation is not None \
                        and (rid, d.match.relation.of) in by_name:
                    d.relation = d.match.relation
                self.source.constraints_fallback.append(key)
            else:
                self.source.constraints_model.append(key)

    def _constraint(self, i: int, raw: object, by_name: dict[tuple[str, str], _Draft]) -> None:
        try:
            c = Constraint.model_validate(raw)
        except ValidationError as exc:
            self.reject("constraints", str(i), "invalid_item", one_line(exc))
            return
        name = " ".join(c.object.lower().split())
        draft = by_name.get((c.room, name))
        if draft is None:
            self.reject("constraints", str(i), "unknown_object",
                        f"{name!r} is no floor object of {c.room!r}", c.room)
            return
        where = self.b.where.get(c.where.lower())
        if where is None:
            self.reject("constraints", str(i), "unknown_constraint",
                        f"{name!r}: where {c.where!r} is not one of {', '.join(self.b.where)}",
                        c.room)
            return
        if c.relation:
            kind = self.b.relations.get(c.relation.lower())
            other = " ".join((c.of or "").lower().split())
            if kind is None:
                self.reject("constraints", str(i), "unknown_constraint",
                            f"{name!r}: relation {c.relation!r} is not one of "
                            f"{', '.join(self.b.relations)}", c.room)
                return
            if other == name or (c.room, other) not in by_name:
                self.reject("constraints", str(i), "unknown_object",
                            f"{name!r} {c.relation} {other!r}: no such other floor object in "
                            f"{c.room}", c.room)
                return
            draft.relation = Relation(kind=kind, of=other)  # type: ignore[arg-type]
        draft.where = where

    # --- results ---------------------------------------------------------------------------

    def picks(self, drafts: dict[str, list[_Draft]]) -> dict[str, list[Pick]]:
        out = {}
        for rid, ds in drafts.items():
            out[rid] = [Pick(self._entry(self.rooms[rid], d), d.count) for d in ds]
            self.source.objects_model.append(rid)
        self.source.objects_fallback.extend(r for r in self.rooms if r not in drafts)
        return out

    def _entry(self, room: Room, d: _Draft) -> CatalogueObject:
        w, h, dd = d.size_cm
        placement = {"floor": d.where or "floor_wall", "wall": "wall"}.get(d.on, "on_surface")
        m = d.match
        return CatalogueObject(
            type=d.name,
            size_cm=SizeRangeCm(width=(w, w), height=(h, h), depth=(dd, dd)),
            placement=placement,  # type: ignore[arg-type]
            shape=m.shape if m is not None else shape_of(d.name, self.b),  # type: ignore[arg-type]
            quantity=(d.count, d.count),
            holds=sorted(d.holds),
            relation=d.relation,
            rooms=[room.room_type],
            colors=list(m.colors) if m is not None else [],
            materials=list(m.materials) if m is not None else [],
        )

    def finish(self) -> House:
        rooms, walls = [], []
        for room in self.house.rooms:
            floor, wall = self.finishes.get(room.id, (None, None))
            update: dict = {}
            if floor is not None:
                update["floor_material"] = floor
                update["floor_rgb"] = _rgb(self.modifiers.rgb_of(floor))
            if wall is not None:
                update["wall_material"] = f"{_wall_colour(room.wall_material)} {wall}".strip()
            (self.source.materials_model if update else self.source.materials_fallback).append(
                room.id)
            rooms.append(room.model_copy(update=update))
        by_id = {r.id: r for r in rooms}
        for w in self.house.walls:
            walls.append(w.model_copy(update={"material": by_id[w.room_id].wall_material}))
        self.source.rejected = len(self.rejections)
        return self.house.model_copy(update={"rooms": rooms, "walls": walls,
                                             "planner": self.source})

    def _room_lines(self, sizes: bool) -> str:
        lines = []
        for r in self.house.rooms:
            x0, z0, x1, z1 = room_polygon(r).bounds
            area = room_polygon(r).area
            extent = f"{round((x1 - x0) * 100)} x {round((z1 - z0) * 100)} cm" if sizes \
                else f"{area:.1f} m2"
            lines.append(f"- {r.id}: {r.room_type}, {extent}")
        return "\n".join(lines)


def _rejection(house_id: str, step: str, item: str, reason: str, detail: str,
               room: str | None) -> Rejection:
    return Rejection(stage=STAGE, item_id=f"{house_id}/planner/{step}/{item}",
                     house_id=house_id, reason=f"planner_{reason}", detail=f"{step}: {detail}",
                     related_id=room)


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


def _wall_colour(material: str) -> str:
    """The colour in front of the catalogue's wall material ("cream painted plaster")."""
    finish = load_finishes().wall_finish
    return material[: -len(finish)].strip() if material.endswith(finish) else ""


def _rgb(rgb: tuple[float, float, float]) -> tuple[float, float, float]:
    return (round(float(rgb[0]), 4), round(float(rgb[1]), 4), round(float(rgb[2]), 4))
