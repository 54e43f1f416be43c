"""Progress bars and stage metrics."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import TypeVar

from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TaskProgressColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from pipeline.io import write_json

T = TypeVar("T")


class _Rate(TextColumn):
    def __init__(self) -> None:
        super().__init__("")

    def render(self, task):  # type: ignore[override]
        speed = task.finished_speed or task.speed
        return "" if speed is None else f"{speed:,.1f}/s"


def track(items: Iterable[T], description: str, total: int | None = None) -> Iterator[T]:
    """Yield items while showing a bar with counts, rate and time left (stderr). An item counts
    once it is handed out, so a consumer that takes exactly its n items and closes the
    generator (Checkpoint.map does) leaves the bar at n/n, not n-1."""
    if total is None and hasattr(items, "__len__"):
        total = len(items)  # type: ignore[arg-type]
    disable = os.environ.get("DIVSCENE_NO_PROGRESS") == "1"
    progress = Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TaskProgressColumn(),
        _Rate(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        disable=disable,
        transient=False,
        refresh_per_second=4 if sys.stderr.isatty() else 0.2,
    )
    with progress:
        task = progress.add_task(description, total=total)
        for item in items:
            progress.advance(task)
            yield item


def numeric_metrics(data: dict) -> dict:
    """The numbers of a metrics dict, nested as they are: what `dvc metrics diff` and
    `dvc exp show` compare. Strings (they repeat params or paths) and the paper's reference
    values (keys `paper` or `paper_*`: constants, kept with the code that cites them) go."""
    out: dict = {}
    for key, value in data.items():
        if key == "paper" or str(key).startswith("paper_"):
            continue
        if isinstance(value, dict):
            value = numeric_metrics(value)
            if value:
                out[key] = value
        elif isinstance(value, bool):
            out[key] = int(value)
        elif isinstance(value, int | float) or hasattr(value, "item"):
            out[key] = value
    return out


def write_metrics(path: Path | str, data: dict) -> dict:
    """Write the numbers of `data` (numeric_metrics) as JSON, atomically; returns them."""
    numbers = numeric_metrics(data)
    write_json(path, numbers)
    return numbers
