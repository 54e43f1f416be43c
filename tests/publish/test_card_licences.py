"""The dataset card's licences: the `license` field and text cover every licence of what the
published frames and houses show (the project's own, CC-BY 3.0, CC0, Sweet Home 3D's default
catalogue's "GNU GPL / CC-BY 3.0"); each CC-BY model the houses draw is credited by title,
creator and library with the changes made to it; the card links this project, not the paper
authors' repository; the repository has a LICENSE and a CITATION.cff that agree with it."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import yaml

from pipeline.config import REPO_ROOT, Params
from pipeline.parquet import write_records
from pipeline.publish.licences import (
    attribution_table,
    licence_ids,
    licence_section,
    model_uses,
)
from schemas.asset import AssetRecord
from schemas.house import HouseRow
from tests.publish.test_publish import make_house

LIBS = {  # library -> (licence, licence text, creator)
    "BlendSwap-CC-BY": ("cc-by-3.0", "Creative Commons Attribution 3.0 license", "Jay-Artist"),
    "BlendSwap-CC-0": ("cc0-1.0", "Public domain", "Someone"),
    "KatorLegaz": ("cc-by-3.0-us", "Creative Commons Attribution 3.0 United States license",
                   "Andrew Kator"),
    "SweetHome3D-default": ("cc-by-3.0", "GNU GPL / CC-BY 3.0  © Emmanuel Puybaret / eTeks",
                            "eTeks"),
}


def _model(asset_id: str, library: str, name: str, source: int, kept: int,
           glass: int = 0) -> AssetRecord:
    licence, text, creator = LIBS[library]
    return AssetRecord(asset_id=asset_id, library=library, source_id=asset_id, name=name,
                       category="Living room", tags=[], width_m=0.5, height_m=1.0, depth_m=0.5,
                       elevation_m=0.0, door_or_window=False, placement="floor",
                       licence=licence, licence_text=text, creator=creator,
                       source_sha256="0" * 64, source_triangles=source, triangles=kept,
                       textures=1, model_path=f"models/{asset_id}.glb", glass_triangles=glass)


MODELS = [
    _model("bs.sofa", "BlendSwap-CC-BY", "Corner sofa", 40_000, 2_000),
    _model("cc0.lamp", "BlendSwap-CC-0", "Floor lamp", 900, 900),
    _model("kl.chair", "KatorLegaz", "Oak chair", 5_000, 1_500, glass=0),
    _model("sh.bed", "SweetHome3D-default", "Bed 140x190", 300, 300),
    _model("bs.unused", "BlendSwap-CC-BY", "Unused table", 9_000, 2_000),
]


def _build(tmp_path: Path) -> Path:
    house = make_house("house-000001", "bedroom", "home", "train", 2)
    objs = house.objects
    drawn = [("bs.sofa", "green corner sofa"), ("cc0.lamp", "floor lamp"),
             ("kl.chair", "red oak chair"), ("sh.bed", "double bed"), ("bs.sofa", "sofa")]
    objs = [o.model_copy(update={"asset_id": a, "name": n}) for o, (a, n) in zip(objs, drawn,
                                                                               strict=True)]
    write_records(tmp_path / "houses.parquet", HouseRow,
                  [HouseRow.from_house(house.model_copy(update={"objects": objs}))])
    write_records(tmp_path / "assets" / "index.parquet", AssetRecord, MODELS)
    return tmp_path


def test_every_licence_shown_is_listed_and_every_cc_by_model_credited(tmp_path: Path) -> None:
    root = _build(tmp_path)
    uses = model_uses(root / "houses.parquet", root / "assets")
    assert [u.record.asset_id for u in uses] == ["cc0.lamp", "bs.sofa", "kl.chair", "sh.bed"]
    assert {u.record.asset_id: u.uses for u in uses}["bs.sofa"] == 2
    ids = licence_ids("mit", uses, [])
    assert ids[0] == "mit" and set(ids) == {"mit", "cc-by-3.0", "cc0-1.0", "gpl"}
    table = attribution_table(uses)
    rows = {line.split(" | ")[0].strip("| "): line for line in table.splitlines()[2:]}
    assert set(rows) == {"Corner sofa", "Oak chair", "Bed 140x190"}  # CC0 needs no credit
    assert "Jay-Artist | BlendSwap-CC-BY | CC-BY 3.0 | 2 |" in rows["Corner sofa"]
    assert "decimated from 40,000 to 2,000 triangles" in rows["Corner sofa"]
    assert "recoloured in 1 of 2 uses" in rows["Corner sofa"]  # "green corner sofa"
    assert "CC-BY 3.0 United States" in rows["Oak chair"] and "recoloured in 1 of 1" in \
        rows["Oak chair"]
    assert "decimated" not in rows["Bed 140x190"] and "recoloured" not in rows["Bed 140x190"]
    text = licence_section("mit", "divscene", uses, [])
    for needle in ("`mit`", "`cc-by-3.0`", "`cc0-1.0`", "`gpl`", "GNU GPL / CC-BY 3.0",
                   "BlendSwap-CC-0**: 1 models", "Credits: 3 models"):
        assert needle in text, needle
    assert "Unused table" not in text


def test_a_procedural_build_says_so() -> None:
    assert licence_ids("mit", [], []) == ["mit"]
    assert "every shape and colour is procedural" in licence_section("mit", "divscene", [], [])


def test_card_template_links_this_project_not_the_authors_repository() -> None:
    card = (REPO_ROOT / "pipeline/publish/templates/card.md").read_text()
    assert "github.com/zhaowei-wang-nlp" not in card.split("## Citation")[0]
    assert "$project" in card and "not the paper authors' code or data" in card
    assert Params().publish.project_url is None  # none configured: named, never a made-up link


def test_repository_licence_and_citation_agree() -> None:
    licence = (REPO_ROOT / "LICENSE").read_text()
    assert licence.startswith("MIT License")
    project = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"]["text"] == "MIT" and Params().publish.license == "mit"
    cff = yaml.safe_load((REPO_ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["license"] == "MIT"
    assert cff["version"] == project["version"]
    assert {"message", "title", "authors", "type"} <= set(cff)
    paper = cff["references"][0]
    assert re.search(r"2410\.02730", paper["url"]) and paper["year"] == 2024
