"""The layout planner (layout.planner: llm) against canned answers over real HTTP."""

from __future__ import annotations

import importlib
import shutil
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from pipeline.describe.backend import make_backend
from pipeline.layout.body import Body
from pipeline.layout.floorplan import FloorPlan, PlanRoom, rectangle, segments
from pipeline.layout.house import build_house
from pipeline.layout.openings import place_openings
from pipeline.layout.planner.plan import Planner, PlannerStopped
from pipeline.parquet import iter_records
from pipeline.paths import Artifacts
from pipeline.scene.catalogue import load_catalogue
from schemas.description import Description
from schemas.house import HouseRow
from schemas.rejection import Rejection
from tests.support.fake_openai_server import running_server
from tests.support.planner_server import GOOD_OBJECTS, make_responder
from tests.support.tiny import TINY, make_params

GOOD_NAMES = {o["name"] for o in GOOD_OBJECTS}
SCENE = "art studio"


def _params(server, cache: Path, **llm):
    settings = {"base_url": server.base_url, "timeout_s": 0.5, "max_retries": 0,
                "cache_dir": str(cache), **llm}
    return make_params(layout={"planner": "llm", "llm": settings})


def _build(params, text: str = "a cosy art studio"):
    cat = load_catalogue()
    d = Description(description_id="desc-000001", scene_type=SCENE,
                    category=cat.category_of(SCENE), attributes=[], text=text, backend="test",
                    model="test", raw_output="")
    planner = Planner(make_backend(params.layout.llm), params.layout, params.seed)
    return build_house(d, "train", params.layout, params.seed, cat, house_id="house-000001",
                       body=Body.from_params(params), planner=planner)


def _planned(rejections: list[Rejection]) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    for r in rejections:
        if r.reason.startswith("planner_"):
            out.setdefault(r.reason, []).append(r.detail)
    return out


def test_a_good_answer_furnishes_the_house_with_the_models_objects(tmp_path):
    with running_server(make_responder(lambda _: "good")) as server:
        house, rejections = _build(_params(server, tmp_path))
        assert len(server.requests) == 6  # plan, doors, windows, materials, objects, constraints
    assert house is not None and house.planner is not None
    rooms = [r.id for r in house.rooms]
    assert house.planner.floor_plan_from_model
    assert [r.room_type for r in house.rooms] == [SCENE, "storage room"]
    xs = sorted({p.x for r in house.rooms for p in r.floor_polygon})
    assert xs == [0.0, 5.0, 8.5]  # the model's rectangles
    assert house.planner.doors_model == ["room-0|room-1"] and not house.planner.doors_fallback
    assert house.planner.windows_model == rooms
    per_room = [sum(w.room_id == r for w in house.windows) for r in rooms]
    assert all(n <= 1 for n in per_room) and sum(per_room) >= 1  # the model's one per room
    assert house.planner.objects_model == rooms and house.planner.materials_model == rooms
    assert {r.floor_material for r in house.rooms} == {"walnut"}
    assert all(r.wall_material.endswith("wood panelling") for r in house.rooms)
    assert all(w.material.endswith("wood panelling") for w in house.walls)
    types = {o.object_type for o in house.objects}
    assert types <= GOOD_NAMES and "oak reading table" in types
    table = next(o for o in house.objects if o.object_type == "oak reading table")
    assert (table.size.x, table.size.y, table.size.z) == (1.2, 0.75, 0.7)
    assert table.placement == "floor_middle" and table.shape == "table"
    teapots = [o for o in house.objects if o.object_type == "ceramic teapot"]
    assert teapots and all("oak-reading-table" in o.support for o in teapots)
    assert _planned(rejections) == {}


@pytest.mark.parametrize(("scenario", "reasons"), [
    ("malformed", {"planner_unusable_answer"}),
    ("timeout", {"planner_unusable_answer"}),
    ("partial", {"planner_room_missing", "planner_unknown_material", "planner_invalid_object",
                 "planner_invalid_item"}),
    ("absurd", {"planner_size_out_of_bounds", "planner_count_over_bound",
                "planner_unknown_constraint", "planner_unknown_object", "planner_off_lattice"}),
    ("unknown_rooms", {"planner_unknown_room", "planner_unknown_support",
                       "planner_unknown_constraint", "planner_unknown_room_type",
                       "planner_unconnected", "planner_overlap"}),
])
def test_bad_answers_are_rejected_item_by_item_and_the_catalogue_fills_in(
        tmp_path, scenario, reasons):
    with running_server(make_responder(lambda _: scenario)) as server:
        house, rejections = _build(_params(server, tmp_path))
    assert house is not None and house.planner is not None
    found = _planned(rejections)
    assert reasons <= set(found), found
    assert house.planner.rejected == sum(len(v) for v in found.values())
    src = house.planner
    assert sorted(src.objects_model + src.objects_fallback) == sorted(r.id for r in house.rooms)
    for o in house.objects:  # a catalogue room holds catalogue types, a model room the model's
        assert (o.object_type in GOOD_NAMES) == (o.room_id in src.objects_model)
        assert max(o.size.x, o.size.y, o.size.z) <= 6.0
    if scenario in ("malformed", "timeout"):
        assert src.objects_model == [] and src.materials_model == []
    if scenario == "timeout":
        assert all("timeout" in d for d in found["planner_unusable_answer"])


def test_the_cache_makes_the_rerun_send_nothing_and_give_the_same_house(tmp_path):
    with running_server(make_responder(lambda _: "absurd")) as server:
        first, rej1 = _build(_params(server, tmp_path))
        n = len(server.requests)
        second, rej2 = _build(_params(server, tmp_path))
        assert len(server.requests) == n
    assert first is not None and second is not None
    assert first.model_dump_json() == second.model_dump_json() and rej1 == rej2


def test_a_server_that_keeps_failing_stops_the_run_with_one_line(tmp_path):
    with running_server(make_responder(lambda _: "malformed")) as server:
        params = _params(server, tmp_path, max_consecutive_failures=2)
        with pytest.raises(PlannerStopped, match="max_consecutive_failures: 2 answers"):
            _build(params)
        assert len(server.requests) == 2


def _run_stages(params, root: Path, stages: tuple[str, ...]) -> dict:
    artifacts = Artifacts(root)
    return {s: importlib.import_module(f"stages.{s}").run(params, artifacts) for s in stages}


@pytest.mark.slow
def test_the_layout_stage_is_byte_identical_for_one_and_two_workers(tmp_path):
    with running_server(make_responder()) as server:
        base = {**TINY, "layout": {**TINY["layout"], "planner": "llm", "llm": {
            "base_url": server.base_url, "timeout_s": 0.5, "max_retries": 0,
            "cache_dir": str(tmp_path / "cache")}}}
        one = make_params(base)
        two = make_params(base, execution={"workers": 2})
        _run_stages(one, tmp_path / "a", ("describe", "assets"))
        for stage in ("descriptions", "assets"):
            shutil.copytree(tmp_path / "a" / stage, tmp_path / "b" / stage)
        metrics = _run_stages(one, tmp_path / "a", ("layout",))["layout"]
        _run_stages(two, tmp_path / "b", ("layout",))
    for name in ("houses.parquet", "rejected.parquet"):
        a = (tmp_path / "a" / "houses" / name).read_bytes()
        assert a == (tmp_path / "b" / "houses" / name).read_bytes(), name
    shares = metrics["planner"]
    assert 0 < shares["objects_model_share"] < 1 and shares["rejected_answer_items"] > 0
    rejected = list(iter_records(tmp_path / "a" / "houses" / "rejected.parquet", Rejection))
    assert sum(r.reason.startswith("planner_") for r in rejected) == \
        shares["rejected_answer_items"]


@pytest.mark.slow
def test_with_the_llm_planner_the_pipeline_runs_through_to_publish(tmp_path):
    with running_server(make_responder()) as server:
        params = make_params({**TINY, "layout": {**TINY["layout"], "planner": "llm", "llm": {
            "base_url": server.base_url, "timeout_s": 0.5, "max_retries": 0,
            "cache_dir": str(tmp_path / "cache")}}})
        stages = ("describe", "assets", "layout", "grid", "episodes", "instruct", "postprocess",
                  "publish")
        _run_stages(params, tmp_path / "art", stages)
    houses = list(iter_records(tmp_path / "art" / "houses" / "houses.parquet", HouseRow))
    named = {o.object_type for r in houses for o in r.house().objects}
    assert named & GOOD_NAMES  # the model's open vocabulary reached the houses
    episodes = pq.read_table(tmp_path / "art" / "episodes" / "episodes.parquet")
    assert set(episodes.column("target_type").to_pylist()) & GOOD_NAMES  # and the targets
    samples = pq.read_table(tmp_path / "art" / "instruct" / "samples.parquet").to_pylist()
    assert any(n in str(s) for s in samples for n in GOOD_NAMES)  # and the instructions
    assert any((tmp_path / "art" / "publish").rglob("*.parquet"))


def test_doors_the_model_asks_for_between_rooms_apart_are_rejected_and_the_tree_completes(
        tmp_path):
    rooms = tuple(PlanRoom(f"room-{i}", SCENE, rectangle(16, 16).shift(16 * i, 0))
                  for i in range(3))  # three 4 m rooms in a row
    plan = FloorPlan(rooms)
    segs = segments(plan)
    answer = '{"doors": [{"between": ["room-2", "room-0"]}, {"between": ["room-2", "room-1"]}]}'
    with running_server(lambda _: answer) as server:
        params = _params(server, tmp_path)
        planner = Planner(make_backend(params.layout.llm), params.layout, params.seed)
        d = Description(description_id="desc-1", scene_type=SCENE, category="working place",
                        attributes=[], text="a row of studios", backend="t", model="t",
                        raw_output="")
        found, rejections = planner.doors("house-1", d, plan, segs, 0)
    assert found == [("room-1", "room-2")]
    assert [r.reason for r in rejections] == ["planner_no_shared_wall"]
    openings = place_openings(plan, segs, params.layout, np.random.default_rng(0),
                              connections=found)
    joined = sorted((d.room0, d.room1) for d in openings.doors if d.room1 is not None)
    assert joined == [("room-0", "room-1"), ("room-1", "room-2")]  # room-0 joined by the tree


def test_model_named_objects_get_a_library_model_by_the_same_score():
    from types import SimpleNamespace

    from pipeline.layout.matching import Matcher
    from tests.layout.test_matching import TINY as MODELS
    from tests.layout.test_matching import entry

    library = SimpleNamespace(models=MODELS)
    armchair = entry("upholstered armchair", size=((70, 80), (85, 95), (75, 85)))
    vase = entry("glazed flower vase", size=((20, 20), (40, 40), (20, 20)), shape="cylinder")
    matcher = Matcher({}, library, 1.5, threshold=0.5, context=("lobby",))  # type: ignore
    found = matcher.match(armchair)
    assert found is not None and found.asset_id == "t.armchair"
    assert matcher.match(vase) is None  # no vase in the library: the procedural cylinder
    assert Matcher({}, library, 1.5).match(armchair) is None  # library off: no threshold
