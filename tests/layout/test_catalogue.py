"""The object catalogue (prompts/objects/*.yaml) and its loader, pipeline/scene/catalogue.py."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from pipeline.scene.catalogue import (
    DEFAULT_PROMPTS_DIR,
    Catalogue,
    CatalogueError,
    fits_on,
    load_catalogue,
)
from schemas.catalogue import CatalogueObject

PAPER_COUNTS = {"store": 16, "home": 21, "public spaces": 9, "leisure": 14, "working place": 21}
FLOOR = ("floor_wall", "floor_middle", "floor_corner")
LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


@pytest.fixture(scope="module")
def cat() -> Catalogue:
    return load_catalogue()


def all_objects(cat: Catalogue) -> list[tuple[str, CatalogueObject]]:
    return [(s, o) for s in cat.scene_types() for o in cat.scene(s).objects]


# ----- coverage -----------------------------------------------------------------------------


def test_81_scene_types_in_the_papers_five_categories(cat: Catalogue) -> None:
    assert len(cat.scene_types()) == 81
    assert len(set(cat.scene_types())) == 81
    counts = {c: 0 for c in PAPER_COUNTS}
    for s in cat.scene_types():
        counts[cat.category_of(s)] += 1
    assert counts == PAPER_COUNTS
    assert cat.category_of("TV studio") == "working place"
    assert cat.category_of("jewellery shop") == "store"
    assert cat.scene("TV studio").rooms[0] == "tv studio"
    with pytest.raises(KeyError):
        cat.category_of("spaceship")


def test_scene_types_agree_with_the_description_stage_list(cat: Catalogue) -> None:
    path = DEFAULT_PROMPTS_DIR / "describe" / "scene_types.yaml"
    if not path.is_file():
        pytest.skip("prompts/describe/scene_types.yaml not present")
    data = yaml.safe_load(path.read_text())
    theirs = {c["name"]: c["scene_types"] for c in data["categories"]}
    ours = {c: [s for s in cat.scene_types() if cat.category_of(s) == c] for c in PAPER_COUNTS}
    assert theirs == ours


def test_at_least_1500_distinct_base_types(cat: Catalogue) -> None:
    types = cat.distinct_types()
    assert len(types) >= 1500
    assert all(t == t.strip().lower() for t in types)


def test_every_scene_type_is_richly_furnished(cat: Catalogue) -> None:
    for s in cat.scene_types():
        objs = cat.scene(s).objects
        floor = sum(o.placement in FLOOR for o in objs)
        wall = sum(o.placement == "wall" for o in objs)
        small = sum(o.placement == "on_surface" for o in objs)
        assert len(objs) >= 25, s
        assert floor >= 8 and wall >= 3 and small >= 10, (s, floor, wall, small)
        # navigation targets: the box must overlap 0.3-2.0 m, so most floor objects are >= 30 cm
        tall_enough = sum(o.placement in FLOOR and o.size_cm.height[1] >= 30 for o in objs)
        assert tall_enough >= 8, s


def test_every_room_of_a_scene_type_has_its_own_furniture(cat: Catalogue) -> None:
    for s in cat.scene_types():
        scene = cat.scene(s)
        for room in scene.rooms:
            usable = [o for o in scene.objects if not o.rooms or room in o.rooms]
            assert sum(o.placement in FLOOR for o in usable) >= 3, (s, room)
            assert any(o.placement == "wall" for o in usable), (s, room)
            assert any(o.placement == "on_surface" for o in usable), (s, room)


# ----- consistency --------------------------------------------------------------------------


def test_every_small_object_fits_on_a_surface_that_holds_it(cat: Catalogue) -> None:
    for s in cat.scene_types():
        objs = {o.type: o for o in cat.scene(s).objects}
        holders: dict[str, list[CatalogueObject]] = {}
        for o in objs.values():
            for h in o.holds:
                holders.setdefault(h, []).append(o)
        for o in objs.values():
            if o.placement != "on_surface":
                continue
            assert holders.get(o.type), (s, o.type, "no holder")
            w, d = o.size_cm.width[1], o.size_cm.depth[1]
            assert any(
                (w <= h.size_cm.width[1] and d <= h.size_cm.depth[1])
                or (w <= h.size_cm.depth[1] and d <= h.size_cm.width[1])
                for h in holders[o.type]
            ), (s, o.type)
            assert all(fits_on(o, h) for h in holders[o.type]), (s, o.type)


def test_references_resolve_within_each_scene_type(cat: Catalogue) -> None:
    for s in cat.scene_types():
        scene = cat.scene(s)
        by_type = {o.type: o for o in scene.objects}
        assert len(by_type) == len(scene.objects), s
        for o in scene.objects:
            assert set(o.rooms) <= set(scene.rooms), (s, o.type)
            for h in o.holds:
                assert by_type[h].placement == "on_surface", (s, o.type, h)
            if o.relation is not None:
                assert o.relation.of in by_type and o.relation.of != o.type, (s, o.type)
            assert set(o.materials) <= set(cat.modifiers.materials), (s, o.type)
            assert set(o.colors) <= set(cat.modifiers.colors), (s, o.type)


def test_sizes_are_plausible(cat: Catalogue) -> None:
    objs = all_objects(cat)
    for s, o in objs:
        w, h, d = o.size_cm.width, o.size_cm.height, o.size_cm.depth
        if o.placement in FLOOR:
            assert h[1] <= 300 and w[1] <= 500 and d[1] <= 500, (s, o.type)
            assert min(w[1], d[1]) >= 15, (s, o.type)  # stands on its own footprint
        elif o.placement == "wall":
            assert d[1] <= 120 and h[1] <= 400 and w[1] <= 500, (s, o.type)
        else:
            assert max(w[1], d[1]) <= 160 and h[1] <= 110, (s, o.type)
    walls = [o for _, o in objs if o.placement == "wall"]
    shallow = sum(o.size_cm.depth[1] <= 20 for o in walls)
    assert shallow / len(walls) >= 0.8  # wall things are mostly flat


@pytest.mark.parametrize(
    ("scene_type", "obj_type", "width", "height", "depth"),
    [
        ("bakery", "cash register", (30, 50), (20, 45), (30, 50)),
        ("hospital room", "hospital bed", (90, 110), (50, 100), (200, 230)),
        ("concert hall", "grand piano", (140, 160), (95, 110), (180, 280)),
        ("bookstore", "coffee mug", (6, 14), (8, 13), (6, 12)),
        ("kitchen", "refrigerator", (60, 95), (160, 200), (60, 80)),
        ("bedroom", "double bed", (130, 210), (60, 140), (190, 230)),
    ],
)
def test_known_objects_have_real_world_sizes(cat: Catalogue, scene_type: str, obj_type: str,
                                             width: tuple[float, float],
                                             height: tuple[float, float],
                                             depth: tuple[float, float]) -> None:
    size = cat.object(scene_type, obj_type).size_cm
    for (lo, hi), (a, b) in ((width, size.width), (height, size.height), (depth, size.depth)):
        assert lo <= a <= b <= hi, (obj_type, size)


def test_no_placement_contradictions(cat: Catalogue) -> None:
    for s, o in all_objects(cat):
        if "microwave" in o.type:
            assert o.placement == "on_surface", (s, o.type)
        if "wardrobe" in o.type:
            assert o.placement == "floor_wall", (s, o.type)
        if o.shape == "rug":
            assert o.size_cm.height[1] <= 15, (s, o.type)
        if o.type.endswith(("chandelier", "ceiling light", "ceiling fan")):
            pytest.fail(f"{s}: {o.type}: ceiling fixtures have no placement in the schema")


# ----- modifiers ----------------------------------------------------------------------------


def test_modifier_pools_meet_their_minimum_sizes(cat: Catalogue) -> None:
    mods = cat.modifiers
    assert len(mods.materials) >= 40 and len(mods.colors) >= 40 and len(mods.styles) >= 40
    for name in ("rustic", "victorian", "industrial", "mid-century", "scandinavian", "art deco"):
        assert name in mods.styles
    assert mods.rgb_of("oak") == mods.materials["oak"].rgb
    assert all(0 <= c <= 1 for rgb in mods.colors.values() for c in rgb)


def test_keyword_map_covers_the_papers_example_attribute_values(cat: Catalogue) -> None:
    kmap = cat.modifiers.keyword_map
    for word in ("victorian", "rustic", "industrial", "contemporary", "modern", "warm ambient",
                 "bright", "soft and cushioned", "hard", "artistic paintings", "calming color"):
        assert word in kmap, word
    assert kmap["farmhouse"].style in ("rustic", "farmhouse")
    assert kmap["chrome"].materials == ["chrome"]
    assert set(kmap["pastel"].colors) >= {"pastel pink", "mint green", "baby blue"}


def test_modifiers_and_base_types_yield_tens_of_thousands_of_names(cat: Catalogue) -> None:
    names = set()
    for _, o in all_objects(cat):
        for style in cat.modifiers.styles.values():
            for material in style.materials:
                names.add(f"{material} {o.type}")
            for color in style.colors:
                names.add(f"{color} {o.type}")
    assert len(names) >= 50_000


# ----- loader behaviour ---------------------------------------------------------------------


def test_the_loaded_catalogue_is_cached_per_path(cat: Catalogue) -> None:
    assert load_catalogue() is cat
    assert load_catalogue(DEFAULT_PROMPTS_DIR / ".." / "prompts") is cat


def _copy_prompts(tmp_path: Path) -> Path:
    dst = tmp_path / "prompts" / "objects"
    shutil.copytree(DEFAULT_PROMPTS_DIR / "objects", dst)
    return tmp_path / "prompts"


def _edit(prompts: Path, name: str, change: Callable[[dict[str, Any]], None]) -> None:
    path = prompts / "objects" / name
    data = yaml.load(path.read_text(), Loader=LOADER)
    change(data)
    path.write_text(yaml.dump(data, Dumper=DUMPER, sort_keys=False))


def _bakery(data: dict[str, Any], obj_type: str) -> dict[str, Any]:
    return next(o for o in data["scene_types"]["bakery"]["objects"] if o["type"] == obj_type)


def _set(obj: dict[str, Any], key: str, value: Any) -> None:
    obj[key] = value


BROKEN_STORE = {
    "bad size": (lambda d: _set(_bakery(d, "bread rack")["size_cm"], "width", [120, 60]),
                 ["bread rack", "size_cm", "width"]),
    "unknown field": (lambda d: _set(_bakery(d, "bread rack"), "colour", ["red"]),
                      ["bread rack", "colour"]),
    "bad placement": (lambda d: _set(_bakery(d, "bread rack"), "placement", "ceiling"),
                      ["bread rack", "placement"]),
    "missing holder target": (lambda d: _bakery(d, "bread rack")["holds"].append("unicorn"),
                              ["bread rack", "holds", "unicorn"]),
    "relation to nothing": (lambda d: _set(_bakery(d, "bistro chair"), "relation",
                                           {"kind": "around", "of": "dining table"}),
                            ["bistro chair", "relation.of"]),
    "unknown material": (lambda d: _set(_bakery(d, "bread rack"), "materials", ["adamantium"]),
                         ["bread rack", "materials", "adamantium"]),
    "unknown room": (lambda d: _set(_bakery(d, "bread rack"), "rooms", ["ballroom"]),
                     ["bread rack", "rooms", "ballroom"]),
    "too big to hold": (lambda d: _set(_bakery(d, "cake stand")["size_cm"], "width", [25, 500]),
                        ["holds", "cake stand", "too big"]),
    "orphan small object": (lambda d: d["scene_types"]["bakery"]["objects"].append(
        {"type": "lonely spoon", "size_cm": {"width": [2, 3], "height": [1, 2], "depth": [15, 18]},
         "placement": "on_surface", "shape": "box"}), ["lonely spoon", "no surface holds"]),
    "missing scene type": (lambda d: d["scene_types"].pop("deli"), ["scene_types", "deli"]),
    "extra scene type": (lambda d: _set(d["scene_types"], "pet shop",
                                        d["scene_types"]["bakery"]), ["scene_types", "pet shop"]),
}


@pytest.mark.parametrize("case", sorted(BROKEN_STORE))
@pytest.mark.slow
def test_a_broken_store_file_names_the_file_and_field(tmp_path: Path, case: str) -> None:
    change, words = BROKEN_STORE[case]
    prompts = _copy_prompts(tmp_path)
    _edit(prompts, "store.yaml", change)
    with pytest.raises(CatalogueError) as err:
        load_catalogue(prompts)
    message = str(err.value)
    assert "store.yaml" in message
    for word in words:
        assert word in message, (word, message)
    if case not in ("missing scene type", "extra scene type"):
        assert err.value.scene_type == "bakery"


def test_a_broken_modifier_file_names_the_style_and_colour(tmp_path: Path) -> None:
    prompts = _copy_prompts(tmp_path)
    _edit(prompts, "modifiers.yaml",
          lambda d: d["styles"]["rustic"]["colors"].append("octarine"))
    with pytest.raises(CatalogueError, match=r"modifiers\.yaml.*styles\.rustic\.colors.*octarine"):
        load_catalogue(prompts)


def test_too_small_modifier_pool_is_rejected(tmp_path: Path) -> None:
    prompts = _copy_prompts(tmp_path)
    _edit(prompts, "modifiers.yaml",
          lambda d: _set(d, "colors", dict(list(d["colors"].items())[:10])))
    with pytest.raises(CatalogueError, match=r"modifiers\.yaml.*colors"):
        load_catalogue(prompts)


def test_a_stray_catalogue_file_is_rejected(tmp_path: Path) -> None:
    prompts = _copy_prompts(tmp_path)
    (prompts / "objects" / "spaceships.yaml").write_text("category: space\nscene_types: {}\n")
    with pytest.raises(CatalogueError, match="spaceships.yaml"):
        load_catalogue(prompts)
