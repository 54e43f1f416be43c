"""What a viewer sees of a target, from geometry alone: how square to its widest side a cell
sees it (`face_share`), how large its pixels' rectangle is (`mask_side`), and which cells are out
of range of a set of objects (`cells_beyond_range`, the start rule)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import shapely

from pipeline.grid import ReachableGrid
from pipeline.sim.camera import Frame
from schemas.house import HouseObject


def face_share(target: HouseObject, from_xz: Sequence[float]) -> float:
    """How much of the target's widest side a viewer at `from_xz` sees, from its box: the
    box's width across the line of sight (size.x across its front times the sight's cosine to
    the front, plus size.z times its cosine to the side) over the box's longer horizontal side
    (what it shows seen square to that side). 1 or more for a view square to the widest side
    (and for any view of a box about as deep as wide, up to sqrt 2 at 45 degrees); a shelf
    0.3 m deep and 1.2 m wide seen from its end shows 0.25. Rounded to 1e-4."""
    dx, dz = target.position.x - float(from_xz[0]), target.position.z - float(from_xz[1])
    norm = math.hypot(dx, dz)
    widest = max(target.size.x, target.size.z)
    if norm == 0.0 or widest <= 0.0:
        return 1.0
    yaw = math.radians(target.yaw_deg)
    along_front = abs(dx * math.sin(yaw) + dz * math.cos(yaw)) / norm
    along_side = abs(dx * math.cos(yaw) - dz * math.sin(yaw)) / norm
    return round((target.size.x * along_front + target.size.z * along_side) / widest, 4)


def mask_side(frame: Frame, body: int) -> int:
    """The shorter side (pixels) of the rectangle the body's pixels cover in the frame (0:
    none; the visible pixels, where a silhouette pass gives the unoccluded silhouette's)."""
    if frame.segmentation is None:
        return 0
    rows, cols = np.nonzero(frame.segmentation == body)
    if len(rows) == 0:
        return 0
    return int(min(rows.max() - rows.min() + 1, cols.max() - cols.min() + 1))


def cells_beyond_range(grid: ReachableGrid, cells: np.ndarray, footprints: Sequence[object],
                       max_distance: float) -> np.ndarray:
    """The rows of `cells` ((n, 2) grid cells) whose centres lie farther than max_distance
    from every footprint (floor distance to its nearest point, rounded to 0.1 mm as the goal
    cells' are): cells from which no such object is within the visibility distance, whatever
    way the agent turns."""
    if len(cells) == 0 or not footprints:
        return cells
    xs = grid.origin_x + cells[:, 0] * grid.cell_size
    zs = grid.origin_z + cells[:, 1] * grid.cell_size
    distance = np.round(shapely.distance(shapely.points(xs, zs), shapely.union_all(
        list(footprints))), 4)
    return cells[distance > max_distance]
