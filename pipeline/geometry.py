"""Floor-plan shapes every stage shares: a room's floor polygon and an object's footprint, both
in the (x, z) plane of the house frame (x east, z north; yaw clockwise seen from above)."""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Polygon

from schemas.house import HouseObject, Room


def room_polygon(room: Room) -> Polygon:
    """The room's floor as a shapely polygon (shapely's y is our z)."""
    return Polygon([(p.x, p.z) for p in room.floor_polygon])


def object_footprint(obj: HouseObject) -> Polygon:
    """The object's bounding box on the floor turned by its yaw: size.x across its front,
    size.z front to back; the object's +z (front) maps to (sin yaw, cos yaw)."""
    rad = math.radians(obj.yaw_deg)
    front = np.array([math.sin(rad), math.cos(rad)])
    right = np.array([math.cos(rad), -math.sin(rad)])
    centre = np.array([obj.position.x, obj.position.z])
    hx, hz = obj.size.x / 2.0, obj.size.z / 2.0
    corners = [centre + sx * hx * right + sz * hz * front for sx, sz in
               ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    return Polygon(corners)


def affine(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """(n, 3) points under a 4x4 affine matrix: each coordinate's products summed in index
    order, then the translation (no BLAS, which picks per CPU how to sum)."""
    p = np.asarray(points, dtype=np.float64)
    m = np.asarray(matrix, dtype=np.float64)
    out = np.empty_like(p)
    for j in range(3):
        out[:, j] = p[:, 0] * m[j, 0] + p[:, 1] * m[j, 1] + p[:, 2] * m[j, 2] + m[j, 3]
    return out
