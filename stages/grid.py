"""Stage `grid`: the reachable 0.25 m grid of every house.

Reads artifacts/houses/houses.parquet; writes artifacts/grid/grids.parquet (GridRecord, one per
usable house, in house order), rejected.parquet (Rejection: houses whose grid is unusable, which
get no grid row and no episodes), pictures/ (<house_id>_grid.png for the first
`grid.n_pictures` gridded houses) and metrics.json. See pipeline/grid.py for the rule.
"""

from __future__ import annotations

import statistics
from dataclasses import replace
from functools import partial
from pathlib import Path

from pipeline.checkpoint import Checkpoint
from pipeline.config import Params
from pipeline.grid import ReachableGrid
from pipeline.grid_task import STAGE, Outcome, grid_one
from pipeline.io import atomic_dir
from pipeline.parquet import (
    RecordFileError,
    RecordWriter,
    check_schema,
    iter_records,
    read_one,
    write_records,
)
from pipeline.paths import Artifacts
from pipeline.pictures.grid import write_grid_picture
from pipeline.progress import track, write_metrics
from schemas.grid import GridRecord
from schemas.house import HouseRow
from schemas.rejection import Rejection
from stages.common import StageError, run_stage

ROWS_PER_GROUP = 256


def _summary(values: list[float]) -> dict:
    if not values:
        return {"mean": 0.0, "min": 0.0, "median": 0.0, "max": 0.0}
    return {
        "mean": round(statistics.fmean(values), 4),
        "min": round(min(values), 4),
        "median": round(statistics.median(values), 4),
        "max": round(max(values), 4),
    }


def _metrics(outcomes: list[Outcome], cell: float, min_room_cells: int) -> dict:
    """From outcomes whose records were already written (and dropped)."""
    gridded = [o.stats for o in outcomes if o.stats is not None and o.rejection is None]
    measured = [o.stats for o in outcomes if o.stats is not None]
    reasons: dict[str, int] = {}
    for o in outcomes:
        if o.rejection is not None:
            reasons[o.rejection.reason] = reasons.get(o.rejection.reason, 0) + 1
    small = sorted(o.house_id for o in outcomes if o.small_rooms)
    return {
        "houses": len(outcomes),
        "grids": len(gridded),
        "rejected": len(outcomes) - len(gridded),
        "rejected_by_reason": dict(sorted(reasons.items())),
        "cells_per_house": _summary([s.n_reachable for s in gridded]),
        "reachable_area_m2_per_house": _summary([s.reachable_area_m2(cell) for s in gridded]),
        "cells_total": sum(s.n_reachable for s in gridded),
        "islands_dropped": sum(s.n_islands_dropped for s in measured),
        "island_cells_dropped": sum(s.n_island_cells_dropped for s in measured),
        "houses_with_islands": sum(1 for s in measured if s.n_islands_dropped),
        "min_room_cells": min_room_cells,
        "houses_with_a_small_room": len(small),
        "houses_with_a_small_room_ids": small,
    }


def _write_pictures(chosen: list[GridRecord], houses: Path, out_dir: Path) -> None:
    """The chosen grids' pictures; their houses are read again, one each, so the stream of
    houses kept none."""
    with atomic_dir(out_dir) as tmp:  # a killed run leaves the old pictures, not a mix
        for record in track(chosen, "grid pictures"):
            house = read_one(houses, HouseRow, "house_id", record.house_id, "house").house()
            write_grid_picture(house, ReachableGrid.from_record(record), tmp)


def _house_id(row: HouseRow) -> str:
    return row.house_id


def run(params: Params, artifacts: Artifacts) -> dict:
    out = artifacts.stage_dir("grid")
    fn = partial(grid_one, grid=params.grid, sim=params.sim)
    checkpoint = Checkpoint.for_stage(STAGE, params, artifacts)
    houses = artifacts.houses / "houses.parquet"
    outcomes: list[Outcome] = []
    pictures: list[GridRecord] = []
    try:
        with RecordWriter(out / "grids.parquet", GridRecord,
                          rows_per_group=ROWS_PER_GROUP) as w:
            total = check_schema(houses, HouseRow).metadata.num_rows
            rows = iter_records(houses, HouseRow)
            for outcome in checkpoint.map(fn, rows, _house_id, params.execution, "grid", total):
                if outcome.record is not None:
                    w.write(outcome.record)
                    if len(pictures) < params.grid.n_pictures:
                        pictures.append(outcome.record)
                outcomes.append(replace(outcome, record=None))  # the metrics, not the cells
        rejections = [o.rejection for o in outcomes if o.rejection is not None]
        write_records(out / "rejected.parquet", Rejection, rejections)
        _write_pictures(pictures, houses, out / "pictures")
    except RecordFileError as exc:
        raise StageError(str(exc)) from None
    metrics = _metrics(outcomes, params.grid.cell_size_m, params.grid.min_room_cells)
    metrics = write_metrics(out / "metrics.json", metrics)
    checkpoint.finish()
    return metrics


def main(argv: list[str] | None = None) -> int:
    return run_stage(STAGE, run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
