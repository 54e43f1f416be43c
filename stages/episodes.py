"""Stage `episodes`: targets, starts, exact shortest paths, actions, replay and frames.

Reads artifacts/houses/houses.parquet and artifacts/grid/grids.parquet (a house the grid stage
rejected has no grid row: it is skipped, counted and listed in rejected.parquet as `no_grid`).
Writes artifacts/episodes/episodes.parquet (Episode), steps/<split>-<i>-of-<n>.parquet (Step,
one frame each, episode then step order within each split: the files publish publishes as its
steps config, pipeline/hf_shards.py), rejected.parquet (Rejection), pictures/
(<episode_id>.png for the first `episodes.n_pictures` episodes) and metrics.json. See
pipeline/episodes/.
"""

from __future__ import annotations

from functools import partial
from itertools import islice
from pathlib import Path

from pipeline.checkpoint import Checkpoint
from pipeline.config import Params
from pipeline.episodes.base import STAGE, EpisodeError
from pipeline.episodes.house import build_strata_plan, house_episodes_from_rows
from pipeline.episodes.metrics import MetricsAccumulator
from pipeline.episodes.strata_plan import wave_bounds
from pipeline.episodes_run import PictureChoice, grids_by_house, house_grid_pairs, with_strata
from pipeline.execution import reusing_workers
from pipeline.grid import ReachableGrid
from pipeline.headline import write_stage_headline
from pipeline.hf_shards import StepShardsWriter
from pipeline.io import atomic_dir
from pipeline.parquet import (
    RecordFileError,
    RecordWriter,
    iter_records,
    read_one,
    write_records,
)
from pipeline.paths import METRICS_FILE, REJECTED_FILE, Artifacts
from pipeline.pictures.episode import write_episode_picture
from pipeline.progress import write_metrics
from schemas.episode import Episode, Step
from schemas.grid import GridRecord
from schemas.house import HouseRow
from schemas.rejection import Rejection
from stages.common import StageError, run_stage


def read_grids(path: Path) -> dict[str, GridRecord]:
    return grids_by_house(iter_records(path, GridRecord), path)


def _write_pictures(chosen: PictureChoice, out_dir: Path, houses: Path,
                    grids: dict[str, GridRecord]) -> None:
    with atomic_dir(out_dir) as tmp:  # a killed run leaves the old pictures, not a mix
        for episode, steps in chosen.items:
            house = read_one(houses, HouseRow, "house_id", episode.house_id, "house")
            write_episode_picture(house.house(),
                                  ReachableGrid.from_record(grids[episode.house_id]),
                                  episode, steps, tmp)


def _house_id(item: tuple[HouseRow, GridRecord]) -> str:
    return item[0].house_id


def run(params: Params, artifacts: Artifacts) -> dict:
    houses_path = artifacts.houses_file
    try:
        grids = read_grids(artifacts.grids_file)
    except RecordFileError as exc:
        raise StageError(str(exc)) from None
    out = artifacts.stage_dir("episodes")
    assets = artifacts.run_assets(params.sim)
    # the build's target pool per kind and size, whose shares the houses' target draws keep,
    # wave by wave (pipeline/episodes/strata_plan.py)
    houses = (row.house() for row in iter_records(houses_path, HouseRow)
              if row.house_id in grids)
    plan = build_strata_plan(houses, params)
    checkpoint = Checkpoint.for_stage(STAGE, params, artifacts)
    accumulator = MetricsAccumulator()
    skipped: list[Rejection] = []
    rejections: list[Rejection] = []
    pictures = PictureChoice(params.episodes.n_pictures)
    try:
        with RecordWriter(artifacts.episodes_file, Episode, rows_per_group=1000) as episodes, \
                StepShardsWriter(out / "steps", Step, params.episodes.steps_rows_per_group,
                                 params.episodes.steps_shard_size_mb) as steps:
            total = len(grids)
            pairs = house_grid_pairs(iter_records(houses_path, HouseRow), grids, skipped)
            waves = wave_bounds(total, params.episodes.strata_waves)
            with reusing_workers():  # one pool for every wave: its workers stay warm
                for k, (start, end) in enumerate(waves):
                    fn = partial(house_episodes_from_rows, params=params, assets=assets,
                                 stratum_weights=plan.weights(start))
                    label = "episodes: houses" + (f" (wave {k + 1}/{len(waves)})"
                                                  if len(waves) > 1 else "")
                    for result in checkpoint.map(fn, islice(pairs, end - start), _house_id,
                                                 params.execution, label, end - start,
                                                 files=[assets.library, assets.textures]):
                        episodes.write_all(result.episodes)
                        steps.write_all(result.steps)
                        rejections += result.rejections
                        accumulator.add(result)
                        pictures.add(result)
                        plan.add(result)
            if next(pairs, None) is not None:  # runs the pairs' own checks to their end
                raise StageError("episodes: more houses with grids than counted")
        accumulator.houses_skipped = len(skipped)
        accumulator.add_rejections(skipped)
        write_records(out / REJECTED_FILE, Rejection, skipped + rejections)
        _write_pictures(pictures, out / "pictures", houses_path, grids)
    except (RecordFileError, EpisodeError) as exc:
        raise StageError(str(exc)) from None
    metrics = accumulator.metrics()
    metrics = write_metrics(out / METRICS_FILE, with_strata(metrics, plan.pool, plan.weights_used))
    write_stage_headline("episodes", out, metrics)
    checkpoint.finish()
    return metrics


def main(argv: list[str] | None = None) -> int:
    return run_stage("episodes", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
