"""Objects wear one of their type's good matches (pipeline/layout/matching.py `good_matches`,
`name_looks`, `Matcher.choose`; pipeline/layout/furnish.py `make_items`), the layout stage
counts the looks (pipeline/layout/stats.py `variety`), and bench/variety.py measures them
from the built files alone."""

from __future__ import annotations

import json

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from bench import variety as measure
from pipeline.layout.furnish import make_items
from pipeline.layout.matching import Matcher, candidate_table, name_looks
from pipeline.layout.naming import Namer
from pipeline.layout.select import LibraryPreference, Pick
from pipeline.layout.stats import LayoutStats
from schemas.house import Room
from tests.layout.test_matching import entry, model

BOTTLES = [model(f"t.bottle{i}", "Bottle", dims=(0.08, 0.25, 0.08), placement="surface")
           for i in range(6)]
BABY = model("t.baby", "Baby bottle", dims=(0.07, 0.18, 0.07), placement="surface")
BOTTLE = entry("bottle", ((6, 9), (20, 30), (6, 9)), "on_surface", "bottle")
BABY_BOTTLE = entry("baby bottle", ((6, 8), (15, 20), (6, 8)), "on_surface", "bottle")


def good(entries, models, variety):
    return candidate_table(entries, models, ["bedroom"], 0.5, 1.5, variety)


def test_near_best_models_are_good_matches_and_variety_one_keeps_the_best_alone():
    assert len(good([BOTTLE], BOTTLES, 0.75)["bottle"]) == 6
    assert [m.asset_id for m in good([BOTTLE], BOTTLES, 1.0)["bottle"]] == ["t.bottle0"]


def test_a_good_match_has_every_word_the_best_has():
    # a plain "Bottle" scores near a "Baby bottle" but does not draw one
    got = good([BABY_BOTTLE], [*BOTTLES, BABY], 0.5)["baby bottle"]
    assert [m.asset_id for m in got] == ["t.baby"]


def test_each_name_gets_its_own_subset_spread_over_the_good_models():
    ms = good([BOTTLE], BOTTLES, 0.75)["bottle"]
    names = [f"{w} bottle" for w in ("red", "blue", "green", "rustic", "modern", "glass",
                                     "plastic", "tall", "amber", "shampoo", "oil", "milk")]
    subsets = {n: name_looks(n, ms, 2) for n in names}
    assert all(len(s) == 2 for s in subsets.values())
    assert subsets == {n: name_looks(n, ms, 2) for n in names}  # deterministic
    assert len({m.asset_id for s in subsets.values() for m in s}) == 6  # every model in use
    assert len(set(subsets.values())) >= 6  # names share subsets little


def _room() -> Room:
    return Room(id="room-0", room_type="bedroom", floor_polygon=[], floor_material="oak",
                floor_rgb=(0.5, 0.5, 0.5), wall_material="paint", wall_rgb=(0.9, 0.9, 0.9))


def _matcher(models_per_name: int, small_models_per_name: int | None = None) -> Matcher:
    table = good([BOTTLE, entry("armchair")],
                 [*BOTTLES, *(model(f"t.arm{i}", "Armchair") for i in range(4))], 0.75)
    return Matcher({t: (ms[0] if ms else None) for t, ms in table.items()}, None, 1.5,
                   good=table, variety=0.75, models_per_name=models_per_name,
                   small_models_per_name=small_models_per_name or models_per_name)


def test_a_small_type_s_name_wears_small_models_per_name_looks():
    matcher = _matcher(2, 4)
    armchair = entry("armchair")
    assert len(matcher.looks(BOTTLE, "red bottle")) == 4
    assert len(matcher.looks(armchair, "red armchair")) == 2
    # the name's looks are the top of one ranking: the 4 start with the 2 a name wore before
    assert matcher.looks(BOTTLE, "red bottle")[:2] == _matcher(2).looks(BOTTLE, "red bottle")


def test_copies_of_a_small_type_vary_and_a_set_of_furniture_matches():
    from pipeline.scene.catalogue import load_catalogue

    namer = Namer(load_catalogue().modifiers, None, [], [])
    picks = [Pick(entry=BOTTLE, count=12), Pick(entry=entry("armchair"), count=4)]
    items = make_items(_room(), picks, namer, np.random.default_rng(0), _matcher(2), 7)
    bottles = {i.match.asset_id for i in items if i.entry.type == "bottle"}
    chairs = {i.match.asset_id for i in items if i.entry.type == "armchair"}
    assert len(bottles) == 2 and len(chairs) == 1
    again = make_items(_room(), picks, namer, np.random.default_rng(0), _matcher(2), 7)
    assert [i.match for i in again] == [i.match for i in items]  # the same seed, the same looks
    other = make_items(_room(), picks, namer, np.random.default_rng(0), _matcher(2), 8)
    assert [i.name for i in other] == [i.name for i in items]  # the look leaves the draw alone


def test_more_copies_of_a_holder_a_model_draws():
    shelf = entry("shelf", placement="floor_wall", shape="shelf").model_copy(
        update={"holds": ["bottle"], "quantity": (1, 2)})
    pref = LibraryPreference(lambda e: True, 0.2, 100.0, 6.0, 0.4, 30, holder_copies=3.0)
    assert pref.max_count(shelf) == 6
    assert LibraryPreference(lambda e: False, 0.2, 100.0, 6.0, 0.4, 30, 3.0).max_count(shelf) == 2


def test_more_copies_of_a_wall_object_a_model_draws():
    picture = entry("picture", placement="wall", shape="frame").model_copy(
        update={"quantity": (1, 2)})
    pref = LibraryPreference(lambda e: True, 0.2, 100.0, 6.0, 0.4, 30, wall_copies=3.0)
    assert pref.max_count(picture) == 6
    assert LibraryPreference(lambda e: True, 0.2, 100.0, 6.0, 0.4, 5,
                             wall_copies=3.0).max_count(picture) == 5  # the cap holds
    assert LibraryPreference(lambda e: False, 0.2, 100.0, 6.0, 0.4, 30,
                             wall_copies=3.0).max_count(picture) == 2  # no model: its own
    assert LibraryPreference(lambda e: True, 0.2, 100.0, 6.0, 0.4, 30).max_count(picture) == 2


def _house_json(objects: list[tuple[str | None, str, str, str]]) -> dict:
    return {"objects": [{"id": f"room-0/o-{k}", "asset_id": a, "shape": s, "object_type": t,
                         "name": n} for k, (a, s, t, n) in enumerate(objects)]}


def test_the_measures_agree_with_the_stage_statistics(tmp_path):
    objects = [("m1", "bottle", "bottle", "red bottle")] * 5 + \
        [("m2", "bottle", "bottle", "blue bottle")] * 3 + [(None, "box", "box", "box")] * 2
    (tmp_path / "houses").mkdir()
    pq.write_table(pa.table({"house_id": ["h0"], "house_json": [json.dumps(
        _house_json(objects))]}), tmp_path / "houses" / "houses.parquet")
    got = measure.measure(tmp_path)
    assert got["procedural_share"] == 0.2 and got["distinct_models_drawing"] == 2
    assert got["max_model_share"] == 0.5 and got["top10_share"] == 0.8
    assert got["objects_per_house"] == 10 and got["types_per_house"] == 2

    stats = LayoutStats()
    stats.looks.update(a or f"procedural:{s}" for a, s, _, _ in objects)
    for a, s, _, n in objects:
        stats.names_of_look.setdefault(a or f"procedural:{s}", set()).add(n)
    v = stats.variety()
    assert (v["procedural_share"], v["models_drawing"], v["max_model_share"],
            v["top10_model_share"]) == (0.2, 2, 0.5, 0.8)
    assert v["names_per_model"] == 1.0
