"""Which catalogue objects go in each room, and how many: a target density sized to the room
(`objects_per_m2`, small objects included; the paper averages ~111 objects and ~32 types per house
of ~2.35 rooms x 30 m2), many types rather than many copies, the catalogue's quantities and room
restrictions honoured, floor and wall capacity budgeted, and the objects the description names
always included (in the main room first).

With a library (`layout.match.prefer_library` above 0), types that a library model draws are
preferred, as Holodeck chooses among the objects its asset library has, mostly by their counts
(`LibraryPreference`): the others keep their place in the draw with small counts.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pipeline.config import LayoutParams
from pipeline.geometry import room_polygon
from pipeline.layout.place.space import is_flat
from pipeline.scene.meshes import local_surfaces
from schemas.catalogue import CatalogueObject, SceneCatalogue
from schemas.house import House, Room

TYPES_PER_M2 = 1.4  # distinct types per room per m2 (the paper: 32 types per ~71 m2 house;
# secondary rooms hold few catalogue types, so the main room takes more; 0.8 before the
# catalogue's types for the unused models: 50-house sample, 28.3 types a house, 1.1 30.7;
# 1.35 since rooms leave out more types without a model: 100 houses with prefer_library 0.3,
# 28.3 types a house at 1.2 and 28.7 at 1.35; with 0.28 and 1.35, 29.0; 1.4 with the sixth
# pass's types and objects_per_m2 2.8: 28.7 at 1.35, 29.2 at 1.4)
MIN_TYPES, MAX_TYPES = 5, 40
COUNT_JITTER = 0.15  # the room's object target varies by this share either way
FLOOR_BUDGET_SHARE = 0.8  # of the coverage limit: placement needs some slack
WALL_BUDGET_SHARE = 0.35  # of the perimeter: wall objects' total width
SURFACE_SHARE = 0.45  # of the holders' top area small objects may fill
ORDER_DECAY = 0.06  # earlier catalogue entries (the scene's signature objects) come first
FLOOR_TYPES_SHARE = 0.5  # the first pass stops adding floor and wall types at this share



@dataclass(frozen=True)
class LibraryPreference:
    """How a room's draw prefers the types a library model draws (`has_model`): each other
    type, unless it holds small objects, is left out of the room's pool with probability
    `leave_out`, and the drawn types come `weight` times as likely early in the draw order.
    The preference acts on counts most: counts grow on the drawn types first, a small one (on
    surfaces) up to `copies` times its catalogue maximum, a holder up to `holder_copies` times
    (room for more small ones); the other types start at their
    catalogue minimum and grow to the middle of their range at most, and a room short of its
    target takes more types before it takes more copies of those."""

    has_model: Callable[[CatalogueObject], bool]
    leave_out: float
    weight: float
    copies: float = 1.0
    share: float = 0.0
    max_copies: int = 30
    holder_copies: float = 1.0  # the same for a holder a model draws (a shelf, a table)
    wall_copies: float = 1.0  # the same for a wall object a model draws (a picture, a clock)
    # a type without a model starts at one copy, not its catalogue minimum (holders and types
    # placed around another keep theirs)
    unmatched_single: bool = False

    def start_count(self, entry: CatalogueObject, drawn: int) -> int:
        """The count a type starts at: the drawn one if a model draws it, else its catalogue
        minimum, or one (`unmatched_single`)."""
        if self.has_model(entry):
            return drawn
        if self.unmatched_single and not entry.holds and entry.relation is None:
            return 1
        return max(1, entry.quantity[0])

    def max_count(self, entry: CatalogueObject) -> int:
        """The most copies of `entry` a room takes: more of a small model-drawn type, but
        never more than `max_copies` (or its own catalogue maximum, if that is more)."""
        hi = max(1, entry.quantity[1])
        if not self.has_model(entry):
            return hi
        if _is_small(entry):
            factor = self.copies
        elif entry.holds:  # more holders a model draws: more room for the small ones
            factor = self.holder_copies
        elif entry.placement == "wall":  # more of the pictures, clocks, mirrors a model draws
            factor = self.wall_copies
        else:
            return hi
        return max(hi, min(math.floor(hi * factor), self.max_copies))


@dataclass
class Pick:
    entry: CatalogueObject
    count: int
    named: bool = False


@dataclass
class _Budget:
    floor_m2: float
    wall_m: float
    step_over_m: float  # floor objects no taller are walked over (place.is_flat)
    surface_m2: float = 0.0
    count: int = 0
    picks: dict[str, Pick] = field(default_factory=dict)
    preference: LibraryPreference | None = None  # counts grow on its types first
    drawn: int = 0  # of `count`, the objects of the preference's types

    def preferred(self, entry: CatalogueObject) -> bool:
        return self.preference is not None and self.preference.has_model(entry)

    def max_count(self, entry: CatalogueObject) -> int:
        return max(1, entry.quantity[1]) if self.preference is None else \
            self.preference.max_count(entry)

    def may_grow(self, entry: CatalogueObject) -> bool:
        """One more of `entry` keeps the room's drawn share at the preference's `share`."""
        return self.preference is None or self.preferred(entry) or \
            self.drawn >= self.preference.share * (self.count + 1)


def room_area(room: Room) -> float:
    return float(room_polygon(room).area)


def main_room(house: House, scene: SceneCatalogue) -> Room:
    for room in house.rooms:
        if room.room_type == scene.rooms[0]:
            return room
    return house.rooms[0]


def eligible(scene: SceneCatalogue, room_type: str) -> list[CatalogueObject]:
    """The scene's objects that belong in this room type (no restriction: any room)."""
    objs = [o for o in scene.objects if not o.rooms or room_type in o.rooms]
    return objs or [o for o in scene.objects if not o.rooms] or list(scene.objects)


def assign_named(house: House, scene: SceneCatalogue, named: list[str],
                 under_window: frozenset[str] = frozenset(),
                 every_room: frozenset[str] = frozenset()) -> dict[str, list[str]]:
    """room id -> the named types it must hold: the main room if the type belongs there, else
    the first room that takes it, else the main room anyway (the description asked for it).
    Types in `under_window` (a window seat) go to the first of those rooms with a window, types
    in `every_room` (light fixtures) to every room that takes them."""
    by_type = {o.type: o for o in scene.objects}
    main = main_room(house, scene)
    rooms = [main] + [r for r in house.rooms if r.id != main.id]
    windowed = {w.room_id for w in house.windows}
    out: dict[str, list[str]] = {r.id: [] for r in house.rooms}
    for t in named:
        entry = by_type.get(t)
        if entry is None:
            raise ValueError(f"knobs.named_objects: {t!r} is not an object of this scene type")
        homes = [r for r in rooms if not entry.rooms or r.room_type in entry.rooms] or [main]
        if t in under_window:
            homes = [r for r in homes if r.id in windowed] or homes
        for home in homes if t in every_room else homes[:1]:
            out[home.id].append(t)
    return out


def borrowed(catalogue: Any, scene_type: str, room_type: str) -> list[CatalogueObject]:
    """Objects a secondary room may borrow from the scene type it is named after: a bakery's
    kitchen takes the kitchen scene's objects, a back office the office's (by its last word).
    Those objects keep their own room restriction (they belong in that scene's main room)."""
    names = {s.lower(): s for s in catalogue.scene_types()}
    other = names.get(room_type.lower()) or names.get(room_type.lower().split()[-1])
    if other is None or other == scene_type:
        return []
    scene = catalogue.scene(other)
    return eligible(scene, scene.rooms[0])


def select_objects(house: House, scene: SceneCatalogue, named: list[str],
                   rng: np.random.Generator, params: LayoutParams, step_over_m: float,
                   extra: dict[str, list[CatalogueObject]] | None = None,
                   named_entries: list[CatalogueObject] | None = None,
                   under_window: frozenset[str] = frozenset(),
                   every_room: frozenset[str] = frozenset(),
                   preference: LibraryPreference | None = None,
                   ) -> dict[str, list[Pick]]:
    """room id -> the picks for that room. `extra`: room type -> objects it may also take
    (see `borrowed`; a room type the scene does not have takes only those). `named_entries`:
    entries of named types from outside the scene (the description asked for them; they are
    never drawn at random). `preference`: how the draw prefers types a library
    model draws (None: it does not).
    Secondary rooms go first; what they cannot hold of their density target moves to the
    main room."""
    have = {o.type for o in scene.objects}
    outside = [e for e in named_entries or [] if e.type not in have]
    named_scene = scene.model_copy(update={"objects": [*scene.objects, *outside]}) \
        if outside else scene
    named_by_room = assign_named(house, named_scene, named, under_window, every_room)
    main = main_room(house, scene)
    out: dict[str, list[Pick]] = {}
    deficit = 0
    for room in [r for r in house.rooms if r.id != main.id] + [main]:
        own = (extra or {}).get(room.room_type, [])
        pool = own if own and room.room_type not in scene.rooms else \
            _pool(scene, room.room_type, own)
        target = _target(room, params, rng) + (deficit if room.id == main.id else 0)
        picks = _select_room(room, pool, named_scene, named_by_room[room.id], target, rng,
                             params, step_over_m, preference)
        deficit += max(0, target - sum(p.count for p in picks))
        out[room.id] = picks
    return {room.id: out[room.id] for room in house.rooms}


def _pool(scene: SceneCatalogue, room_type: str,
          extra: list[CatalogueObject]) -> list[CatalogueObject]:
    pool = eligible(scene, room_type)
    have = {o.type for o in pool}
    return pool + [o for o in extra if o.type not in have]


def _target(room: Room, params: LayoutParams, rng: np.random.Generator) -> int:
    jitter = rng.uniform(1 - COUNT_JITTER, 1 + COUNT_JITTER)
    return max(4, round(room_area(room) * params.objects_per_m2 * jitter))


def _mean_m(rng_cm: tuple[float, float]) -> float:
    return (rng_cm[0] + rng_cm[1]) / 200.0


def _footprint(entry: CatalogueObject) -> float:
    return _mean_m(entry.size_cm.width) * _mean_m(entry.size_cm.depth)


def _surface_area(entry: CatalogueObject) -> float:
    """The area of all the levels of an average-sized holder (a shelf's boards count)."""
    size = (_mean_m(entry.size_cm.width), _mean_m(entry.size_cm.height),
            _mean_m(entry.size_cm.depth))
    return sum((f.x1 - f.x0) * (f.z1 - f.z0) for f in local_surfaces(entry.shape, size))


def _is_small(entry: CatalogueObject) -> bool:
    return entry.placement == "on_surface"


def _perimeter(room: Room) -> float:
    return float(room_polygon(room).length)


def _select_room(room: Room, pool: list[CatalogueObject], scene: SceneCatalogue,
                 named: list[str], target: int, rng: np.random.Generator,
                 params: LayoutParams, step_over_m: float,
                 preference: LibraryPreference | None = None) -> list[Pick]:
    area = room_area(room)
    # the types the description names come on top of the room's own share
    n_types = int(np.clip(round(area * TYPES_PER_M2), MIN_TYPES, MAX_TYPES)) + len(named)
    budget = _Budget(floor_m2=area * params.max_floor_coverage * FLOOR_BUDGET_SHARE,
                     wall_m=_perimeter(room) * WALL_BUDGET_SHARE, step_over_m=step_over_m,
                     preference=preference)
    by_type = {o.type: o for o in scene.objects}
    for t in named:
        _add_named(by_type[t], pool, budget, rng)
    if preference is not None:
        pool = _leave_out(pool, preference, rng)
    order = _ordered(pool, rng, preference)
    large = [o for o in order if not _is_small(o)]
    small = [o for o in order if _is_small(o)]
    for entry in large:
        if len(budget.picks) >= max(1, round(n_types * FLOOR_TYPES_SHARE)):
            break
        _try_add(entry, pool, budget, rng)
    _add_small_types(small, budget, n_types, rng)
    # with a preference the types without a model keep small counts: more types come before
    # more copies of them
    _raise_counts(budget, target, preferred_only=preference is not None)
    if budget.count < target:  # the types so far cannot reach the density: take more
        for entry in large:
            _try_add(entry, pool, budget, rng)
        _add_small_types(small, budget, MAX_TYPES, rng)
        _raise_counts(budget, target)
    return list(budget.picks.values())


def _leave_out(pool: list[CatalogueObject], preference: LibraryPreference,
               rng: np.random.Generator) -> list[CatalogueObject]:
    """The pool without a seeded share of the types no library model draws (holders stay:
    the small objects stand on them)."""
    draws = rng.random(len(pool))
    return [e for e, u in zip(pool, draws, strict=True)
            if e.holds or preference.has_model(e) or u >= preference.leave_out]


def _ordered(pool: list[CatalogueObject], rng: np.random.Generator,
             preference: LibraryPreference | None = None) -> list[CatalogueObject]:
    """A weighted random order (Gumbel top-k): the catalogue's first objects usually lead,
    and the preferred ones."""
    weights = np.array([(preference.weight if preference is not None and
                         preference.has_model(e) else 1.0) / (1.0 + ORDER_DECAY * i)
                        for i, e in enumerate(pool)])
    keys = np.log(weights) + rng.gumbel(size=len(pool))
    return [pool[i] for i in np.argsort(-keys, kind="stable")]


def _draw_count(entry: CatalogueObject, rng: np.random.Generator) -> int:
    lo, hi = entry.quantity
    return max(1, int(rng.integers(lo, hi + 1)))


def _holders(entry: CatalogueObject, pool: list[CatalogueObject]) -> list[CatalogueObject]:
    return [o for o in pool if entry.type in o.holds]


def _take(budget: _Budget, entry: CatalogueObject, count: int, named: bool = False) -> None:
    pick = budget.picks.get(entry.type)
    if pick is None:
        budget.picks[entry.type] = Pick(entry, count, named)
    else:
        pick.count += count
        pick.named = pick.named or named
    budget.count += count
    budget.drawn += count if budget.preferred(entry) else 0
    if _is_small(entry):
        budget.surface_m2 -= count * _footprint(entry)
    elif entry.placement == "wall":
        budget.wall_m -= count * _mean_m(entry.size_cm.width)
    elif not is_flat(entry, budget.step_over_m):
        budget.floor_m2 -= count * _footprint(entry)
    if entry.holds:
        budget.surface_m2 += count * _surface_area(entry) * SURFACE_SHARE


def _fit_count(entry: CatalogueObject, count: int, budget: _Budget) -> int:
    """How many of `count` fit the room's remaining budget for that placement."""
    if _is_small(entry):
        left, each = budget.surface_m2, _footprint(entry)
    elif entry.placement == "wall":
        left, each = budget.wall_m, _mean_m(entry.size_cm.width)
    elif is_flat(entry, budget.step_over_m):
        return count
    else:
        left, each = budget.floor_m2, _footprint(entry)
    return min(count, max(0, math.floor(left / max(each, 1e-6))))


def _add_named(entry: CatalogueObject, pool: list[CatalogueObject], budget: _Budget,
               rng: np.random.Generator) -> None:
    """A named object goes in whatever the budget says; a small one brings a holder."""
    if _is_small(entry) and not any(t in budget.picks for t in
                                    (h.type for h in _holders(entry, pool))):
        holders = _holders(entry, pool) or [
            o for o in pool if o.holds and not _is_small(o)]
        if holders:
            holder = holders[int(rng.integers(len(holders)))]
            _take(budget, holder, 1)
    if entry.relation is not None:
        _add_relation_target(entry, pool, budget, rng)
    _take(budget, entry, max(1, entry.quantity[0]), named=True)


def _add_relation_target(entry: CatalogueObject, pool: list[CatalogueObject], budget: _Budget,
                         rng: np.random.Generator) -> None:
    """Chairs `around` a table want the table: add it if the room takes it."""
    target = next((o for o in pool if o.type == entry.relation.of), None)
    if target is None or target.type in budget.picks:
        return
    count = _fit_count(target, _first_count(target, budget, rng), budget)
    if count > 0:
        _take(budget, target, count)


def _try_add(entry: CatalogueObject, pool: list[CatalogueObject], budget: _Budget,
             rng: np.random.Generator) -> None:
    if entry.type in budget.picks:
        return
    if entry.relation is not None:
        _add_relation_target(entry, pool, budget, rng)
    count = _fit_count(entry, _first_count(entry, budget, rng), budget)
    if count > 0:
        _take(budget, entry, count)


def _first_count(entry: CatalogueObject, budget: _Budget, rng: np.random.Generator) -> int:
    """The drawn count; a type the preference passes over takes its catalogue minimum (the
    draw still happens, so the stream of random numbers stays the same)."""
    count = _draw_count(entry, rng)
    if budget.preference is None:
        return count
    return budget.preference.start_count(entry, count)


def _add_small_types(small: list[CatalogueObject], budget: _Budget, n_types: int,
                     rng: np.random.Generator) -> None:
    for entry in small:
        if len(budget.picks) >= n_types:
            return
        if entry.type in budget.picks:
            continue
        if not any(entry.type in p.entry.holds for p in budget.picks.values()):
            continue
        count = _fit_count(entry, _first_count(entry, budget, rng), budget)
        if count > 0:
            _take(budget, entry, count)


def _raise_counts(budget: _Budget, target: int, preferred_only: bool = False) -> None:
    """Round-robin one more of each small type (then any type) up to its maximum
    (`_Budget.max_count`), until the room reaches its target count or nothing fits; the
    preferred types first (only those if `preferred_only`)."""
    every = ("on_surface", "wall", "floor_wall", "floor_middle", "floor_corner")
    phases = [(kinds, p) for p in (True, False) for kinds in (("on_surface",), every)
              if p or not preferred_only]
    for kinds, only_preferred in phases:
        if only_preferred and budget.preference is None:
            continue
        group = [p for p in budget.picks.values()
                 if not only_preferred or budget.preferred(p.entry)]
        grew = True
        while budget.count < target and grew:
            grew = False
            for pick in group:
                if budget.count >= target:
                    return
                e = pick.entry
                if e.placement in kinds and pick.count < budget.max_count(e) and \
                        budget.may_grow(e) and _fit_count(e, 1, budget) == 1:
                    _take(budget, e, 1)
                    grew = True
