"""Small objects: on the surfaces that hold them, the least used first."""

from __future__ import annotations

import numpy as np

from pipeline.layout.place.base import (
    CEILING_GAP_M,
    EPS,
    GAP_M,
    MAX_SURFACES_TRIED,
    SMALL_GAP_M,
    SMALL_GRID,
    TALL_SUPPORT_M,
    W_JITTER,
    W_SPREAD,
    Failure,
    Item,
)
from pipeline.layout.place.boxes import _boxes, _gap, _overlap, footprint_dims
from pipeline.layout.place.candidates import Cands
from pipeline.layout.place.state import RoomState, _commit
from pipeline.layout.place.wall import _overlap3
from pipeline.scene.meshes import Surface
from schemas.house import HouseObject


def place_small(state: RoomState, item: Item, rng: np.random.Generator) -> HouseObject | Failure:
    entry = item.entry
    holders = [i for i, p in enumerate(state.placed)
               if entry.type in p.entry.holds and p.obj.support in ("floor", "wall")]
    surfaces = [(i, f) for i in holders for f in state.placed[i].surfaces]
    if not surfaces:
        return Failure("no_surface", f"{entry.type}: nothing in the room holds it")
    sizes = [item.size] if item.min_size == item.size else [item.size, item.min_size]
    for size in sizes:
        found = _solve_small(state, item, size, surfaces, rng)
        if found is not None:
            return found
    return Failure("no_surface", f"{entry.type}: no room left on the {len(surfaces)} "
                   f"surface(s) of {len(holders)} object(s) that hold it")


def _fits_surface(f: Surface, w: float, h: float, d: float, ceiling: float) -> bool:
    sx, sz = f.x1 - f.x0 - 2 * SMALL_GAP_M, f.z1 - f.z0 - 2 * SMALL_GAP_M
    flat = (w <= sx and d <= sz) or (d <= sx and w <= sz)
    return flat and h <= f.clearance - SMALL_GAP_M and f.y + h <= ceiling


def _small_cands(f: Surface, w: float, d: float, base_yaw: int) -> Cands:
    xs, zs, yaws = [], [], []
    for yaw in (base_yaw % 360, (base_yaw + 90) % 360):
        fx, fz = (w, d) if yaw % 180 == 0 else (d, w)
        lo_x, hi_x = f.x0 + SMALL_GAP_M + fx / 2, f.x1 - SMALL_GAP_M - fx / 2
        lo_z, hi_z = f.z0 + SMALL_GAP_M + fz / 2, f.z1 - SMALL_GAP_M - fz / 2
        if hi_x < lo_x - EPS or hi_z < lo_z - EPS:
            continue
        step = max(0.04, min(fx, fz) / 2)
        nx = int(np.clip((hi_x - lo_x) // step + 1, 1, SMALL_GRID))
        nz = int(np.clip((hi_z - lo_z) // step + 1, 1, SMALL_GRID))
        xs.append(np.tile(np.linspace(lo_x, max(lo_x, hi_x), nx), nz))
        zs.append(np.repeat(np.linspace(lo_z, max(lo_z, hi_z), nz), nx))
        yaws.append(np.full(nx * nz, yaw))
    if not xs:
        return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
    return Cands(np.concatenate(xs), np.concatenate(zs), np.concatenate(yaws).astype(int))


def _surface_key(support_id: str, y: float) -> tuple[str, float]:
    return support_id, round(y, 4)


def _solve_small(state: RoomState, item: Item, size: tuple[float, float, float],
                 surfaces: list[tuple[int, Surface]],
                 rng: np.random.Generator) -> HouseObject | None:
    """The surface that is least used (low ones before high ones) with room for it, then the
    freest spot on it."""
    w, h, d = size
    ceiling = state.space.ceiling - CEILING_GAP_M
    fitting = [(i, f) for i, f in surfaces if _fits_surface(f, w, h, d, ceiling)]
    if not fitting:
        return None
    prefs = []
    for i, f in fitting:
        used = state.surface_use.get(_surface_key(state.placed[i].obj.id, f.y), 0.0)
        area = (f.x1 - f.x0) * (f.z1 - f.z0)
        prefs.append(used / area + (f.y > TALL_SUPPORT_M) + rng.uniform(0, 0.3))
    for k in np.argsort(prefs, kind="stable")[:MAX_SURFACES_TRIED]:
        si, f = fitting[k]
        support = state.placed[si]
        cands = _small_cands(f, w, d, support.obj.yaw_deg)
        if len(cands.cx) == 0:
            continue
        fx, fz = footprint_dims(w, d, cands.yaw)
        boxes = _boxes(cands.cx, cands.cz, fx, fz)
        rect = np.array([[f.x0, f.z0, f.x1, f.z1]])
        ys = state.heights()
        near = [j for j in np.flatnonzero(_overlap(rect, state.boxes(), GAP_M)[0])
                if j != si and ys[j, 0] < f.y + h + GAP_M and ys[j, 1] > f.y - GAP_M]
        valid = ~_overlap3(state, boxes, f.y, f.y + h, near)
        if not valid.any():
            continue
        score = rng.uniform(0, W_JITTER, len(boxes)) + 0.2 * (cands.yaw == support.obj.yaw_deg)
        if near:
            score += W_SPREAD * np.minimum(_gap(boxes, state.boxes(near)).min(axis=1), 0.5)
        score = np.where(valid, score, -np.inf)
        best = int(np.argmax(score))
        key = _surface_key(support.obj.id, f.y)
        state.surface_use[key] = state.surface_use.get(key, 0.0) + w * d
        return _commit(state, item, item.entry, boxes[best], int(cands.yaw[best]), f.y, size,
                       support.obj.id)
    return None
