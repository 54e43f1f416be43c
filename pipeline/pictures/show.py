"""`divscene show`: the records a picture needs, read from one artifacts root, and the picture
written (the stages draw theirs from the records they hold)."""

from __future__ import annotations

from pathlib import Path

import pyarrow.parquet as pq

from pipeline.grid import ReachableGrid
from pipeline.hf_shards import shard_paths
from pipeline.parquet import (
    RecordFileError,
    check_schema,
    find_one,
    iter_records,
    read_one,
)
from pipeline.paths import REJECTED_FILE, Artifacts
from pipeline.pictures.episode import write_episode_picture
from pipeline.pictures.evaluation import write_eval_picture
from pipeline.pictures.grid import write_grid_picture
from pipeline.pictures.house_files import write_pictures
from schemas.episode import Episode, Step
from schemas.eval import EvalEpisode
from schemas.grid import GridRecord
from schemas.house import House, HouseRow
from schemas.rejection import Rejection


def load_house(house_id: str, artifacts: Artifacts) -> House:
    path = artifacts.houses_file
    return read_one(path, HouseRow, "house_id", house_id, "house").house()


def load_grid(house_id: str, artifacts: Artifacts) -> GridRecord:
    """The house's grid; a house the grid stage rejected is named with its reasons."""
    path = artifacts.grids_file
    record = find_one(path, GridRecord, "house_id", house_id)
    if record is not None:
        return record
    rejected = artifacts.grid / REJECTED_FILE
    reasons = []
    if rejected.exists():
        reasons = [r.reason for r in iter_records(rejected, Rejection) if r.house_id == house_id]
    why = f" (rejected: {', '.join(reasons)})" if reasons else ""
    raise RecordFileError(f"{path}: no grid for house {house_id!r}{why}")


def load_episode(episode_id: str, artifacts: Artifacts) -> tuple[Episode, list[Step]]:
    """One episode and its steps (the steps are read shard by shard, filtered on episode_id)."""
    episode = read_one(artifacts.episodes_file, Episode, "episode_id",
                       episode_id, "episode")
    steps = []
    for shard in shard_paths(artifacts.episodes / "steps"):
        check_schema(shard, Step)
        table = pq.read_table(shard, filters=[("episode_id", "=", episode_id)])
        steps += [Step.model_validate(r) for r in table.to_pylist()]
    steps.sort(key=lambda s: s.step)
    if len(steps) != episode.n_actions:
        raise RecordFileError(f"{artifacts.episodes / 'steps'}: episode {episode_id!r} has "
                              f"{len(steps)} steps, expected {episode.n_actions}")
    return episode, steps


def load_result(agent: str, episode_id: str, artifacts: Artifacts) -> EvalEpisode:
    path = artifacts.eval_episodes_file(agent)
    if not path.exists():
        raise RecordFileError(f"{path}: missing (run `divscene eval --agent {agent}` first)")
    return read_one(path, EvalEpisode, "episode_id", episode_id, "episode")


def show_house(house_id: str, artifacts: Artifacts, out_dir: Path | str,
               assets_dir: str | None = None) -> list[Path]:
    """<house_id>.png and .glb. Objects drawn with library models read them from `assets_dir`
    (default: the artifacts' assets/)."""
    if assets_dir is None:
        assets_dir = str(artifacts.assets)
    return write_pictures(load_house(house_id, artifacts), Path(out_dir), assets_dir)


def show_grid(house_id: str, artifacts: Artifacts, out_dir: Path | str) -> list[Path]:
    """<house_id>_grid.png, the reachable cells over the plan."""
    grid = ReachableGrid.from_record(load_grid(house_id, artifacts))
    return [write_grid_picture(load_house(house_id, artifacts), grid, Path(out_dir))]


def show_episode(episode_id: str, artifacts: Artifacts, out_dir: Path | str) -> list[Path]:
    """<episode_id>.png, the path on the grid beside its frames."""
    episode, steps = load_episode(episode_id, artifacts)
    house = load_house(episode.house_id, artifacts)
    grid = ReachableGrid.from_record(load_grid(episode.house_id, artifacts))
    return [write_episode_picture(house, grid, episode, steps, Path(out_dir))]


def show_eval(agent: str, episode_id: str, artifacts: Artifacts, out_dir: Path | str
              ) -> list[Path]:
    """<episode_id>_<agent>.png: the agent's path beside the shortest path."""
    result = load_result(agent, episode_id, artifacts)
    episode = read_one(artifacts.episodes_file, Episode, "episode_id",
                       episode_id, "episode")
    house = load_house(episode.house_id, artifacts)
    grid = ReachableGrid.from_record(load_grid(episode.house_id, artifacts))
    return [write_eval_picture(house, grid, episode, result, Path(out_dir))]
