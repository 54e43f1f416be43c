"""The DivScene paper's reference numbers, from prompts/paper.yaml (their one copy)."""

from __future__ import annotations

from functools import cache
from typing import Any

import yaml

from pipeline.paths import PROMPTS_DIR

PAPER_FILE = PROMPTS_DIR / "paper.yaml"


@cache
def _paper() -> dict[str, Any]:
    return yaml.safe_load(PAPER_FILE.read_text())


def dataset_comparison() -> dict[str, dict[str, float]]:
    """tab:dataset_comparison: dataset -> its per-house averages."""
    return _paper()["dataset_comparison"]


def action_share_pct(when: str) -> dict[str, float]:
    """The action table's shares (%), `when` "before" or "after" post-processing."""
    return _paper()["action_share_pct"][when]


def random_agent() -> dict[str, dict[str, float]]:
    """Table 2's Random row by split: sr, spl, sel (%)."""
    return _paper()["random_agent"]


def card_numbers() -> dict[str, Any]:
    """What the dataset card prints beside the run: houses, episodes and actions."""
    paper = _paper()
    return {
        "houses": {**paper["dataset_comparison"]["DivScene"],
                   "houses_per_split": paper["houses_per_split"]},
        "episodes": paper["episodes"],
        "actions": paper["action_share_pct"],
    }
