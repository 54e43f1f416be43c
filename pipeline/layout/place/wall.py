"""Wall objects: hung on the walls' inner faces, clear of doors, windows and tall furniture."""

from __future__ import annotations

import numpy as np

from pipeline.layout.place.base import (
    CEILING_GAP_M,
    CONNECT_TRIES,
    EPS,
    GAP_M,
    HANG_GAP_M,
    MIN_HANG_BOTTOM_M,
    W_JITTER,
    W_RELATION,
    W_SPREAD,
    WALL_STEP_M,
    Edge,
    Failure,
    Item,
    RoomSpace,
)
from pipeline.layout.place.boxes import _boxes, _gap, _inside, _overlap, footprint_dims
from pipeline.layout.place.candidates import _edge_cands
from pipeline.layout.place.floor import _targets
from pipeline.layout.place.relations import relation_holds
from pipeline.layout.place.state import Placed, RoomState, _commit, _keeps_floor
from pipeline.layout.shapes import load_shape_rules
from schemas.catalogue import CatalogueObject
from schemas.house import HouseObject


def hang_height(shape: str, rng: np.random.Generator) -> float:
    """The kind's wall centre height (prompts/layout/shapes.yaml hang_m)."""
    return load_shape_rules().hang_height(shape, rng)


def place_wall(state: RoomState, item: Item, rng: np.random.Generator) -> HouseObject | Failure:
    space, entry = state.space, item.entry
    w, h, d = item.size
    top_limit = space.ceiling - CEILING_GAP_M
    if h + MIN_HANG_BOTTOM_M > top_limit:
        return Failure("no_wall_space", f"{entry.type}: {h:.2f} m tall, too tall to hang")
    centre = float(np.clip(hang_height(entry.shape, rng), MIN_HANG_BOTTOM_M + h / 2,
                           top_limit - h / 2))
    levels = [centre] + [float(np.clip(centre + dy, MIN_HANG_BOTTOM_M + h / 2,
                                       top_limit - h / 2)) for dy in (0.3, -0.3)]
    cands = _edge_cands(space, w, d, False, gap=HANG_GAP_M, step=WALL_STEP_M)
    if len(cands.cx) == 0:
        return Failure("no_wall_space", f"{entry.type}: {w:.2f} m wide, wider than every wall")
    fx, fz = footprint_dims(w, d, cands.yaw)
    boxes = _boxes(cands.cx, cands.cz, fx, fz)
    ok = _inside(space, boxes) & ~_on_openings(space, boxes, cands.yaw)
    ok &= ~_overlap(boxes, space.keep_free, 0.0).any(axis=1)
    targets = _targets(state, entry)
    best: tuple[float, int, int, object] | None = None
    for li, y_mid in enumerate(levels):
        y0 = y_mid - h / 2
        valid = ok & ~_overlap3(state, boxes, y0, y0 + h)
        if not valid.any():
            continue
        score = _wall_score(state, entry, boxes, cands.yaw, targets, rng) - 2.0 * li
        score = np.where(valid, score, -np.inf)
        for k in np.argsort(-score, kind="stable")[:CONNECT_TRIES]:
            if not np.isfinite(score[k]):
                break
            if best is not None and score[k] <= best[0]:
                break
            if y0 >= state.space.body.agent_height_m:
                best = (float(score[k]), int(k), li, None)
                break
            keeps, merged = _keeps_floor(state, boxes[k])
            if keeps:
                best = (float(score[k]), int(k), li, merged)
                break
    if best is None:
        return Failure("no_wall_space", f"{entry.type}: no free wall stretch clear of doors, "
                       "windows and furniture")
    _, k, li, merged = best
    y0 = levels[li] - h / 2
    return _commit(state, item, entry, boxes[k], int(cands.yaw[k]), y0, item.size, "wall",
                   merged)


def _on_openings(space: RoomSpace, boxes: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """Boxes whose span along their wall meets a door or window there."""
    out = np.zeros(len(boxes), bool)
    for e in space.edges:
        if not e.blocked:
            continue
        on = (yaw == e.yaw) & _touches_walls_edge(e, boxes)
        u0, u1 = (boxes[:, 0], boxes[:, 2]) if e.horizontal else (boxes[:, 1], boxes[:, 3])
        for lo, hi in e.blocked:
            out |= on & (u0 < hi) & (u1 > lo)
    return out


def _touches_walls_edge(e: Edge, boxes: np.ndarray) -> np.ndarray:
    if e.horizontal:
        coord = boxes[:, 1] if e.normal[1] == 1 else boxes[:, 3]
        along = (boxes[:, 0] < e.hi) & (boxes[:, 2] > e.lo)
    else:
        coord = boxes[:, 0] if e.normal[0] == 1 else boxes[:, 2]
        along = (boxes[:, 1] < e.hi) & (boxes[:, 3] > e.lo)
    return along & (np.abs(coord - e.line) <= 0.05)


def _overlap3(state: RoomState, boxes: np.ndarray, y0: float, y1: float,
              idx: list[int] | None = None) -> np.ndarray:
    """(N,) boxes spanning y0..y1 that meet a placed object (of `idx`, default all) in 3D."""
    idx = list(range(len(state.placed))) if idx is None else list(idx)
    if not idx:
        return np.zeros(len(boxes), bool)
    others = state.boxes(idx)
    ys = state.heights()[idx]
    meet = _overlap(boxes, others, GAP_M) & ((ys[None, :, 0] < y1 + GAP_M - EPS)
                                              & (ys[None, :, 1] > y0 - GAP_M + EPS))
    return meet.any(axis=1)


def _wall_score(state: RoomState, entry: CatalogueObject, boxes: np.ndarray, yaw: np.ndarray,
                targets: list[Placed], rng: np.random.Generator) -> np.ndarray:
    score = rng.uniform(0, W_JITTER, len(boxes))
    hung = [i for i, p in enumerate(state.placed) if p.obj.support == "wall"]
    if hung:
        score += W_SPREAD * np.minimum(_gap(boxes, state.boxes(hung)).min(axis=1), 2.0)
    if targets:
        holds = np.stack([relation_holds(entry.relation.kind, boxes, yaw, t) for t in targets],
                         axis=1).any(axis=1)
        score += W_RELATION * holds
    return score
