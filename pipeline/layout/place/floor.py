"""Floor objects: the best valid pose that keeps the free floor connected."""

from __future__ import annotations

import numpy as np

from pipeline.layout.place.base import (
    CONNECT_TRIES,
    EPS,
    FRONT_REACH_SCORE_M,
    GAP_M,
    MIDDLE_MARGIN_M,
    W_BALANCE,
    W_CENTRE,
    W_FRONT,
    W_JITTER,
    W_KIND,
    W_RELATION,
    W_SPREAD,
    W_SQUARE,
    WALL_GAP_M,
    WINDOW_SPAN_MARGIN_M,
    Failure,
    Item,
    RoomSpace,
)
from pipeline.layout.place.boxes import (
    BACK_SIDE,
    LEFT_RIGHT,
    _boxes,
    _front_dir,
    _front_zone,
    _gap,
    _inside,
    _overlap,
    _touches_walls,
    footprint_dims,
)
from pipeline.layout.place.candidates import Cands, _edge_cands, _grid_cands, _relation_cands
from pipeline.layout.place.relations import relation_holds
from pipeline.layout.place.space import is_flat
from pipeline.layout.place.state import Placed, RoomState, _commit, _keeps_floor
from pipeline.layout.shapes import load_shape_rules
from schemas.catalogue import CatalogueObject
from schemas.house import HouseObject


def place_floor(state: RoomState, item: Item, rng: np.random.Generator) -> HouseObject | Failure:
    space = state.space
    limit = state.max_coverage * space.area
    sizes = [item.size] if item.min_size == item.size else [item.size, item.min_size]
    failure = Failure("unplaceable", f"{item.entry.type}: no free floor position fits it")
    for size in sizes:
        w, _, d = size
        flat = is_flat(item.entry, space.body.step_over_m)
        if not flat and state.coverage_m2 + w * d > limit + EPS:
            failure = Failure("coverage_limit",
                              f"{item.entry.type}: the room's floor is {state.coverage_m2:.1f} of "
                              f"{limit:.1f} m2 covered; {w * d:.2f} m2 more would pass the limit")
            continue
        result = _solve_floor(state, item, size, rng)
        if isinstance(result, HouseObject):
            return result
        failure = result
    return failure


def _solve_floor(state: RoomState, item: Item, size: tuple[float, float, float],
                 rng: np.random.Generator) -> HouseObject | Failure:
    entry = item.entry
    w, h, d = size
    if item.under_window:
        cands = _under_window(state.space, _edge_cands(state.space, w, d, False, step=0.05), h)
        if len(cands.cx) == 0:
            return Failure("no_window", f"{entry.type}: no window in the room has its sill "
                           f"above {h:.2f} m and wall to sit against")
        result = _best_floor(state, item, size, cands, [], rng)
        if isinstance(result, HouseObject):
            return result
        return Failure("blocks_path" if result else "unplaceable",
                       f"{entry.type}: no free floor under a window")
    targets = _targets(state, entry)
    rel = [_relation_cands(entry.relation.kind, targets, w, d, state.space)] if targets else []
    primary = {"floor_wall": lambda: _edge_cands(state.space, w, d, False),
               "floor_corner": lambda: _edge_cands(state.space, w, d, True),
               "floor_middle": lambda: _grid_cands(state.space)}[entry.placement]
    fallback = (lambda: _edge_cands(state.space, w, d, False)) \
        if entry.placement != "floor_wall" else None
    blocked_path = False
    for cands in (Cands.concat([*rel, primary()]), fallback() if fallback else None):
        if cands is None or len(cands.cx) == 0:
            continue
        result = _best_floor(state, item, size, cands, targets, rng)
        if isinstance(result, HouseObject):
            return result
        blocked_path = blocked_path or result
    if blocked_path:
        return Failure("blocks_path", f"{entry.type}: every free position would cut the free "
                       "floor off a door")
    return Failure("unplaceable", f"{entry.type}: no free floor position fits it")


def _under_window(space: RoomSpace, cands: Cands, h: float) -> Cands:
    """The candidates whose centre lies in the zone in front of a window with its sill above
    `h` (the zones run the window's width along the wall, WINDOW_DEPTH_M into the room)."""
    m = WINDOW_SPAN_MARGIN_M  # the zones run this much past the window on each side
    zones = space.windows[space.window_sills > h + 0.02] + np.array([m, m, -m, -m])
    if len(zones) == 0 or len(cands.cx) == 0:
        return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
    inside = ((cands.cx[:, None] > zones[None, :, 0]) & (cands.cx[:, None] < zones[None, :, 2])
              & (cands.cz[:, None] > zones[None, :, 1]) & (cands.cz[:, None] < zones[None, :, 3]))
    keep = inside.any(axis=1)
    return Cands(cands.cx[keep], cands.cz[keep], cands.yaw[keep])


def _targets(state: RoomState, entry: CatalogueObject) -> list[Placed]:
    if entry.relation is None:
        return []
    return [state.placed[i] for i in state.of_type(entry.relation.of)]


def _best_floor(state: RoomState, item: Item, size: tuple[float, float, float], cands: Cands,
                targets: list[Placed], rng: np.random.Generator) -> HouseObject | bool:
    """The best valid pose that keeps the floor connected; else whether any valid pose was
    turned down for the path (True) or none was valid (False)."""
    entry = item.entry
    w, h, d = size
    fx, fz = footprint_dims(w, d, cands.yaw)
    boxes = _boxes(cands.cx, cands.cz, fx, fz)
    ok = _floor_valid(state, item, h, boxes, cands.yaw, targets)
    if not ok.any():
        return False
    idx = np.flatnonzero(ok)
    boxes, yaw = boxes[idx], cands.yaw[idx]
    score, rel_by_target = _floor_score(state, entry, boxes, yaw, targets, rng)
    tried: list[np.ndarray] = []
    for k in np.argsort(-score, kind="stable"):
        if len(tried) >= CONNECT_TRIES:
            break
        b = boxes[k]
        if any(np.hypot(*((b[:2] + b[2:]) / 2 - (t[:2] + t[2:]) / 2)) < 0.5 for t in tried):
            continue
        keeps, merged = _keeps_floor(state, b)
        if not keeps:
            tried.append(b)
            continue
        if rel_by_target is not None and rel_by_target[k].any():
            best = min(np.flatnonzero(rel_by_target[k]),
                       key=lambda j: state.related.get(targets[j].obj.id, 0))
            tid = targets[best].obj.id
            state.related[tid] = state.related.get(tid, 0) + 1
        return _commit(state, item, entry, b, int(yaw[k]), 0.0, size, "floor", merged)
    return True


def _floor_valid(state: RoomState, item: Item, h: float, boxes: np.ndarray,
                 yaw: np.ndarray, targets: list[Placed]) -> np.ndarray:
    space = state.space
    floor = state.floor_idx()
    target_ids = {t.obj.id for t in targets}
    # everything the footprint must stay off, as one array: other footprints grown by the gap,
    # door clearance, windows (for tall objects), fronts kept clear (except the target's)
    blocks = [state.boxes(floor) + np.array([-GAP_M, -GAP_M, GAP_M, GAP_M]), space.keep_free]
    tall = space.window_sills < h + 0.02
    if tall.any():
        blocks.append(space.windows[tall])
    blocks += [z[None, :] for z, owner in state.fronts
               if state.placed[owner].obj.id not in target_ids]
    ok = _inside(space, boxes)
    idx = np.flatnonzero(ok)
    ok[idx] = ~_overlap(boxes[idx], np.vstack(blocks), 0.0).any(axis=1)
    if item.front_depth() > 0 and ok.any():
        idx = np.flatnonzero(ok)
        zone = _front_zone(boxes[idx], yaw[idx], item.front_depth())
        blockers = [i for i in floor if state.placed[i].obj.id not in target_ids]
        ok[idx] = _inside(space, zone) & ~_overlap(zone, state.boxes(blockers), 0.0).any(axis=1)
    return ok


def _floor_score(state: RoomState, entry: CatalogueObject, boxes: np.ndarray, yaw: np.ndarray,
                 targets: list[Placed],
                 rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray | None]:
    space = state.space
    n = len(boxes)
    score = rng.uniform(0, W_JITTER, n)
    rel_by_target = None
    if targets:
        rel_by_target = np.stack([relation_holds(entry.relation.kind, boxes, yaw, t)
                                  for t in targets], axis=1)
        counts = np.array([state.related.get(t.obj.id, 0) for t in targets], float)
        sat_cost = np.where(rel_by_target, counts[None, :], np.inf).min(axis=1)
        holds = np.isfinite(sat_cost)
        score += W_RELATION * holds - W_BALANCE * np.where(holds, sat_cost, 0)
        if entry.relation.kind in ("in_front_of", "beside"):  # square to the target
            axes = np.array([t.obj.yaw_deg % 180 for t in targets])
            square = rel_by_target & ((yaw % 180)[:, None] == axes[None, :])
            score += W_SQUARE * square.any(axis=1)
    touch = _touches_walls(space, boxes, WALL_GAP_M + 0.005)
    quarter = (yaw % 360) // 90
    back = touch[np.arange(n), BACK_SIDE[quarter]]
    if entry.placement == "floor_wall":
        score += W_KIND * back
    elif entry.placement == "floor_corner":
        lr = LEFT_RIGHT[quarter]
        side = touch[np.arange(n), lr[:, 0]] | touch[np.arange(n), lr[:, 1]]
        score += W_KIND * (back & side) + 0.5 * W_KIND * back
    else:
        m = MIDDLE_MARGIN_M
        score += W_KIND * _inside(space, boxes + np.array([-m, -m, m, m]))
        cx, cz = (boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2
        c = space.usable.centroid
        x0, z0, x1, z1 = space.bounds
        score -= W_CENTRE * np.hypot(cx - c.x, cz - c.y) / max(np.hypot(x1 - x0, z1 - z0), 1)
    others = state.boxes(state.floor_idx())
    if len(others):
        score += W_SPREAD * np.minimum(_gap(boxes, others).min(axis=1), 1.5)
    if entry.shape in load_shape_rules().faced:
        score += W_FRONT * _front_space(space, boxes, yaw, others) / FRONT_REACH_SCORE_M
    return score, rel_by_target


def _front_space(space: RoomSpace, b: np.ndarray, yaw: np.ndarray,
                 others: np.ndarray) -> np.ndarray:
    """(N,) free floor straight ahead of each box's front, up to FRONT_REACH_SCORE_M."""
    fx, fz = _front_dir(yaw)
    x0, z0, x1, z1 = space.bounds
    walls = np.where(fx == 1, x1 - b[:, 2], np.where(fx == -1, b[:, 0] - x0,
                     np.where(fz == 1, z1 - b[:, 3], b[:, 1] - z0)))
    obst = others if space.notches is None else np.vstack([others, space.notches])
    free = np.minimum(walls, FRONT_REACH_SCORE_M)
    if len(obst) == 0:
        return free
    o = obst[None, :, :]
    along_x = (fx != 0)[:, None]
    front = np.where(fx == 1, b[:, 2], np.where(fx == -1, -b[:, 0],
                     np.where(fz == 1, b[:, 3], -b[:, 1])))[:, None]
    near = np.where(along_x, np.where(fx[:, None] == 1, o[..., 0], -o[..., 2]),
                    np.where(fz[:, None] == 1, o[..., 1], -o[..., 3]))
    lat_lo = np.where(along_x[:, 0], b[:, 1], b[:, 0])[:, None]
    lat_hi = np.where(along_x[:, 0], b[:, 3], b[:, 2])[:, None]
    o_lo = np.where(along_x, o[..., 1], o[..., 0])
    o_hi = np.where(along_x, o[..., 3], o[..., 2])
    ahead = (o_lo < lat_hi) & (o_hi > lat_lo) & (near >= front - 1e-6)
    dist = np.where(ahead, near - front, np.inf).min(axis=1)
    return np.minimum(free, dist)
