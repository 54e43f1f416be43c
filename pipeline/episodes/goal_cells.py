"""The goal search's candidate poses: the reachable cells nearest a target and the headings
each may face it with, kept per grid and target (the search and a rejection's detail ask for
the same poses)."""

from __future__ import annotations

import weakref
from collections.abc import Sequence

import numpy as np
import shapely

from pipeline.geometry import object_footprint
from pipeline.grid import ReachableGrid
from pipeline.planning import heading_towards
from schemas.house import HouseObject

_CELL_POINTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _cell_points(grid: ReachableGrid) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The grid's reachable cells, their centres' x and z and those as shapely points: made
    once per grid (every target of a house asks for them), the same values each time."""
    got = _CELL_POINTS.get(grid)
    if got is None:
        cells = grid.cells()
        xs = grid.origin_x + cells[:, 0] * grid.cell_size
        zs = grid.origin_z + cells[:, 1] * grid.cell_size
        got = (cells, xs, zs, shapely.points(xs, zs))
        _CELL_POINTS[grid] = got
    return got


def goal_candidate_cells(
    grid: ReachableGrid, target: HouseObject, max_distance: float, n: int,
    min_distance: float = 0.0,
) -> list[tuple[int, int]]:
    """Up to n reachable cells nearest the target's footprint, within max_distance (and not
    nearer than min_distance).

    Cells in the target's own room come first: the nearest cells to a picture on a wall are
    often on the wall's other side. Then nearest first; ties go to the cell nearer the target's
    centre (it faces the target more squarely), then by (i, j). Distances are rounded to 0.1 mm
    so float noise does not decide ties."""
    cells, xs, zs, points = _cell_points(grid)
    if len(cells) == 0:
        return []
    distance = np.round(shapely.distance(points, object_footprint(target)), 4)
    to_centre = np.round(np.hypot(xs - target.position.x, zs - target.position.z), 4)
    other_room = grid.room_of[cells[:, 0], cells[:, 1]] != target.room_id
    keep = np.flatnonzero((distance <= max_distance) & (distance >= min_distance))
    order = np.lexsort((cells[keep, 1], cells[keep, 0], to_centre[keep], distance[keep],
                        other_room[keep]))
    return [(int(cells[k, 0]), int(cells[k, 1])) for k in keep[order][:n]]


_POSES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
MAX_POSE_SETS = 256  # targets' pose lists a grid keeps (a house tries a few dozen targets)


def goal_poses(grid: ReachableGrid, target: HouseObject, max_distance: float, n: int,
               min_distance: float = 0.0) -> list[tuple[tuple[int, int], int]]:
    """The candidate poses of a Done view: each of the `goal_candidate_cells` with each of its
    `candidate_headings`."""
    kept = _POSES.setdefault(grid, {})
    # what the footprint, the room and the distances fix
    key = (target.id, target.room_id, target.position.x, target.position.z, target.size.x,
           target.size.z, target.yaw_deg, max_distance, n, min_distance)
    if key not in kept:
        if len(kept) >= MAX_POSE_SETS:
            kept.clear()
        kept[key] = _goal_poses(grid, target, max_distance, n, min_distance)
    return list(kept[key])


def _goal_poses(grid: ReachableGrid, target: HouseObject, max_distance: float, n: int,
                min_distance: float = 0.0) -> list[tuple[tuple[int, int], int]]:
    target_xz = (target.position.x, target.position.z)
    cells = goal_candidate_cells(grid, target, max_distance, n, min_distance)
    return [((i, j), heading) for i, j in cells
            for heading in candidate_headings(grid.position_of(i, j), target_xz)]


def candidate_headings(from_xz: Sequence[float], to_xz: Sequence[float]) -> list[int]:
    """The headings a goal cell may face the target with: the bearing quantised to 90
    degrees, then the other heading within 90 degrees of the bearing (off the axes; a target
    off-centre is sometimes seen whole only so), nearest first."""
    first = heading_towards(from_xz, to_xz)
    dx, dz = float(to_xz[0]) - float(from_xz[0]), float(to_xz[1]) - float(from_xz[1])
    if dx == 0.0 or dz == 0.0:
        return [first]
    if first in (0, 180):
        return [first, 90 if dx > 0 else 270]
    return [first, 0 if dz > 0 else 180]
