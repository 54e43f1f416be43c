"""Rendering speed: frames per second per core at 300x300, with and without the segmentation
mask, on houses the real layout builds, plus the time to build a world and a grid per house.

Houses come from the describe (offline) and layout stages run into a temporary directory with
the default params. "default" is every house of that sample (1-5 rooms, the default
distribution); "full_scale" is the subset shaped like the paper's houses (2-3 rooms, at least
100 objects). Frames are rendered from seeded random reachable cells and headings. Speeds are
per CPU second of this process (TinyRenderer is single-threaded), so other work on the machine
does not count against them; wall-clock rates are reported too.

Also: the build time of the two ways to give pybullet a mesh (temporary OBJ files, which the
library uses, and vertex arrays), a breakdown of one frame's cost (an empty scene, walls and
floors only, the whole house, half the resolution), and a cProfile of one render loop.

    .venv/bin/python -m bench.bench_render [--houses 24] [--frames 40] [--egl]

Writes bench/results/render.json.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import json
import os
import platform
import pstats
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import pybullet as p

from pipeline.config import GridParams, SimParams, load_params
from pipeline.grid import compute_grid
from pipeline.parquet import read_records
from pipeline.paths import Artifacts
from pipeline.scene.house import house_meshes
from pipeline.sim.camera import Camera
from pipeline.sim.world import World, shape_parts
from schemas.episode import Pose
from schemas.house import House, HouseRow
from stages import describe, layout

RESULTS = Path(__file__).parent / "results" / "render.json"
SEED = 20240607


def make_houses(n: int, workers: int) -> list[House]:
    params = load_params()
    params = params.model_copy(update={
        "describe": params.describe.model_copy(update={"n_houses": n}),
        "execution": params.execution.model_copy(update={"workers": workers}),
        "layout": params.layout.model_copy(update={"n_pictures": 0}),
    })
    with tempfile.TemporaryDirectory() as tmp:
        artifacts = Artifacts(Path(tmp))
        describe.run(params, artifacts)
        layout.run(params, artifacts)
        rows = read_records(artifacts.houses / "houses.parquet", HouseRow)
    return [r.house() for r in rows]


def poses_for(house: House, sim: SimParams, n: int) -> list[Pose]:
    grid, _ = compute_grid(house, 0.25, sim.agent_radius_m, sim.agent_height_m,
                           GridParams().step_over_m)
    cells = grid.cells()
    rng = np.random.default_rng(SEED)
    picks = rng.integers(0, len(cells), n)
    return [Pose(x=grid.position_of(*cells[k])[0], z=grid.position_of(*cells[k])[1],
                 rotation=int(rng.choice([0, 90, 180, 270]))) for k in picks]


def frame_rate(camera: Camera, poses: list[Pose], segmentation: bool) -> tuple[float, float]:
    """(frames per CPU second, frames per wall second)."""
    _ = camera.render(poses[0], segmentation).rgb  # warm up
    cpu, wall = time.process_time(), time.perf_counter()
    for pose in poses:
        _ = camera.render(pose, segmentation).rgb  # the raster renderer shades it when read
    return (len(poses) / (time.process_time() - cpu), len(poses) / (time.perf_counter() - wall))


def measure_house(house: House, sim: SimParams, n_frames: int) -> dict:
    t0 = time.perf_counter()
    grid, _ = compute_grid(house, 0.25, sim.agent_radius_m, sim.agent_height_m,
                           GridParams().step_over_m)
    t1 = time.perf_counter()
    meshes = house_meshes(house, str(Artifacts().assets))  # the repository's library
    t2 = time.perf_counter()
    world = World(house, sim, meshes=meshes)
    t3 = time.perf_counter()
    with world:
        camera = Camera(world)
        poses = poses_for(house, sim, n_frames)
        rgb = frame_rate(camera, poses, False)
        seg = frame_rate(camera, poses, True)
    return {
        "house_id": house.house_id,
        "rooms": len(house.rooms),
        "objects": len(house.objects),
        "triangles": sum(len(m.mesh.faces) for m in meshes),
        "grid_s": round(t1 - t0, 4),
        "meshes_s": round(t2 - t1, 4),
        "world_s": round(t3 - t2, 4),
        "fps_cpu": round(rgb[0], 2),
        "fps_cpu_with_mask": round(seg[0], 2),
        "fps_wall": round(rgb[1], 2),
        "fps_wall_with_mask": round(seg[1], 2),
    }


def summarise(rows: list[dict]) -> dict:
    if not rows:
        return {"houses": 0}
    keys = ["objects", "triangles", "grid_s", "meshes_s", "world_s", "fps_cpu",
            "fps_cpu_with_mask", "fps_wall", "fps_wall_with_mask"]
    out: dict = {"houses": len(rows)}
    for key in keys:
        values = [r[key] for r in rows]
        out[key] = {"mean": round(statistics.fmean(values), 3), "min": min(values),
                    "max": max(values)}
    return out


def build_methods(house: House) -> dict:
    """Seconds to create every visual shape and body: OBJ files (the library) vs arrays."""
    meshes = house_meshes(house, str(Artifacts().assets))  # the repository's library
    parts = [part for m in meshes for part in shape_parts(m.mesh)]
    out = {}
    client = p.connect(p.DIRECT)
    p.setPhysicsEngineParameter(enableFileCaching=0, physicsClientId=client)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            for k, part in enumerate(parts):
                path = os.path.join(tmp, f"{k}.obj")
                Path(path).write_text(part.obj_text())
                shape = p.createVisualShape(p.GEOM_MESH, fileName=path, rgbaColor=part.rgba,
                                            physicsClientId=client)
                p.createMultiBody(0, -1, shape, physicsClientId=client)
            out["obj_files_s"] = round(time.perf_counter() - t0, 4)
        p.resetSimulation(physicsClientId=client)
        t0 = time.perf_counter()
        for part in parts:
            corners = part.vertices[part.faces].reshape(-1, 3)  # flat shading: unshared corners
            shape = p.createVisualShape(
                p.GEOM_MESH, vertices=corners.tolist(), indices=list(range(len(corners))),
                normals=np.repeat(part.normals, 3, axis=0).tolist(), rgbaColor=part.rgba,
                physicsClientId=client)
            p.createMultiBody(0, -1, shape, physicsClientId=client)
        out["vertex_arrays_s"] = round(time.perf_counter() - t0, 4)
    finally:
        p.disconnect(physicsClientId=client)
    out["shapes"] = len(parts)
    return out


def frame_breakdown(house: House, sim: SimParams, n_frames: int) -> dict:
    """Milliseconds of CPU per frame for parts of the scene and at half the resolution."""
    meshes = house_meshes(house, str(Artifacts().assets))  # the repository's library
    poses = poses_for(house, sim, n_frames)
    bare = house.model_copy(update={"objects": []})
    structure = [m for m in meshes if m.kind != "object"]
    half = sim.model_copy(update={"width": sim.width // 2, "height": sim.height // 2})
    cases = {
        "empty_scene": (bare, [], sim),
        "walls_and_floors": (bare, structure, sim),
        "whole_house": (house, meshes, sim),
        "whole_house_half_resolution": (house, meshes, half),
    }
    out = {}
    for name, (h, m, s) in cases.items():
        with World(h, s, meshes=m) as world:
            cpu_fps, _ = frame_rate(Camera(world), poses, False)
        out[name] = round(1000.0 / cpu_fps, 2)
    return out


def profile_loop(house: House, sim: SimParams, n_frames: int) -> list[dict]:
    with World(house, sim) as world:
        camera = Camera(world)
        poses = poses_for(house, sim, n_frames)
        profiler = cProfile.Profile()
        profiler.enable()
        for pose in poses:
            frame = camera.render(pose, True)
            camera.visible_objects(frame, pose)
        profiler.disable()
    stats = pstats.Stats(profiler, stream=io.StringIO())
    total = stats.total_tt  # type: ignore[attr-defined]
    rows = []
    for (file, line, name), (_, ncalls, tottime, _, _) in stats.stats.items():  # type: ignore
        rows.append({"function": f"{Path(file).name}:{line}:{name}", "calls": ncalls,
                     "share": round(tottime / total, 4)})
    rows.sort(key=lambda r: -r["share"])
    return rows[:8]


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--houses", type=int, default=24)
    parser.add_argument("--frames", type=int, default=40)
    parser.add_argument("--workers", type=int, default=2, help="for building the houses")
    parser.add_argument("--egl", action="store_true", help="also measure the EGL renderer")
    args = parser.parse_args()
    os.environ.setdefault("DIVSCENE_NO_PROGRESS", "1")
    houses = make_houses(args.houses, args.workers)
    sim = SimParams()
    rows = [measure_house(h, sim, args.frames) for h in houses]
    full = [r for r in rows if 2 <= r["rooms"] <= 3 and r["objects"] >= 100]
    biggest = max(houses, key=lambda h: len(h.objects))
    result = {
        "machine": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "resolution": [sim.width, sim.height],
        "frames_per_house": args.frames,
        "default": summarise(rows),
        "full_scale": summarise(full),
        "per_house": rows,
        "build_methods": build_methods(biggest),
        "frame_ms_breakdown": frame_breakdown(biggest, sim, args.frames),
        "profile_top": profile_loop(biggest, sim, args.frames),
        "profiled_house": biggest.house_id,
    }
    if args.egl:
        egl = sim.model_copy(update={"renderer": "egl"})
        result["egl"] = summarise([measure_house(h, egl, args.frames) for h in houses[:4]])
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    summary = {k: result[k] for k in ("default", "full_scale", "build_methods",
                                      "frame_ms_breakdown", "profile_top")}
    print(json.dumps(summary, indent=2, sort_keys=True))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
