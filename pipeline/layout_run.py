"""The layout stage's aggregation, apart from its reads and writes (stages/layout.py): the
descriptions' ids checked, the houses given their splits while their statistics accumulate, and
the stage's metrics."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from pathlib import Path

from pipeline.config import LayoutParams
from pipeline.layout.matching import Matcher
from pipeline.layout.planner.metrics import PlannerShares
from pipeline.layout.splits import split_requests
from pipeline.layout.stats import LayoutStats, library_metrics
from schemas.base import InputError
from schemas.description import Description
from schemas.house import HouseRow


def check_unique_ids(descriptions: list[Description], path: Path) -> None:
    """A description_id twice (two houses from one id: their seeds, ids and splits would
    collide) is an InputError naming both rows of `path`."""
    first: dict[str, int] = {}
    for row, description in enumerate(descriptions):
        seen = first.setdefault(description.description_id, row)
        if seen != row:
            raise InputError(f"{path}: row {row}: description_id "
                             f"{description.description_id!r} repeats row {seen}'s")


def with_splits(rows: Iterable[HouseRow], splits: dict[str, str], stats: LayoutStats,
                shares: PlannerShares) -> Iterator[HouseRow]:
    """The houses with their splits filled in, accumulating statistics on the way."""
    for row in rows:
        house = row.house().model_copy(update={"split": splits[row.house_id]})
        stats.add_house(house)
        shares.add_house(house)
        yield HouseRow.from_house(house)


def layout_metrics(stats: LayoutStats, library: Matcher | None, shares: PlannerShares,
                   params: LayoutParams, counts: dict[str, int]) -> dict:
    """The stage's metrics; `counts`: descriptions, houses_wanted, houses (built),
    spare_descriptions_used and spare_descriptions_left."""
    metrics = stats.metrics()
    metrics["library"] = library_metrics(library, stats.object_types_placed)
    if params.planner == "llm":
        metrics["planner"] = shares.metrics()
    metrics["descriptions"] = counts["descriptions"]
    metrics["houses_wanted"] = counts["houses_wanted"]
    metrics["split_requests"] = split_requests(counts["houses"], params.split)
    metrics["spare_descriptions_used"] = counts["spare_descriptions_used"]
    metrics["spare_descriptions_left"] = counts["spare_descriptions_left"]
    return metrics
