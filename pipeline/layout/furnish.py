"""Fill every room of a house (rooms, walls, doors and windows present, no objects): select the
catalogue objects, name them, draw their sizes, and place them: floor objects, then wall objects,
then small objects on the surfaces that hold them. Every object that cannot be placed comes back
as a Rejection with its reason.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from pipeline.config import LayoutParams
from pipeline.layout.body import Body
from pipeline.layout.effects import (
    find_entry,
    load_storage_room,
    window_seat_entry,
    window_seat_type,
)
from pipeline.layout.knobs import LayoutKnobs
from pipeline.layout.matching import Match, Matcher, fit_size
from pipeline.layout.naming import Namer
from pipeline.layout.place.base import Failure, Item
from pipeline.layout.place.floor import place_floor
from pipeline.layout.place.small import place_small
from pipeline.layout.place.space import is_flat, room_space
from pipeline.layout.place.state import RoomState, new_state
from pipeline.layout.place.wall import place_wall
from pipeline.layout.select import (
    LibraryPreference,
    Pick,
    borrowed,
    select_objects,
)
from pipeline.scene.catalogue import Catalogue
from pipeline.scene.library import UnitSurface
from pipeline.scene.meshes import asset_key
from pipeline.seeding import item_seed
from schemas.catalogue import CatalogueObject
from schemas.house import House, HouseObject, Room
from schemas.rejection import Rejection

STAGE = "layout"
Placer = Callable[[RoomState, Item, np.random.Generator], "HouseObject | Failure"]
MAX_RELATION_DEPTH = 5
PREFER_WEIGHT = 100.0  # a type a library model draws comes this many times as likely early
FRONT_RESERVE_GAP_M = 0.5  # reserved in front of a target: its dependant's depth plus this


def furnish(house: House, knobs: LayoutKnobs, catalogue: Catalogue, rng: np.random.Generator,
            params: LayoutParams, body: Body, matcher: Matcher | None = None,
            planned: dict[str, list[Pick]] | None = None, look_seed: int = 0,
            ) -> tuple[list[HouseObject], list[Rejection]]:
    """The house's objects, and a Rejection for each selected object that could not be
    placed, spaced for the agent `body`. Uses the knobs' style, materials, colours and named
    objects; `matcher`: the library models objects are drawn with (None: procedural shapes
    only); `planned`: room id -> the language-model planner's objects, in place of the
    catalogue's for those rooms; `look_seed`: the house's seed for which of its good models
    each object wears."""
    if house.objects:
        raise ValueError(f"house {house.house_id}: furnish expects a house without objects")
    scene = catalogue.scene(house.scene_type)
    style = house.style or knobs.style  # the shell may draw one (naming.pick_style) and record it
    if style is not None and style not in catalogue.modifiers.styles:
        raise ValueError(f"house {house.house_id}: style {style!r} is not in the modifier pools")
    namer = Namer(catalogue.modifiers, style, list(knobs.materials), list(knobs.colors),
                  list(knobs.accent_styles))
    extra = {r.room_type: borrowed(catalogue, house.scene_type, r.room_type)
             for r in house.rooms}
    extra.update(_storage_objects(house, scene, catalogue))
    named, entries = list(knobs.named_objects), list(knobs.borrowed)
    seat: frozenset[str] = frozenset()
    entry = window_seat_entry(catalogue) if "window_seat" in knobs.effects.plan else None
    if entry is not None:
        named.append(entry.type)
        entries.append(entry)
        seat = frozenset({entry.type})
    fixtures = frozenset(knobs.effects.fixtures)  # light fixtures light every room
    picks = select_objects(house, scene, named, rng, params, body.step_over_m, extra, entries,
                           seat, fixtures, _preference(matcher, params))
    picks.update(planned or {})  # after the draw, so the catalogue's rooms draw the same
    objects: list[HouseObject] = []
    rejections: list[Rejection] = []
    for room in house.rooms:
        placed, rejected = furnish_room(house, room, picks[room.id], namer, rng, params, body,
                                         matcher, look_seed)
        objects += placed
        rejections += rejected
    return objects, rejections


def _preference(matcher: Matcher | None, params: LayoutParams) -> LibraryPreference | None:
    """How the draw prefers types a library model draws (`layout.match.prefer_library`);
    none without a library."""
    share = params.match.prefer_library
    if share == 0.0 or matcher is None or matcher.library is None or \
            not matcher.library.models:
        return None
    return LibraryPreference(lambda entry: matcher.match(entry) is not None, share,
                             PREFER_WEIGHT, params.match.library_copies,
                             params.match.library_share, params.match.library_max_copies,
                             params.match.holder_copies,
                             unmatched_single=params.match.unmatched_single,
                             wall_copies=params.match.wall_copies)


def _storage_objects(house: House, scene: Any,
                     catalogue: Catalogue) -> dict[str, list[CatalogueObject]]:
    """An attached storage room the scene has no room type for holds the storage objects of
    prompts/layout/effects.yaml (and only those)."""
    spec = load_storage_room()
    if spec.room_type in scene.rooms or all(r.room_type != spec.room_type for r in house.rooms):
        return {}
    found = [find_entry(catalogue, house.scene_type, t) for t in spec.objects]
    return {spec.room_type: [e for e in found if e is not None]}


def furnish_room(house: House, room: Room, picks: list[Pick], namer: Namer,
                 rng: np.random.Generator, params: LayoutParams, body: Body,
                 matcher: Matcher | None = None, look_seed: int = 0,
                 ) -> tuple[list[HouseObject], list[Rejection]]:
    """One room's objects and rejections."""
    space = room_space(house, room, params.wall_height_m, body)
    state = new_state(space, params.max_floor_coverage)
    items = make_items(room, picks, namer, rng, matcher, look_seed)
    rejections = []
    for item, placer in placement_order(items, body.step_over_m):
        result = placer(state, item, rng)
        if isinstance(result, Failure):
            rejections.append(Rejection(
                stage=STAGE, item_id=item.id, house_id=house.house_id, reason=result.reason,
                detail=f"{item.name} ({item.entry.placement}) in {room.id} "
                       f"({room.room_type}): {result.detail}",
                related_id=room.id))
    return [p.obj for p in state.placed], rejections


def _draw_size(entry: CatalogueObject,
               rng: np.random.Generator) -> tuple[float, float, float]:
    s = entry.size_cm
    return tuple(round(float(rng.uniform(lo, hi)) / 100.0, 4)
                 for lo, hi in (s.width, s.height, s.depth))  # type: ignore[return-value]


def _min_size(entry: CatalogueObject) -> tuple[float, float, float]:
    s = entry.size_cm
    return (s.width[0] / 100.0, s.height[0] / 100.0, s.depth[0] / 100.0)


def make_items(room: Room, picks: list[Pick], namer: Namer, rng: np.random.Generator,
               matcher: Matcher | None = None, look_seed: int = 0) -> list[Item]:
    """One Item per object: copies of a type in a room share their name and drawn size. A
    matched type's objects wear one of its name's good models (`Matcher.choose`, by the
    object's seed from `look_seed` and its id): each small object (on surfaces) its own,
    the copies of a piece of furniture one for the set (a table's chairs match). An object
    with a model takes its proportions: the drawn size shrunk on the sides the model's shape
    needs, within the matcher's stretch bound."""
    items = []
    for pick in picks:
        variant = namer.variant(pick.entry, rng)
        drawn, min_drawn = _draw_size(pick.entry, rng), _min_size(pick.entry)
        ids = [f"{room.id}/{asset_key(pick.entry.type)}-{k}" for k in range(pick.count)]
        seat = pick.entry.type == window_seat_type()
        one_set = pick.entry.placement != "on_surface"
        for item_id in ids:
            seed = item_seed(look_seed, ids[0] if one_set else item_id)
            match = matcher.choose(pick.entry, variant.name, seed) \
                if matcher is not None else None
            size, min_size, surfaces = _fitted(pick.entry, match, matcher, drawn, min_drawn)
            items.append(Item(
                id=item_id, entry=pick.entry, size=size, min_size=min_size,
                name=variant.name, material=variant.material, rgb=variant.rgb,
                named=pick.named, match=match, model_surfaces=surfaces, under_window=seat))
    return items


def _fitted(entry: CatalogueObject, match: Match | None, matcher: Matcher | None,
            size: tuple[float, float, float], min_size: tuple[float, float, float],
            ) -> tuple[tuple[float, float, float], tuple[float, float, float],
                       tuple[UnitSurface, ...] | None]:
    """The drawn and smallest sizes fitted to the model's proportions, and where small
    objects stand on it (a holder's)."""
    if match is None or matcher is None or matcher.library is None:
        return size, min_size, None
    surfaces = matcher.library.surfaces(match.asset_id, match.axes) if entry.holds else None
    return (fit_size(match.dims_m, size, matcher.max_stretch),
            fit_size(match.dims_m, min_size, matcher.max_stretch), surfaces)


def _reserve_fronts(items: list[Item]) -> None:
    """An object that others stand in front of (a sofa and its coffee table) keeps that much
    floor free in front of it until they come."""
    need: dict[str, float] = {}
    for i in items:
        rel = i.entry.relation
        if rel is not None and rel.kind == "in_front_of" and i.entry.placement != "wall":
            need[rel.of] = max(need.get(rel.of, 0.0), i.size[2] + FRONT_RESERVE_GAP_M)
    for i in items:
        i.front_clear = max(i.front_clear, need.get(i.entry.type, 0.0))


def _relation_depth(entry: CatalogueObject, present: dict[str, CatalogueObject]) -> int:
    depth, seen = 0, {entry.type}
    while entry.relation is not None and entry.relation.of in present and depth < \
            MAX_RELATION_DEPTH:
        entry = present[entry.relation.of]
        if entry.type in seen:
            break
        seen.add(entry.type)
        depth += 1
    return depth


def placement_order(items: list[Item], step_over_m: float) -> list[tuple[Item, Placer]]:
    """Floor objects (relation targets before the objects related to them, then named, then
    large first), wall objects (named, then wide first), small objects (named first, one of
    each type per round so a shortage of surface spreads over the types)."""
    present = {i.entry.type: i.entry for i in items}
    _reserve_fronts(items)
    floor = [i for i in items if i.entry.placement.startswith("floor")]
    wall = [i for i in items if i.entry.placement == "wall"]
    small = [i for i in items if i.entry.placement == "on_surface"]
    # rugs go last: they take what floor is left
    floor.sort(key=lambda i: (is_flat(i.entry, step_over_m), _relation_depth(i.entry, present),
                              not i.named, -i.size[0] * i.size[2], i.id))
    wall.sort(key=lambda i: (not i.named, -i.size[0], i.id))
    small = _round_robin(small)
    return ([(i, place_floor) for i in floor] + [(i, place_wall) for i in wall]
            + [(i, place_small) for i in small])


def _round_robin(items: list[Item]) -> list[Item]:
    by_type: dict[str, list[Item]] = {}
    for i in items:
        by_type.setdefault(i.entry.type, []).append(i)
    groups = sorted(by_type.values(), key=lambda g: (not g[0].named, g[0].entry.type))
    out = []
    for k in range(max((len(g) for g in groups), default=0)):
        out += [g[k] for g in groups if k < len(g)]
    return out
