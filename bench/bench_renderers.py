"""TinyRenderer against the numpy rasteriser (`sim.renderer: raster`, flat: TinyRenderer's look,
and textured: the default), side by side in one run.

Same houses (describe + layout stages run with the default params, as bench_render builds
them), same seeded poses on reachable cells, 300x300. For every house:
- frames per CPU second of this process (the renderers are single-threaded, so this is per
  core and other work on the machine does not count), with and without the segmentation mask,
  for TinyRenderer, for TinyRenderer on meshes whose never-facing triangles are cut (the cheap
  win: undersides below eye height, tops above it), for the flat rasteriser (today's untextured
  frames) and the textured one (textures from sim.textures_dir, light, sky and ground);
- the textured frames' masks against the flat ones', and both frames' distinct colours and
  pure-white pixels;
- setup: the world build (with pybullet's visual shapes for TinyRenderer, without for the
  rasteriser), and the rasteriser's triangle collection;
- PNG encoding of the textured frames, as the episodes stage writes them (zlib level 1, no row
  filter) against the earlier setting (level 3, libpng's adaptive filters): ms and KiB a frame;
- agreement on the same frames: mask pixels (body ids, and objects only: walls, floors and
  background as -1), the visible-object sets, RGB where both masks show the same body.
Then the ratio and the projected render time of the full-scale profile (about 284,000 frames,
4,614 houses) on this machine's cores.

    .venv/bin/python -m bench.bench_renderers [--houses 12] [--frames 40]
        [--houses-from artifacts/houses/houses.parquet]

`--houses-from`: the first --houses houses of a build (the default build's houses, with their
library models from artifacts/assets) instead of building new ones.

Writes bench/results/renderers.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

import cv2
import numpy as np

from bench.bench_render import make_houses, poses_for
from pipeline.config import SimParams
from pipeline.episodes.replay import encode_frame
from pipeline.parquet import read_records
from pipeline.paths import Artifacts
from pipeline.scene.house import SceneMesh, house_meshes
from pipeline.scene.textures import catalogue_or_none
from pipeline.sim.camera import Camera
from pipeline.sim.coords import to_pybullet, to_pybullet_faces
from pipeline.sim.raster.scene import never_facing
from pipeline.sim.shading import colour_stats
from pipeline.sim.world import World
from schemas.episode import Pose
from schemas.house import House, HouseRow

RESULTS = Path(__file__).parent / "results" / "renderers.json"
FULL_SCALE_FRAMES = 284_000
FULL_SCALE_HOUSES = 4_614


def cut_never_facing(meshes: list[SceneMesh], eye_height: float) -> list[SceneMesh]:
    """The meshes without the triangles no eye at `eye_height` over the house faces."""
    points = np.concatenate([to_pybullet(m.mesh.vertices) for m in meshes])
    lo, hi = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
    out = []
    for m in meshes:
        corners = to_pybullet(m.mesh.vertices)[to_pybullet_faces(m.mesh.faces)]
        normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
        offsets = np.einsum("ij,ij->i", normals, corners[:, 0])
        keep = np.flatnonzero(~never_facing(normals, offsets, eye_height, lo, hi))
        out.append(SceneMesh(m.kind, m.id, m.mesh.submesh([keep], append=True)))
    return out


def fps(camera: Camera, poses: list[Pose], segmentation: bool) -> float:
    _ = camera.render(poses[0], segmentation).rgb  # warm up
    start = time.process_time()
    for pose in poses:
        _ = camera.render(pose, segmentation).rgb  # the rgb is shaded when read
    return len(poses) / (time.process_time() - start)


def agreement(tiny: Camera, raster: Camera, poses: list[Pose]) -> dict:
    bodies = [*tiny.world.body_to_object, *tiny.world.structure_bodies]
    objects = np.full(max(bodies) + 2, -1, dtype=np.int64)  # the extra last entry: mask -1
    objects[list(tiny.world.body_to_object)] = list(tiny.world.body_to_object)
    body, object_level, rgb_close, visible_same = [], [], [], 0
    for pose in poses:
        a, b = tiny.render(pose, True), raster.render(pose, True)
        body.append(float((a.segmentation == b.segmentation).mean()))
        object_level.append(float((objects[a.segmentation] == objects[b.segmentation]).mean()))
        same = a.segmentation == b.segmentation
        diff = np.abs(a.rgb.astype(np.int16) - b.rgb.astype(np.int16)).max(axis=2)
        rgb_close.append(float((diff[same] <= 2).mean()))
        visible_same += set(tiny.visible_objects(a, pose)) == set(raster.visible_objects(b, pose))
    return {
        "mask_body_mean": statistics.fmean(body), "mask_body_min": min(body),
        "mask_objects_mean": statistics.fmean(object_level),
        "mask_objects_min": min(object_level),
        "rgb_within_2_mean": statistics.fmean(rgb_close),
        "visible_sets_equal": visible_same / len(poses),
    }


def timed_world(house: House, sim: SimParams, meshes: list[SceneMesh]) -> tuple[World, float]:
    start = time.process_time()
    return World(house, sim, meshes=meshes), time.process_time() - start


def measure_house(house: House, sim: SimParams, n_frames: int,
                  artifacts: Artifacts | None = None) -> dict:
    """`artifacts`: the root whose asset library the house was laid out with (default: the
    repository's; `make bench`'s sample houses come from the full profile's library)."""
    artifacts = artifacts or Artifacts()
    meshes = house_meshes(house, str(artifacts.assets))
    poses = poses_for(house, sim, n_frames)
    raster_sim = sim.model_copy(update={"renderer": "raster", "shading": "flat"})
    textured_sim = sim.model_copy(update={"renderer": "raster", "shading": "textured"})
    catalogue = catalogue_or_none(artifacts.run_assets(sim).textures)
    row: dict = {"house_id": house.house_id, "rooms": len(house.rooms),
                 "objects": len(house.objects), "textures": catalogue is not None}
    tiny_world, row["world_s"] = timed_world(house, sim, meshes)
    raster_world, row["raster_world_s"] = timed_world(house, raster_sim, meshes)
    textured_meshes = house_meshes(house, str(artifacts.assets), textures=catalogue)
    textured_world, _ = timed_world(house, textured_sim, textured_meshes)
    cut = cut_never_facing(meshes, sim.eye_height_m)
    cut_world, _ = timed_world(house, sim, cut)
    with tiny_world, raster_world, cut_world, textured_world:
        tiny, cut_tiny = Camera(tiny_world), Camera(cut_world)
        start = time.process_time()
        raster = Camera(raster_world)  # collects and shades the triangles
        row["raster_setup_s"] = time.process_time() - start
        start = time.process_time()
        textured = Camera(textured_world)  # and the textures, their mip pyramids
        row["textured_setup_s"] = time.process_time() - start
        row["triangles"] = sum(len(m.mesh.faces) for m in meshes)
        row["triangles_cut"] = sum(len(m.mesh.faces) for m in cut)
        for name, camera in (("tiny", tiny), ("tiny_cut", cut_tiny), ("raster", raster),
                             ("textured", textured)):
            row[f"{name}_fps"] = fps(camera, poses, False)
            row[f"{name}_fps_with_mask"] = fps(camera, poses, True)
        row.update(agreement(tiny, raster, poses))
        row.update(look(raster, textured, poses))
        row.update(png_cost([textured.render(pose).rgb for pose in poses]))
    return {k: round(v, 4) if isinstance(v, float) else v for k, v in row.items()}


def look(flat: Camera, textured: Camera, poses: list[Pose]) -> dict:
    """Masks of the textured frames against the flat ones (the same, by construction), and
    the frames' distinct colours and pure-white pixels, flat and textured."""
    same, colours, white = [], {"flat": [], "textured": []}, {"flat": [], "textured": []}
    for pose in poses:
        a, b = flat.render(pose, True), textured.render(pose, True)
        same.append(bool(np.array_equal(a.segmentation, b.segmentation)))
        for name, frame in (("flat", a), ("textured", b)):
            n, w = colour_stats(frame.rgb)
            colours[name].append(n)
            white[name].append(w)
    out: dict = {"textured_masks_equal": statistics.fmean(same)}
    for name in colours:
        out[f"{name}_colours_median"] = float(statistics.median(colours[name]))
        out[f"{name}_white_pct"] = 100.0 * statistics.fmean(white[name])
    return out


def png_cost(frames: list[np.ndarray]) -> dict:
    """CPU ms and KiB a frame of the stage's PNG encoding and of the earlier one."""
    def earlier(rgb: np.ndarray) -> bytes:
        bgr = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)
        return cv2.imencode(".png", bgr, [cv2.IMWRITE_PNG_COMPRESSION, 3])[1].tobytes()

    out = {}
    for name, encode in (("png", lambda rgb: encode_frame(rgb, "png", 0)),
                         ("png_level3_filtered", earlier)):
        start = time.process_time()
        size = sum(len(encode(rgb)) for rgb in frames)
        out[f"{name}_ms"] = 1000.0 * (time.process_time() - start) / len(frames)
        out[f"{name}_kib"] = size / len(frames) / 1024.0
    return out


def summarise(rows: list[dict]) -> dict:
    if not rows:
        return {"houses": 0}
    out: dict = {"houses": len(rows)}
    for key in rows[0]:
        if key in ("house_id", "rooms", "textures"):
            continue
        values = [r[key] for r in rows]
        out[key] = {"mean": round(statistics.fmean(values), 4), "min": min(values),
                    "max": max(values)}
    for mask in ("", "_with_mask"):
        ratios = [r[f"raster_fps{mask}"] / r[f"tiny_fps{mask}"] for r in rows]
        out[f"speedup{mask}"] = {"mean": round(statistics.fmean(ratios), 2),
                                 "min": round(min(ratios), 2), "max": round(max(ratios), 2)}
        ratios = [r[f"textured_fps{mask}"] / r[f"raster_fps{mask}"] for r in rows]
        out[f"textured_vs_flat{mask}"] = {"mean": round(statistics.fmean(ratios), 2),
                                          "min": round(min(ratios), 2),
                                          "max": round(max(ratios), 2)}
    return out


def projection(summary: dict, cores: int) -> dict:
    """Full-scale render time: every frame with its mask (episodes need it for visibility)."""
    out = {}
    for name in ("tiny", "raster", "textured"):
        rate = summary[f"{name}_fps_with_mask"]["mean"]
        frames_h = FULL_SCALE_FRAMES / (rate * cores) / 3600.0
        # the raster renderers' worlds carry no pybullet visual shapes (built faster)
        setup = summary["world_s" if name == "tiny" else "raster_world_s"]["mean"]
        if name != "tiny":
            setup += summary[f"{name}_setup_s"]["mean"]
        out[name] = {"frames_hours": round(frames_h, 3),
                     "setup_hours": round(FULL_SCALE_HOUSES * setup / cores / 3600.0, 3)}
    return out


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--houses", type=int, default=12)
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--workers", type=int, default=2, help="for building the houses")
    parser.add_argument("--houses-from", type=Path, default=None,
                        help="a houses.parquet to take the houses from")
    args = parser.parse_args()
    os.environ.setdefault("DIVSCENE_NO_PROGRESS", "1")
    if args.houses_from is not None:
        rows = read_records(args.houses_from, HouseRow)[:args.houses]
        houses = [r.house() for r in rows]
    else:
        houses = make_houses(args.houses, args.workers)
    sim = SimParams(renderer="tiny")
    rows = [measure_house(h, sim, args.frames) for h in houses]
    full = [r for r in rows if 2 <= r["rooms"] <= 3 and r["objects"] >= 100]
    cores = os.cpu_count() or 1
    default = summarise(rows)
    result = {
        "machine": platform.processor() or platform.machine(),
        "cpus": cores,
        "resolution": [sim.width, sim.height],
        "frames_per_house": args.frames,
        "houses_from": str(args.houses_from) if args.houses_from else "built (describe, layout)",
        "default": default,
        "full_scale": summarise(full),
        "full_scale_projection": projection(default, cores),
        "per_house": rows,
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    keys = ("tiny_fps", "tiny_fps_with_mask", "tiny_cut_fps", "raster_fps",
            "raster_fps_with_mask", "textured_fps", "textured_fps_with_mask", "speedup",
            "speedup_with_mask", "textured_vs_flat_with_mask", "mask_objects_min",
            "mask_body_mean", "visible_sets_equal", "rgb_within_2_mean", "world_s",
            "raster_world_s",
            "raster_setup_s", "textured_setup_s", "textured_masks_equal",
            "flat_colours_median", "textured_colours_median", "flat_white_pct",
            "textured_white_pct", "png_ms", "png_kib", "png_level3_filtered_ms",
            "png_level3_filtered_kib")
    print(json.dumps({
        "default": {k: default[k] for k in keys},
        "full_scale": {k: result["full_scale"].get(k) for k in keys},
        "full_scale_projection": result["full_scale_projection"],
    }, indent=2, sort_keys=True))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
