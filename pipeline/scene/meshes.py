"""Procedural object meshes: a few trimesh primitives per catalogue shape (a table is a top and
four legs, a shelf side panels and boards, a lamp a base, stem and shade), fitted exactly into
the object's bounding box and coloured by its material.

Each mesh is built in the object's own frame (x in [-w/2, w/2], y in [0, h], z in [-d/2, d/2],
front +z), then turned by the yaw and moved to the object's position. Parts are kept as separate
closed shells (not unioned), so every mesh is watertight and cheap: a renderer draws ~100 per
frame. `support_surface` says where things placed on an object stand, consistent with the mesh.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from pipeline.geometry import affine
from pipeline.memo import BoundedMemo
from pipeline.scene.catalogue import load_catalogue, name_states_colour
from pipeline.scene.library import (
    AXES,
    ModelLibrary,
    UnitSurface,
    fitted_mesh,
    library_root,
    open_library,
    tinted,
    turned,
)
from schemas.house import HouseObject

SECTIONS = 16  # sides of round parts (a multiple of 4: the bounds are the radius)
FOLIAGE_RGB = (0.22, 0.48, 0.2)
SCREEN_RGB = (0.05, 0.06, 0.08)
MIRROR_RGB = (0.8, 0.86, 0.9)
PAGES_RGB = (0.95, 0.93, 0.86)
PICTURE_TINT = (0.9, 0.84, 0.7)
ACCENT = 0.6  # legs, plinths and other details are this much darker


# ----- unit primitives: bounds exactly [-0.5, 0.5]^3, round ones around the y axis -----------


def _normalised(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = mesh.bounds
    verts = (mesh.vertices - (lo + hi) / 2) / (hi - lo)
    return np.ascontiguousarray(verts), np.ascontiguousarray(mesh.faces)


@functools.cache
def _unit(kind: str) -> tuple[np.ndarray, np.ndarray]:
    y_up = trimesh.transformations.rotation_matrix(-math.pi / 2, [1, 0, 0])
    if kind == "box":
        return _normalised(trimesh.creation.box())
    if kind == "cylinder":
        return _normalised(trimesh.creation.cylinder(radius=1, height=1, sections=SECTIONS,
                                                     transform=y_up))
    if kind == "sphere":
        return _normalised(trimesh.creation.icosphere(subdivisions=2))
    if kind == "bottle":
        profile = [[0, 0], [1, 0], [1, 0.62], [0.4, 0.8], [0.36, 1.0], [0, 1.0]]
        mesh = trimesh.creation.revolve(np.array(profile, float), sections=SECTIONS)
        return _normalised(mesh.apply_transform(y_up))
    raise ValueError(f"unknown primitive {kind!r}")


@functools.cache
def _taper(bottom: float, top: float) -> tuple[np.ndarray, np.ndarray]:
    """A cylinder with its bottom and top rings scaled (both <= 1, one of them 1: the bounds
    stay the unit box)."""
    verts, faces = _unit("cylinder")
    verts = verts.copy()
    upper = verts[:, 1] > 0
    verts[upper, 0::2] *= top
    verts[~upper, 0::2] *= bottom
    return verts, faces


RGB = tuple[float, float, float]


@dataclass
class _Part:
    verts: np.ndarray
    faces: np.ndarray
    rgb: RGB


def _place(unit: tuple[np.ndarray, np.ndarray], lo: tuple[float, float, float],
           hi: tuple[float, float, float], rgb: RGB) -> _Part:
    verts, faces = unit
    lo_a, hi_a = np.asarray(lo, float), np.asarray(hi, float)
    return _Part(verts * (hi_a - lo_a) + (lo_a + hi_a) / 2, faces, rgb)


def _box(x0: float, x1: float, y0: float, y1: float, z0: float, z1: float, rgb: RGB) -> _Part:
    return _place(_unit("box"), (x0, y0, z0), (x1, y1, z1), rgb)


def _cyl(x0: float, x1: float, y0: float, y1: float, z0: float, z1: float, rgb: RGB,
         bottom: float = 1.0, top: float = 1.0) -> _Part:
    """A round part filling the box; `bottom` or `top` < 1 tapers it."""
    unit = _unit("cylinder") if bottom == top == 1.0 else _taper(bottom, top)
    return _place(unit, (x0, y0, z0), (x1, y1, z1), rgb)


def _dark(rgb: RGB, k: float = ACCENT) -> RGB:
    return (rgb[0] * k, rgb[1] * k, rgb[2] * k)


def _mix(a: RGB, b: RGB, t: float) -> RGB:
    return (a[0] * (1 - t) + b[0] * t, a[1] * (1 - t) + b[1] * t, a[2] * (1 - t) + b[2] * t)


def _clamp(v: float, lo: float, hi: float) -> float:
    return max(lo, min(hi, v))


# ----- shapes: each returns parts inside [-w/2, w/2] x [0, h] x [-d/2, d/2] ------------------

Builder = Callable[[float, float, float, RGB, bool], list[_Part]]


def _legs(w: float, d: float, y1: float, side: float, inset: float, rgb: RGB) -> list[_Part]:
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            cx = sx * (w / 2 - inset - side / 2)
            cz = sz * (d / 2 - inset - side / 2)
            parts.append(_box(cx - side / 2, cx + side / 2, 0, y1, cz - side / 2,
                              cz + side / 2, rgb))
    return parts


def _slab_thickness(h: float) -> float:
    return _clamp(0.08 * h, 0.01, 0.05)


def _table(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    t = _slab_thickness(h)
    side = _clamp(0.08 * min(w, d), 0.02, 0.07)
    top = _box(-w / 2, w / 2, h - t, h, -d / 2, d / 2, rgb)
    return [top, *_legs(w, d, h - t, side, min(0.03, 0.05 * min(w, d)), _dark(rgb))]


def _desk(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    t = _slab_thickness(h)
    ped = 0.35 * w
    leg = _clamp(0.05 * min(w, d), 0.02, 0.05)
    dark = _dark(rgb)
    return [
        _box(-w / 2, w / 2, h - t, h, -d / 2, d / 2, rgb),
        _box(-w / 2, -w / 2 + ped, 0, h - t, -d / 2, d / 2 - 0.01 * d, _dark(rgb, 0.85)),
        _box(w / 2 - leg, w / 2, 0, h - t, -d / 2, -d / 2 + leg, dark),
        _box(w / 2 - leg, w / 2, 0, h - t, d / 2 - leg, d / 2, dark),
        _box(-w / 2 + ped, w / 2 - leg, 0.35 * h, h - t, -d / 2, -d / 2 + 0.02 * d, dark),
    ]


def _counter(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    t = _slab_thickness(h)
    kick = min(0.08, 0.1 * h)
    return [
        _box(-w / 2, w / 2, 0, kick, -d / 2, d / 2 - 0.08 * d, _dark(rgb)),
        _box(-w / 2, w / 2, kick, h - t, -d / 2, d / 2 - 0.03 * d, _dark(rgb, 0.85)),
        _box(-w / 2, w / 2, h - t, h, -d / 2, d / 2, rgb),
    ]


def _boards(h: float, spacing: float) -> int:
    return max(2, round(h / spacing) + 1)


@dataclass(frozen=True)
class _Boards:
    side: float  # side panel (shelf) or corner post (rack) thickness
    board: float  # board thickness
    back: float  # back panel depth (0: open rack)
    levels: tuple[float, ...]  # bottom of each board, lowest first


def _shelf_dims(w: float, h: float, d: float) -> _Boards:
    bt = _clamp(0.04 * h, 0.01, 0.025)
    n = _boards(h, 0.35)
    return _Boards(side=_clamp(0.04 * w, 0.01, 0.03), board=bt, back=min(0.01, 0.1 * d),
                   levels=tuple(k * (h - bt) / (n - 1) for k in range(n)))


def _rack_dims(w: float, h: float, d: float) -> _Boards:
    bt = _clamp(0.03 * h, 0.008, 0.02)
    n = _boards(h, 0.4)
    low = min(0.1 * h, 0.08)
    return _Boards(side=_clamp(0.04 * min(w, d), 0.01, 0.035), board=bt, back=0.0,
                   levels=tuple(low + k * (h - bt - low) / (n - 1) for k in range(n)))


def _shelf(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    b = _shelf_dims(w, h, d)
    p = b.side
    parts = [
        _box(-w / 2, -w / 2 + p, 0, h, -d / 2, d / 2, rgb),
        _box(w / 2 - p, w / 2, 0, h, -d / 2, d / 2, rgb),
        _box(-w / 2 + p, w / 2 - p, 0, h, -d / 2, -d / 2 + b.back, _dark(rgb, 0.8)),
    ]
    for y0 in b.levels:
        parts.append(_box(-w / 2, w / 2, y0, y0 + b.board, -d / 2, d / 2, rgb))
    return parts


def _rack(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    b = _rack_dims(w, h, d)
    parts = _legs(w, d, h, b.side, 0.0, _dark(rgb))
    for y0 in b.levels:
        parts.append(_box(-w / 2, w / 2, y0, y0 + b.board, -d / 2, d / 2, rgb))
    return parts


def _cabinet(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    door = min(0.015, 0.1 * d)
    gap = min(0.005, 0.02 * w)
    parts = [_box(-w / 2, w / 2, 0, h, -d / 2, d / 2 - door, rgb)]
    n = 2 if w > 0.6 else 1
    step = w / n
    for k in range(n):
        x0 = -w / 2 + k * step + gap
        parts.append(_box(x0, x0 + step - 2 * gap, gap, h - gap, d / 2 - door, d / 2,
                          _dark(rgb, 0.85)))
    return parts


def _seat_height(h: float) -> float:
    return min(0.47, 0.55 * h)


def _chair_back(d: float) -> float:
    return _clamp(0.1 * d, 0.02, 0.06)


def _chair(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    sh = _seat_height(h)
    st = _clamp(0.06 * h, 0.015, 0.05)
    bt = _chair_back(d)
    side = _clamp(0.08 * min(w, d), 0.015, 0.045)
    return [
        _box(-w / 2, w / 2, sh - st, sh, -d / 2, d / 2, rgb),
        _box(-w / 2, w / 2, sh - st, h, -d / 2, -d / 2 + bt, rgb),
        *_legs(w, d, sh - st, side, 0.0, _dark(rgb)),
    ]


def _stool(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    st = _clamp(0.08 * h, 0.02, 0.05)
    side = _clamp(0.06 * min(w, d), 0.015, 0.035)
    # legs inside the inscribed square of the round seat
    return [
        _cyl(-w / 2, w / 2, h - st, h, -d / 2, d / 2, rgb),
        *_legs(w * 0.7, d * 0.7, h - st, side, 0.0, _dark(rgb)),
    ]


def _bench(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    t = _slab_thickness(h)
    leg = _clamp(0.05 * w, 0.03, 0.06)
    inset = 0.08 * d
    dark = _dark(rgb)
    return [
        _box(-w / 2, w / 2, h - t, h, -d / 2, d / 2, rgb),
        _box(-w / 2 + inset, -w / 2 + inset + leg, 0, h - t, -d / 2 + inset, d / 2 - inset, dark),
        _box(w / 2 - inset - leg, w / 2 - inset, 0, h - t, -d / 2 + inset, d / 2 - inset, dark),
    ]


@dataclass(frozen=True)
class _SofaDims:
    seat: float
    arm: float
    back: float


def _sofa_dims(w: float, h: float, d: float) -> _SofaDims:
    return _SofaDims(seat=_clamp(0.5 * h, 0.2, 0.46), arm=_clamp(0.1 * w, 0.05, 0.2),
                     back=_clamp(0.22 * d, 0.08, 0.25))


def _sofa(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    s = _sofa_dims(w, h, d)
    arm_top = min(h, s.seat + 0.2)
    dark = _dark(rgb, 0.85)
    return [
        _box(-w / 2, w / 2, 0, s.seat, -d / 2, d / 2, rgb),
        _box(-w / 2, w / 2, 0, h, -d / 2, -d / 2 + s.back, dark),
        _box(-w / 2, -w / 2 + s.arm, 0, arm_top, -d / 2, d / 2, dark),
        _box(w / 2 - s.arm, w / 2, 0, arm_top, -d / 2, d / 2, dark),
    ]


@dataclass(frozen=True)
class _BedDims:
    mattress_top: float
    mattress: float
    headboard: float
    pillow_depth: float
    pillow_height: float


def _bed_dims(w: float, h: float, d: float) -> _BedDims:
    top = min(_clamp(0.5 * h, 0.25, 0.55), 0.8 * h)
    pillow_h = min(0.1, 0.5 * (h - top))
    return _BedDims(mattress_top=top, mattress=min(0.2, 0.5 * top),
                    headboard=_clamp(0.04 * d, 0.02, 0.08), pillow_depth=min(0.35, 0.2 * d),
                    pillow_height=pillow_h)


def _bed(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    b = _bed_dims(w, h, d)
    z_head = -d / 2 + b.headboard
    inset = min(0.02, 0.02 * w)
    parts = [
        _box(-w / 2, w / 2, 0, h, -d / 2, z_head, _dark(rgb, 0.8)),
        _box(-w / 2, w / 2, 0, b.mattress_top - b.mattress, z_head, d / 2, rgb),
        _box(-w / 2 + inset, w / 2 - inset, b.mattress_top - b.mattress, b.mattress_top, z_head,
             d / 2 - inset, PAGES_RGB),
    ]
    if b.pillow_height > 0.01:
        parts.append(_box(-w / 2 + 2 * inset, w / 2 - 2 * inset, b.mattress_top,
                          b.mattress_top + b.pillow_height, z_head, z_head + b.pillow_depth,
                          (0.97, 0.97, 0.97)))
    return parts


def _lamp(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    dark = _dark(rgb)
    shade_rgb = _mix(rgb, (1.0, 0.96, 0.85), 0.6)
    if wall:  # a sconce: back plate, arm, shade
        plate = min(0.02, 0.2 * d)
        return [
            _box(-0.15 * w, 0.15 * w, 0.2 * h, 0.6 * h, -d / 2, -d / 2 + plate, dark),
            _box(-0.04 * w, 0.04 * w, 0.35 * h, 0.45 * h, -d / 2 + plate, 0, dark),
            _cyl(-w / 2, w / 2, 0.4 * h, h, -d / 2 + plate, d / 2, shade_rgb, top=0.65),
        ]
    base_h = _clamp(0.04 * h, 0.01, 0.04)
    stem = _clamp(0.06 * min(w, d), 0.006, 0.03)
    shade_y = 0.62 * h
    return [
        _cyl(-0.35 * w, 0.35 * w, 0, base_h, -0.35 * d, 0.35 * d, dark),
        _cyl(-stem, stem, base_h, shade_y + 0.05 * h, -stem, stem, dark),
        _cyl(-w / 2, w / 2, shade_y, h, -d / 2, d / 2, shade_rgb, top=0.65),
    ]


def _cylinder(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    return [_cyl(-w / 2, w / 2, 0, h, -d / 2, d / 2, rgb)]


def _sphere(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    return [_place(_unit("sphere"), (-w / 2, 0, -d / 2), (w / 2, h, d / 2), rgb)]


def _plant(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    pot = _clamp(0.3 * h, 0.05, 0.45)
    return [
        _cyl(-0.3 * w, 0.3 * w, 0, pot, -0.3 * d, 0.3 * d, rgb, bottom=0.75),
        _place(_unit("sphere"), (-w / 2, pot * 0.8, -d / 2), (w / 2, h, d / 2), FOLIAGE_RGB),
    ]


def _screen(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    bezel = _dark(rgb, 0.35)
    if wall:
        pd = d
        panel_y0, z0, z1 = 0.0, -d / 2, d / 2
        parts: list[_Part] = []
    else:
        pd = _clamp(0.2 * d, 0.01, 0.06)
        panel_y0 = 0.22 * h
        z0, z1 = -pd / 2, pd / 2
        foot = min(0.02, 0.1 * h)
        neck = _clamp(0.05 * w, 0.02, 0.08)
        parts = [
            _box(-0.2 * w, 0.2 * w, 0, foot, -d / 2, d / 2, bezel),
            _box(-neck / 2, neck / 2, foot, panel_y0 + 0.05 * h, -pd / 4, pd / 4, bezel),
        ]
    face = min(0.004, 0.2 * pd)
    rim = min(0.02, 0.05 * min(w, h))
    parts += [
        _box(-w / 2, w / 2, panel_y0, h, z0, z1 - face, bezel),
        _box(-w / 2 + rim, w / 2 - rim, panel_y0 + rim, h - rim, z1 - face, z1, SCREEN_RGB),
    ]
    return parts


def _panel(w: float, h: float, d: float, rgb: RGB, inset_rgb: RGB) -> list[_Part]:
    face = min(0.004, 0.3 * d)
    rim = _clamp(0.08 * min(w, h), 0.005, 0.06)
    return [
        _box(-w / 2, w / 2, 0, h, -d / 2, d / 2 - face, rgb),
        _box(-w / 2 + rim, w / 2 - rim, rim, h - rim, d / 2 - face, d / 2, inset_rgb),
    ]


def _frame(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    return _panel(w, h, d, _dark(rgb, 0.8), _mix(rgb, PICTURE_TINT, 0.6))


def _mirror(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    return _panel(w, h, d, rgb, MIRROR_RGB)


def _sign(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    return _panel(w, h, d, rgb, _mix(rgb, (1.0, 1.0, 1.0), 0.5))


def _rug(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    border = _clamp(0.06 * min(w, d), 0.02, 0.12)
    return [
        _box(-w / 2, w / 2, 0, h * 0.9, -d / 2, d / 2, _dark(rgb, 0.75)),
        _box(-w / 2 + border, w / 2 - border, h * 0.9, h, -d / 2 + border, d / 2 - border, rgb),
    ]


def _bin(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    rim = min(0.02, 0.08 * h)
    return [
        _cyl(-0.85 * w / 2, 0.85 * w / 2, 0, h - rim, -0.85 * d / 2, 0.85 * d / 2, rgb,
             bottom=0.85),
        _cyl(-w / 2, w / 2, h - rim, h, -d / 2, d / 2, _dark(rgb)),
    ]


def _machine(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    face = min(0.01, 0.05 * d)
    return [
        _box(-w / 2, w / 2, 0, h, -d / 2, d / 2 - face, rgb),
        _box(-0.4 * w, 0.4 * w, 0.3 * h, 0.9 * h, d / 2 - face, d / 2, _dark(rgb, 0.45)),
    ]


def _bottle(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    cap_h = 0.08 * h
    return [
        _place(_unit("bottle"), (-w / 2, 0, -d / 2), (w / 2, h - cap_h, d / 2), rgb),
        _cyl(-0.18 * w, 0.18 * w, h - cap_h, h, -0.18 * d, 0.18 * d, _dark(rgb)),
    ]


def _bowl(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    foot = 0.15 * h
    return [
        _cyl(-0.3 * w, 0.3 * w, 0, foot, -0.3 * d, 0.3 * d, _dark(rgb, 0.8)),
        _cyl(-w / 2, w / 2, foot, h, -d / 2, d / 2, rgb, bottom=0.55),
    ]


def _book(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    c = min(0.004, 0.15 * h)
    spine = min(0.006, 0.05 * w)
    edge = min(0.004, 0.03 * min(w, d))
    return [
        _box(-w / 2, w / 2, 0, c, -d / 2, d / 2, rgb),
        _box(-w / 2, w / 2, h - c, h, -d / 2, d / 2, rgb),
        _box(-w / 2, -w / 2 + spine, c, h - c, -d / 2, d / 2, rgb),
        _box(-w / 2 + spine, w / 2 - edge, c, h - c, -d / 2 + edge, d / 2 - edge, PAGES_RGB),
    ]


def _handle(w: float, h: float, d: float, y0: float, half: float, rgb: RGB) -> list[_Part]:
    t = _clamp(0.04 * min(w, d), 0.005, 0.02)
    return [
        _box(-half, -half + t, y0, h, -t / 2, t / 2, rgb),
        _box(half - t, half, y0, h, -t / 2, t / 2, rgb),
        _box(-half, half, h - t, h, -t / 2, t / 2, rgb),
    ]


def _basket(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    body = 0.6 * h
    return [
        _cyl(-w / 2, w / 2, 0, body, -d / 2, d / 2, rgb, bottom=0.8),
        *_handle(w, h, d, body * 0.9, 0.4 * w, _dark(rgb)),
    ]


def _bag(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    body = 0.78 * h
    return [
        _box(-w / 2, w / 2, 0, body, -d / 2, d / 2, rgb),
        *_handle(w, h, d, body, 0.25 * w, _dark(rgb)),
    ]


def _plain_box(w: float, h: float, d: float, rgb: RGB, wall: bool) -> list[_Part]:
    return [_box(-w / 2, w / 2, 0, h, -d / 2, d / 2, rgb)]


BUILDERS: dict[str, Builder] = {
    "box": _plain_box, "table": _table, "desk": _desk, "counter": _counter, "shelf": _shelf,
    "cabinet": _cabinet, "chair": _chair, "stool": _stool, "sofa": _sofa, "bed": _bed,
    "lamp": _lamp, "cylinder": _cylinder, "sphere": _sphere, "plant": _plant,
    "screen": _screen, "frame": _frame, "rug": _rug, "bin": _bin, "machine": _machine,
    "rack": _rack, "bench": _bench, "bottle": _bottle, "bowl": _bowl, "book": _book,
    "basket": _basket, "bag": _bag, "mirror": _mirror, "sign": _sign,
}


# ----- the world-frame mesh -------------------------------------------------------------------


def object_transform(obj: HouseObject) -> np.ndarray:
    """4x4 from the object's frame (bottom centre at the origin, front +z) to the world."""
    matrix = _yaw_rotation(float(obj.yaw_deg)).copy()
    matrix[:3, 3] = [obj.position.x, obj.position.y - obj.size.y / 2, obj.position.z]
    return matrix


@functools.lru_cache(maxsize=4096)  # yaws are few (mostly multiples of 90 degrees)
def _yaw_rotation(yaw_deg: float) -> np.ndarray:
    matrix = trimesh.transformations.rotation_matrix(math.radians(yaw_deg), [0, 1, 0])
    matrix.flags.writeable = False
    return matrix


def local_mesh(shape: str, size: tuple[float, float, float], rgb: RGB,
               wall: bool = False) -> trimesh.Trimesh:
    """The procedural mesh of one shape in its own frame (bottom centre at the origin)."""
    builder = BUILDERS.get(shape)
    if builder is None:
        raise ValueError(f"shape: unknown mesh kind {shape!r}; known: {sorted(BUILDERS)}")
    w, h, d = size
    if min(w, h, d) <= 0:
        raise ValueError(f"size: every side must be positive, got {size}")
    parts = builder(w, h, d, rgb, wall)
    verts, faces, colors = [], [], []
    offset = 0
    for part in parts:
        verts.append(part.verts)
        faces.append(part.faces + offset)
        offset += len(part.verts)
        rgba = [*(round(255 * _clamp(c, 0.0, 1.0)) for c in part.rgb), 255]
        colors.append(np.tile(np.array(rgba, np.uint8), (len(part.faces), 1)))
    return trimesh.Trimesh(np.vstack(verts), np.vstack(faces), face_colors=np.vstack(colors),
                           process=False)


# A mesh's metadata key: meshes that carry the same value have the same faces in the same
# order with the same texture and uv, so the same face colours (pipeline/sim caches them).
LOOK_KEY = "divscene_look"


def object_mesh(obj: HouseObject, assets_dir: str | Path | None = None) -> trimesh.Trimesh:
    """The object's mesh in the world frame, filling its bounding box: its library model
    (`asset_id`, from the asset library at `assets_dir`, which it then needs) scaled to
    the box and tinted to the object's colour where its name states one, else the procedural
    mesh of its shape."""
    size = (obj.size.x, obj.size.y, obj.size.z)
    if obj.asset_id:
        model = _turned_model(obj, assets_dir)
        mesh = fitted_mesh(model, size)
        if _states_colour(obj.name, obj.material):
            mesh = tinted(mesh, obj.rgb)  # "oak trunk": the name says it, the model shows it
        else:  # its faces' colours are the model's whatever its size and pose
            root = library_root(f"object {obj.id}", obj.asset_id, assets_dir)
            mesh.metadata[LOOK_KEY] = (str(root), obj.asset_id, obj.asset_axes)
    else:
        mesh = local_mesh(obj.shape, size, obj.rgb, wall=obj.support == "wall")
    mesh.vertices = affine(mesh.vertices, object_transform(obj))  # a rotation: no flip
    return mesh


# (assets root, asset id, axes) -> the library model turned by the axes (a copy of the model:
# turning it per object was a tenth of the object meshes' time); read-only like the models
MAX_TURNED = 2048
_TURNED: BoundedMemo[tuple[str, str, str], trimesh.Trimesh] = BoundedMemo(MAX_TURNED)


def _turned_model(obj: HouseObject, assets_dir: str | Path | None) -> trimesh.Trimesh:
    model = _library(obj, assets_dir).load(obj.asset_id)
    if obj.asset_axes is None or obj.asset_axes == AXES:
        return model
    root = library_root(f"object {obj.id}", obj.asset_id, assets_dir)
    return _TURNED.get((str(root), obj.asset_id, obj.asset_axes),
                       lambda: turned(model, obj.asset_axes))

@functools.lru_cache(maxsize=65536)
def _states_colour(name: str, material: str) -> bool:
    return name_states_colour(name, material, load_catalogue().modifiers.colors)


def _library(obj: HouseObject, assets_dir: str | Path | None) -> ModelLibrary:
    root = library_root(f"object {obj.id}", obj.asset_id, assets_dir)
    library = open_library(root)
    if library is None:
        raise FileNotFoundError(f"object {obj.id}: drawn with library model {obj.asset_id}, "
                                f"but {root} has no asset index (run the assets stage)")
    return library


def asset_key(text: str) -> str:
    """An object type as an id part: lower case, words joined by '-'."""
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


# ----- where things stand on an object --------------------------------------------------------


# Shapes whose top is not flat (or is taken by a handle) hold nothing.
NO_SURFACE = frozenset({"lamp", "sphere", "plant", "screen", "bottle", "basket", "bag", "mirror",
                        "sign"})


@dataclass(frozen=True)
class Surface:
    """A flat place to stand things on, in the object's frame: a rectangle at height `y` above
    the object's bottom with `clearance` metres free above it (inf: open to the ceiling)."""

    x0: float
    x1: float
    z0: float
    z1: float
    y: float
    clearance: float = math.inf


def _board_surfaces(w: float, h: float, d: float, b: _Boards) -> list[Surface]:
    """The boards of a shelf or rack: inside the side panels (or posts) and in front of the
    back, each with the gap to the board above; the top board is open."""
    out = []
    for k, y0 in enumerate(b.levels[:-1]):
        top = y0 + b.board
        out.append(Surface(-w / 2 + b.side, w / 2 - b.side, -d / 2 + b.back, d / 2, top,
                           b.levels[k + 1] - top))
    out.append(Surface(-w / 2, w / 2, -d / 2, d / 2, h))
    return out


def local_surfaces(shape: str, size: tuple[float, float, float]) -> list[Surface]:
    """Where small objects may stand on this shape, in its own frame; empty when it has no
    flat place (a lamp, a plant)."""
    w, h, d = size
    if shape in NO_SURFACE:
        return []
    if shape == "shelf":
        return _board_surfaces(w, h, d, _shelf_dims(w, h, d))
    if shape == "rack":
        return _board_surfaces(w, h, d, _rack_dims(w, h, d))
    if shape == "chair":
        return [Surface(-w / 2, w / 2, -d / 2 + _chair_back(d), d / 2, _seat_height(h))]
    if shape == "sofa":
        s = _sofa_dims(w, h, d)
        return [Surface(-w / 2 + s.arm, w / 2 - s.arm, -d / 2 + s.back, d / 2, s.seat)]
    if shape == "bed":
        b = _bed_dims(w, h, d)
        inset = min(0.02, 0.02 * w)
        z0 = -d / 2 + b.headboard + (b.pillow_depth if b.pillow_height > 0.01 else 0.0)
        return [Surface(-w / 2 + inset, w / 2 - inset, z0, d / 2 - inset, b.mattress_top)]
    if shape in ("stool", "cylinder", "bin", "bowl"):
        k = 0.5 / math.sqrt(2) * (0.85 if shape == "bin" else 1.0)
        return [Surface(-k * w, k * w, -k * d, k * d, h)]
    if shape in ("cabinet", "machine"):
        face = min(0.015, 0.1 * d) if shape == "cabinet" else min(0.01, 0.05 * d)
        return [Surface(-w / 2, w / 2, -d / 2, d / 2 - face, h)]
    return [Surface(-w / 2, w / 2, -d / 2, d / 2, h)]


def model_local_surfaces(unit: Sequence[UnitSurface],
                         size: tuple[float, float, float]) -> list[Surface]:
    """A library model's flat places (found on the model in its unit box) at the object's
    size."""
    w, h, d = size
    return [Surface(f.x0 * w, f.x1 * w, f.z0 * d, f.z1 * d, f.y * h, f.clearance * h)
            for f in unit]


def support_surfaces(obj: HouseObject,
                     model_surfaces: Sequence[UnitSurface] | None = None) -> list[Surface]:
    """The object's surfaces in the world frame: rectangles as (x0, x1, z0, z1) world bounds,
    `y` as world height. `model_surfaces`: those of its library model (unit box), when it is
    drawn with one; else those of its procedural shape."""
    out = []
    theta = math.radians(obj.yaw_deg)
    c, s = round(math.cos(theta)), round(math.sin(theta))
    bottom = obj.position.y - obj.size.y / 2
    size = (obj.size.x, obj.size.y, obj.size.z)
    local = (model_local_surfaces(model_surfaces, size) if model_surfaces is not None
             else local_surfaces(obj.shape, size))
    for f in local:
        xs = np.array([f.x0, f.x1, f.x1, f.x0])
        zs = np.array([f.z0, f.z0, f.z1, f.z1])
        wx = xs * c + zs * s + obj.position.x
        wz = -xs * s + zs * c + obj.position.z
        out.append(Surface(float(wx.min()), float(wx.max()), float(wz.min()), float(wz.max()),
                           bottom + f.y, f.clearance))
    return out
