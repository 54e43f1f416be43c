"""Reachable grids: the output of the `grid` stage."""

from __future__ import annotations

from schemas.base import Record
from schemas.vocab import Split


class GridRecord(Record):
    """Cell (i, j) is at world x = origin_x + i * cell_size, z = origin_z + j * cell_size."""

    SCHEMA_NAME = "grid"
    SCHEMA_VERSION = 1

    house_id: str
    split: Split
    origin_x: float
    origin_z: float
    cell_size: float
    shape_i: int
    shape_j: int
    cells_i: list[int]  # reachable cells, sorted by (i, j)
    cells_j: list[int]
    room_of_cell: list[str]  # the room id of each reachable cell
    n_reachable: int
    n_islands_dropped: int
    n_island_cells_dropped: int
