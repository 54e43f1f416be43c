"""The catalogue's relations as tests over candidate poses."""

from __future__ import annotations

import math

import numpy as np

from pipeline.layout.place.base import (
    ADJACENT_M,
    ALIGN_TOL_M,
    EPS,
    FACING_REACH_M,
    FAR_M,
    FRONT_REACH_M,
    NEAR_M,
    NEAR_MIN_CENTRES_M,
)
from pipeline.layout.place.boxes import _front_dir, _gap
from pipeline.layout.place.candidates import _target_dims
from pipeline.layout.place.state import Placed


def _faces(boxes: np.ndarray, yaw: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The ray from each box's centre along its front hits target box t."""
    fx, fz = _front_dir(yaw)
    cx, cz = (boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2
    within_x = (cx >= t[0] - EPS) & (cx <= t[2] + EPS)
    within_z = (cz >= t[1] - EPS) & (cz <= t[3] + EPS)
    return (((fz == 1) & (t[1] >= cz) & within_x) | ((fz == -1) & (t[3] <= cz) & within_x)
            | ((fx == 1) & (t[0] >= cx) & within_z) | ((fx == -1) & (t[2] <= cx) & within_z))


def relation_holds(kind: str, boxes: np.ndarray, yaw: np.ndarray, t: Placed) -> np.ndarray:
    """(N,) whether each candidate pose satisfies `kind` relative to target t."""
    gap = _gap(boxes, t.box[None, :])[:, 0]
    cx, cz = (boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2
    tx, tz = t.obj.position.x, t.obj.position.z
    if kind == "near":
        return (gap <= NEAR_M) & (np.hypot(cx - tx, cz - tz) >= NEAR_MIN_CENTRES_M)
    if kind == "far_from":
        return gap >= FAR_M
    if kind == "around":
        return (gap <= ADJACENT_M) & _faces(boxes, yaw, t.box)
    if kind == "facing":
        return (gap <= FACING_REACH_M) & _faces(boxes, yaw, t.box)
    if kind == "aligned":
        same = (yaw % 180) == (t.obj.yaw_deg % 180)
        return same & ((np.abs(cx - tx) <= ALIGN_TOL_M) | (np.abs(cz - tz) <= ALIGN_TOL_M))
    # in the target's frame: lx to its right, lz to its front
    a = math.radians(t.obj.yaw_deg)
    c, s = round(math.cos(a)), round(math.sin(a))
    lx = (cx - tx) * c - (cz - tz) * s
    lz = (cx - tx) * s + (cz - tz) * c
    tw, td = _target_dims(t)
    # the candidate's extent along the target's depth axis
    ext_z = boxes[:, 3] - boxes[:, 1] if t.obj.yaw_deg % 180 == 0 else boxes[:, 2] - boxes[:, 0]
    if kind == "in_front_of":
        return (lz - ext_z / 2 >= td / 2 - 0.01) & (np.abs(lx) <= tw / 2) & (gap <= FRONT_REACH_M)
    if kind == "beside":
        return ((yaw % 360) == t.obj.yaw_deg) & (np.abs(lx) >= tw / 2) & (gap <= ADJACENT_M) \
            & (np.abs(lz) <= td / 2 + 0.05)
    raise ValueError(f"relation.kind: unknown relation {kind!r}")
