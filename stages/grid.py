"""Stage `grid`: the reachable 0.25 m grid of every house.

Reads artifacts/houses/houses.parquet; writes artifacts/grid/grids.parquet (GridRecord, one per
usable house, in house order), rejected.parquet (Rejection: houses whose grid is unusable, which
get no grid row and no episodes), pictures/ (<house_id>_grid.png for the first
`grid.n_pictures` gridded houses) and metrics.json. See pipeline/grid.py for the rule.
"""

from __future__ import annotations

from dataclasses import replace
from functools import partial
from pathlib import Path

from pipeline.checkpoint import Checkpoint
from pipeline.config import Params
from pipeline.grid import ReachableGrid
from pipeline.grid_run import PictureChoice, grid_metrics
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
from pipeline.paths import METRICS_FILE, REJECTED_FILE, Artifacts
from pipeline.pictures.grid import write_grid_picture
from pipeline.progress import track, write_metrics
from schemas.grid import GridRecord
from schemas.house import HouseRow
from schemas.rejection import Rejection
from stages.common import StageError, run_stage

ROWS_PER_GROUP = 256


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
    houses = artifacts.houses_file
    outcomes: list[Outcome] = []
    pictures = PictureChoice(params.grid.n_pictures)
    try:
        with RecordWriter(artifacts.grids_file, GridRecord,
                          rows_per_group=ROWS_PER_GROUP) as w:
            total = check_schema(houses, HouseRow).metadata.num_rows
            rows = iter_records(houses, HouseRow)
            for outcome in checkpoint.map(fn, rows, _house_id, params.execution, "grid", total):
                if outcome.record is not None:
                    w.write(outcome.record)
                    pictures.add(outcome.record)
                outcomes.append(replace(outcome, record=None))  # the metrics, not the cells
        rejections = [o.rejection for o in outcomes if o.rejection is not None]
        write_records(out / REJECTED_FILE, Rejection, rejections)
        _write_pictures(pictures.records, houses, out / "pictures")
    except RecordFileError as exc:
        raise StageError(str(exc)) from None
    metrics = grid_metrics(outcomes, params.grid.cell_size_m, params.grid.min_room_cells)
    metrics = write_metrics(out / METRICS_FILE, metrics)
    checkpoint.finish()
    return metrics


def main(argv: list[str] | None = None) -> int:
    return run_stage(STAGE, run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
