"""The session's tiny pipeline end to end: what each stage writes is what the next one reads."""

from __future__ import annotations

import pytest

from pipeline.hf_shards import iter_sharded_records
from pipeline.parquet import read_records
from schemas.episode import Episode, Step
from schemas.grid import GridRecord
from schemas.house import HouseRow
from schemas.sample import Sample
from schemas.vocab import SPLITS

pytestmark = pytest.mark.slow


def test_every_stage_feeds_the_next(tiny_run):
    a = tiny_run.artifacts
    houses = read_records(a.houses / "houses.parquet", HouseRow)
    grids = read_records(a.grid / "grids.parquet", GridRecord)
    episodes = read_records(a.episodes / "episodes.parquet", Episode)
    steps = list(iter_sharded_records(a.episodes / "steps", Step))
    samples = read_records(a.instruct / "samples.parquet", Sample)
    assert {h.split for h in houses} == set(SPLITS)
    assert {g.house_id for g in grids} <= {h.house_id for h in houses}
    assert {e.house_id for e in episodes} <= {g.house_id for g in grids}
    assert sum(e.n_actions for e in episodes) == len(steps) == len(samples)
    kept = read_records(a.postprocess / "samples.parquet", Sample)
    assert 0 < len(kept) <= len(samples)
    assert tiny_run.metrics["postprocess"]  # every stage returned its metrics
