"""Contact sheets of every model that can draw targets, as the Done frames show it: each model's
object alone in a room (the house's other objects taken out, its floor and walls kept), drawn
by the dataset's own renderer from the camera the goal search uses (`sim.eye_height_m` high,
`sim.horizon_deg` down, `sim.fov_deg` wide) at a Done view's distance from its box, from its
front, its front corner, its side and its back (a wall object: its front and both front
corners), each tile the frame's pixels round the target (at least `CROP_PX` square, scaled
to `TILE_PX`), labelled with the names the houses give the model. A look check for
people: which models do not read as their names, from which side
(prompts/episodes/unrecognisable_targets.yaml).

    python -m bench.target_models_sheet [ARTIFACTS] [--out DIR] [--per-sheet 24]

Models: those of the target pool (the height band's objects drawn with a model, before the
unrecognisable list) of every house and of every episode's target, most objects first, each
alone in the middle of the first house's largest room (`draw_model`); then
(`--library`) every other furnishable model of the assets index in the height band (not a door
or window, not hung from the ceiling), which another catalogue or matcher could draw, each
standing in the middle of the first house's largest room, labelled with its library name
(`L`). Prints one line per model and writes DIR/models-NN.png.
"""

from __future__ import annotations

import argparse
import math
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
from PIL import Image, ImageDraw

from pipeline.config import load_params
from pipeline.episodes.targets import target_candidates, unrecognisable_models
from pipeline.parquet import iter_records
from pipeline.paths import Artifacts
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from schemas.asset import AssetRecord
from schemas.episode import Episode, Pose
from schemas.house import House, HouseObject, HouseRow, Room, Vec3

TILE_PX = 150
CROP_PX = 100  # the least square of the frame a tile shows (a small target scaled up)
LABEL_PX = 30
DONE_GAP_M = 0.8  # the camera this far from the target's box (the nearest goal cells' distance)
SIDES = {"floor": (0, 45, 90, 180), "surface": (0, 45, 90, 180), "wall": (0, 40, -40)}  # off
# the model's front, degrees
SURFACE_M = 0.75  # a surface model of the library's stands this high (a table's top)


@dataclass
class ModelLook:
    asset_id: str
    house: House
    obj: HouseObject
    names: Counter = field(default_factory=Counter)
    targets: Counter = field(default_factory=Counter)
    library: bool = False  # not in today's houses: shown in `library_looks`'s room


def collect(artifacts: Artifacts, params_path: Path) -> tuple[list[ModelLook], House]:
    """Every target-drawing model with one object of it (the first by house and id), the
    names the houses give it (pool objects) and the names its episodes' targets have."""
    params = load_params(params_path)
    episodes = params.episodes.model_copy(update={"exclude_unrecognisable_models": False})
    targets: dict[str, list[str]] = defaultdict(list)
    for e in iter_records(artifacts.episodes_file, Episode):
        targets[e.house_id].append(e.target_object_id)
    looks: dict[str, ModelLook] = {}
    first = None
    for row in iter_records(artifacts.houses_file, HouseRow):
        house = row.house()
        first = first or house
        by_id = {o.id: o for o in house.objects}
        pool = target_candidates(house, episodes, models_only=episodes.targets_with_model_only)
        for o in pool + [by_id[i] for i in targets.get(house.house_id, [])]:
            if o.asset_id is None:
                continue
            look = looks.setdefault(o.asset_id, ModelLook(o.asset_id, house, o))
            if o in pool:
                look.names[o.name] += 1
        for i in targets.get(house.house_id, []):
            o = by_id[i]
            if o.asset_id is not None:
                looks[o.asset_id].targets[o.name] += 1
    return sorted(looks.values(), key=lambda m: (-sum(m.names.values()), m.asset_id)), first


def library_looks(artifacts: Artifacts, params_path: Path, known: set[str], stage: House
                  ) -> list[ModelLook]:
    """Every furnishable model of the assets index in the height band that is not in
    `known`, as an object alone in the middle of `stage`'s largest room: a floor model on the
    floor, a surface model `SURFACE_M` up (a table's top), a wall model at its elevation."""
    ep = load_params(params_path).episodes
    room = largest_room(stage)
    out = []
    for a in iter_records(artifacts.assets / "index.parquet", AssetRecord):
        if a.door_or_window or a.placement not in SIDES or a.asset_id in known:
            continue
        bottom = {"surface": SURFACE_M, "wall": a.elevation_m}.get(a.placement, 0.0)
        if not (bottom <= ep.target_max_height_m and bottom + a.height_m >= ep.target_min_height_m):
            continue
        obj = stage.objects[0].model_copy(update=dict(
            id="look", name=a.name, object_type=a.category, room_id=room.id, yaw_deg=0,
            position=Vec3(x=0.0, y=bottom + a.height_m / 2, z=0.0),
            size=Vec3(x=a.width_m, y=a.height_m, z=a.depth_m), placement=a.placement,
            support="wall" if a.placement == "wall" else "floor", asset_id=a.asset_id,
            asset_library=a.library, asset_axes=None))
        look = ModelLook(a.asset_id, stage, obj, library=True)
        look.names[f"{a.name} ({a.category})"] += 1
        out.append(look)
    return sorted(out, key=lambda m: (m.obj.placement, m.obj.object_type, m.asset_id))


def largest_room(house: House) -> Room:
    return max(house.rooms, key=lambda r: shapely.Polygon([(p.x, p.z) for p in
                                                           r.floor_polygon]).area)


def view_poses(obj: HouseObject) -> list[tuple[int, Pose]]:
    """The camera's poses round the object: at each side's angle off its front, DONE_GAP_M
    beyond its box's half-extent that way, facing it (rotation to the whole degree)."""
    sides = SIDES["wall" if obj.support == "wall" else "floor"]
    out = []
    for off in sides:
        a = math.radians(obj.yaw_deg + off)
        dx, dz = math.sin(a), math.cos(a)
        local = math.radians(off)
        half = abs(math.cos(local)) * obj.size.z / 2 + abs(math.sin(local)) * obj.size.x / 2
        r = half + DONE_GAP_M
        rotation = round(math.degrees(math.atan2(-dx, -dz))) % 360
        out.append((off, Pose(x=obj.position.x + r * dx, z=obj.position.z + r * dz,
                              rotation=rotation)))
    return out


def tile(rgb: np.ndarray, mask: np.ndarray, label: str) -> Image.Image:
    """The frame round the target's pixels: a square at least TILE_PX of the frame's pixels
    (clamped to the frame), scaled to TILE_PX; the target's pixels outlined thinly."""
    height, width = mask.shape
    img = Image.fromarray(rgb)
    rows, cols = np.nonzero(mask)
    if len(rows):
        side = max(int(np.ptp(rows)), int(np.ptp(cols))) + 24
        side = min(max(side, CROP_PX), height, width)
        cy, cx = (rows.min() + rows.max()) // 2, (cols.min() + cols.max()) // 2
        y0 = int(min(max(cy - side // 2, 0), height - side))
        x0 = int(min(max(cx - side // 2, 0), width - side))
        img = img.crop((x0, y0, x0 + side, y0 + side))
    out = Image.new("RGB", (TILE_PX, TILE_PX + 12), "white")
    out.paste(img.resize((TILE_PX, TILE_PX)), (0, 0))
    ImageDraw.Draw(out).text((2, TILE_PX), f"{label} {len(rows)}px", fill="black")
    return out


def draw_model(look: ModelLook, stage: House, params_path: Path, artifacts: Artifacts
               ) -> list[Image.Image]:
    """The model's tiles, its object alone in the middle of `stage`'s largest room, yaw 0, on
    the floor, `SURFACE_M` up when it stands on something, a wall object at its height (in
    its own house the views behind it are often beyond a wall)."""
    sim = load_params(params_path).sim
    room = largest_room(stage)
    centre = shapely.Polygon([(p.x, p.z) for p in room.floor_polygon]).centroid
    y = look.obj.position.y if look.obj.support == "wall" else look.obj.size.y / 2 + (
        0.0 if look.obj.support == "floor" else SURFACE_M)
    obj = look.obj.model_copy(update={"room_id": room.id, "yaw_deg": 0,
                                      "position": Vec3(x=centre.x, y=y, z=centre.y)})
    house = stage.model_copy(update={"objects": [obj]})
    tiles = []
    with World(house, sim, assets=artifacts.run_assets(sim)) as world:
        camera = Camera(world)
        body = world.object_to_body[obj.id]
        for off, pose in view_poses(obj):
            frame = camera.render(pose, with_segmentation=True)
            tiles.append(tile(frame.rgb, frame.segmentation == body, f"{off:+d}"))
    return tiles


def sheet(rows: list[tuple[str, list[Image.Image]]], per_row: int) -> Image.Image:
    cell_w = 4 * TILE_PX + 8
    cell_h = TILE_PX + 12 + LABEL_PX
    n_rows = math.ceil(len(rows) / per_row)
    out = Image.new("RGB", (per_row * cell_w, n_rows * cell_h), (200, 200, 200))
    draw = ImageDraw.Draw(out)
    for k, (label, tiles) in enumerate(rows):
        x, y = (k % per_row) * cell_w, (k // per_row) * cell_h
        draw.rectangle((x, y, x + cell_w - 8, y + cell_h - 2), fill="white")
        for t, img in enumerate(tiles):
            out.paste(img, (x + t * TILE_PX, y + LABEL_PX))
        for line, text in enumerate((label[:90], label[90:180])):
            draw.text((x + 2, y + 1 + 14 * line), text, fill="black")
    return out


def label_of(k: int, look: ModelLook, listed: set[str]) -> str:
    names = ", ".join(f"{n} x{c}" for n, c in look.names.most_common(4))
    star = ("*" if look.asset_id in listed else "") + ("L " if look.library else "")
    return f"{k}. {star}{look.asset_id} [{sum(look.targets.values())}T]: {names}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("artifacts", nargs="?", default="artifacts", type=Path)
    parser.add_argument("--params", type=Path, default=Path("params.yaml"))
    parser.add_argument("--out", type=Path, default=Path("/tmp/target-models"))
    parser.add_argument("--per-sheet", type=int, default=24)
    parser.add_argument("--per-row", type=int, default=3)
    parser.add_argument("--library", action="store_true", help="and the index's other models")
    parser.add_argument("--limit", type=int, default=None)
    parser.add_argument("--start", type=int, default=0, help="from the model of this number")
    args = parser.parse_args(argv)
    artifacts = Artifacts(args.artifacts)
    looks, first = collect(artifacts, args.params)
    if args.library:
        looks += library_looks(artifacts, args.params, {m.asset_id for m in looks}, first)
    listed = set(unrecognisable_models())
    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    for k, look in enumerate(looks[:args.limit]):
        if k < args.start:
            continue
        label = label_of(k, look, listed)
        print(f"{k // args.per_sheet:02d} {label}; targets: "
              + ", ".join(f"{n} x{c}" for n, c in look.targets.most_common()), flush=True)
        rows.append((label, draw_model(look, first, args.params, artifacts)))
        if (k + 1) % args.per_sheet == 0 or k == len(looks[:args.limit]) - 1:
            path = args.out / f"models-{k // args.per_sheet:02d}.png"
            sheet(rows, args.per_row).save(path)
            rows = []
    print(f"{len(looks[:args.limit])} models: {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
