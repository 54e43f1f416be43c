"""The layout stage end to end on a small descriptions file: outputs, determinism, workers."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pipeline.parquet import RecordFileError, read_records, write_records
from pipeline.paths import Artifacts
from pipeline.pictures.show import show_house
from pipeline.scene.catalogue import load_catalogue
from schemas.description import Attribute, Description
from schemas.house import HouseRow
from schemas.rejection import Rejection
from stages.common import StageError
from stages.layout import run
from tests.support.tiny import make_params, procedural_assets

SCENES = [
    ("bakery", [("Room Style", "rustic"), ("Objects in the Room", "bread racks, a cash register")]),
    ("bedroom", [("Number of Rooms", "single room"), ("Room Size", "cozy")]),
    ("office", [("Objects in the Room", "computers, desks, chairs, servers")]),
    ("library", [("Era", "victorian"), ("Room Size", "spacious and airy")]),
    ("gym", [("Number of Rooms", "two connected rooms")]),
    ("classroom", [("Users of the Room", "children of various ages")]),
    ("bar", [("Lighting", "warm ambient"), ("Theme", "industrial")]),
    ("museum", [("Wall Treatment", "artistic paintings, calming color")]),
    ("garage", [("Flooring", "hard"), ("Configurations", "individual cubicles")]),
    ("kitchen", [("Window", "small, slightly slanted")]),
]
OUTPUTS = ["houses.parquet", "rejected.parquet", "metrics.json"]


def _descriptions() -> list[Description]:
    catalogue = load_catalogue()
    out = []
    for i, (scene_type, attrs) in enumerate(SCENES):
        out.append(
            Description(
                description_id=f"desc-{i * 3:06d}",
                scene_type=scene_type,
                category=catalogue.category_of(scene_type),
                attributes=[Attribute(name=n, value=v) for n, v in attrs],
                text=f"a {attrs[0][1]} {scene_type}",
                backend="test",
                model="test",
                raw_output="",
            )
        )
    return out


def _run(root: Path, workers: int) -> dict:
    artifacts = Artifacts(root)
    if not (artifacts.descriptions / "accepted.parquet").exists():
        write_records(artifacts.descriptions / "accepted.parquet", Description, _descriptions())
        procedural_assets(artifacts)
    params = make_params(
        {
            "seed": 3,
            "execution": {"workers": workers},
            "layout": {"n_pictures": 1, "split": {"test_scene_types": 2, "valid_houses": 2}},
        }
    )
    return run(params, artifacts)


def _outputs(root: Path) -> dict[str, bytes]:
    houses = root / "houses"
    files = {name: (houses / name).read_bytes() for name in OUTPUTS}
    files |= {f"pictures/{p.name}": p.read_bytes() for p in sorted((houses / "pictures").iterdir())}
    return files


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict]:
    one = tmp_path_factory.mktemp("w1")
    two = tmp_path_factory.mktemp("w2")
    metrics = _run(one, workers=1)
    _run(two, workers=2)
    return one, two, metrics


@pytest.mark.slow
def test_identical_bytes_for_any_workers_and_reruns(runs: tuple[Path, Path, dict]) -> None:
    one, two, _ = runs
    first = _outputs(one)
    assert first == _outputs(two)
    _run(one, workers=1)
    assert _outputs(one) == first


@pytest.mark.slow
def test_houses_table(runs: tuple[Path, Path, dict]) -> None:
    one, _, metrics = runs
    rows = read_records(one / "houses" / "houses.parquet", HouseRow)
    rejected = read_records(one / "houses" / "rejected.parquet", Rejection)
    house_rejects = [r for r in rejected if r.item_id == r.house_id]
    assert len(rows) + len(house_rejects) == len(SCENES)
    assert [r.house_id for r in rows] == sorted(r.house_id for r in rows)
    for row in rows:
        house = row.house()
        index = int(row.house_id.split("-")[1])
        assert house.description_id == f"desc-{index * 3:06d}"
        assert house.scene_type == SCENES[index][0] == row.scene_type
        assert row.split == house.split
        assert row.n_rooms == len(house.rooms) and row.n_objects == len(house.objects)
        assert house.rooms[0].room_type == house.scene_type
    splits = [r.split for r in rows]
    assert splits.count("test") == 2 and splits.count("validation") == 2
    assert all(r.stage == "layout" and r.reason for r in rejected)
    overall = metrics["overall"]
    assert overall["houses"] == len(rows)
    assert sum(metrics["splits"][s]["houses"] for s in ("train", "validation", "test")) == len(rows)
    assert overall["rooms_per_house"] == pytest.approx(sum(r.n_rooms for r in rows) / len(rows))
    assert "paper" not in metrics  # the reference values are constants, not metrics
    assert set(metrics["vs_paper"]) == {
        "rooms_per_house", "room_size_m2", "objects_per_house", "object_types_per_house"
    }
    on_disk = json.loads((one / "houses" / "metrics.json").read_text())
    assert on_disk["overall"] == overall


@pytest.mark.slow
def test_named_objects_and_style_reach_the_house(runs: tuple[Path, Path, dict]) -> None:
    one, _, _ = runs
    houses = {r.scene_type: r.house() for r in read_records(one / "houses" / "houses.parquet",
                                                            HouseRow)}
    bedroom = houses.get("bedroom")
    if bedroom is not None:
        assert len(bedroom.rooms) == 1
    gym = houses.get("gym")
    if gym is not None:
        assert len(gym.rooms) == 2
    bakery = houses.get("bakery")
    if bakery is not None:
        assert bakery.style == "rustic"
    garage = houses.get("garage")
    if garage is not None:  # the configuration brings its objects, the flooring the floor
        assert "cubicle workstation" in {o.object_type for o in garage.objects}
        assert all(r.floor_material == "ceramic" for r in garage.rooms)
        assert not garage.unmatched_attributes
        assert all(r.matched for r in garage.realised_attributes)
    bar = houses.get("bar")
    if bar is not None:  # warm ambient light: the light record and a lamp
        assert bar.lighting.colour_temperature_k == 3000.0
        assert bar.lighting.source == "Lighting: warm ambient"


@pytest.mark.slow
def test_pictures_and_show_house(runs: tuple[Path, Path, dict], tmp_path: Path) -> None:
    one, _, _ = runs
    pictures = sorted(p.name for p in (one / "houses" / "pictures").iterdir())
    rows = read_records(one / "houses" / "houses.parquet", HouseRow)
    first = [r.house_id for r in rows[:1]]
    assert pictures == sorted([f"{h}.glb" for h in first] + [f"{h}.png" for h in first])
    paths = show_house(rows[-1].house_id, Artifacts(one), tmp_path)
    assert [p.suffix for p in paths] == [".png", ".glb"]
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert paths[1].read_bytes()[:4] == b"glTF"
    with pytest.raises(RecordFileError, match="no house"):
        show_house("house-999999", Artifacts(one), tmp_path)


def test_missing_descriptions_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(StageError, match="accepted.parquet: missing"):
        run(make_params(), Artifacts(tmp_path))


def test_missing_library_index_is_a_clear_error(tmp_path: Path) -> None:
    """Without the assets stage's index layout would silently draw every object procedurally."""
    artifacts = Artifacts(tmp_path)
    write_records(artifacts.descriptions / "accepted.parquet", Description, _descriptions()[:1])
    with pytest.raises(StageError, match=r"assets/index.parquet: missing; run the assets stage"):
        run(make_params({"describe": {"n_houses": 1}}), artifacts)
    assert not (tmp_path / "houses").exists()


def test_a_house_that_cannot_be_made_is_replaced_by_a_spare(tmp_path: Path) -> None:
    """A rejected house is kept with its reason and the next spare description takes its place."""
    descriptions = _descriptions()[:4]
    broken = descriptions[1].model_copy(update={"scene_type": "moon base"})
    artifacts = Artifacts(tmp_path)
    write_records(artifacts.descriptions / "accepted.parquet", Description,
                  [descriptions[0], broken, descriptions[2], descriptions[3]])
    procedural_assets(artifacts)
    params = make_params({"describe": {"n_houses": 3}, "execution": {"workers": 1},
                           "layout": {"n_pictures": 0,
                                      "split": {"test_scene_types": 0, "valid_houses": 0}}})
    metrics = run(params, artifacts)
    houses = read_records(tmp_path / "houses" / "houses.parquet", HouseRow)
    assert [h.description_id for h in houses] == [
        descriptions[0].description_id, descriptions[2].description_id,
        descriptions[3].description_id]
    rejected = read_records(tmp_path / "houses" / "rejected.parquet", Rejection)
    assert [r.reason for r in rejected if r.item_id == "house-000001"] == ["unknown_scene_type"]
    assert metrics["spare_descriptions_used"] == 1
    assert metrics["spare_descriptions_left"] == 0
