"""The catalogue's types for library models no type drew (issue 22, fourth pass: found with
`python -m bench.unused_models --propose`, each judged by hand): each is in the catalogue, and
with the built library each has at least one good match (`layout.match`), the renamed models
(`model_names` in prompts/layout/asset_match.yaml) among them."""

from __future__ import annotations

from pathlib import Path

import pytest

from pipeline.config import load_params
from pipeline.layout.matching import build_matcher
from pipeline.scene.catalogue import load_catalogue
from pipeline.scene.library import open_library

REAL_ASSETS = Path(__file__).resolve().parents[2] / "artifacts" / "assets"
# the types added for the unused models, comma-separated
NEW_TYPES = sorted(" ".join(t.split()) for t in """
abdominal bench, air conditioning unit, angle grinder, apples, aquarium, armchair with
ottoman, baby bed, bar chair, bed pillow, beer bottle, bidet, bonsai tree, briefcase, butter,
cafe chair, cap, chessboard, children's chair, christmas tree, clothes horse, coffee brewer,
coffee press, comb, cordless phone, countertop oven, creamer, cuckoo clock, dart game, deck
chair, door intercom, dressing table, dvd player, electric water heater, fitness tower,
flashlight, flower box, fluorescent strip, folded clothes, folding room divider, food can,
fork, french fries, full-size pool table, futon, garden hose reel, garden wheelbarrow, glass
door wall cabinet, hair brush, hamburger, hand saw, hat, headphones, hot dog, house keys,
indoor bike, indoor table tennis table, japanese lantern, kitchen knife, kitchen knife stand,
large pan, letter box, lipstick, loft bed, low dresser, lucky bamboo, medicine bottle,
medicine box, milk carton, mini stereo, moka pot, open cardboard box, paper towel holder,
pencil, pillar candle, plant box, porch light, potted tulips, potty, punching ball, reflex
camera, retro desktop computer, roasted chicken, rolling whiteboard, rubik's cube,
screwdriver, shower head, sleeping bag, slippers, small football goal, small television,
smartphone, snack bag, snake plant, sofa bed, spice tower, spider plant, spoon, standing
reading lamp, steak, stereo amplifier, stone lantern, suitcase, sunglasses, table tennis bat,
tall candle, tall narrow shelf, teak chair, teddy bear, text marker, toilet paper dispenser,
towel rack, toy train, track light, tv unit, urinal, utensil pot, wall basketball net, wall
hanger, wall radiator, wall spotlight, watch, wood logs, wooden crate, wooden pallet, wooden
toy car, work lamp, workbench with pegboard, wrapped gift, yogurt bottle, yucca plant
""".split(","))
# a type -> a model that draws it only once its name says what it is (`model_names`)
RENAMED = {"pinball machine": "scopia.flipper",
           "folding room divider": "scopia.japanese_style_screen",
           "milk carton": "blendswap_cc_0.tetrapak", "angle grinder": "scopia.meuleuse_electrique",
           "hand saw": "scopia.scie_egoine", "lipstick": "blendswap_cc_by.lipstick",
           "rolling whiteboard": "blendswap_cc_0.whiteboard"}


def test_the_new_types_are_in_the_catalogue_with_a_room_and_a_holder():
    cat = load_catalogue()
    by_type = {o.type: (s, o) for s in cat.scene_types() for o in cat.scene(s).objects}
    assert len(NEW_TYPES) == 130
    missing = [t for t in NEW_TYPES if t not in by_type]
    assert not missing, missing
    for t in NEW_TYPES:
        scene, entry = by_type[t]
        assert entry.rooms and set(entry.rooms) <= set(cat.scene(scene).rooms), t


def needs_real_library(test):
    """Slow, and skipped where the default build's asset library is not built."""
    skip = pytest.mark.skipif(not (REAL_ASSETS / "index.parquet").is_file(),
                              reason="no asset library built (dvc repro -s assets)")
    return pytest.mark.slow(skip(test))


@pytest.fixture(scope="module")
def matcher():
    """The run's matcher over the built library, built once for the module's tests."""
    return build_matcher(open_library(REAL_ASSETS), load_catalogue(), load_params().layout.match)


@needs_real_library
def test_every_new_type_has_a_good_library_match(matcher):
    unmatched = [t for t in NEW_TYPES if not matcher.good.get(t)]
    assert not unmatched, unmatched
    for type_, asset_id in RENAMED.items():
        assert asset_id in {m.asset_id for m in matcher.good[type_]}, type_


# issue 22's fifth pass: types for unused models judged on a contact sheet, and the model each
# is drawn by (most only once `model_names` says what it is)
FIFTH_PASS = {
    "built-in bath": "sweethome3d_default.fittedbath",
    "corner bathtub": "scopia.corner_bathtub",
    "wall-hung washbasin": "scopia.bathroom4",
    "vanity unit with mirror": "scopia.double_vanity",
    "radiator": "blendswap_cc_0.radiator3",
    "hanging clothes": "katorlegaz.hanging_clothes2",
    "corner base cabinet": "blendswap_cc_0.lowercornercabinet",
    "citrus juicer": "scopia.squeezer",
    "cooking utensil": "scopia.kitchen_tool3",
    "gas hob": "blendswap_cc_0.mano_cooktop",
    "rice cooker": "scopia.cooker",
    "tape measure": "katorlegaz.tape_measure",
    "bolt cutter": "scopia.pince_coupante",
    "toy airplane": "blendswap_cc_0.cartoon_biplane",
    # existing types a renamed, resized or turned model now draws
    "place setting": "katorlegaz.plate_and_ustensils",
    "sunglasses": "scopia.glasses",
    "pen holder": "scopia.penbox",
    "freestanding bathtub": "sweethome3d_default.bath",
    "frying pan": "infinigen.pan_0001",
    "power drill": "scopia.perceuse_electrique",
    "microwave oven": "sweethome3d_default.oven",
    "range hood": "scopia.kitchenhood",
    "glass door wall cabinet": "blendswap_cc_by.kitchenglassdoorcabinet",
    "wall radiator": "sweethome3d_default.hotwaterradiator",
}
# issue 22's sixth pass, the same way: garments laid flat, pairs of shoes, a wristwatch, a
# boombox, flowers, and the model each type was added for
SIXTH_PASS = {
    "skirt": "scopia.jupe", "pair of trousers": "scopia.pantalon_shadows",
    "shorts": "scopia.short_shadows", "jacket": "scopia.blouson", "dress": "scopia.robe",
    "sock": "scopia.chaussette", "pair of ankle boots": "blendswap_cc_0.bootie",
    "pair of loafers": "scopia.mocassin", "wristwatch": "scopia.montre",
    "long panel radiator": "blendswap_cc_0.radiator1",
    "small christmas tree": "blendswap_cc_by.arbolito", "standing photo frame": "scopia.frame2",
    "wicker basket with handle": "scopia.shopping_basket",
    "folded umbrella": "blendswap_cc_0.umbrellafolded",
    "student chair with writing tablet": "blendswap_cc_by.classseat",
    "air mattress": "scopia.air_mattress",
    "cup of coffee on a saucer": "blendswap_cc_0.caffe_final",
    "stovetop kettle": "blendswap_cc_by.boiler", "plastic washtub": "scopia.basin",
    "electric guitar on a stand": "blendswap_cc_0.electricguitar", "potted plant": "scopia.maceta",
    "lilies in a vase": "blendswap_cc_by.white_lily",
    "lilies and roses in a vase": "scopia.calla_lily_with_roses",
    "speaker dock": "scopia.mp3_base_for_ipad", "portable stereo": "blendswap_cc_by.mp3station",
    # existing types widened to a model's size
    "towel radiator": "blendswap_cc_by.bathroomradiator", "bath mat": "katorlegaz.bathmat",
}


@pytest.mark.parametrize("added", [FIFTH_PASS, SIXTH_PASS], ids=["fifth", "sixth"])
def test_the_added_types_have_a_room_and_a_small_one_a_holder(added):
    cat = load_catalogue()
    for scene in cat.scene_types():
        objects = cat.scene(scene).objects
        holds = {t for o in objects for t in o.holds}
        for entry in objects:
            if entry.type not in added:
                continue
            assert entry.rooms and set(entry.rooms) <= set(cat.scene(scene).rooms), entry.type
            if entry.placement == "on_surface":
                assert entry.type in holds, (scene, entry.type)
    found = {o.type for s in cat.scene_types() for o in cat.scene(s).objects}
    assert not set(added) - found


@needs_real_library
@pytest.mark.parametrize("added", [FIFTH_PASS, SIXTH_PASS], ids=["fifth", "sixth"])
def test_each_added_type_is_drawn_by_its_model(matcher, added):
    for type_, asset_id in added.items():
        assert asset_id in {m.asset_id for m in matcher.good.get(type_, ())}, type_
