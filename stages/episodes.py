"""Stage `episodes`: targets, starts, exact shortest paths, actions, replay and frames.

Reads artifacts/houses/houses.parquet and artifacts/grid/grids.parquet (a house the grid stage
rejected has no grid row: it is skipped, counted and listed in rejected.parquet as `no_grid`).
Writes artifacts/episodes/episodes.parquet (Episode), steps/part-*.parquet (Step, episode then
step order, one frame each), rejected.parquet (Rejection), pictures/ (<episode_id>.png for the
first `episodes.n_pictures` episodes) and metrics.json. See pipeline/episodes.py.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import partial
from pathlib import Path

from pipeline.checkpoint import Checkpoint
from pipeline.config import Params
from pipeline.episodes import (
    STAGE,
    EpisodeError,
    HouseEpisodes,
    MetricsAccumulator,
    build_stratum_weights,
    house_episodes_from_rows,
)
from pipeline.grid import ReachableGrid
from pipeline.headline import write_stage_headline
from pipeline.io import atomic_dir
from pipeline.parquet import (
    IMAGE_ROWS_PER_GROUP,
    RecordFileError,
    RecordWriter,
    ShardedRecordWriter,
    iter_records,
    read_one,
    write_records,
)
from pipeline.paths import Artifacts
from pipeline.pictures.episode import write_episode_picture
from pipeline.progress import write_metrics
from schemas.episode import Episode, Step
from schemas.grid import GridRecord
from schemas.house import HouseRow
from schemas.rejection import Rejection
from stages.common import StageError, run_stage

STEPS_PER_SHARD = 2000


def read_grids(path: Path) -> dict[str, GridRecord]:
    grids: dict[str, GridRecord] = {}
    for record in iter_records(path, GridRecord):
        if record.house_id in grids:
            raise StageError(f"{path}: two grids for house {record.house_id}")
        grids[record.house_id] = record
    return grids


def _pairs(houses: Path, grids: dict[str, GridRecord], skipped: list[Rejection]
           ) -> Iterator[tuple[HouseRow, GridRecord]]:
    """(house, grid) pairs in house order, streamed; houses without a grid go to `skipped`."""
    seen: set[str] = set()
    for row in iter_records(houses, HouseRow):
        seen.add(row.house_id)
        if row.house_id in grids:
            yield row, grids[row.house_id]
        else:
            skipped.append(Rejection(
                stage=STAGE, item_id=row.house_id, house_id=row.house_id, reason="no_grid",
                detail="the grid stage gave this house no grid (see grid/rejected.parquet)"))
    unknown = sorted(set(grids) - seen)
    if unknown:
        raise StageError(f"grids.parquet: grids for houses not in houses.parquet: {unknown[:5]}")


class _Pictures:
    """Keeps what the first n episodes' pictures need while the results stream past; their
    houses are read again when the pictures are drawn, so the stream keeps none."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.items: list[tuple[Episode, list[Step]]] = []

    def add(self, result: HouseEpisodes) -> None:
        for episode in result.episodes:
            if len(self.items) >= self.n:
                return
            steps = [s for s in result.steps if s.episode_id == episode.episode_id]
            self.items.append((episode, steps))

    def write(self, out_dir: Path, houses: Path, grids: dict[str, GridRecord]) -> None:
        with atomic_dir(out_dir) as tmp:  # a killed run leaves the old pictures, not a mix
            for episode, steps in self.items:
                house = read_one(houses, HouseRow, "house_id", episode.house_id, "house")
                write_episode_picture(house.house(),
                                      ReachableGrid.from_record(grids[episode.house_id]),
                                      episode, steps, tmp)


def _house_id(item: tuple[HouseRow, GridRecord]) -> str:
    return item[0].house_id


def run(params: Params, artifacts: Artifacts) -> dict:
    houses_path = artifacts.houses / "houses.parquet"
    try:
        grids = read_grids(artifacts.grid / "grids.parquet")
    except RecordFileError as exc:
        raise StageError(str(exc)) from None
    out = artifacts.stage_dir("episodes")
    assets = artifacts.run_assets(params.sim)
    # the build's target pool per kind and size, and the weights each house draws its
    # targets' strata with (pipeline/episodes.py TargetDraw)
    houses = (row.house() for row in iter_records(houses_path, HouseRow)
              if row.house_id in grids)
    pool, weights = build_stratum_weights(houses, params)
    fn = partial(house_episodes_from_rows, params=params, assets=assets,
                 stratum_weights=weights)
    checkpoint = Checkpoint.for_stage(STAGE, params, artifacts)
    accumulator = MetricsAccumulator()
    skipped: list[Rejection] = []
    rejections: list[Rejection] = []
    pictures = _Pictures(params.episodes.n_pictures)
    try:
        with RecordWriter(out / "episodes.parquet", Episode, rows_per_group=1000) as episodes, \
                ShardedRecordWriter(out / "steps", Step, rows_per_shard=STEPS_PER_SHARD,
                                    rows_per_group=IMAGE_ROWS_PER_GROUP) as steps:
            total = len(grids)
            for result in checkpoint.map(fn, _pairs(houses_path, grids, skipped), _house_id,
                                         params.execution, "episodes: houses", total,
                                         files=[assets.library, assets.textures]):
                episodes.write_all(result.episodes)
                steps.write_all(result.steps)
                rejections += result.rejections
                accumulator.add(result)
                pictures.add(result)
        accumulator.houses_skipped = len(skipped)
        accumulator.add_rejections(skipped)
        write_records(out / "rejected.parquet", Rejection, skipped + rejections)
        pictures.write(out / "pictures", houses_path, grids)
    except (RecordFileError, EpisodeError) as exc:
        raise StageError(str(exc)) from None
    metrics = accumulator.metrics()
    names = {s: f"{s[0]}/{'small' if s[1] else 'large'}" for s in pool}
    metrics["target_pool"]["strata"] = {names[s]: n for s, n in sorted(pool.items())}
    metrics["target_pool"]["strata_draw_weights"] = {
        names[s]: round(v, 4) for s, v in sorted(weights.items())}
    metrics = write_metrics(out / "metrics.json", metrics)
    write_stage_headline("episodes", out, metrics)
    checkpoint.finish()
    return metrics


def main(argv: list[str] | None = None) -> int:
    return run_stage("episodes", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
