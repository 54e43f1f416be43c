"""The reachable grid of a house: where an agent of a given radius and height can stand.

Cells sit on multiples of the cell size: cell (i, j) is at x = origin_x + i * cell, z = origin_z +
j * cell, with origin_x and origin_z themselves multiples of the cell, so on the 0.25 m room grid
cell centres fall on room edges exactly as AI2-THOR's reachable positions do.

A cell is reachable when
- its centre lies in the house's floor (a room polygon, edges included),
- the agent's disc (radius `agent_radius`) at the centre overlaps no obstacle footprint by more
  than `TOUCH_TOLERANCE_M`: wall slabs with their passable openings cut out (an opening is
  passable when it starts at or below `step_over` and ends at or above the agent's height: a
  door) and the floor footprints of objects that reach into the agent's height band
  (bottom below `agent_height`, top above `step_over`: rugs are walked over, a painting hung
  above the agent's head is walked under),
- and it belongs to the kept 4-connected component of such cells: the one covering the most
  rooms, then the most cells (islands are dropped and counted).

The obstacle test is exact geometry (GEOS `dwithin` on an STR-tree), not a raster: the common
case "wall face exactly one radius from a cell centre" would otherwise come out at the whim of
the raster's rounding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from scipy import ndimage
from shapely.geometry import Polygon

from pipeline.config import MAX_GRID_CELLS
from pipeline.geometry import object_footprint, room_polygon
from schemas.grid import GridRecord
from schemas.house import House, HouseObject, Room, Wall

# A disc that only grazes an obstacle (overlap under 1 mm, i.e. float noise) is not blocked.
TOUCH_TOLERANCE_M = 1e-3
# Room polygons are grown by this much so that a cell centre on an edge counts as inside.
EDGE_TOLERANCE_M = 1e-6


class GridError(ValueError):
    """A house cannot be gridded (bad geometry); the message names the house and the part."""


@dataclass(frozen=True)
class GridStats:
    n_floor_cells: int  # cell centres inside the floor
    n_free_cells: int  # floor cells clear of obstacles, before dropping islands
    n_reachable: int
    n_islands_dropped: int
    n_island_cells_dropped: int
    cells_per_room: dict[str, int] = field(default_factory=dict)  # reachable cells, every room

    def reachable_area_m2(self, cell_size: float) -> float:
        return self.n_reachable * cell_size * cell_size


@dataclass(frozen=True, eq=False)
class ReachableGrid:
    """reachable[i, j]: i along x (east), j along z (north); room_of[i, j] is the room id of a
    reachable cell and "" elsewhere."""

    origin_x: float
    origin_z: float
    cell_size: float
    reachable: np.ndarray
    room_of: np.ndarray

    def __post_init__(self) -> None:
        if self.reachable.ndim != 2 or self.reachable.dtype != bool:
            raise GridError(f"reachable: need a 2-D bool array, got {self.reachable.dtype}")
        if self.room_of.shape != self.reachable.shape:
            raise GridError(
                f"room_of: shape {self.room_of.shape} != reachable {self.reachable.shape}"
            )

    @property
    def shape(self) -> tuple[int, int]:
        return self.reachable.shape  # type: ignore[return-value]

    @property
    def n_reachable(self) -> int:
        return int(self.reachable.sum())

    def cell_of(self, x: float, z: float) -> tuple[int, int]:
        """The cell whose centre is nearest (x, z); it may lie outside the grid."""
        return (
            int(math.floor((x - self.origin_x) / self.cell_size + 0.5)),
            int(math.floor((z - self.origin_z) / self.cell_size + 0.5)),
        )

    def position_of(self, i: int, j: int) -> tuple[float, float]:
        return self.origin_x + i * self.cell_size, self.origin_z + j * self.cell_size

    def in_bounds(self, i: int, j: int) -> bool:
        return 0 <= i < self.shape[0] and 0 <= j < self.shape[1]

    def is_reachable(self, i: int, j: int) -> bool:
        return self.in_bounds(i, j) and bool(self.reachable[i, j])

    def cells(self) -> np.ndarray:
        """The reachable cells as an (n, 2) int array, sorted by (i, j)."""
        return np.argwhere(self.reachable)

    def to_record(self, house_id: str, split: str, stats: GridStats) -> GridRecord:
        cells = self.cells()
        return GridRecord(
            house_id=house_id,
            split=split,
            origin_x=self.origin_x,
            origin_z=self.origin_z,
            cell_size=self.cell_size,
            shape_i=self.shape[0],
            shape_j=self.shape[1],
            cells_i=cells[:, 0].tolist(),
            cells_j=cells[:, 1].tolist(),
            room_of_cell=[str(self.room_of[i, j]) for i, j in cells],
            n_reachable=len(cells),
            n_islands_dropped=stats.n_islands_dropped,
            n_island_cells_dropped=stats.n_island_cells_dropped,
        )

    @classmethod
    def from_record(cls, record: GridRecord) -> ReachableGrid:
        where = f"grids.parquet: grid of {record.house_id}"
        n = len(record.cells_i)
        if n == 0 or record.shape_i * record.shape_j == 0:  # the grid stage writes none such
            raise GridError(f"{where}: no reachable cell (shape {record.shape_i} x "
                            f"{record.shape_j}); the grid file is damaged, rerun the grid stage")
        if len(record.cells_j) != n or len(record.room_of_cell) != n or record.n_reachable != n:
            raise GridError(f"{where}: cells_i, cells_j, room_of_cell and n_reachable disagree")
        shape = (record.shape_i, record.shape_j)
        ii = np.asarray(record.cells_i, dtype=np.int64)
        jj = np.asarray(record.cells_j, dtype=np.int64)
        if n and (ii.min() < 0 or jj.min() < 0 or ii.max() >= shape[0] or jj.max() >= shape[1]):
            raise GridError(f"{where}: a cell lies outside the shape {shape}")
        reachable = np.zeros(shape, dtype=bool)
        reachable[ii, jj] = True
        if int(reachable.sum()) != n:
            raise GridError(f"{where}: duplicate cells")
        room_of = np.full(shape, "", dtype=object)
        room_of[ii, jj] = record.room_of_cell
        return cls(record.origin_x, record.origin_z, record.cell_size, reachable, room_of)


# ---------------------------------------------------------------------------------------------
# Footprints


def object_blocks(obj: HouseObject, agent_height: float, step_over: float) -> bool:
    """Whether the object reaches into the agent's height band (step_over, agent_height)."""
    bottom = obj.position.y - obj.size.y / 2.0
    top = obj.position.y + obj.size.y / 2.0
    return bottom < agent_height and top > step_over


def wall_footprints(wall: Wall, agent_height: float, step_over: float) -> list[Polygon]:
    """The wall slab on the floor minus the openings an agent walks through, one rectangle per
    solid stretch. The slab is the one pipeline/layout/walls.py builds: an exterior wall is
    centred on its line and stretched by half its thickness at both ends; a wall shared by two
    rooms is a half-thickness slab on its own room's side (the left of start -> end)."""
    start = np.array([wall.start.x, wall.start.z])
    end = np.array([wall.end.x, wall.end.z])
    length = float(np.linalg.norm(end - start))
    if length <= 0:
        raise GridError(f"wall {wall.id}: start and end coincide")
    along = (end - start) / length
    left = np.array([-along[1], along[0]])
    t = wall.thickness_m
    if wall.exterior:
        lo_end, hi_end, inner, outer = -t / 2, length + t / 2, t / 2, -t / 2
    else:
        lo_end, hi_end, inner, outer = 0.0, length, t / 2, 0.0
    gaps = sorted(
        (o.offset_m, o.offset_m + o.width_m)
        for o in wall.openings
        if o.bottom_m <= step_over and o.top_m >= agent_height
    )
    pieces, cursor = [], lo_end
    for lo, hi in [*gaps, (hi_end, hi_end)]:
        if lo > cursor:
            a, b = start + along * cursor, start + along * min(lo, hi_end)
            pieces.append(Polygon([a + left * outer, b + left * outer,
                                   b + left * inner, a + left * inner]))
        cursor = max(cursor, hi)
    return pieces


def obstacle_footprints(house: House, agent_height: float, step_over: float) -> list[Polygon]:
    polygons: list[Polygon] = []
    for wall in house.walls:
        polygons.extend(wall_footprints(wall, agent_height, step_over))
    for obj in house.objects:
        if object_blocks(obj, agent_height, step_over):
            polygons.append(object_footprint(obj))
    return polygons


def checked_room_polygon(room: Room) -> Polygon:
    """The room's floor polygon, or a GridError when it is not a simple polygon with area."""
    if len(room.floor_polygon) < 3:
        raise GridError(f"room {room.id}: floor_polygon needs at least 3 points")
    polygon = room_polygon(room)
    if not polygon.is_valid or polygon.area <= 0:
        raise GridError(f"room {room.id}: floor_polygon is not a simple polygon with area")
    return polygon


# ---------------------------------------------------------------------------------------------
# The grid


def _axis(lo: float, hi: float, cell: float) -> tuple[int, int]:
    """First cell index (in units of cells from 0) and the count covering [lo, hi]."""
    first = math.floor(lo / cell + 1e-9)
    last = math.ceil(hi / cell - 1e-9)
    return first, last - first + 1


def _room_index(rooms: list[Polygon], xs: np.ndarray, zs: np.ndarray) -> np.ndarray:
    """Per cell, the index of the first room containing its centre (edges included), or -1."""
    index = np.full(xs.shape, -1, dtype=np.int32)
    for k, polygon in enumerate(rooms):
        inside = shapely.contains_xy(polygon.buffer(EDGE_TOLERANCE_M, join_style="mitre"), xs, zs)
        index[(index < 0) & inside] = k
    return index


def _blocked(obstacles: list[Polygon], xs: np.ndarray, zs: np.ndarray, radius: float) -> np.ndarray:
    blocked = np.zeros(xs.shape, dtype=bool)
    if not obstacles or xs.size == 0:
        return blocked
    tree = shapely.STRtree(obstacles)
    points = shapely.points(xs, zs)
    hits = tree.query(points, predicate="dwithin", distance=radius - TOUCH_TOLERANCE_M)
    blocked[np.unique(hits[0])] = True
    return blocked


def _keep_component(free: np.ndarray, room_index: np.ndarray) -> tuple[np.ndarray, int, int]:
    """The 4-connected component covering the most rooms, then the most cells, then the one
    whose first cell comes first; returns (mask, islands dropped, island cells dropped)."""
    labels, n = ndimage.label(free)
    if n == 0:
        return free.copy(), 0, 0
    flat = labels.ravel()
    sizes = np.bincount(flat, minlength=n + 1)
    best, best_key = 0, None
    for label in range(1, n + 1):
        rooms = np.unique(room_index.ravel()[flat == label])
        key = (len(rooms), int(sizes[label]))
        if best_key is None or key > best_key:
            best, best_key = label, key
    kept = labels == best
    return kept, n - 1, int(free.sum() - kept.sum())


@dataclass(frozen=True, eq=False)
class FreeSpace:
    """Every floor cell clear of obstacles, before islands are dropped."""

    origin_x: float
    origin_z: float
    room_index: np.ndarray  # (n_i, n_j) int32: index into house.rooms, -1 off the floor
    free: np.ndarray  # (n_i, n_j) bool


def free_space(
    house: House, cell_size: float, agent_radius: float, agent_height: float, step_over: float
) -> FreeSpace:
    if cell_size <= 0 or agent_radius <= 0 or agent_height <= step_over:
        raise GridError(
            f"house {house.house_id}: need cell_size > 0, agent_radius > 0 and "
            f"agent_height > step_over, got {cell_size}, {agent_radius}, {agent_height}, "
            f"{step_over}"
        )
    if not house.rooms:
        raise GridError(f"house {house.house_id}: no rooms")
    rooms = [checked_room_polygon(r) for r in house.rooms]
    min_x, min_z, max_x, max_z = shapely.union_all(rooms).bounds
    first_i, n_i = _axis(min_x, max_x, cell_size)
    first_j, n_j = _axis(min_z, max_z, cell_size)
    if n_i * n_j > MAX_GRID_CELLS:  # before any array: a damaged house would exhaust memory
        raise GridError(f"house {house.house_id}: its rooms span {max_x - min_x:.6g} x "
                        f"{max_z - min_z:.6g} m, {n_i * n_j:,} cells of {cell_size:g} m, more "
                        f"than the {MAX_GRID_CELLS:,} a grid may hold")
    ii, jj = np.meshgrid(np.arange(n_i), np.arange(n_j), indexing="ij")
    xs, zs = (first_i + ii) * cell_size, (first_j + jj) * cell_size
    room_index = _room_index(rooms, xs, zs)
    floor = room_index >= 0
    obstacles = obstacle_footprints(house, agent_height, step_over)
    blocked = np.zeros(floor.shape, dtype=bool)
    blocked[floor] = _blocked(obstacles, xs[floor], zs[floor], agent_radius)
    return FreeSpace(first_i * cell_size, first_j * cell_size, room_index, floor & ~blocked)


def compute_grid(
    house: House,
    cell_size: float,
    agent_radius: float,
    agent_height: float,
    step_over: float,
) -> tuple[ReachableGrid, GridStats]:
    """The reachable grid of a house (see the module docstring for the rule)."""
    space = free_space(house, cell_size, agent_radius, agent_height, step_over)
    reachable, n_islands, n_island_cells = _keep_component(space.free, space.room_index)
    room_ids = np.array([r.id for r in house.rooms], dtype=object)
    room_of = np.full(reachable.shape, "", dtype=object)
    room_of[reachable] = room_ids[space.room_index[reachable]]
    counts = np.bincount(space.room_index[reachable], minlength=len(house.rooms))
    grid = ReachableGrid(space.origin_x, space.origin_z, cell_size, reachable, room_of)
    stats = GridStats(
        n_floor_cells=int((space.room_index >= 0).sum()),
        n_free_cells=int(space.free.sum()),
        n_reachable=int(reachable.sum()),
        n_islands_dropped=n_islands,
        n_island_cells_dropped=n_island_cells,
        cells_per_room={r.id: int(c) for r, c in zip(house.rooms, counts, strict=True)},
    )
    return grid, stats


# ---------------------------------------------------------------------------------------------
# The rule a usable grid meets


@dataclass(frozen=True)
class GridRejection:
    reason: str  # a stable code: no_reachable_cells | room_too_few_cells
    detail: str


def grid_rejection(stats: GridStats, min_room_cells: int) -> GridRejection | None:
    """Why a grid is unusable, or None: no reachable cell at all, or a room keeps fewer than
    `min_room_cells` cells in the kept component. The grid stage rejects such a house and
    layout redoes it while it still can (pipeline/layout/house.py verify_grid)."""
    if stats.n_reachable == 0:
        return GridRejection("no_reachable_cells", "no cell is reachable")
    small = {r: n for r, n in stats.cells_per_room.items() if n < min_room_cells}
    if small:
        listed = ", ".join(f"{r}: {n} cells" for r, n in small.items())
        return GridRejection("room_too_few_cells",
                             f"rooms under {min_room_cells} reachable cells: {listed}")
    return None
