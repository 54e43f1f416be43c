"""`divscene export habitat DEST`: the episodes as habitat-lab ObjectNav episodes and the houses
as GLB scenes.

    DEST/objectnav/<split>/<split>.json.gz   one ObjectNav-v1 dataset per split
    DEST/scenes/<house_id>.glb               each house with an episode

The dataset follows facebookresearch/habitat-lab's reader,
`habitat-lab/habitat/datasets/object_nav/object_nav_dataset.py` (`ObjectNavDatasetV1.from_json`)
with `habitat/tasks/nav/object_nav_task.py` (`ObjectGoalNavEpisode`, `ObjectGoal`,
`ObjectViewLocation`) and `habitat/core/dataset.py` / `habitat/tasks/nav/nav.py` (`Episode`,
`NavigationEpisode`, `ShortestPathPoint`): `episodes` with empty `goals` and the goals
deduplicated into `goals_by_category`, keyed `<scene basename>_<object_category>`, and
`category_to_task_category_id` / `category_to_scene_annotation_category_id` with the same
keys. Rotations are [x, y, z, w] quaternions about +y; habitat's agent looks along its -z.

Axes (`axes`): "house" (the default) writes the GLB in the house JSON's own axes, x east, y
up, z north, so every position of the house JSON, of the episodes and of the THOR export
indexes the scene as it is. That frame is left-handed (AI2-THOR's), and glTF and habitat-sim
read it as right-handed: the scene is a mirror image of ours, so habitat-sim's frames are our
frames mirrored left to right and its turn_left is our RotateRight (the shortest paths' actions
say so). "gltf" writes the GLB in glTF's frame (z negated, as `divscene show house` and the
house pictures' GLB do) with the positions' z negated to match: no mirror, turn_left is
RotateLeft. Either way habitat-lab must be configured with `forward_step_size: sim.step_m`
and `turn_angle: 90` to take our steps.
"""

from __future__ import annotations

import gzip
import io
import json
import math
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import trimesh

from pipeline.io import atomic_dir
from pipeline.parquet import RecordFileError, iter_records
from pipeline.paths import Artifacts
from pipeline.planning import DONE, LEFT, MOVE, RIGHT
from pipeline.scene.house import GLTF_FROM_HOUSE, house_meshes
from pipeline.scene.meshes import LOOK_KEY
from pipeline.sim.coords import heading_xz
from schemas.episode import Episode, Pose
from schemas.house import House, HouseRow

Axes = Literal["house", "gltf"]
# habitat_sim's HabitatSimActions: 0 stop, 1 move_forward, 2 turn_left, 3 turn_right
STOP, FORWARD, TURN_LEFT, TURN_RIGHT = 0, 1, 2, 3
DIGITS = 6


@dataclass
class HabitatReport:
    episodes: int = 0
    scenes: int = 0
    splits: dict[str, int] = field(default_factory=dict)


def _z(axes: Axes) -> float:
    return 1.0 if axes == "house" else -1.0


def position(x: float, y: float, z: float, axes: Axes) -> list[float]:
    return [round(x, DIGITS), round(y, DIGITS), round(z * _z(axes), DIGITS)]


def rotation(heading_deg: int, axes: Axes) -> list[float]:
    """habitat's [x, y, z, w] for our heading: its agent looks along R_y(phi) (0, 0, -1) =
    (-sin phi, 0, -cos phi), ours along (sin h, 0, cos h) in the house frame, so
    phi = h + 180 in the house's axes and phi = -h with z negated."""
    phi = math.radians(heading_deg + 180 if axes == "house" else -heading_deg)
    y, w = math.sin(phi / 2), math.cos(phi / 2)
    if w < 0 or (w == 0 and y < 0):  # q and -q are one rotation: the one with w >= 0
        y, w = -y, -w
    return [0.0, round(y, DIGITS) + 0.0, 0.0, round(w, DIGITS) + 0.0]


def habitat_action(action: str, axes: Axes) -> int:
    """Our action as habitat's; in the house's (mirrored) axes the turns swap."""
    if action == MOVE:
        return FORWARD
    if action == DONE:
        return STOP
    left = action == LEFT if axes == "gltf" else action == RIGHT
    return TURN_LEFT if left else TURN_RIGHT


def shortest_path(episode: Episode, step_m: float, axes: Axes) -> list[dict]:
    """The episode's actions as habitat's ShortestPathPoints: each action with the pose it
    leads to (the recorded moves all succeed)."""
    x, z, heading = episode.start.x, episode.start.z, episode.start.rotation
    points = []
    for action in episode.actions:
        if action == MOVE:
            dx, dz = heading_xz(heading)
            x, z = x + step_m * round(dx), z + step_m * round(dz)
        elif action in (LEFT, RIGHT):
            heading = (heading + (90 if action == RIGHT else -90)) % 360
        points.append({"position": position(x, 0.0, z, axes),
                       "rotation": rotation(heading, axes),
                       "action": habitat_action(action, axes)})
    return points


def _agent_state(pose: Pose, axes: Axes) -> dict:
    return {"position": position(pose.x, 0.0, pose.z, axes),
            "rotation": rotation(pose.rotation, axes)}


def scene_id(house_id: str) -> str:
    return f"scenes/{house_id}.glb"


def goal(episode: Episode, house: House, axes: Axes) -> dict:
    """The target as an ObjectGoal: its centre, the room it stands in, and the goal pose the
    episode ends on as the one view point (the only pose we know it is seen from)."""
    target = next(o for o in house.objects if o.id == episode.target_object_id)
    room = next((r for r in house.rooms if r.id == target.room_id), None)
    p = episode.target_position
    return {"position": position(p.x, p.y, p.z, axes), "radius": None,
            "object_id": target.id, "object_name": target.name, "object_name_id": None,
            "object_category": episode.target_type, "room_id": target.room_id,
            "room_name": room.room_type if room else None,
            "view_points": [{"agent_state": _agent_state(episode.goal, axes), "iou": None}]}


def habitat_episode(episode: Episode, step_m: float, axes: Axes) -> dict:
    return {"episode_id": episode.episode_id, "scene_id": scene_id(episode.house_id),
            "scene_dataset_config": "default", "additional_obj_config_paths": [],
            "start_position": position(episode.start.x, 0.0, episode.start.z, axes),
            "start_rotation": rotation(episode.start.rotation, axes),
            "info": {"geodesic_distance": episode.shortest_path_length_m,
                     "divscene_episode_id": episode.episode_id,
                     "target_object_id": episode.target_object_id},
            "goals": [], "start_room": None, "object_category": episode.target_type,
            "shortest_paths": [shortest_path(episode, step_m, axes)]}


def split_dataset(episodes: list[Episode], houses: dict[str, House], step_m: float,
                  axes: Axes) -> dict:
    categories = sorted({e.target_type for e in episodes})
    ids = {c: k for k, c in enumerate(categories)}
    goals: dict[str, list[dict]] = {}
    for ep in episodes:
        key = f"{Path(scene_id(ep.house_id)).name}_{ep.target_type}"
        goals.setdefault(key, []).append(goal(ep, houses[ep.house_id], axes))
    return {"episodes": [habitat_episode(e, step_m, axes) for e in episodes],
            "category_to_task_category_id": ids,
            "category_to_scene_annotation_category_id": dict(ids),
            "goals_by_category": goals}


def scene_glb(house: House, assets_dir: str, axes: Axes) -> bytes:
    """The house as a binary glTF in `axes`: "house" keeps the JSON's coordinates as they are
    (the normals, computed from the numbers, stay outward), "gltf" negates z as the house
    pictures' GLB does (trimesh reverses the windings of a mirroring transform)."""
    scene = trimesh.Scene()
    for item in house_meshes(house, assets_dir):
        mesh = item.mesh.copy()
        mesh.metadata.pop(LOOK_KEY, None)  # the renderers' cache key holds a local path
        if axes == "gltf":
            mesh.apply_transform(GLTF_FROM_HOUSE)
        scene.add_geometry(mesh, node_name=f"{item.kind}:{item.id}", geom_name=item.id)
    buffer = io.BytesIO()
    scene.export(buffer, file_type="glb")
    return buffer.getvalue()


def write_json_gz(path: Path, data: dict) -> None:
    text = json.dumps(data, sort_keys=True, separators=(",", ":")).encode()
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0,
                                                  filename="") as f:
        f.write(text)


def export_habitat(artifacts: Artifacts, dest: Path, step_m: float,
                   axes: Axes = "house") -> HabitatReport:
    path = artifacts.episodes_file
    if not path.exists():
        raise RecordFileError(f"{path}: missing (run the episodes stage first)")
    by_split: dict[str, list[Episode]] = defaultdict(list)
    for ep in iter_records(path, Episode):
        by_split[ep.split].append(ep)
    wanted = {e.house_id for eps in by_split.values() for e in eps}
    houses = {row.house_id: row.house()
              for row in iter_records(artifacts.houses_file, HouseRow)
              if row.house_id in wanted}
    missing = sorted(wanted - set(houses))
    if missing:
        raise RecordFileError(f"{artifacts.houses_file}: no house {missing[0]!r} "
                              "for its episodes")
    report = HabitatReport()
    with atomic_dir(Path(dest)) as out:
        for split, eps in sorted(by_split.items()):
            write_json_gz(out / "objectnav" / split / f"{split}.json.gz",
                          split_dataset(eps, houses, step_m, axes))
            report.splits[split] = len(eps)
            report.episodes += len(eps)
        (out / "scenes").mkdir()
        for house_id, house in sorted(houses.items()):
            (out / scene_id(house_id)).write_bytes(scene_glb(house, str(artifacts.assets), axes))
            report.scenes += 1
    return report
