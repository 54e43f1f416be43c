"""The grid stage's aggregation, apart from its reads and writes (stages/grid.py): which
outcomes' grids get pictures, and the metrics of all outcomes."""

from __future__ import annotations

import statistics

from pipeline.grid_task import Outcome
from schemas.grid import GridRecord


def summary(values: list[float]) -> dict:
    """mean, min, median and max, rounded to 4 places (zeros for no values)."""
    if not values:
        return {"mean": 0.0, "min": 0.0, "median": 0.0, "max": 0.0}
    return {
        "mean": round(statistics.fmean(values), 4),
        "min": round(min(values), 4),
        "median": round(statistics.median(values), 4),
        "max": round(max(values), 4),
    }


def grid_metrics(outcomes: list[Outcome], cell: float, min_room_cells: int) -> dict:
    """The stage's metrics, from outcomes whose records were already written (and dropped)."""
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
        "cells_per_house": summary([s.n_reachable for s in gridded]),
        "reachable_area_m2_per_house": summary([s.reachable_area_m2(cell) for s in gridded]),
        "cells_total": sum(s.n_reachable for s in gridded),
        "islands_dropped": sum(s.n_islands_dropped for s in measured),
        "island_cells_dropped": sum(s.n_island_cells_dropped for s in measured),
        "houses_with_islands": sum(1 for s in measured if s.n_islands_dropped),
        "min_room_cells": min_room_cells,
        "houses_with_a_small_room": len(small),
        "houses_with_a_small_room_ids": small,
    }


class PictureChoice:
    """The first `n` grids written: the ones the stage draws."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.records: list[GridRecord] = []

    def add(self, record: GridRecord) -> None:
        if len(self.records) < self.n:
            self.records.append(record)
