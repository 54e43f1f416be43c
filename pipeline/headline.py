"""Headline metrics: the few numbers DVC shows and compares.

Every stage keeps writing its whole `metrics.json` (a DVC output: every count, distribution
and reason); the files declared as DVC `metrics` are the `headline.json` written beside four
of them, seven flat numbers in all, so that `dvc exp show` puts every one of them, with
`Experiment` and `Created`, within a 120-column screen (DVC pipes the table into `less -S`,
metrics left of the params and deps) and `dvc metrics diff` is seven short lines. The names
hold no `.` or `/`, so `dvc exp show --drop '.*[./]'` keeps exactly them (and `seed`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pipeline.io import write_json

HEADLINE_NAME = "headline.json"


@dataclass(frozen=True)
class Headline:
    name: str  # the column DVC shows
    path: tuple[str, ...]  # where in the stage's metrics
    scale: float = 1.0  # a share becomes a percentage
    digits: int | None = None  # rounding after scaling
    meaning: str = ""


HEADLINES: dict[str, tuple[Headline, ...]] = {
    "layout": (
        Headline("houses", ("overall", "houses"), meaning="houses built"),
        Headline("lib_pct", ("library", "placed_with_model_share"), 100, 2,
                 "placed objects drawn with a library model (%)"),
    ),
    "episodes": (
        Headline("episodes", ("episodes",), meaning="shortest-path episodes"),
        Headline("targets", ("distinct_target_types",), meaning="distinct target types"),
    ),
    "postprocess": (
        Headline("sft", ("samples_after",), meaning="instruction samples after post-processing"),
        Headline("move_pct", ("actions_after_per_split", "train", "MoveAhead", "share_pct"),
                 meaning="MoveAhead share of the train samples after post-processing (%); "
                         "the paper's is 49.32"),
    ),
}
# eval: one `sr_<agent>` per agent but the oracle (whose 100 is a check, kept in its metrics),
# the test split's success rate, the paper's Random row being 6.79.
EVAL_SPLIT = "test"


def _get(metrics: Mapping[str, Any], path: tuple[str, ...], stage: str) -> float:
    value: Any = metrics
    for key in path:
        if not isinstance(value, Mapping) or key not in value:
            raise KeyError(f"{stage} metrics: no {'.'.join(path)} for the headline")
        value = value[key]
    return value


def headline(stage: str, metrics: Mapping[str, Any]) -> dict[str, float]:
    """The stage's headline numbers from its metrics (HEADLINES)."""
    out: dict[str, float] = {}
    for h in HEADLINES[stage]:
        value = _get(metrics, h.path, stage)
        if h.scale != 1.0:
            value = value * h.scale
        out[h.name] = round(value, h.digits) if h.digits is not None else value
    return out


def eval_headline(per_agent: Mapping[str, Mapping[str, Any]]) -> dict[str, float]:
    """`sr_<agent>` on the test split, for every agent run but the oracle."""
    return {f"sr_{agent}": m["splits"][EVAL_SPLIT]["sr"] for agent, m in sorted(per_agent.items())
            if agent != "oracle" and EVAL_SPLIT in m.get("splits", {})}


def write_headline(directory: Path, numbers: Mapping[str, float]) -> Path:
    """directory/headline.json, atomically."""
    for name in numbers:
        if "." in name or "/" in name:
            raise ValueError(f"headline {name!r}: a DVC column name must hold no '.' or '/'")
    path = Path(directory) / HEADLINE_NAME
    write_json(path, dict(numbers))
    return path


def write_stage_headline(stage: str, directory: Path, metrics: Mapping[str, Any]) -> Path:
    return write_headline(directory, headline(stage, metrics))
