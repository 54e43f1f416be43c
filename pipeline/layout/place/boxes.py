"""Vectorised tests over axis-aligned footprint boxes (all yaws are multiples of 90 degrees)."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon, box

from pipeline.layout.place.base import EPS, RoomSpace


def footprint_dims(w: float, d: float, yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    turned = (yaw % 180) == 90
    return np.where(turned, d, w), np.where(turned, w, d)


def _boxes(cx: np.ndarray, cz: np.ndarray, fx: np.ndarray, fz: np.ndarray) -> np.ndarray:
    return np.stack([cx - fx / 2, cz - fz / 2, cx + fx / 2, cz + fz / 2], axis=1)


def _overlap(a: np.ndarray, b: np.ndarray, gap: float) -> np.ndarray:
    """(N, M): boxes a[i] and b[j] are closer than `gap` (touching at exactly `gap` is fine)."""
    if len(a) == 0 or len(b) == 0:
        return np.zeros((len(a), len(b)), bool)
    g = gap - EPS
    return ((a[:, None, 0] < b[None, :, 2] + g) & (a[:, None, 2] > b[None, :, 0] - g)
            & (a[:, None, 1] < b[None, :, 3] + g) & (a[:, None, 3] > b[None, :, 1] - g))


def _gap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, M) distances between boxes (0 when they overlap)."""
    dx = np.maximum(np.maximum(b[None, :, 0] - a[:, None, 2], a[:, None, 0] - b[None, :, 2]), 0)
    dz = np.maximum(np.maximum(b[None, :, 1] - a[:, None, 3], a[:, None, 1] - b[None, :, 3]), 0)
    return np.hypot(dx, dz)


def _inside(space: RoomSpace, boxes: np.ndarray) -> np.ndarray:
    if len(boxes) == 0:
        return np.zeros(0, bool)
    x0, z0, x1, z1 = space.bounds
    ok = ((boxes[:, 0] >= x0 - EPS) & (boxes[:, 1] >= z0 - EPS) & (boxes[:, 2] <= x1 + EPS)
          & (boxes[:, 3] <= z1 + EPS))
    if space.is_rect or not ok.any():
        return ok
    if space.notches is not None:  # inside the bounds and clear of the cut-out rectangles
        return ok & ~_overlap(boxes, space.notches, -10 * EPS).any(axis=1)
    idx = np.flatnonzero(ok)
    shapes = shapely.box(*(boxes[idx] + np.array([EPS, EPS, -EPS, -EPS])).T)
    ok[idx] = shapely.contains(space.usable, shapes)
    return ok


def _notches(usable: Polygon) -> np.ndarray | None:
    """The bounding box minus the floor as rectangles (an L-shape has one), or None when a
    piece is not a rectangle."""
    rest = box(*usable.bounds).difference(usable)
    pieces = list(getattr(rest, "geoms", [rest])) if not rest.is_empty else []
    if any(abs(p.area - box(*p.bounds).area) > 1e-9 for p in pieces):
        return None
    return np.array([p.bounds for p in pieces], float).reshape(-1, 4)


def _front_dir(yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    rad = np.radians(yaw)
    return np.round(np.sin(rad)).astype(int), np.round(np.cos(rad)).astype(int)


def _front_zone(boxes: np.ndarray, yaw: np.ndarray, depth: float) -> np.ndarray:
    fx, fz = _front_dir(yaw)
    out = boxes.copy()
    out[:, 0] = np.where(fx == 1, boxes[:, 2], np.where(fx == -1, boxes[:, 0] - depth,
                                                          boxes[:, 0]))
    out[:, 2] = np.where(fx == 1, boxes[:, 2] + depth, np.where(fx == -1, boxes[:, 0],
                                                                 boxes[:, 2]))
    out[:, 1] = np.where(fz == 1, boxes[:, 3], np.where(fz == -1, boxes[:, 1] - depth,
                                                          boxes[:, 1]))
    out[:, 3] = np.where(fz == 1, boxes[:, 3] + depth, np.where(fz == -1, boxes[:, 1],
                                                                 boxes[:, 3]))
    return out


def _touches_walls(space: RoomSpace, boxes: np.ndarray, tol: float) -> np.ndarray:
    """(N, 4): box side x-min, x-max, z-min, z-max lies on a wall face (within tol)."""
    out = np.zeros((len(boxes), 4), bool)
    for e in space.edges:
        if e.horizontal:
            along = (boxes[:, 0] < e.hi - EPS) & (boxes[:, 2] > e.lo + EPS)
            side, coord = (2, boxes[:, 1]) if e.normal[1] == 1 else (3, boxes[:, 3])
        else:
            along = (boxes[:, 1] < e.hi - EPS) & (boxes[:, 3] > e.lo + EPS)
            side, coord = (0, boxes[:, 0]) if e.normal[0] == 1 else (1, boxes[:, 2])
        out[:, side] |= along & (np.abs(coord - e.line) <= tol)
    return out


# by yaw // 90: which box side (x-min, x-max, z-min, z-max) is the back, and the two sides
BACK_SIDE = np.array([2, 0, 3, 1])
LEFT_RIGHT = np.array([(0, 1), (2, 3), (0, 1), (2, 3)])
