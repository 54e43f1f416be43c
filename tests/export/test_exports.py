"""`divscene export thor` and `divscene export habitat` on the tiny run: every house validates
against the ProcTHOR house schema (schemas/thor/, written from allenai/procthor's source), and
the ObjectNav episodes read back with a reader written from habitat-lab's
`ObjectNavDatasetV1.from_json` (habitat-lab itself needs habitat-sim, which has no wheel
here; tests/manual/habitat_lab_reader.py ran its own reader on the default build)."""

from __future__ import annotations

import copy
import gzip
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
import yaml

from pipeline.export.habitat import export_habitat, rotation
from pipeline.export.thor import ThorExportError, export_thor, load_schema, validate
from pipeline.parquet import iter_records
from schemas.episode import Episode
from schemas.house import HouseRow

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def thor(tiny_run, tmp_path_factory):
    dest = tmp_path_factory.mktemp("thor") / "thor"
    sim = tiny_run.params.sim
    report = export_thor(tiny_run.artifacts, dest, sim.horizon_deg, sim.eye_height_m)
    return dest, report


def _houses(tiny_run) -> list:
    return [row.house() for row in iter_records(tiny_run.artifacts.houses / "houses.parquet",
                                                HouseRow)]


def _keys(data) -> set[str]:
    if isinstance(data, dict):
        return set(data) | {k for v in data.values() for k in _keys(v)}
    if isinstance(data, list):
        return {k for v in data for k in _keys(v)}
    return set()


def _objects(objects: list[dict]) -> list[dict]:
    return [o for obj in objects for o in [obj, *_objects(obj["children"])]]


def test_every_house_validates_with_camel_case_keys(thor, tiny_run):
    dest, report = thor
    houses = _houses(tiny_run)
    assert report.houses == len(houses) == len(list(dest.glob("*.json")))
    schema = load_schema()
    for house in houses:
        data = json.loads((dest / f"{house.house_id}.json").read_text())
        validate(data, schema, house.house_id)
        assert data["metadata"]["schema"] == "1.0.0"
        snake = {k for k in _keys(data) if "_" in k and k != "objectNames"}
        assert not snake - {o.id for o in house.objects}, snake
        objects = {o["id"]: o for o in _objects(data["objects"])}
        assert set(objects) == {o.id for o in house.objects}
        for obj in house.objects:
            thor_obj = objects[obj.id]
            assert thor_obj["position"] == {"x": obj.position.x, "y": obj.position.y,
                                            "z": obj.position.z}
            assert thor_obj["rotation"]["y"] == obj.yaw_deg
        assert {r["id"] for r in data["rooms"]} == {r.id for r in house.rooms}
        assert len(data["doors"]) == len(house.doors)


def test_the_schema_refuses_divscene_s_own_house_json(thor, tiny_run):
    """The house JSON as layout writes it (snake_case) fails, and so does a THOR house with a
    key renamed or missing: the schema can fail."""
    dest, _ = thor
    schema = load_schema()
    house = _houses(tiny_run)[0]
    ours = json.loads(house.model_dump_json())
    with pytest.raises(ThorExportError, match="Additional properties"):
        validate(ours, schema, house.house_id)
    data = json.loads((dest / f"{house.house_id}.json").read_text())
    parts = {k: ours[k] for k in ("rooms", "walls", "doors", "windows", "objects")}
    with pytest.raises(ThorExportError, match="doors/0|objects/0|rooms/0|walls/0"):
        validate({**data, **parts}, schema, house.house_id)
    broken = copy.deepcopy(data)
    broken["rooms"][0]["floor_polygon"] = broken["rooms"][0].pop("floorPolygon")
    with pytest.raises(ThorExportError, match="rooms/0"):
        validate(broken, schema, house.house_id)
    broken = copy.deepcopy(data)
    del broken["doors"][0]["holePolygon"]
    with pytest.raises(ThorExportError, match="doors/0.*holePolygon"):
        validate(broken, schema, house.house_id)


# ---------------------------------------------------------------------------------------------
# habitat


def read_objectnav(path: Path, scenes_dir: Path) -> list[dict]:
    """habitat-lab's ObjectNavDatasetV1.from_json, in plain Python (habitat-lab/habitat/
    datasets/object_nav/object_nav_dataset.py at facebookresearch/habitat-lab@0fb6f43): the
    category maps must have the same keys; each episode's goals are
    goals_by_category[f"{basename(scene_id)}_{object_category}"]; scene_id is joined to
    scenes_dir; shortest-path points are {action, rotation, position}."""
    with gzip.open(path, "rt") as f:
        data = json.loads(f.read())
    tasks = data["category_to_task_category_id"]
    scene = data["category_to_scene_annotation_category_id"]
    assert len(tasks) == len(scene) and set(tasks) == set(scene)
    goals = data["goals_by_category"]
    episodes = []
    for episode in data["episodes"]:
        episode = dict(episode)
        required = {"episode_id", "scene_id", "start_position", "start_rotation", "goals"}
        assert required <= set(episode), required - set(episode)
        episode["scene_id"] = os.path.join(scenes_dir, episode["scene_id"])
        key = f"{os.path.basename(episode['scene_id'])}_{episode['object_category']}"
        episode["goals"] = goals[key]
        for goal in episode["goals"]:
            assert goal["object_id"] is not None and goal["position"] is not None
            for view in goal["view_points"]:
                assert set(view["agent_state"]) == {"position", "rotation"}
        for points in episode["shortest_paths"] or []:
            for point in points:
                assert set(point) == {"action", "rotation", "position"}
        assert episode["object_category"] in tasks
        episodes.append(episode)
    return episodes


@pytest.fixture(scope="module", params=["house", "gltf"])
def habitat(request, tiny_run, tmp_path_factory):
    dest = tmp_path_factory.mktemp(f"habitat-{request.param}") / "habitat"
    report = export_habitat(tiny_run.artifacts, dest, tiny_run.params.sim.step_m,
                            request.param)
    return dest, report, request.param


def test_the_episodes_read_back_where_they_are(habitat, tiny_run):
    dest, report, axes = habitat
    sign = 1 if axes == "house" else -1
    episodes = list(iter_records(tiny_run.artifacts.episodes / "episodes.parquet", Episode))
    read = {}
    for split in report.splits:
        for episode in read_objectnav(dest / "objectnav" / split / f"{split}.json.gz", dest):
            assert Path(episode["scene_id"]).is_file()
            read[episode["episode_id"]] = episode
    assert sorted(read) == sorted(e.episode_id for e in episodes)
    for ep in episodes:
        got = read[ep.episode_id]
        assert got["start_position"] == [ep.start.x, 0.0, sign * ep.start.z]
        assert got["start_rotation"] == rotation(ep.start.rotation, axes)
        assert got["object_category"] == ep.target_type
        assert got["goals"][0]["object_id"] == ep.target_object_id
        path = got["shortest_paths"][0]
        assert len(path) == ep.n_actions and path[-1]["action"] == 0  # STOP
        view = got["goals"][0]["view_points"][0]["agent_state"]
        assert path[-1]["position"] == view["position"] == [ep.goal.x, 0.0, sign * ep.goal.z]
        assert path[-1]["rotation"] == view["rotation"] == rotation(ep.goal.rotation, axes)


def test_habitat_s_forward_is_our_heading():
    """habitat's agent looks along R(q) (0, 0, -1); ours along (sin h, 0, cos h) in the house
    frame, and along (sin h, 0, -cos h) with z negated."""
    for heading in (0, 90, 180, 270):
        for axes, sign in (("house", 1), ("gltf", -1)):
            x, y, z, w = rotation(heading, axes)
            rot = trimesh.transformations.quaternion_matrix([w, x, y, z])[:3, :3]
            forward = rot @ np.array([0.0, 0.0, -1.0])
            h = np.radians(heading)
            assert np.allclose(forward, [np.sin(h), 0.0, sign * np.cos(h)], atol=1e-6)


def test_the_scene_glb_is_in_the_house_json_s_axes(habitat, tiny_run):
    dest, _, axes = habitat
    sign = 1 if axes == "house" else -1
    for house in _houses(tiny_run):
        path = dest / "scenes" / f"{house.house_id}.glb"
        if not path.exists():
            continue
        scene = trimesh.load(path, force="scene")
        xs = [p.x for r in house.rooms for p in r.floor_polygon]
        zs = [p.z * sign for r in house.rooms for p in r.floor_polygon]
        lo, hi = scene.bounds
        assert lo[0] <= min(xs) + 1e-6 and hi[0] >= max(xs) - 1e-6
        assert lo[2] <= min(zs) + 1e-6 and hi[2] >= max(zs) - 1e-6
        # the house lies on the positive side of z in its own axes, the negative in glTF's
        assert (hi[2] > 0.5) if axes == "house" else (lo[2] < -0.5)


def _lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines()
            if line.strip() and not line.startswith("pybullet build time")]


@pytest.mark.slow
def test_the_commands_as_a_user_runs_them(tiny_run, tmp_path):
    """`divscene export thor|habitat` and `divscene show site` in a fresh process."""
    params = tmp_path / "params.yaml"
    params.write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json")))
    root = str(tiny_run.artifacts.root)
    base = [sys.executable, "-m", "pipeline.cli"]
    common = ["--artifacts", root, "--params", str(params)]
    for args, expect in (
        (["export", "thor", str(tmp_path / "thor")], "houses validated"),
        (["export", "habitat", str(tmp_path / "hab")], "scenes"),
        (["show", "site", str(tmp_path / "site")], "episodes"),
    ):
        done = subprocess.run([*base, *args, *common], capture_output=True, text=True,
                              cwd=ROOT, timeout=600)
        assert done.returncode == 0, done.stderr
        assert expect in done.stdout
    done = subprocess.run([*base, "export", "habitat", str(tmp_path / "x"), "--axes", "yz",
                           *common], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 2 and len(_lines(done.stderr)) == 1
    assert "--axes" in done.stderr
    for command, needle in ((["export", "thor"], "houses.parquet"),
                            (["export", "habitat"], "episodes.parquet"),
                            (["show", "site"], "episodes.parquet")):
        missing = subprocess.run([*base, *command, str(tmp_path / "y"), "--artifacts",
                                  str(tmp_path / "none"), "--params", str(params)],
                                 capture_output=True, text=True, cwd=ROOT)
        assert missing.returncode == 2 and needle in missing.stderr, missing.stderr
        assert len(_lines(missing.stderr)) == 1 and "Traceback" not in missing.stderr
        assert not (tmp_path / "y").exists()
