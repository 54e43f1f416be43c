"""The episodes stage's aggregation, apart from its reads and writes (stages/episodes.py): the
grids by house, the (house, grid) pairs the houses get episodes from, and which episodes get
pictures. pipeline/episodes/house.py makes one house's episodes."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from pathlib import Path

from pipeline.episodes.base import STAGE, HouseEpisodes
from schemas.base import InputError
from schemas.episode import Episode, Step
from schemas.grid import GridRecord
from schemas.house import HouseRow
from schemas.rejection import Rejection


def grids_by_house(records: Iterable[GridRecord], path: Path) -> dict[str, GridRecord]:
    """house_id -> its grid; a house twice is an InputError naming `path`."""
    grids: dict[str, GridRecord] = {}
    for record in records:
        if record.house_id in grids:
            raise InputError(f"{path}: two grids for house {record.house_id}")
        grids[record.house_id] = record
    return grids


def house_grid_pairs(houses: Iterable[HouseRow], grids: dict[str, GridRecord],
                     skipped: list[Rejection]) -> Iterator[tuple[HouseRow, GridRecord]]:
    """(house, grid) pairs in house order, streamed; houses without a grid go to `skipped`;
    a grid of no house is an InputError."""
    seen: set[str] = set()
    for row in houses:
        seen.add(row.house_id)
        if row.house_id in grids:
            yield row, grids[row.house_id]
        else:
            skipped.append(Rejection(
                stage=STAGE, item_id=row.house_id, house_id=row.house_id, reason="no_grid",
                detail="the grid stage gave this house no grid (see grid/rejected.parquet)"))
    unknown = sorted(set(grids) - seen)
    if unknown:
        raise InputError(f"grids.parquet: grids for houses not in houses.parquet: {unknown[:5]}")


class PictureChoice:
    """Keeps what the first n episodes' pictures need while the results stream past (their
    houses are read again when the pictures are drawn, so the stream keeps none)."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.items: list[tuple[Episode, list[Step]]] = []

    def add(self, result: HouseEpisodes) -> None:
        for episode in result.episodes:
            if len(self.items) >= self.n:
                return
            steps = [s for s in result.steps if s.episode_id == episode.episode_id]
            self.items.append((episode, steps))


def with_strata(metrics: dict, pool: dict, waves: list[dict]) -> dict:
    """The metrics with the build's target pool per stratum (kind, under 0.3 m) and the draw
    weights each wave's houses drew their targets' strata with (pipeline/episodes/targets.py
    TargetDraw, pipeline/episodes/strata_plan.py)."""
    names = {s: f"{s[0]}/{'small' if s[1] else 'large'}" for s in pool}
    metrics["target_pool"]["strata"] = {names[s]: n for s, n in sorted(pool.items())}
    metrics["target_pool"]["strata_draw_weights"] = {  # a mapping: metrics keep no lists
        f"wave{k + 1}": {names[s]: round(v, 4) for s, v in sorted(weights.items())}
        for k, weights in enumerate(waves)}
    return metrics
