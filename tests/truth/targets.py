"""An independent count of what issue 23 asks of targets, starts and Done frames, from a
build's records (no code shared with `pipeline/episodes/` or the raster renderer):

    python -m tests.truth.targets ARTIFACTS [--params params.yaml] [--houses N] [--no-render]
                                            [--out FILE.json]

- target kinds (floor / on top of something / wall, from each object's `support`) and the
  share under 0.3 m (largest side), against the pool: every object of the houses whose box
  overlaps 0.3-2.0 m in height, and of those the ones drawn with a library model (the pool
  under `episodes.targets_with_model_only`); and the share of targets drawn with a library
  model;
- ambiguous targets under the rule "alike" (success counts every object a viewer cannot tell
  apart from the target): an episode whose recorded class (`target_object_ids`) is not the
  set this module finds itself from the house JSON (the objects reached from the target by
  steps between objects of one display name or one library model), or misses the target, or
  leaves out an object carrying the target's name or model; and whether each episode
  records the rule;
- starts in the target's room, from the grid records; and starts out of range of every object
  of the target's class (`episodes.start_beyond_class_range`): the start's floor distance to
  each one's box (this module's own point-to-rectangle distance) over `sim.visibility_distance_m`;
- Done frames: the target's pixels (the steps' counts), its box (8 corners, projected by this
  module's own pinhole camera) reaching past the frame's edge, and, rendered again with
  pybullet's TinyRenderer (not the raster renderer that chose them): the target's pixels in
  the Done frame's segmentation, whether they touch the frame's edge, and their share of the
  target's silhouette drawn alone (every other body moved away) in a frame 3x as wide at the
  same focal length; and of the targets whose top is above `episodes.top_in_frame_above_m`,
  how many Done frames cut it at the top edge.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

LOW_M, HIGH_M = 0.3, 2.0
SMALL_M = 0.3
# the camera (the release's AI2-THOR defaults); `--params` reads a build's sim section instead
CAMERA = {"eye_height_m": 1.5, "horizon_deg": 30.0, "fov_deg": 90.0, "width": 300}
VISIBILITY_M = {"m": 1.5}  # sim.visibility_distance_m (the release's 1.5 m)
TOP_ABOVE_M = {"m": 1.5}  # episodes.top_in_frame_above_m: a target whose top is above shows it


def kind(obj: dict) -> str:
    return obj["support"] if obj["support"] in ("floor", "wall") else "on top"


def in_band(obj: dict) -> bool:
    y, h = obj["position"]["y"], obj["size"]["y"]
    return y - h / 2 <= HIGH_M and y + h / 2 >= LOW_M


def alike(a: dict, b: dict) -> bool:
    """A viewer cannot tell a from b: one display name, or one library model."""
    return a["name"] == b["name"] or (a.get("asset_id") is not None
                                      and a.get("asset_id") == b.get("asset_id"))


def same_class(target: dict, objects: list[dict]) -> set[str]:
    """The ids reached from the target by steps between alike objects (breadth first)."""
    found, frontier = {target["id"]}, [target]
    while frontier:
        nxt = [o for o in objects if o["id"] not in found
               and any(alike(o, f) for f in frontier)]
        found.update(o["id"] for o in nxt)
        frontier = nxt
    return found


def ambiguous(e: dict, target: dict, objects: list[dict]) -> bool:
    recorded = set(e.get("target_object_ids") or [])
    outside = [o for o in objects if o["id"] not in recorded]
    return (recorded != same_class(target, objects) or target["id"] not in recorded
            or any(alike(o, target) for o in outside))


def small(obj: dict) -> bool:
    return max(obj["size"]["x"], obj["size"]["y"], obj["size"]["z"]) < SMALL_M


def shares(objects: list[dict]) -> dict:
    n = len(objects)
    kinds = Counter(kind(o) for o in objects)
    out = {k: round(100 * kinds[k] / n, 2) if n else 0.0 for k in ("floor", "on top", "wall")}
    out["under_0.3m"] = round(100 * sum(small(o) for o in objects) / n, 2) if n else 0.0
    out["n"] = n
    return out


def floor_distance(obj: dict, x: float, z: float) -> float:
    """Floor-plane distance from (x, z) to the object's yawed box (0 inside it): the point in
    the box's own axes (x across its front, z front to back), then past each half side."""
    yaw = math.radians(obj["yaw_deg"])
    dx, dz = x - obj["position"]["x"], z - obj["position"]["z"]
    across = dx * math.cos(yaw) - dz * math.sin(yaw)
    along = dx * math.sin(yaw) + dz * math.cos(yaw)
    out_x = max(abs(across) - obj["size"]["x"] / 2, 0.0)
    out_z = max(abs(along) - obj["size"]["z"] / 2, 0.0)
    return math.hypot(out_x, out_z)


def box_corners(obj: dict) -> np.ndarray:
    """(8, 3) world corners (x east, y up, z north) of the object's yawed box."""
    c, s = obj["position"], obj["size"]
    yaw = math.radians(obj["yaw_deg"])
    # yaw 0 faces +z, 90 faces +x: the object's x axis turns to (cos, -sin) in (x, z)
    ax = np.array([math.cos(yaw), 0.0, -math.sin(yaw)])
    az = np.array([math.sin(yaw), 0.0, math.cos(yaw)])
    out = []
    for dx in (-0.5, 0.5):
        for dy in (-0.5, 0.5):
            for dz in (-0.5, 0.5):
                out.append(np.array([c["x"], c["y"], c["z"]]) + dx * s["x"] * ax
                           + np.array([0.0, dy * s["y"], 0.0]) + dz * s["z"] * az)
    return np.array(out)


def camera_axes(heading: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """forward, right, up (world x, y, z) of the agent's camera: heading 0 north (+z), 90
    east (+x), tilted down by the horizon."""
    h, t = math.radians(heading), math.radians(CAMERA["horizon_deg"])
    flat = np.array([math.sin(h), 0.0, math.cos(h)])
    forward = flat * math.cos(t) + np.array([0.0, -math.sin(t), 0.0])
    up = flat * math.sin(t) + np.array([0.0, math.cos(t), 0.0])
    right = np.cross(forward, up)
    return forward, right, up


def box_past_edge(obj: dict, x: float, z: float, heading: int) -> bool:
    """Whether the projected box reaches past the frame's edge (or behind the eye)."""
    forward, right, up = camera_axes(heading)
    rel = box_corners(obj) - np.array([x, CAMERA["eye_height_m"], z])
    depth = rel @ forward
    if (depth <= 0.05).any():
        return True
    f = 1.0 / math.tan(math.radians(CAMERA["fov_deg"] / 2))
    u, v = f * (rel @ right) / depth, f * (rel @ up) / depth
    return bool((np.abs(u) > 1).any() or (np.abs(v) > 1).any())


def render_counts(world, body: int, x: float, z: float, heading: int
                  ) -> tuple[int, bool, int, bool]:
    """TinyRenderer: the body's pixels in the frame and whether they touch its edge; then its
    pixels alone in a 3x wider frame at the same focal length (every other body moved away);
    and whether its pixels touch the frame's top edge."""
    from pipeline.sim.bullet import p

    forward, _, up = camera_axes(heading)
    eye = (x, z, CAMERA["eye_height_m"])  # pybullet frame: east, north, up
    fov, size = CAMERA["fov_deg"], CAMERA["width"]
    fwd = (forward[0], forward[2], forward[1])
    upv = (up[0], up[2], up[1])
    view = p.computeViewMatrix(eye, tuple(e + f for e, f in zip(eye, fwd, strict=True)), upv)
    near, far = 0.05, 30.0
    proj = p.computeProjectionMatrixFOV(fov, 1.0, near, far)
    _, _, _, _, seg = p.getCameraImage(size, size, view, proj, renderer=p.ER_TINY_RENDERER,
                                       physicsClientId=world.client)
    mask = np.asarray(seg).reshape(size, size) == body
    touches = bool(mask[0].any() or mask[-1].any() or mask[:, 0].any() or mask[:, -1].any())
    wide_fov = 2 * math.degrees(math.atan(3 * math.tan(math.radians(fov / 2))))
    wide = p.computeProjectionMatrixFOV(wide_fov, 1.0, near, far)
    moved = []
    for other in [*world.body_to_object, *world.structure_bodies]:
        if other != body:
            pos, orn = p.getBasePositionAndOrientation(other, physicsClientId=world.client)
            moved.append((other, pos, orn))
            p.resetBasePositionAndOrientation(other, (pos[0], pos[1], pos[2] - 500.0), orn,
                                              physicsClientId=world.client)
    _, _, _, _, seg = p.getCameraImage(3 * size, 3 * size, view, wide,
                                       renderer=p.ER_TINY_RENDERER,
                                       physicsClientId=world.client)
    for other, pos, orn in moved:
        p.resetBasePositionAndOrientation(other, pos, orn, physicsClientId=world.client)
    whole = int((np.asarray(seg).reshape(3 * size, 3 * size) == body).sum())
    return int(mask.sum()), touches, whole, bool(mask[0].any())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("artifacts", type=Path)
    ap.add_argument("--params", type=Path, help="a build's params.yaml (its sim camera)")
    ap.add_argument("--houses", type=int, default=0, help="render only the first N houses")
    ap.add_argument("--no-render", action="store_true")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args(argv)
    root = args.artifacts
    sim = {}
    if args.params:
        import yaml

        sim = (yaml.safe_load(args.params.read_text()) or {}).get("sim") or {}
        CAMERA.update({k: sim[k] for k in CAMERA if k in sim})
        VISIBILITY_M["m"] = float(sim.get("visibility_distance_m", VISIBILITY_M["m"]))
        episodes_section = (yaml.safe_load(args.params.read_text()) or {}).get("episodes") or {}
        TOP_ABOVE_M["m"] = float(episodes_section.get("top_in_frame_above_m", math.inf))
    houses = {r["house_id"]: json.loads(r["house_json"]) for r in pq.read_table(
        root / "houses/houses.parquet", columns=["house_id", "house_json"]).to_pylist()}
    grids = {r["house_id"]: r for r in pq.read_table(root / "grid/grids.parquet").to_pylist()}
    episodes = pq.read_table(root / "episodes/episodes.parquet").to_pylist()
    steps = pq.read_table(root / "episodes/steps", columns=[
        "episode_id", "action", "target_pixels", "x", "z", "rotation"]).to_pylist()
    done = {s["episode_id"]: s for s in steps if s["action"] == "Done"}

    pool, targets, class_sizes = [], [], []
    for house in houses.values():
        pool += [o for o in house["objects"] if in_band(o)]
    modelled = [o for o in pool if o.get("asset_id") is not None]
    n_ambiguous, no_rule, out_of_room, box_cut = 0, 0, 0, 0
    in_range, nearest = 0, []
    for e in episodes:
        house = houses[e["house_id"]]
        target = next(o for o in house["objects"] if o["id"] == e["target_object_id"])
        targets.append(target)
        n_ambiguous += ambiguous(e, target, house["objects"])
        no_rule += e.get("target_rule") != "alike"
        class_sizes.append(len(same_class(target, house["objects"])))
        g = grids[e["house_id"]]
        i = round((e["start"]["x"] - g["origin_x"]) / g["cell_size"])
        j = round((e["start"]["z"] - g["origin_z"]) / g["cell_size"])
        rooms = {(a, b): r for a, b, r in zip(g["cells_i"], g["cells_j"], g["room_of_cell"],
                                               strict=True)}
        out_of_room += rooms.get((i, j)) != target["room_id"]
        by_id = {o["id"]: o for o in house["objects"]}
        near = min(floor_distance(by_id[k], e["start"]["x"], e["start"]["z"])
                   for k in same_class(target, house["objects"]))
        nearest.append(near)
        in_range += near <= VISIBILITY_M["m"]
        box_cut += box_past_edge(target, e["goal"]["x"], e["goal"]["z"], e["goal"]["rotation"])
    pixels = [done[e["episode_id"]]["target_pixels"] for e in episodes]
    n = len(episodes)
    report = {
        "episodes": n,
        "targets": shares(targets), "pool_in_band": shares(pool),
        "pool_in_band_with_model": shares(modelled),
        "library_drawn_targets_pct": round(
            100 * sum(t.get("asset_id") is not None for t in targets) / n, 2) if n else 0.0,
        "ambiguous_targets": n_ambiguous, "episodes_without_rule": no_rule,
        "targets_with_siblings": sum(c > 1 for c in class_sizes),
        "class_size_max": max(class_sizes, default=0),
        "starts_outside_target_room": out_of_room,
        "starts_in_range_of_class": in_range,
        "start_to_class_m_min": round(min(nearest), 4) if nearest else None,
        "done_pixels_min": min(pixels), "done_pixels_median": float(np.median(pixels)),
        "done_box_past_edge_pct": round(100 * box_cut / n, 2),
    }
    if not args.no_render:
        report.update(render_report(root, houses, episodes, args.houses, sim))
    text = json.dumps(report, indent=1)
    print(text)
    if args.out:
        args.out.write_text(text + "\n")
    return 0


def render_report(root: Path, houses: dict, episodes: list[dict], limit: int,
                  sim_keys: dict) -> dict:
    from pipeline.config import SimParams
    from pipeline.paths import Artifacts
    from pipeline.sim.world import World
    from schemas.house import House

    sim = SimParams(**{**sim_keys, "renderer": "tiny"})
    assets = Artifacts(root).run_assets(sim)
    by_house: dict[str, list[dict]] = {}
    for e in episodes:
        by_house.setdefault(e["house_id"], []).append(e)
    rows, tops = [], []
    for k, (house_id, eps) in enumerate(by_house.items()):
        if limit and k >= limit:
            break
        house = House.model_validate(houses[house_id])
        with World(house, sim, assets=assets) as world:
            for e in eps:
                body = world.object_to_body[e["target_object_id"]]
                g = e["goal"]
                px, touches, whole, top = render_counts(world, body, g["x"], g["z"],
                                                        g["rotation"])
                target = next(o for o in houses[house_id]["objects"]
                              if o["id"] == e["target_object_id"])
                tall = target["position"]["y"] + target["size"]["y"] / 2 > TOP_ABOVE_M["m"]
                rows.append((e["episode_id"], px, touches, whole))
                tops.append((tall, top))
    share = [px / w if w else 0.0 for _, px, _, w in rows]
    return {
        "rendered_episodes": len(rows),
        "tiny_done_pixels_min": min(px for _, px, _, _ in rows),
        "tiny_touching_edge_pct": round(100 * sum(t for _, _, t, _ in rows) / len(rows), 2),
        "tiny_share_min": round(min(share), 4),
        "tiny_share_under_60pct": sum(s < 0.6 for s in share),
        "tiny_share_under_55pct": sum(s < 0.55 for s in share),
        "tiny_share_median": round(float(np.median(share)), 4),
        # targets whose box's top is above episodes.top_in_frame_above_m: how many, and how
        # many of those the Done frame cuts at its top edge
        "tiny_tall_targets": sum(t for t, _ in tops),
        "tiny_tall_top_cut": sum(t and c for t, c in tops),
        "tiny_worst": sorted(((round(s, 3), r[0]) for s, r in zip(share, rows, strict=True)))[:8],
    }


if __name__ == "__main__":
    sys.exit(main())
