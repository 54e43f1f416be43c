"""The closed vocabularies every record and table shares: the agent's actions and the splits,
each in its one order (the order tables and plots list them in)."""

from __future__ import annotations

from typing import Literal

MOVE_AHEAD = "MoveAhead"
ROTATE_LEFT = "RotateLeft"
ROTATE_RIGHT = "RotateRight"
DONE = "Done"
# The order of the paper's action tables.
ACTIONS: tuple[str, ...] = (MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT, DONE)
ROTATIONS = frozenset({ROTATE_LEFT, ROTATE_RIGHT})
# A MoveAhead's grid step (di, dj) at each heading (degrees clockwise from north, +z): the one
# convention the simulator's agent and the episode planner share.
HEADING_STEP: dict[int, tuple[int, int]] = {0: (0, 1), 90: (1, 0), 180: (0, -1), 270: (-1, 0)}
Action = Literal["MoveAhead", "RotateLeft", "RotateRight", "Done"]
# A step's action; "" only for the state an agent is still deciding on (eval), never written.
StepAction = Literal["MoveAhead", "RotateLeft", "RotateRight", "Done", ""]

# The one spelling of the splits, wherever a user types or reads one: the records' `split`
# column, the CLI's --split, file names (publish's shards, the LLaVA files) and the card. It is
# Hugging Face's (`datasets` and the Hub call the split "validation"); no alias is taken
# silently: `check_split` refuses any other name with one line that names the three.
TRAIN, VALIDATION, TEST = "train", "validation", "test"
SPLITS: tuple[str, ...] = (TRAIN, VALIDATION, TEST)
EVAL_SPLITS: tuple[str, ...] = (VALIDATION, TEST)
Split = Literal["train", "validation", "test"]


class SplitNameError(ValueError):
    """A split name that is not one of SPLITS."""


def check_split(name: str) -> str:
    """`name` if it is a split; else SplitNameError naming the splits (and the one meant, for
    the short spellings people type)."""
    if name in SPLITS:
        return name
    hint = f" (did you mean {VALIDATION!r}?)" if name.lower() in {"valid", "val", "dev"} else ""
    raise SplitNameError(f"unknown split {name!r}{hint}; the splits are {', '.join(SPLITS)}")


def action_table(counts: dict[str, int], paper_share_pct: dict[str, float] | None = None
                 ) -> dict[str, dict[str, float | None]]:
    """Count and share (%) of each action, in ACTIONS order then any others by name; with the
    paper's share beside each when given."""
    total = sum(counts.values()) or 1
    names = list(ACTIONS) + sorted(set(counts) - set(ACTIONS))
    table: dict[str, dict[str, float | None]] = {}
    for name in names:
        row: dict[str, float | None] = {"count": counts.get(name, 0),
                                        "share_pct": round(100 * counts.get(name, 0) / total, 2)}
        if paper_share_pct is not None:
            row["paper_share_pct"] = paper_share_pct.get(name)
        table[name] = row
    return table
