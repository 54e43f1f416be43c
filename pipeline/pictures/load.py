"""The records a `divscene show` picture needs, read from one artifacts root."""

from __future__ import annotations

import pyarrow.parquet as pq

from pipeline.parquet import (
    RecordFileError,
    check_schema,
    find_one,
    iter_records,
    read_one,
    shard_paths,
)
from pipeline.paths import Artifacts
from schemas.episode import Episode, Step
from schemas.eval import EvalEpisode
from schemas.grid import GridRecord
from schemas.house import House, HouseRow
from schemas.rejection import Rejection


def load_house(house_id: str, artifacts: Artifacts) -> House:
    path = artifacts.houses / "houses.parquet"
    return read_one(path, HouseRow, "house_id", house_id, "house").house()


def load_grid(house_id: str, artifacts: Artifacts) -> GridRecord:
    """The house's grid; a house the grid stage rejected is named with its reasons."""
    path = artifacts.grid / "grids.parquet"
    record = find_one(path, GridRecord, "house_id", house_id)
    if record is not None:
        return record
    rejected = artifacts.grid / "rejected.parquet"
    reasons = []
    if rejected.exists():
        reasons = [r.reason for r in iter_records(rejected, Rejection) if r.house_id == house_id]
    why = f" (rejected: {', '.join(reasons)})" if reasons else ""
    raise RecordFileError(f"{path}: no grid for house {house_id!r}{why}")


def load_episode(episode_id: str, artifacts: Artifacts) -> tuple[Episode, list[Step]]:
    """One episode and its steps (the steps are read shard by shard, filtered on episode_id)."""
    episode = read_one(artifacts.episodes / "episodes.parquet", Episode, "episode_id",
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
    path = artifacts.eval / agent / "episodes.parquet"
    if not path.exists():
        raise RecordFileError(f"{path}: missing (run `divscene eval --agent {agent}` first)")
    return read_one(path, EvalEpisode, "episode_id", episode_id, "episode")
