"""Candidate poses: wall slots, corners, a grid, and slots around a relation's target."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pipeline.layout.place.base import EPS, GAP_M, WALL_GAP_M, RoomSpace
from pipeline.layout.place.state import Placed


@dataclass
class Cands:
    cx: np.ndarray
    cz: np.ndarray
    yaw: np.ndarray

    @staticmethod
    def concat(parts: list[Cands]) -> Cands:
        parts = [p for p in parts if len(p.cx)]
        if not parts:
            return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
        return Cands(np.concatenate([p.cx for p in parts]), np.concatenate([p.cz for p in parts]),
                     np.concatenate([p.yaw for p in parts]).astype(int))


def _slots(lo: float, hi: float, step: float) -> np.ndarray:
    if hi < lo - EPS:
        return np.zeros(0)
    if hi - lo < step:
        return np.array([(lo + hi) / 2]) if hi - lo > EPS else np.array([lo])
    return np.unique(np.concatenate([np.arange(lo, hi + EPS, step), [hi]]))


def _edge_cands(space: RoomSpace, w: float, d: float, corners_only: bool,
                gap: float = WALL_GAP_M, step: float | None = None) -> Cands:
    """Backs against wall faces, fronts into the room; corner slots where the corner is
    convex."""
    step = step or space.step
    xs, zs, yaws = [], [], []
    for e in space.edges:
        lo, hi = e.lo + w / 2, e.hi - w / 2
        if corners_only:
            us = np.array([u for u, ok in ((lo, e.lo_convex), (hi, e.hi_convex))
                           if ok and hi >= lo], float)
        else:
            us = _slots(lo, hi, step)
        n = e.normal[1] if e.horizontal else e.normal[0]
        vs = np.full(len(us), e.line + n * (gap + d / 2))
        xs.append(us if e.horizontal else vs)
        zs.append(vs if e.horizontal else us)
        yaws.append(np.full(len(us), e.yaw, int))
    if not xs:
        return Cands(np.zeros(0), np.zeros(0), np.zeros(0, int))
    return Cands(np.concatenate(xs), np.concatenate(zs), np.concatenate(yaws))


def _grid_cands(space: RoomSpace) -> Cands:
    x0, z0, x1, z1 = space.bounds
    s = space.step
    xs = np.arange(x0 + s / 2, x1, s)
    zs = np.arange(z0 + s / 2, z1, s)
    gx, gz = np.meshgrid(xs, zs)
    gx, gz = gx.ravel(), gz.ravel()
    yaws = np.repeat(np.array([0, 90, 180, 270]), len(gx))
    return Cands(np.tile(gx, 4), np.tile(gz, 4), yaws)


def _to_world(t: Placed, lx: np.ndarray, lz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = math.radians(t.obj.yaw_deg)
    c, s = round(math.cos(a)), round(math.sin(a))
    return t.obj.position.x + lx * c + lz * s, t.obj.position.z - lx * s + lz * c


def _relation_cands(kind: str, targets: list[Placed], w: float, d: float,
                    space: RoomSpace) -> Cands:
    parts = []
    for t in targets:
        if kind == "around":
            parts.append(_around(t, w, d))
        elif kind == "beside":
            parts.append(_beside(t, w, d))
        elif kind == "in_front_of":
            parts.append(_in_front(t, w, d))
        elif kind == "aligned":
            parts.append(_aligned(t, space))
    return Cands.concat(parts)


def _around(t: Placed, w: float, d: float) -> Cands:
    """Slots along each side of the target, each facing it (chairs around a table)."""
    b = t.box
    xs, zs, yaws = [], [], []
    g = GAP_M + 0.02
    for side_yaw, fixed in ((180, b[3] + g), (0, b[1] - g), (270, b[2] + g), (90, b[0] - g)):
        fx, fz = (w, d) if side_yaw in (0, 180) else (d, w)
        along_lo, along_hi, half_along, half_out = (
            (b[0], b[2], fx / 2, fz / 2) if side_yaw in (0, 180) else (b[1], b[3], fz / 2,
                                                                        fx / 2))
        length = along_hi - along_lo
        n = max(1, int((length + 0.1) // (2 * half_along + 0.1)))
        centres = along_lo + length * (np.arange(n) + 0.5) / n
        out = fixed + half_out if side_yaw in (180, 270) else fixed - half_out
        for u in centres:
            if side_yaw in (0, 180):
                xs.append(u)
                zs.append(out)
            else:
                xs.append(out)
                zs.append(u)
            yaws.append(side_yaw)
    return Cands(np.array(xs), np.array(zs), np.array(yaws, int))


def _target_dims(t: Placed) -> tuple[float, float]:
    return t.obj.size.x, t.obj.size.z


def _beside(t: Placed, w: float, d: float) -> Cands:
    tw, td = _target_dims(t)
    g = GAP_M + 0.02
    lx = np.array([-(tw / 2 + g + w / 2), tw / 2 + g + w / 2] * 2)
    lz = np.array([-td / 2 + d / 2] * 2 + [td / 2 - d / 2] * 2)
    cx, cz = _to_world(t, lx, lz)
    return Cands(cx, cz, np.full(len(cx), t.obj.yaw_deg, int))


def _in_front(t: Placed, w: float, d: float) -> Cands:
    tw, td = _target_dims(t)
    gaps = np.array([0.05, 0.25, 0.45, 0.7, 1.0])
    offsets = np.array([0.0, -tw / 4, tw / 4])
    lx, lz, yaws = [], [], []
    for yaw in (t.obj.yaw_deg + 180, t.obj.yaw_deg):
        for g in gaps:
            for o in offsets:
                lx.append(o)
                lz.append(td / 2 + GAP_M + g + d / 2)
                yaws.append(yaw % 360)
    cx, cz = _to_world(t, np.array(lx), np.array(lz))
    return Cands(cx, cz, np.array(yaws, int))


def _aligned(t: Placed, space: RoomSpace) -> Cands:
    x0, z0, x1, z1 = space.bounds
    s = space.step
    px, pz = t.obj.position.x, t.obj.position.z
    along_x = np.arange(x0 + s / 2, x1, s)
    along_z = np.arange(z0 + s / 2, z1, s)
    cx = np.concatenate([along_x, np.full(len(along_z), px)])
    cz = np.concatenate([np.full(len(along_x), pz), along_z])
    yaw = np.full(len(cx), t.obj.yaw_deg, int)
    return Cands(np.concatenate([cx, cx]), np.concatenate([cz, cz]),
                 np.concatenate([yaw, (yaw + 180) % 360]))
