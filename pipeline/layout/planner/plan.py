"""The planner (`layout.planner: llm`): steps 1, 3 and 4 (floor plan, doors, windows) before
the house shell is built, then `plan` over the shell (rooms, walls, openings from the
catalogue's floor plan): materials, object selection, constraints, one module each
(`materials`, `objects`, `constraints`; `results` turns a run into the picks and the house).
Each step is one chat request; each answer is checked item by item, and every item it gets
wrong becomes a Rejection with its reason while the catalogue's choice stands in for it."""

from __future__ import annotations

from dataclasses import dataclass
from string import Template

from pydantic import BaseModel, ValidationError

from pipeline.config import LayoutParams
from pipeline.layout.floorplan import FloorPlan, Segment
from pipeline.layout.openings import door_pairs
from pipeline.layout.planner.answers import (
    AnswerError,
    DoorPair,
    DoorsAnswer,
    RoomWindows,
    WindowsAnswer,
    one_line,
    parse_answer,
)
from pipeline.layout.planner.constraints import constraints
from pipeline.layout.planner.floor import FloorAnswer, check_floor_plan
from pipeline.layout.planner.materials import materials
from pipeline.layout.planner.objects import objects
from pipeline.layout.planner.results import finish, picks
from pipeline.layout.planner.rules import PLANNER_DIR, Bounds, load_bounds
from pipeline.layout.planner.run import Run, rejection
from pipeline.layout.select import Pick
from pipeline.llm.base import GenerationRequest, LLMBackend, LLMServiceError
from pipeline.seeding import item_seed
from schemas.catalogue import SceneCatalogue
from schemas.house import House
from schemas.rejection import Rejection

SYSTEM = "You plan houses step by step for a 3D scene generator. Answer with JSON only."
RECOVERABLE = ("timeout", "HTTP 5", "malformed")  # service errors that fall back, not stop


class PlannerStopped(RuntimeError):
    """The server kept failing: the run stops with this one line."""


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
            rejections.append(rejection(house_id, "floor_plan", item, reason, detail, None))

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
            rejections.append(rejection(house_id, "doors", item, reason, detail, None))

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
            rejections.append(rejection(house_id, "windows", item, reason, detail, room))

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
        run = Run(self, house, scene, modifiers, attempt)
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
        materials(run, keep_floor, keep_walls)
        drafts = objects(run)
        if drafts:
            constraints(run, drafts)
        return PlanOutcome(finish(run), picks(run, drafts), run.rejections)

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
