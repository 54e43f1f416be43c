"""`divscene export thor DEST`: every house as an AI2-THOR / ProcTHOR house JSON, one file per
house (DEST/<house_id>.json), validated against schemas/thor/procthor-house-1.0.0.schema.json.

Neither the `procthor` (0.0.1.dev2) nor the `ai2thor` (5.0.0) package on PyPI ships a house
schema, so the schema is written from ProcTHOR's own source at allenai/procthor@53d5bd4c
("Update house specification", house schema 1.0.0): the TypedDicts of
`procthor/utils/types.py` (HouseDict, RoomType, Wall, Door, Window, Object,
ProceduralParameters, Light) as `PartialHouse.to_house_dict` and the generators in
`procthor/generation/` fill them in, with the 1.0.0 changes of
`procthor/utils/upgrade_house_version.py` (materials as {name, color}, doors' and windows'
`holePolygon` and `assetPosition` in the wall's frame, `metadata.schema`).

The frame is the same: x east, y up, z north in metres, yaw clockwise seen from above (Unity's
rotation about y), so positions and rotations are copied as they are. What does not carry
over: `assetId` names divscene's models (artifacts/assets/models/<assetId>.glb, Sweet Home 3D's
libraries) or, for the procedural shapes, `divscene/procedural/<shape>`, none of them in
AI2-THOR's asset database; material names are divscene's finishes, not THOR's materials; room
types are the scene's open-vocabulary ones, not ProcTHOR's four.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from pipeline.io import atomic_dir, json_text
from pipeline.parquet import RecordFileError, iter_records
from pipeline.paths import Artifacts
from schemas.episode import Episode
from schemas.house import RGB, Door, House, HouseObject, Room, Vec3, Wall, Window

SCHEMA_VERSION = "1.0.0"
SCHEMA_PATH = Path(__file__).resolve().parents[2] / "schemas" / "thor" / \
    "procthor-house-1.0.0.schema.json"
PROCEDURAL_ASSET = "divscene/procedural/{shape}"
EXTERIOR = "exterior"


class ThorExportError(ValueError):
    """A house that does not validate against the schema; names the house and the key."""


@dataclass
class ThorReport:
    houses: int = 0
    objects: int = 0
    library_objects: int = 0


def _vec(x: float, y: float, z: float) -> dict:
    return {"x": x, "y": y, "z": z}


def _v3(v: Vec3) -> dict:
    return _vec(v.x, v.y, v.z)


def _material(name: str, rgb: RGB) -> dict:
    return {"name": name, "color": {"r": rgb[0], "g": rgb[1], "b": rgb[2]}}


def thor_room(room: Room) -> dict:
    return {"id": room.id, "roomType": room.room_type,
            "floorMaterial": _material(room.floor_material, room.floor_rgb),
            "floorPolygon": [_vec(p.x, 0.0, p.z) for p in room.floor_polygon],
            "ceilings": [], "children": []}


def _wall_polygon(x0: float, z0: float, x1: float, z1: float, height: float) -> list[dict]:
    """ProcTHOR's order: the two floor corners, then the two top corners."""
    return [_vec(x0, 0.0, z0), _vec(x1, 0.0, z1), _vec(x0, height, z0), _vec(x1, height, z1)]


def thor_walls(wall: Wall) -> list[dict]:
    """The room's side of the wall; an outside wall also gets ProcTHOR's exterior side
    (roomId "exterior", the edge reversed)."""
    s, e = wall.start, wall.end
    out = [{"id": wall.id, "roomId": wall.room_id, "material": _material(wall.material, wall.rgb),
            "polygon": _wall_polygon(s.x, s.z, e.x, e.z, wall.height_m)}]
    if wall.exterior:
        out.append({"id": exterior_wall_id(wall), "roomId": EXTERIOR,
                    "material": _material(wall.material, wall.rgb),
                    "polygon": _wall_polygon(e.x, e.z, s.x, s.z, wall.height_m)})
    return out


def exterior_wall_id(wall: Wall) -> str:
    return f"{wall.id}|{EXTERIOR}"


def _hole(corners: list[Vec3]) -> list[dict]:
    return [_v3(corners[0]), _v3(corners[1])]


def _asset_position(corners: list[Vec3]) -> dict:
    """The opening's centre in the wall's frame (x along the wall, y up; z 0), as ProcTHOR's
    `assetPosition`."""
    a, b = corners[0], corners[1]
    return _vec((a.x + b.x) / 2, (a.y + b.y) / 2, 0.0)


def thor_door(door: Door, walls: dict[str, Wall]) -> dict:
    outside = door.room1 is None
    wall1 = exterior_wall_id(walls[door.wall0]) if outside else door.wall1
    return {"id": door.id, "assetId": door.asset_id or f"divscene/door/{door.kind}",
            "room0": door.room0, "room1": door.room0 if outside else door.room1,
            "wall0": door.wall0, "wall1": wall1, "holePolygon": _hole(door.hole_polygon),
            "assetPosition": _asset_position(door.hole_polygon),
            "openable": not outside, "openness": 1.0}


def thor_window(window: Window, walls: dict[str, Wall]) -> dict:
    wall = walls[window.wall_id]
    return {"id": window.id, "assetId": window.asset_id or "divscene/window",
            "room0": window.room_id, "room1": window.room_id, "wall0": window.wall_id,
            "wall1": exterior_wall_id(wall) if wall.exterior else wall.id,
            "holePolygon": _hole(window.hole_polygon),
            "assetPosition": _asset_position(window.hole_polygon)}


def thor_object(obj: HouseObject) -> dict:
    return {"id": obj.id,
            "assetId": obj.asset_id or PROCEDURAL_ASSET.format(shape=obj.shape),
            "position": _v3(obj.position), "rotation": _vec(0.0, float(obj.yaw_deg), 0.0),
            "kinematic": obj.support in ("floor", "wall"),
            "material": _material(obj.material, obj.rgb), "children": []}


def thor_objects(objects: Iterable[HouseObject]) -> list[dict]:
    """Objects standing on another are its `children` (global positions, as ProcTHOR's)."""
    objects = list(objects)
    made = {o.id: thor_object(o) for o in objects}
    top = []
    for o in objects:
        parent = made.get(o.support)
        (parent["children"] if parent is not None else top).append(made[o.id])
    return top


def _sun(house: House) -> dict:
    """The sun as ProcTHOR's directional light: a Unity light shines along its forward axis,
    Euler (x, y, 0) forward = (sin y cos x, -sin x, cos y cos x), here minus the direction
    towards the sun."""
    light = house.lighting
    s = light.sun_direction
    norm = math.sqrt(s.x * s.x + s.y * s.y + s.z * s.z) or 1.0
    sx, sy, sz = s.x / norm, s.y / norm, s.z / norm
    pitch = math.degrees(math.asin(max(-1.0, min(1.0, sy))))
    yaw = math.degrees(math.atan2(-sx, -sz)) % 360
    r, g, b = light.rgb
    return {"id": "DirectionalLight", "type": "directional",
            "position": _vec(0.0, 0.0, 0.0), "rotation": _vec(round(pitch, 6), round(yaw, 6), 0.0),
            "intensity": light.sun_intensity, "indirectMultiplier": 1.0,
            "rgb": {"r": r, "g": g, "b": b, "a": 1.0},
            "shadow": {"type": "Soft", "strength": 1, "normalBias": 0, "bias": 0,
                       "nearPlane": 0.2, "resolution": "FromQualitySettings"}}


def thor_house(house: House, agent: dict | None = None) -> dict:
    walls = {w.id: w for w in house.walls}
    first = house.rooms[0] if house.rooms else None
    ceiling = _material(first.wall_material, first.wall_rgb) if first else \
        _material("white", (1.0, 1.0, 1.0))
    metadata: dict = {"schema": SCHEMA_VERSION, "generator": "divscene",
                      "houseId": house.house_id, "sceneType": house.scene_type,
                      "category": house.category, "split": house.split,
                      "objectNames": {o.id: o.name for o in house.objects}}
    if agent is not None:
        metadata["agent"] = agent
    return {
        "metadata": metadata,
        "proceduralParameters": {
            "ceilingMaterial": ceiling, "floorColliderThickness": 1.0,
            "receptacleHeight": 0.7, "skyboxId": "divscene-sky",
            "lights": [_sun(house)], "reflections": []},
        "rooms": [thor_room(r) for r in house.rooms],
        "walls": [w for wall in house.walls for w in thor_walls(wall)],
        "doors": [thor_door(d, walls) for d in house.doors],
        "windows": [thor_window(w, walls) for w in house.windows],
        "objects": thor_objects(house.objects),
    }


def thor_agent(episode: Episode, horizon_deg: float, eye_height_m: float) -> dict:
    """metadata.agent: AI2-THOR's agent pose, the house's first episode's start."""
    return {"horizon": horizon_deg, "standing": True,
            "position": _vec(episode.start.x, eye_height_m, episode.start.z),
            "rotation": _vec(0.0, float(episode.start.rotation), 0.0)}


def load_schema() -> dict:
    return json.loads(SCHEMA_PATH.read_text())


def validate(data: dict, schema: dict, where: str) -> None:
    """One line naming the house and the first key that breaks the schema."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema)
    error = next(iter(sorted(validator.iter_errors(data), key=lambda e: list(e.path))), None)
    if error is not None:
        key = "/".join(str(p) for p in error.absolute_path) or "(top)"
        raise ThorExportError(f"{where}: {key}: {error.message}")


def export_thor(artifacts: Artifacts, dest: Path, horizon_deg: float,
                eye_height_m: float) -> ThorReport:
    path = artifacts.houses_file
    if not path.exists():
        raise RecordFileError(f"{path}: missing (run the layout stage first)")
    from schemas.house import HouseRow

    firsts: dict[str, Episode] = {}
    episodes = artifacts.episodes_file
    if episodes.exists():
        for ep in iter_records(episodes, Episode):
            firsts.setdefault(ep.house_id, ep)
    schema = load_schema()
    report = ThorReport()
    with atomic_dir(Path(dest)) as out:
        for row in iter_records(path, HouseRow):
            house = row.house()
            first = firsts.get(house.house_id)
            agent = thor_agent(first, horizon_deg, eye_height_m) if first else None
            data = thor_house(house, agent)
            validate(data, schema, f"{path}: house {house.house_id}")
            (out / f"{house.house_id}.json").write_text(json_text(data))
            report.houses += 1
            report.objects += len(house.objects)
            report.library_objects += sum(o.asset_id is not None for o in house.objects)
    return report
