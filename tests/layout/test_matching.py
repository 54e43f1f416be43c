"""Matching catalogue objects to library models (pipeline/layout/matching.py) and drawing them
(pipeline/scene/library.py, meshes.py): text, size and placement ranking, bounded
stretch, determinism, the house JSON fields, textured meshes that fill the object's box, and
the flat places small objects stand on."""

from __future__ import annotations

import dataclasses
import itertools
import json
import random
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from pipeline.config import MatchParams
from pipeline.layout.matching import (
    Matcher,
    fit_size,
    load_vocabulary,
    match_table,
    stretch_of,
)
from pipeline.parquet import write_records
from pipeline.scene.library import (
    ModelLibrary,
    axes_matrix,
    fitted_mesh,
    open_library,
    turned,
    turned_dims,
    unit_surfaces,
)
from pipeline.scene.meshes import local_mesh, object_mesh, support_surfaces
from schemas.asset import AssetRecord
from schemas.catalogue import CatalogueObject
from schemas.house import HouseObject, Vec3


def entry(type_: str, size=((70, 90), (80, 100), (70, 90)), placement="floor_wall",
          shape="chair") -> CatalogueObject:
    (w, h, d) = size
    return CatalogueObject.model_validate({
        "type": type_, "placement": placement, "shape": shape,
        "size_cm": {"width": list(w), "height": list(h), "depth": list(d)}})


def model(asset_id: str, name: str, dims=(0.8, 0.9, 0.8), category="Living room",
          tags=(), placement="floor", door=False) -> AssetRecord:
    return AssetRecord(asset_id=asset_id, library="tiny", source_id=asset_id, name=name,
                       category=category, tags=list(tags), width_m=dims[0], height_m=dims[1],
                       depth_m=dims[2], elevation_m=0.0, door_or_window=door,
                       placement="opening" if door else placement, licence="cc0-1.0",
                       licence_text="CC0", creator="tests", source_sha256="0" * 64,
                       source_triangles=12, triangles=12, textures=0,
                       model_path=f"models/{asset_id}.glb")


TINY = [
    model("t.armchair", "Armchair", tags=["Seat"]),
    model("t.chair_table", "Chair table", dims=(0.8, 0.75, 0.8), category="Kitchen"),
    model("t.chair", "Chair", dims=(0.45, 0.9, 0.5), tags=["Seat"]),
    model("t.tv", "Television", dims=(1.1, 0.7, 0.1), tags=["TV", "Electronics"],
          placement="surface"),
    model("t.phone", "Phone", dims=(0.2, 0.1, 0.2), tags=["Telephone"], placement="surface"),
    model("t.door", "Door", dims=(0.9, 2.1, 0.15), category="Doors and windows", door=True),
    model("t.bookcase", "Bookcase", dims=(1.0, 1.9, 0.4), tags=["Shelf"]),
]


def table(entries, models=TINY, threshold=0.5):
    return match_table(entries, models, ["bedroom", "lobby"], threshold, 1.5)


def test_armchair_finds_the_armchair_not_the_chair_table():
    got = table([entry("armchair"), entry("lobby armchair")])
    assert got["armchair"].asset_id == "t.armchair"
    assert got["lobby armchair"].asset_id == "t.armchair"


def test_head_noun_decides_a_desk_phone_is_no_tv():
    phone = entry("desk phone", size=((18, 22), (8, 12), (18, 22)), placement="on_surface",
                  shape="machine")
    got = table([phone], models=[m for m in TINY if m.asset_id != "t.phone"])
    assert got["desk phone"] is None
    assert table([phone])["desk phone"].asset_id == "t.phone"


def test_door_models_never_match_objects():
    doors = [entry("door", size=((80, 100), (200, 220), (10, 20))),
             entry("door stop", size=((5, 10), (2, 5), (5, 10)), placement="on_surface")]
    got = table(doors, threshold=0.0)
    assert all(m is None or m.asset_id != "t.door" for m in got.values())


def test_aspect_mismatch_is_penalised():
    # a long low bench is not drawn with a tall narrow bookcase, whatever the words
    tall = [model("t.case", "Bench case", dims=(0.5, 1.9, 0.4))]
    bench = entry("case bench", size=((150, 180), (40, 50), (40, 50)), shape="bench")
    assert table([bench], models=tall)["case bench"] is None


def test_synonyms_and_plurals_meet_on_both_sides():
    got = table([entry("lobby couch", size=((180, 220), (80, 90), (80, 95)), shape="sofa"),
                 entry("storage shelves", size=((90, 110), (180, 200), (35, 45)),
                       shape="shelf")],
                models=[model("t.sofa", "Sofa 3 seats", dims=(2.0, 0.85, 0.9)), *TINY])
    assert got["lobby couch"].asset_id == "t.sofa"
    assert got["storage shelves"].asset_id == "t.bookcase"


def test_table_is_deterministic_whatever_the_order_of_models():
    entries = [entry("armchair"), entry("chair"), entry("reading chair")]
    first = table(entries)
    shuffled = TINY[:]
    random.Random(3).shuffle(shuffled)
    assert table(list(reversed(entries)), models=shuffled) == first


# A labelled set: real Sweet Home 3D names, tags and sizes; real catalogue types. True pairs
# must match that model, false pairs must not (the type stays procedural or takes another).
LABELLED_MODELS = [
    model("r.clothes_rack", "Clothes rack", (1.3, 1.7, 0.5), "Bedroom", ["Clothes"]),
    model("r.bread_box", "Bread box", (0.56, 0.28, 0.28), "Kitchen", [], "floor"),
    model("r.washer", "Clothes washer", (0.6, 0.85, 0.6), "Bathroom", ["Appliance", "Laundry"]),
    model("r.printer", "Inkjet printer and scanner", (0.45, 0.2, 0.35), "Office", ["Computer"],
          "surface"),
    model("r.towel_holder", "Paper towel holder", (0.3, 0.15, 0.12), "Kitchen", [], "surface"),
    model("r.fridge", "Fridge", (0.6, 1.8, 0.65), "Kitchen", ["Appliance"]),
    model("r.office_chair", "Office chair", (0.6, 1.0, 0.6), "Office", ["Seat"]),
    model("r.bar_stool", "Bar stool", (0.4, 0.75, 0.4), "Kitchen", ["Seat"]),
    model("r.coffee_table", "Coffee table", (1.2, 0.45, 0.6), "Living room", []),
    model("r.bookcase", "Bookcase", (1.0, 1.9, 0.4), "Living room", ["Shelf"]),
    model("r.tv", "Flat screen TV", (1.1, 0.7, 0.08), "Living room", ["Television"], "wall"),
    model("r.table_lamp", "Desk lamp", (0.2, 0.45, 0.2), "Lights", [], "surface"),
    model("r.book", "Book", (0.28, 0.024, 0.18), "Miscellaneous", [], "surface"),  # lies open
    model("r.laptop", "Laptop", (0.34, 0.27, 0.25), "Office", [], "surface"),  # open
    model("r.stapler", "Stapler", (0.03, 0.035, 0.115), "Office", [], "surface"),  # along z
    model("r.rug", "Rug", (2.0, 0.01, 1.4), "Living room", [], "floor"),
    model("r.handbag", "Handbag", (0.26, 0.19, 0.12), "Bedroom", [], "surface"),
    model("r.keyboard", "Keyboard", (0.8, 0.08, 0.25), "Living room", [], "floor"),
    model("r.stool", "Stool", (0.4, 0.45, 0.4), "Kitchen", [], "floor"),
    # Infinigen's bottle (prompts/assets/infinigen.yaml): tags of several words name what
    # else it may be, not a kind qualifying it
    model("r.gen_bottle", "bottle", (0.09, 0.2, 0.09), "Kitchen",
          ["bottle", "water bottle", "wine bottle", "plastic bottle", "drink bottle"], "surface"),
]
LABELLED = [
    ("stockroom garment rack", ((120, 160), (150, 180), (45, 60)), "floor_wall", "r.clothes_rack",
     True),
    ("magazine display rack", ((60, 90), (120, 160), (30, 45)), "floor_wall", "r.clothes_rack",
     False),
    ("shoe box", ((30, 35), (10, 13), (18, 22)), "on_surface", "r.bread_box", False),
    ("under-bar glass washer", ((55, 60), (80, 85), (55, 60)), "floor_wall", "r.washer", False),
    ("barcode scanner", ((15, 25), (10, 20), (15, 25)), "on_surface", "r.printer", False),
    ("scalpel holder", ((10, 15), (10, 15), (8, 10)), "on_surface", "r.towel_holder", False),
    ("lab refrigerator", ((60, 70), (170, 190), (60, 70)), "floor_wall", "r.fridge", True),
    ("nurse office chair", ((55, 65), (90, 115), (55, 65)), "floor_middle", "r.office_chair",
     True),
    ("restaurant bar stool", ((35, 45), (70, 80), (35, 45)), "floor_middle", "r.bar_stool", True),
    ("lobby coffee table", ((100, 130), (40, 50), (50, 70)), "floor_middle", "r.coffee_table",
     True),
    ("library bookshelf", ((90, 120), (180, 200), (30, 40)), "floor_wall", "r.bookcase", True),
    ("break room tv", ((100, 130), (60, 80), (5, 10)), "wall", "r.tv", True),
    ("desk phone", ((18, 22), (8, 12), (18, 22)), "on_surface", "r.tv", False),
    ("decorative table lamp", ((20, 30), (40, 60), (20, 30)), "on_surface", "r.table_lamp", True),
    # a side thin on one of them only counts: the lying book's 2.4 cm never becomes 28
    ("cookbook", ((20, 25), (26, 30), (3, 4)), "on_surface", "r.book", False),
    ("recipe book", ((20, 28), (3, 5), (15, 22)), "on_surface", "r.book", True),
    ("laptop", ((30, 38), (2, 3), (22, 26)), "on_surface", "r.laptop", False),  # closed
    ("living room rug", ((180, 220), (1, 2), (120, 150)), "floor_middle", "r.rug", True),
    # a stapler has no front: its model turns a quarter to lie along the desk's width
    ("desk stapler", ((15, 20), (6, 8), (4, 5)), "on_surface", "r.stapler", True),
    ("fertilizer bag", ((40, 50), (60, 70), (15, 20)), "on_surface", "r.handbag", False),
    ("leather handbag", ((25, 30), (18, 22), (10, 14)), "on_surface", "r.handbag", True),
    # the Keyboard model is a synthesizer's (asset_match.yaml model_names)
    ("computer keyboard", ((40, 45), (2, 4), (12, 15)), "on_surface", "r.keyboard", False),
    ("synthesizer keyboard", ((90, 100), (8, 12), (25, 35)), "floor_middle", "r.keyboard",
     True),
    # what a type says comes with it must be there, if models are named after it
    ("coffee table with stools", ((100, 130), (40, 50), (50, 70)), "floor_middle",
     "r.coffee_table", False),
    ("coffee table with glass top", ((100, 130), (40, 50), (50, 70)), "floor_middle",
     "r.coffee_table", True),
    # "water bottle" among a model's tags says what else it may be: no conflict with the
    # detergent (a one-word tag still qualifies: the clothes rack is no magazine rack, above)
    ("detergent bottle", ((12, 18), (25, 32), (8, 12)), "on_surface", "r.gen_bottle", True),
]


@pytest.mark.parametrize(("type_", "size", "placement", "asset_id", "right"), LABELLED)
def test_labelled_pairs(type_, size, placement, asset_id, right):
    vocab = load_vocabulary()
    names = {"r.keyboard": vocab.model_names["katorlegaz.midi_keyboard"]}
    named = dataclasses.replace(vocab, model_names=names)
    got = match_table([entry(type_, size, placement)], LABELLED_MODELS, ["bedroom", "lobby"],
                      0.5, 1.5, named)[type_]
    if right:
        assert got is not None and got.asset_id == asset_id
    else:
        assert got is None or got.asset_id != asset_id


def test_vocabulary_file_is_consistent():
    vocab = load_vocabulary()
    assert vocab.tokens("Chests of drawers") == ["dresser"]
    assert vocab.tokens("TV couches") == ["television", "sofa"]
    assert vocab.head("drum of oil") == "drum"
    assert vocab.head("bedside nightstand") == "nightstand"


# ----- fitting --------------------------------------------------------------------------


def test_fitted_size_stays_in_the_box_and_within_the_stretch_bound():
    rng = np.random.default_rng(0)
    for _ in range(500):
        dims = tuple(rng.uniform(0.01, 3.0, 3))
        target = tuple(rng.uniform(0.01, 3.0, 3))
        k = float(rng.uniform(1.0, 2.0))
        got = fit_size(dims, target, k)
        assert all(g <= t + 1e-4 for g, t in zip(got, target, strict=True))
        assert stretch_of(dims, got) <= k * (1 + 1e-3)


def test_a_model_of_the_right_proportions_takes_the_drawn_size():
    assert fit_size((1.0, 2.0, 0.5), (0.9, 1.8, 0.45), 1.5) == (0.9, 1.8, 0.45)
    # twice as deep as the model's proportions allow: the depth stays, the rest shrinks
    w, h, d = fit_size((1.0, 1.0, 1.0), (2.0, 2.0, 1.0), 1.5)
    assert d == 1.0 and w == pytest.approx(1.5) and h == pytest.approx(1.5)


# ----- a tiny library on disk ----------------------------------------------------------


def _textured_box(extents) -> trimesh.Trimesh:
    mesh = trimesh.creation.box(extents=extents)
    uv = np.random.default_rng(0).uniform(0, 1, (len(mesh.vertices), 2))
    image = Image.fromarray(np.full((4, 4, 3), (200, 40, 40), np.uint8))
    mesh.visual = trimesh.visual.TextureVisuals(uv=uv, image=image)
    return mesh


def _table_mesh(w, h, d) -> trimesh.Trimesh:
    """A table model: a top and four legs, off-centre in its own file."""
    mesh = local_mesh("table", (w, h, d), (0.5, 0.3, 0.1))
    mesh.apply_translation((3.0, 1.0, -2.0))
    return mesh


def write_library(root: Path, models: list[AssetRecord],
                  meshes: dict[str, trimesh.Trimesh]) -> Path:
    (root / "models").mkdir(parents=True)
    write_records(root / "index.parquet", AssetRecord, models)
    for asset_id, mesh in meshes.items():
        mesh.export(root / "models" / f"{asset_id}.glb")
    return root


@pytest.fixture
def library(tmp_path) -> ModelLibrary:
    models = [model("t.armchair", "Armchair", (0.8, 0.9, 0.8)),
              model("t.table", "Table", (1.2, 0.75, 0.8))]
    root = write_library(tmp_path / "assets", models, {
        "t.armchair": _textured_box((0.8, 0.9, 0.8)), "t.table": _table_mesh(1.2, 0.75, 0.8)})
    lib = open_library(root)
    assert lib is not None
    return lib


@pytest.fixture(scope="module")
def real_catalogue():
    from pipeline.scene.catalogue import load_catalogue

    return load_catalogue()


def obj(asset_id=None, size=(0.6, 0.8, 0.7), yaw=90) -> HouseObject:
    return HouseObject(
        id="room-0/armchair-0", object_type="armchair", name="oak armchair", room_id="room-0",
        position=Vec3(x=2.0, y=size[1] / 2, z=3.0), yaw_deg=yaw,
        size=Vec3(x=size[0], y=size[1], z=size[2]), support="floor", placement="floor_wall",
        shape="chair", material="oak", rgb=(0.5, 0.3, 0.1), asset_id=asset_id,
        asset_library="tiny" if asset_id else None, match_score=0.9 if asset_id else None)


def test_a_turned_stapler_is_drawn_along_its_box(library, tmp_path):
    models = [model("t.stapler", "Stapler", (0.03, 0.035, 0.115), "Office", [], "surface")]
    got = match_table([entry("stapler", ((15, 20), (6, 8), (4, 5)), "on_surface")], models,
                      [], 0.5, 1.5)["stapler"]
    assert got is not None and got.axes == "zyx"
    assert got.dims_m == (0.115, 0.035, 0.03)
    root = write_library(tmp_path / "lib", models,
                         {"t.stapler": _textured_box((0.03, 0.035, 0.115))})
    size = fit_size(got.dims_m, (0.17, 0.07, 0.045), 1.5)
    o = obj("t.stapler", size=size, yaw=0).model_copy(update={"asset_axes": got.axes})
    back = HouseObject.model_validate_json(o.model_dump_json())
    assert back.asset_axes == "zyx"
    mesh = object_mesh(back, root)
    assert mesh.extents == pytest.approx(size, abs=1e-6)


def test_a_closed_factory_book_stands_where_the_catalogue_stands_a_book():
    """A book lying closed (Infinigen's BookFactory, any_pose_factories) draws a paperback the
    catalogue stands upright; a library's book, turned about the vertical only, does not."""
    lying = (0.12, 0.025, 0.19)
    factory_book = model("infinigen.book_0001", "Book", lying, "Miscellaneous", ["book"],
                         "surface").model_copy(update={"factory": "BookFactory", "seed": 1})
    library_book = model("t.book", "Book", lying, "Miscellaneous", ["book"], "surface")
    standing = entry("paperback novel", ((11, 13), (18, 20), (2, 3)), "on_surface", "book")
    got = match_table([standing], [factory_book], [], 0.5, 1.5)["paperback novel"]
    assert got is not None and got.asset_id == "infinigen.book_0001"
    assert got.axes != "xyz" and got.dims_m[1] == pytest.approx(0.19)
    assert match_table([standing], [library_book], [], 0.5, 1.5)["paperback novel"] is None


def test_axes_turn_a_model_and_never_mirror_it():
    for axes in ("xyz", "zyx", "xzy", "yxz", "yzx", "zxy"):
        rot = axes_matrix(axes)
        assert np.linalg.det(rot) == pytest.approx(1.0)
        box = trimesh.creation.box(extents=(0.1, 0.2, 0.3))
        assert tuple(turned(box, axes).extents) == pytest.approx(
            turned_dims((0.1, 0.2, 0.3), axes))
    with pytest.raises(ValueError, match="not a permutation"):
        axes_matrix("xxz")


def test_house_json_records_the_match():
    o = obj("t.armchair")
    back = HouseObject.model_validate_json(o.model_dump_json())
    assert (back.asset_id, back.asset_library, back.match_score) == ("t.armchair", "tiny", 0.9)
    assert json.loads(obj().model_dump_json())["asset_id"] is None


def test_library_mesh_is_textured_and_fills_the_box_exactly(library, tmp_path):
    o = obj("t.armchair")
    mesh = object_mesh(o, assets_dir=tmp_path / "assets")
    assert mesh.visual.kind == "texture"
    # yaw 90: width along z, depth along x
    assert np.allclose(mesh.extents, [0.7, 0.8, 0.6], atol=1e-6)
    assert np.allclose(mesh.bounds[0], [2.0 - 0.35, 0.0, 3.0 - 0.3], atol=1e-6)


def test_missing_library_is_one_clear_line(tmp_path):
    with pytest.raises(FileNotFoundError, match="asset index"):
        object_mesh(obj("t.armchair"), assets_dir=tmp_path / "nowhere")


def test_things_stand_on_the_model_top_not_inside_it(library):
    unit = library.surfaces("t.table")
    assert len(unit) == 1 and unit[0].y == pytest.approx(1.0, abs=1e-6)
    table_obj = obj("t.table", size=(1.2, 0.75, 0.8), yaw=0)
    (top,) = support_surfaces(table_obj, unit)
    assert top.y == pytest.approx(0.75, abs=1e-6)
    assert top.x1 - top.x0 > 1.0 and top.z1 - top.z0 > 0.6


def test_shelf_levels_are_found_on_a_model():
    shelf = fitted_mesh(local_mesh("rack", (1.0, 1.8, 0.4), (0.5, 0.5, 0.5)), (1, 1, 1))
    levels = sorted(round(s.y, 2) for s in unit_surfaces(shelf))
    assert len(levels) >= 4 and levels[-1] == 1.0


def test_furnished_objects_use_the_matcher(library, real_catalogue):
    from pipeline.layout.furnish import make_items
    from pipeline.layout.naming import Namer
    from pipeline.layout.select import Pick
    from schemas.house import Room

    entries = [o for s in real_catalogue.scene_types() for o in real_catalogue.scene(s).objects]
    armchair = next(e for e in entries if e.type == "reading armchair")
    matcher = Matcher({"reading armchair": table([armchair], models=library.models)[
        "reading armchair"]}, library, 1.5)
    room = Room(id="room-0", room_type="bedroom", floor_polygon=[], floor_material="oak",
                floor_rgb=(0.5, 0.5, 0.5), wall_material="paint", wall_rgb=(0.9, 0.9, 0.9))
    namer = Namer(real_catalogue.modifiers, None, [], [])
    items = make_items(room, [Pick(entry=armchair, count=1)], namer, np.random.default_rng(0),
                       matcher)
    (item,) = items
    assert item.match is not None and item.match.asset_id == "t.armchair"
    assert stretch_of(item.match.dims_m, item.size) <= 1.5 + 1e-3


def test_build_matcher_off_or_without_library_matches_nothing(real_catalogue):
    from pipeline.layout.matching import build_matcher

    m = build_matcher(None, real_catalogue, MatchParams())
    assert m.table and all(v is None for v in m.table.values())


def test_match_pairs_are_stable_in_itertools_order():
    # the table does not depend on the order entries come in
    entries = [entry("armchair"), entry("chair"), entry("bookcase", ((90, 110), (180, 200),
                                                                      (35, 45)), shape="shelf")]
    tables = [table(list(p)) for p in itertools.permutations(entries)]
    assert all(t == tables[0] for t in tables)


# ----- doors and windows -------------------------------------------------------------------


def test_openings_take_the_nearest_proportion_within_the_stretch_bound():
    from pipeline.layout.matching import pick_opening_model

    frames = [model("t.frame", "Door frame", (0.92, 2.08, 0.1), door=True)]
    windows = [model("t.small", "Small window", (0.9, 1.3, 0.3), door=True),
               model("t.wide", "Double window", (1.3, 1.3, 0.3), door=True)]
    assert pick_opening_model(frames, 1.0, 2.1, 1.5).asset_id == "t.frame"
    assert pick_opening_model(frames, 2.0, 2.1, 1.5) is None  # a double door: 2.2x wider
    assert pick_opening_model(windows, 1.35, 1.2, 1.5).asset_id == "t.wide"
    assert pick_opening_model(windows, 0.8, 1.2, 1.5).asset_id == "t.small"


def frame_model_mesh(w=0.92, h=2.08, d=0.1, post=0.06) -> trimesh.Trimesh:
    """A door frame: two posts and a lintel around a (w - 2 post) x (h - post) passage."""
    parts = [trimesh.creation.box(extents=(post, h, d)) for _ in range(2)]
    parts[0].apply_translation((-(w - post) / 2, h / 2, 0))
    parts[1].apply_translation(((w - post) / 2, h / 2, 0))
    lintel = trimesh.creation.box(extents=(w - 2 * post, post, d))
    lintel.apply_translation((0, h - post / 2, 0))
    mesh = trimesh.util.concatenate([*parts, lintel])
    textured = _textured_box((1, 1, 1))
    mesh.visual = trimesh.visual.TextureVisuals(
        uv=np.random.default_rng(0).uniform(0, 1, (len(mesh.vertices), 2)),
        image=textured.visual.material.image)
    return mesh


def test_opening_models_fill_the_holes_of_a_real_house(tmp_path):
    from pipeline.layout.matching import with_opening_models
    from pipeline.scene.house import house_meshes
    from pipeline.scene.library import FRAME_PROUD_M
    from tests.support.houses import real_houses

    models = [model("t.frame", "Door frame", (0.92, 2.08, 0.1), door=True),
              model("t.slab", "Door frame slab", (0.92, 2.08, 0.1), door=True),  # no passage
              model("t.window", "Window", (1.2, 1.2, 0.3), door=True),
              model("t.round", "Round window", (1.2, 1.2, 0.3), door=True)]
    meshes_of = {m.asset_id: _textured_box((m.width_m, m.height_m, m.depth_m)) for m in models}
    meshes_of["t.frame"] = frame_model_mesh()
    root = write_library(tmp_path / "assets", models, meshes_of)
    house = with_opening_models(real_houses(1, "match")[0], open_library(root), 1.5)
    assert any(d.asset_id == "t.frame" for d in house.doors)
    assert all(d.asset_id in ("t.frame", None) for d in house.doors)
    assert all(w.asset_id in ("t.window", None) for w in house.windows)
    walls = {w.id: w for w in house.walls}
    meshes = {m.id: m for m in house_meshes(house, assets_dir=root)}
    passage = (0.92 - 0.12, 2.08 - 0.06)
    for d in house.doors:
        if d.asset_id is None:
            assert d.width_m / d.height_m / (passage[0] / passage[1]) > 1.5
            continue
        mesh = meshes[f"{d.wall0}/{d.id}"].mesh
        assert mesh.visual.kind == "texture"
        wall = walls[d.wall0]
        along = np.array([wall.end.x - wall.start.x, wall.end.z - wall.start.z])
        along /= np.linalg.norm(along)
        # the frame in the door's own frame: u along the wall from its centre, y up, n across
        rel = mesh.vertices[:, [0, 2]] - [d.position.x, d.position.z]
        u, n = rel @ along, rel @ np.array([-along[1], along[0]])
        y = mesh.vertices[:, 1]
        assert y.min() == pytest.approx(0.0, abs=1e-6)
        # its clear passage is the door's hole, FRAME_PROUD_M inside it; posts and lintel
        # lie in the wall around the hole
        tri_u, tri_y = u[mesh.faces], y[mesh.faces]
        post = np.abs(tri_u).min(axis=1)
        in_passage = (post < d.width_m / 2 - FRAME_PROUD_M - 1e-6) & \
            (tri_y.min(axis=1) < d.height_m - FRAME_PROUD_M - 1e-6)
        assert not in_passage.any()
        assert u.min() < -d.width_m / 2 and u.max() > d.width_m / 2 and y.max() > d.height_m
        assert np.abs(u).min() == pytest.approx(d.width_m / 2 - FRAME_PROUD_M, abs=1e-6)
        assert n.max() - n.min() == pytest.approx(wall.thickness_m + 2 * FRAME_PROUD_M,
                                                  abs=1e-6)


def test_face_colours_of_a_textured_mesh_with_short_uv():
    from pipeline.sim.world import face_colours

    mesh = _textured_box((1.0, 1.0, 1.0))
    mesh.visual = trimesh.visual.TextureVisuals(uv=mesh.visual.uv[:4],
                                                image=mesh.visual.material.image)
    colours = face_colours(mesh)
    assert colours.shape == (len(mesh.faces), 4)


def test_head_noun_comes_before_a_preposition():
    vocab = load_vocabulary()
    assert vocab.head("laptop on table") == "laptop"
    assert vocab.head("bud vase with rose") == "vase"
    assert vocab.tokens("laptop on table") == ["laptop", "table"]
    got = table([entry("laptop on table", ((30, 40), (2, 3), (20, 30)), "on_surface", "box")],
                models=[model("t.table", "Table", (0.35, 0.05, 0.25), placement="surface")],
                threshold=0.0)["laptop on table"]
    assert got is None or got.score < 0.5


def test_face_colours_of_a_textured_mesh_without_uv():
    from pipeline.sim.world import face_colours

    mesh = _textured_box((1.0, 1.0, 1.0))
    mesh.visual = trimesh.visual.TextureVisuals(uv=None, image=mesh.visual.material.image)
    assert face_colours(mesh).shape == (len(mesh.faces), 4)


REAL_ASSETS = Path(__file__).resolve().parents[2] / "artifacts" / "assets"


@pytest.mark.slow
@pytest.mark.skipif(not (REAL_ASSETS / "index.parquet").is_file(),
                    reason="no asset library built (dvc repro -s assets)")
def test_real_libraries_match_what_a_person_would():
    from pipeline.layout.matching import build_matcher
    from pipeline.scene.catalogue import load_catalogue

    table = build_matcher(open_library(REAL_ASSETS), load_catalogue(), MatchParams()).table
    expected = {"reading armchair": "armchair", "double bed": "bed", "wardrobe": "wardrobe",
                "desk phone": "phone", "chest of drawers": "dresser", "office desk": "desk",
                "souvenir mug": "mug", "martini glass": "cocktail", "stapler": "stapler",
                "wall cabinet": "upper cabinet", "hallway sconce": "wall light"}
    for type_, word in expected.items():
        assert table[type_] is not None and word in table[type_].name.lower(), type_
    for type_ in ("popcorn machine", "gooseneck microphone", "canned tomato"):
        got = table[type_]
        assert got is None or not any(w in got.name.lower() for w in ("tv", "television"))
    wrong = {"computer keyboard": "keyboard", "fertilizer bag": "handbag", "cookbook": "ibook",
             "souvenir mug": "plastic cup", "round brush set": "toilet brush",
             "electric kettle": "espresso", "hurricane lantern": "stone",
             "exhibit pedestal": "lamp", "kitchen island with stools": "island",
             "sneakers pair": "woman"}
    for type_, word in wrong.items():
        assert table[type_] is None or word not in table[type_].name.lower(), type_


def test_library_models_take_the_colour_their_name_states(library, tmp_path):
    from pipeline.sim.world import face_colours

    red = obj("t.armchair").model_copy(update={"rgb": (0.2, 0.4, 0.3)})  # the box is red
    colours = face_colours(object_mesh(red, assets_dir=tmp_path / "assets"))[:, :3] / 255.0
    assert np.allclose(colours.mean(axis=0), (0.2, 0.4, 0.3), atol=0.02)


def test_the_glb_of_a_house_is_the_same_bytes_wherever_its_library_lies(library, tmp_path):
    """The renderers key a model's look by its library's path; the GLB must not carry it."""
    import shutil

    from pipeline.scene.house import house_glb
    from tests.support.houses import real_houses

    house = real_houses(1, "glb-path")[0]
    armchair = obj("t.armchair").model_copy(update={"room_id": house.rooms[0].id,
                                                   "name": "armchair"})  # the model's own look
    house = house.model_copy(update={"objects": [armchair]})
    elsewhere = shutil.copytree(tmp_path / "assets", tmp_path / "elsewhere" / "assets")
    here, there = house_glb(house, str(tmp_path / "assets")), house_glb(house, str(elsewhere))
    assert b"glTF" == here[:4] and str(tmp_path).encode() not in here
    assert here == there
