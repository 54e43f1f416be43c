"""The grid stage's per-house unit and its result, in an importable module: a stage module runs
as `__main__` under `python -m stages.grid`, and what it defines could not be unpickled by a Ray
worker or by the driver from a worker's result."""

from __future__ import annotations

from dataclasses import dataclass

from pipeline.config import GridParams, SimParams
from pipeline.grid import GridError, GridStats, compute_grid, grid_rejection
from schemas.grid import GridRecord
from schemas.house import HouseRow
from schemas.rejection import Rejection

STAGE = "grid"


@dataclass(frozen=True)
class Outcome:
    house_id: str
    record: GridRecord | None
    rejection: Rejection | None
    stats: GridStats | None
    small_rooms: dict[str, int]  # rooms under grid.min_room_cells: reachable cells


def _reject(house_id: str, reason: str, detail: str) -> Rejection:
    return Rejection(stage=STAGE, item_id=house_id, house_id=house_id, reason=reason,
                     detail=detail)


def grid_one(row: HouseRow, grid: GridParams, sim: SimParams) -> Outcome:
    """Per-house work in the pool or a Ray task."""
    house = row.house()
    try:
        reachable, stats = compute_grid(
            house, grid.cell_size_m, sim.agent_radius_m, sim.agent_height_m, grid.step_over_m
        )
    except GridError as exc:
        return Outcome(house.house_id, None, _reject(house.house_id, "bad_geometry", str(exc)),
                       None, {})
    small = {r: n for r, n in stats.cells_per_room.items() if n < grid.min_room_cells}
    unusable = grid_rejection(stats, grid.min_room_cells)
    if unusable is None:
        record = reachable.to_record(house.house_id, house.split, stats)
        return Outcome(house.house_id, record, None, stats, small)
    rejection = _reject(house.house_id, unusable.reason, unusable.detail)
    return Outcome(house.house_id, None, rejection, stats, small)
