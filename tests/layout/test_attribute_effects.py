"""Descriptions shape houses: every value the offline sampler can produce has a defined effect
(prompts/layout/effects.yaml and the knobs), and the effects hold in the built house, checked on
its geometry (windows, rooms, doors, objects), not on the record the layout writes."""

from __future__ import annotations

import math

import pytest
from shapely.geometry import LineString, Polygon
from shapely.geometry import Point as ShapelyPoint

from pipeline.config import load_params
from pipeline.describe.vocab import load_vocabulary
from pipeline.layout.body import Body
from pipeline.layout.effects import (
    _all_entries,
    kelvin_rgb,
    load_rules,
    load_storage_room,
    matching_rules,
    window_seat_type,
)
from pipeline.layout.house import build_house
from pipeline.layout.knobs import map_attributes
from pipeline.layout.walls import load_finishes
from pipeline.scene.catalogue import load_catalogue
from schemas.description import Attribute, Description
from schemas.house import House

OBJECTS = "Objects in the Room"


@pytest.fixture(scope="module")
def catalogue():
    return load_catalogue()


def _offline_cases() -> list[tuple[str, str, str]]:
    """(attribute, value, scene type) for every value the offline sampler can draw: each scene
    type's most specific pool, as OfflineSampler.answer picks it."""
    vocab = load_vocabulary()
    cases: dict[tuple[str, str, str], None] = {}
    for spec in vocab.attributes:
        for scene in vocab.scene_types:
            for value in spec.pool(scene.name, scene.category):
                cases[(spec.name, value, scene.name)] = None
    return list(cases)


@pytest.mark.slow
def test_every_offline_value_has_an_effect(catalogue) -> None:
    cases = _offline_cases()
    pools = {(a, v) for a, v, _ in cases}
    vocab = load_vocabulary()
    # every pool of every attribute is in the enumeration: generic, by category and by scene
    for spec in vocab.attributes:
        everything = set(spec.generic) | {v for p in spec.by_category.values() for v in p} | {
            v for p in spec.by_scene.values() for v in p}
        reachable = {v for a, v in pools if a == spec.name}
        assert reachable <= everything
        assert set(spec.generic) <= reachable or spec.by_category or spec.by_scene
    missing = []
    seen: set[tuple[str, str]] = set()
    checked = 0
    for attribute, value, scene in cases:
        # object items name types of their scene; other values act the same in any scene
        if attribute != OBJECTS and (attribute, value) in seen:
            continue
        seen.add((attribute, value))
        checked += 1
        knobs = map_attributes([Attribute(name=attribute, value=value)], scene, catalogue)
        missing += [(attribute, value, scene, u.value) for u in knobs.unmatched]
        assert all(ve.effects for ve in knobs.values), (attribute, value)
    assert not missing, f"{len(missing)} values without an effect, e.g. {missing[:10]}"
    assert len(seen) > 1000 and checked > 1000  # the enumeration ran over every pool


def test_the_rules_name_real_types_styles_and_finishes(catalogue) -> None:
    types = _all_entries(catalogue)
    mods = catalogue.modifiers
    floors = load_finishes().floor_materials
    for attribute, rules in load_rules().items():
        for rule in rules:
            for spec in (*rule.objects, *rule.fixtures):
                default = spec if isinstance(spec, str) else next(iter(spec.values()))
                assert default in types, (attribute, rule.match, default)
            assert rule.style is None or rule.style in mods.styles, rule.style
            assert all(m in mods.materials for m in rule.materials), rule.materials
            assert all(c in mods.colors for c in rule.colors), rule.colors
            assert rule.floor is None or rule.floor in floors, rule.floor
    assert all(t in types for t in load_storage_room().objects)


def test_rules_match_whole_words_and_hyphen_parts() -> None:
    assert [r.style for r in matching_rules("Room Style", "Japanese-inspired")] == ["japanese"]
    assert not matching_rules("Window", "windowsill cushions")  # not "window seat", not "few"
    assert matching_rules("Window", "NO WINDOWS")[0].windows == {"count": "none"}


def test_colour_temperature() -> None:
    warm, cool = kelvin_rgb(2700), kelvin_rgb(6500)
    assert max(warm) == 1.0 and warm[2] < 0.5 * warm[0]
    assert min(cool) > 0.9


# --- built houses ----------------------------------------------------------------------------


def _build(catalogue, scene: str, attrs: list[tuple[str, str]], index: int = 1,
           seed: int = 0) -> House:
    description = Description(
        description_id=f"desc-{index:06d}", scene_type=scene,
        category=catalogue.category_of(scene),
        attributes=[Attribute(name=n, value=v) for n, v in attrs], text=f"a {scene}",
        backend="test", model="test", raw_output="")
    params = load_params()
    house, _ = build_house(description, "train", params.layout, seed, catalogue,
                           house_id=f"house-{index:06d}", body=Body.from_params(params))
    assert house is not None
    return house


def _window_holes(house: House) -> list:
    return [o for w in house.walls for o in w.openings if o.kind == "window"]


def _record(house: House, attribute: str):
    return next(r for r in house.realised_attributes if r.attribute == attribute)


def test_no_windows_means_no_windows(catalogue) -> None:
    for i in range(3):
        house = _build(catalogue, "bakery", [("Window", "no windows")], index=i)
        assert house.windows == [] and _window_holes(house) == []
        assert _record(house, "Window").matched


@pytest.mark.slow
def test_window_counts_follow_few_and_many(catalogue) -> None:
    counts = {}
    for word in ("few", "many"):
        total = 0
        for i in range(4):
            house = _build(catalogue, "office", [("Window", f"{word} windows"),
                                                 ("Number of Rooms", "two rooms")], index=i)
            per_room = {r.id: 0 for r in house.rooms}
            for hole in _window_holes(house):
                per_room[next(w.room_id for w in house.walls
                              if any(o.id == hole.id for o in w.openings))] += 1
            if word == "few":
                assert max(per_room.values()) <= 1
            total += len(_window_holes(house))
        counts[word] = total
    assert counts["many"] > 2 * counts["few"]


@pytest.mark.slow
def test_window_sills_and_tops_vary_with_seed_and_attribute(catalogue) -> None:
    frames = set()
    for i in range(6):
        house = _build(catalogue, "bedroom", [], index=i)
        frames |= {(h.bottom_m, h.top_m) for h in _window_holes(house)}
    assert len(frames) >= 3
    high = _build(catalogue, "bedroom", [("Window", "narrow clerestory")], index=9)
    holes = _window_holes(high)
    assert holes and all(h.bottom_m >= 1.7 and h.top_m - h.bottom_m >= 0.4 for h in holes)
    low = _build(catalogue, "bedroom", [("Window", "floor-to-ceiling")], index=9)
    assert all(h.bottom_m <= 0.1 and h.top_m >= 2.4 for h in _window_holes(low))


def test_lighting_brings_fixtures_and_the_light_record(catalogue) -> None:
    house = _build(catalogue, "dining room", [("Lighting", "crystal chandeliers")])
    types = {o.object_type for o in house.objects}
    assert {"crystal chandelier floor lamp", "crystal wall sconce"} & types
    light = house.lighting
    assert light.colour_temperature_k == 2900 and light.rgb == kelvin_rgb(2900)
    d = light.sun_direction
    assert math.isclose(d.x ** 2 + d.y ** 2 + d.z ** 2, 1.0, abs_tol=1e-3) and d.y > 0
    dusk = _build(catalogue, "dining room", [("Lighting", "golden-hour")])
    assert math.degrees(math.asin(dusk.lighting.sun_direction.y)) == pytest.approx(12, abs=0.05)
    assert dusk.lighting.colour_temperature_k == 2600


def test_fixtures_light_every_room(catalogue) -> None:
    house = _build(catalogue, "living room", [("Lighting", "industrial cage"),
                                              ("Number of Rooms", "three rooms")])
    lit = {o.room_id for o in house.objects if o.object_type == "caged wall light"}
    assert len(house.rooms) == 3 and len(lit) >= 2


def test_open_plan_is_one_room_or_wide_openings(catalogue) -> None:
    for i in range(3):
        house = _build(catalogue, "office", [("Configurations", "an open-plan layout")], index=i)
        assert len(house.rooms) == 1
    counted = _build(catalogue, "office", [("Configurations", "an open-plan layout"),
                                           ("Number of Rooms", "three rooms")])
    interior = [d for d in counted.doors if d.room1 is not None]
    assert len(counted.rooms) == 3 and any(d.width_m >= 2.0 for d in interior)


def test_window_seat_sits_under_a_window(catalogue) -> None:
    placed = 0
    for i in range(3):
        house = _build(catalogue, "living room", [("Configurations", "a window seat")], index=i)
        seats = [o for o in house.objects if o.object_type == window_seat_type()]
        for seat in seats:
            top = seat.position.y + seat.size.y / 2
            centre = ShapelyPoint(seat.position.x, seat.position.z)
            under = [w for w in house.windows if w.room_id == seat.room_id and w.sill_m > top
                     and _window_span(house, w).distance(centre) < 0.5]
            assert under, f"{house.house_id}: the window seat is under no window"
            placed += 1
        assert _record(house, "Configurations").matched == bool(seats)
    assert placed >= 2
    dark = _build(catalogue, "living room", [("Configurations", "a window seat"),
                                             ("Window", "no windows")])
    assert window_seat_type() not in {o.object_type for o in dark.objects}
    assert not _record(dark, "Configurations").matched  # the record does not claim it


def _window_span(house: House, window):
    """The window's line on the floor: its wall from offset to offset + width."""
    wall = next(w for w in house.walls if w.id == window.wall_id)
    hole = next(o for o in wall.openings if o.id == window.id)
    dx, dz = wall.end.x - wall.start.x, wall.end.z - wall.start.z
    length = math.hypot(dx, dz)
    ux, uz = dx / length, dz / length
    a = (wall.start.x + ux * hole.offset_m, wall.start.z + uz * hole.offset_m)
    b = (a[0] + ux * hole.width_m, a[1] + uz * hole.width_m)
    return LineString([a, b])


def test_attached_storage_room_and_l_shape(catalogue) -> None:
    house = _build(catalogue, "living room",
                   [("Number of Rooms", "a main room with an attached storage room")])
    storage = [r for r in house.rooms if r.room_type == load_storage_room().room_type]
    assert len(storage) == 1
    assert any(storage[0].id in (d.room0, d.room1) for d in house.doors)
    held = {o.object_type for o in house.objects if o.room_id == storage[0].id}
    assert held and held <= set(load_storage_room().objects)
    ell = _build(catalogue, "bedroom", [("Configurations", "an L-shaped layout")])
    main = Polygon([(p.x, p.z) for p in ell.rooms[0].floor_polygon])
    assert len(ell.rooms[0].floor_polygon) == 6 and main.area < main.envelope.area


def test_occupants_finishes_and_era(catalogue) -> None:
    house = _build(catalogue, "bedroom", [("Users of the Room", "children of various ages"),
                                          ("Flooring", "marble"),
                                          ("Wall Treatment", "exposed brick"),
                                          ("Era", "1920s")])
    types = {o.object_type for o in house.objects}
    assert {"toy chest", "kids' chair"} & types
    assert all(r.floor_material == "marble" for r in house.rooms)
    assert all(r.wall_material.endswith("exposed brick") for r in house.rooms)
    assert house.style == "art deco"
    assert all(r.matched for r in house.realised_attributes)


@pytest.mark.slow
def test_room_size_words_size_the_rooms(catalogue) -> None:
    def mean_area(word: str) -> float:
        areas = [Polygon([(p.x, p.z) for p in r.floor_polygon]).area
                 for i in range(4) for r in _build(catalogue, "office", [("Room Size", word)],
                                                   index=i).rooms]
        return sum(areas) / len(areas)

    assert mean_area("tiny") < 0.75 * mean_area("vast")


def test_borrowed_objects_reach_the_house(catalogue) -> None:
    house = _build(catalogue, "bakery", [(OBJECTS, "a grand piano")])
    assert "grand piano" in {o.object_type for o in house.objects}
    assert _record(house, OBJECTS).effect == "object: grand piano"


def test_effects_are_deterministic(catalogue) -> None:
    attrs = [("Window", "arched"), ("Lighting", "dim"), ("Configurations", "a window seat")]
    one = _build(catalogue, "living room", attrs, index=4, seed=7)
    two = _build(catalogue, "living room", attrs, index=4, seed=7)
    assert one.model_dump_json() == two.model_dump_json()


def test_free_text_nobody_planned_for_is_recorded_unmatched(catalogue) -> None:
    house = _build(catalogue, "bakery", [("Lighting", "whatever the owner likes"),
                                         ("Window", "no windows")])
    lighting = _record(house, "Lighting")
    assert not lighting.matched and lighting.effect == "none"
    assert [(a.name, a.value) for a in house.unmatched_attributes] == [
        ("Lighting", "whatever the owner likes")]
    assert house.lighting.source == "default"

    from pipeline.layout.stats import LayoutStats

    stats = LayoutStats()
    stats.add_house(house)
    overall = stats.metrics()["overall"]
    assert overall["attribute_values"] == 2 and overall["attribute_values_realised"] == 1
    assert overall["attribute_values_unmatched_share"] == 0.5
    assert overall["unmatched_values_top"] == {"Lighting: whatever the owner likes": 1}


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("attributes: {window: [{match: [x]}]}", "has no effect"),
        ("attributes: {window: [{match: [x], windows: {count: lots}}]}", "count"),
        ("attributes: {window: [{match: [x], plan: [moat]}]}", "unknown features"),
        ("attributes: {lighting: [{match: [x], lighting: {kelvin: 90}}]}", "kelvin"),
        ("attributes: {window: [{match: [x], colour: [red]}]}", "unknown keys"),
        ("window: []", "attributes must map"),
    ],
)
def test_a_bad_effects_file_is_one_clear_line(tmp_path, text: str, message: str) -> None:
    path = tmp_path / "effects.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match=message) as info:
        load_rules(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)
