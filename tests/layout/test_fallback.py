"""A catalogue type without a good match of its own falls back to its name without the place
it starts with, then to its head noun drawn by plain models only, unless the vocabulary's
`fallback_unless` keeps it (pipeline/layout/matching.py fallback_queries)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from pipeline.layout.matching import (
    Matcher,
    candidate_table,
    fallback_queries,
    load_vocabulary,
)
from schemas.asset import AssetRecord
from schemas.catalogue import CatalogueObject

PLACES = ("storage room", "bakery", "break room", "video store")


def entry(type_: str, size=((50, 60), (55, 65), (50, 60)), placement="floor_corner",
          shape="box") -> CatalogueObject:
    (w, h, d) = size
    return CatalogueObject.model_validate({
        "type": type_, "placement": placement, "shape": shape,
        "size_cm": {"width": list(w), "height": list(h), "depth": list(d)}})


def model(asset_id: str, name: str, dims=(0.6, 0.6, 0.6), tags=(),
          placement="floor") -> AssetRecord:
    return AssetRecord(asset_id=asset_id, library="tiny", source_id=asset_id, name=name,
                       category="Misc", tags=list(tags), width_m=dims[0], height_m=dims[1],
                       depth_m=dims[2], elevation_m=0.0, door_or_window=False,
                       placement=placement, licence="cc0-1.0", licence_text="CC0",
                       creator="tests", source_sha256="0" * 64, source_triangles=12,
                       triangles=12, textures=0, model_path=f"models/{asset_id}.glb")


MODELS = [
    model("t.crate", "Crate"),
    model("t.rack", "Rack", tags=["Clothes"], dims=(1.0, 1.6, 0.5)),
    model("t.extinguisher", "Extinguisher", dims=(0.2, 0.6, 0.2)),
    model("t.bin", "Dustbin", dims=(0.35, 0.6, 0.35)),
    model("t.woodcrate", "Wine crate"),
]


THRESHOLD = 0.75  # over what "apple crate" scores by its own words in this tiny library


def good(entries, places=PLACES, fallbacks=None, vocab=None):
    return candidate_table(entries, MODELS, ["room", "storage"], THRESHOLD, 1.5, 0.75,
                           vocab, places=places, fallbacks=fallbacks)


def test_a_specific_crate_falls_back_to_the_plain_crate_only():
    got: dict[str, str] = {}
    table = good([entry("apple crate")], fallbacks=got)
    assert [m.asset_id for m in table["apple crate"]] == ["t.crate"]  # not the wine crate
    assert got == {"apple crate": "crate"}
    # by its own words alone nothing draws it: the rule is what matched
    vocab = load_vocabulary()
    never = dataclasses.replace(vocab, fallback_unless={"crate": frozenset({"*"})})
    assert good([entry("apple crate")], vocab=never)["apple crate"] == ()


def test_the_place_a_name_starts_with_says_where_not_what():
    ext = entry("break room fire extinguisher", size=((15, 25), (50, 60), (15, 25)))
    got: dict[str, str] = {}
    table = good([ext], fallbacks=got)
    assert [m.asset_id for m in table[ext.type]] == ["t.extinguisher"]
    assert got == {ext.type: "fire extinguisher"}


def test_fallback_unless_keeps_a_head_from_its_plain_models():
    vocab = load_vocabulary()
    assert vocab.fallback_unless["rack"] == frozenset({"*"})
    rack = entry("dvd wall rack", size=((90, 110), (150, 170), (40, 50)))
    assert good([rack])[rack.type] == ()  # the clothes rack is no dvd rack
    assert fallback_queries("video store bin", vocab, PLACES) == []  # "video": a bargain bin
    assert fallback_queries("break room fridge", vocab, PLACES) == [
        ("fridge", False), ("refrigerator", True)]


def test_a_type_with_a_preposition_keeps_its_words():
    vocab = load_vocabulary()
    assert fallback_queries("coffee mug with pens", vocab) == []
    assert fallback_queries("apple crate", vocab) == [("crate", True)]
    assert fallback_queries("crate", vocab) == []  # its own words are its head already


def test_the_matcher_falls_back_for_a_planner_type_too():
    from pipeline.scene.library import ModelLibrary

    library = ModelLibrary(MODELS, lambda _: None)  # type: ignore[arg-type]
    matcher = Matcher({}, library, 1.5, threshold=THRESHOLD, context=("room",), variety=0.75,
                      places=PLACES)
    got = matcher.candidates(entry("bakery apple crate"))
    assert [m.asset_id for m in got] == ["t.crate"]


def test_a_bad_fallback_list_is_one_clear_error(tmp_path: Path):
    base = Path("prompts/layout/asset_match.yaml").read_text(encoding="utf-8")
    bad = tmp_path / "asset_match.yaml"
    bad.write_text(base.replace('  stack: ["*"]', "  stack: yes"), encoding="utf-8")
    with pytest.raises(ValueError, match="fallback_unless"):
        load_vocabulary(bad)
