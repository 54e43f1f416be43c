"""A room's geometry for placement: its floor inside the walls, the wall faces, door clearance
and approach points, the zones in front of windows."""

from __future__ import annotations

import numpy as np
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry import Polygon, box
from shapely.geometry.polygon import orient

from pipeline.geometry import room_polygon
from pipeline.layout.body import Body
from pipeline.layout.place.base import (
    APPROACH_GAP_M,
    DOOR_SPAN_MARGIN_M,
    STEP_MAX_M,
    STEP_MIN_M,
    WINDOW_DEPTH_M,
    WINDOW_SPAN_MARGIN_M,
    Edge,
    RoomSpace,
)
from pipeline.layout.place.boxes import _notches
from schemas.catalogue import CatalogueObject
from schemas.house import House, Room


def is_flat(entry: CatalogueObject, step_over_m: float) -> bool:
    """Rugs and mats: walked over, so they do not count toward the floor coverage limit (they
    still may not overlap other objects, and still count as obstacles for connectivity)."""
    return entry.placement != "on_surface" and entry.size_cm.height[1] / 100 <= step_over_m


def _polygon(room: Room) -> Polygon:
    poly = room_polygon(room)
    if not poly.is_valid or poly.area <= 0:
        raise ValueError(f"room {room.id}: floor_polygon is not a valid polygon")
    return orient(poly, 1.0)


def _edges(usable: Polygon, room_id: str) -> list[Edge]:
    pts = np.array(usable.exterior.coords[:-1])
    keep = []
    n = len(pts)
    for i in range(n):  # drop collinear and repeated vertices
        a, b, c = pts[i - 1], pts[i], pts[(i + 1) % n]
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if abs(cross) > 1e-9:
            keep.append(b)
    pts = np.array(keep)
    n = len(pts)
    dirs = [pts[(i + 1) % n] - pts[i] for i in range(n)]
    edges = []
    for i in range(n):
        a, d = pts[i], dirs[i]
        if abs(d[0]) > 1e-9 and abs(d[1]) > 1e-9:
            raise ValueError(f"room {room_id}: floor_polygon edge {i} is not axis-aligned")
        horizontal = abs(d[0]) > abs(d[1])
        sign = np.sign(d[0] if horizontal else d[1])
        normal = (0, int(sign)) if horizontal else (int(-sign), 0)  # left of d: CCW interior
        yaw = {(0, 1): 0, (1, 0): 90, (0, -1): 180, (-1, 0): 270}[normal]
        before = _cross(dirs[i - 1], d) > 0
        after = _cross(d, dirs[(i + 1) % n]) > 0
        u0 = a[0] if horizontal else a[1]
        u1 = u0 + (d[0] if horizontal else d[1])
        lo_convex, hi_convex = (before, after) if u1 > u0 else (after, before)
        edges.append(Edge(horizontal=horizontal, line=float(a[1] if horizontal else a[0]),
                          lo=float(min(u0, u1)), hi=float(max(u0, u1)), normal=normal, yaw=yaw,
                          lo_convex=lo_convex, hi_convex=hi_convex))
    return edges


def _cross(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def _edge_at(edges: list[Edge], x: float, z: float, tol: float) -> tuple[Edge, float] | None:
    """The edge a door or window at (x, z) sits on, and its position along it."""
    best = None
    for e in edges:
        u, v = (x, z) if e.horizontal else (z, x)
        dist = abs(v - e.line)
        if dist <= tol and e.lo - tol <= u <= e.hi + tol and (best is None or dist < best[2]):
            best = (e, u, dist)
    return (best[0], best[1]) if best else None


def _edge_box(e: Edge, u0: float, u1: float, depth: float, offset: float = 0.0) -> np.ndarray:
    """The floor box along edge e from u0 to u1, from `offset` to `offset + depth` inside."""
    n = e.normal[1] if e.horizontal else e.normal[0]
    v0, v1 = sorted((e.line + n * offset, e.line + n * (offset + depth)))
    if e.horizontal:
        return np.array([u0, v0, u1, v1])
    return np.array([v0, u0, v1, u1])


def room_space(house: House, room: Room, wall_height_m: float, body: Body) -> RoomSpace:
    poly = _polygon(room)
    walls = [w for w in house.walls if w.room_id == room.id]
    inset = max((w.thickness_m for w in walls), default=0.0) / 2  # walls.py: inner face at t/2
    usable = orient(poly.buffer(-inset, join_style="mitre"), 1.0) if inset > 0 else poly
    if usable.is_empty or usable.geom_type != "Polygon":
        raise ValueError(f"room {room.id}: no floor left inside its walls")
    edges = _edges(usable, room.id)
    tol = inset + 0.06
    keep_free, approach = _doors(house, room, poly, edges, inset, tol, body.agent_radius_m)
    windows, sills = _windows(house, room, edges, tol)
    bx = usable.bounds
    side = max(bx[2] - bx[0], bx[3] - bx[1])
    walkable = usable.buffer(-body.agent_radius_m, join_style="mitre")
    return RoomSpace(
        room=room, usable=usable, is_rect=abs(usable.area - box(*bx).area) < 1e-9,
        notches=_notches(usable),
        bounds=bx, area=float(poly.area), edges=edges,
        keep_free=np.array(keep_free, float).reshape(-1, 4),
        windows=np.array(windows, float).reshape(-1, 4), window_sills=np.array(sills, float),
        walkable=walkable, approach=approach,
        ceiling=min((w.height_m for w in walls), default=wall_height_m),
        step=float(np.clip(side / 20, STEP_MIN_M, STEP_MAX_M)), body=body,
    )


def _doors(house: House, room: Room, poly: Polygon, edges: list[Edge], inset: float,
           tol: float, agent_radius_m: float) -> tuple[list[np.ndarray], list[ShapelyPoint]]:
    keep_free: list[np.ndarray] = []
    approach: list[ShapelyPoint] = []
    depth = inset + agent_radius_m + APPROACH_GAP_M
    for door in house.doors:
        if room.id not in (door.room0, door.room1):
            continue
        for b in door.clearance_boxes:
            clip = box(b.min_x, b.min_z, b.max_x, b.max_z).intersection(poly)
            if clip.area > 0:
                keep_free.append(np.array(clip.bounds))
        hit = _edge_at(edges, door.position.x, door.position.z, tol)
        if hit is None:
            raise ValueError(f"room {room.id}: door {door.id} is not on any of its walls")
        e, u = hit
        half = door.width_m / 2
        keep_free.append(_edge_box(e, u - half, u + half, 1.0))
        e.blocked.append((u - half - DOOR_SPAN_MARGIN_M, u + half + DOOR_SPAN_MARGIN_M))
        x, z = door.position.x, door.position.z
        approach.append(ShapelyPoint(x + e.normal[0] * depth, z + e.normal[1] * depth))
    return keep_free, approach


def _windows(house: House, room: Room, edges: list[Edge],
             tol: float) -> tuple[list[np.ndarray], list[float]]:
    zones, sills = [], []
    for win in house.windows:
        if win.room_id != room.id:
            continue
        hit = _edge_at(edges, win.position.x, win.position.z, tol)
        if hit is None:
            continue  # a window on another room's side of a wall
        e, u = hit
        half = win.width_m / 2 + WINDOW_SPAN_MARGIN_M
        zones.append(_edge_box(e, u - half, u + half, WINDOW_DEPTH_M))
        sills.append(win.sill_m)
        e.blocked.append((u - half, u + half))
    return zones, sills
