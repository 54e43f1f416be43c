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
Action = Literal["MoveAhead", "RotateLeft", "RotateRight", "Done"]
# A step's action; "" only for the state an agent is still deciding on (eval), never written.
StepAction = Literal["MoveAhead", "RotateLeft", "RotateRight", "Done", ""]

TRAIN, VALID, TEST = "train", "valid", "test"
SPLITS: tuple[str, ...] = (TRAIN, VALID, TEST)
EVAL_SPLITS: tuple[str, ...] = (VALID, TEST)
Split = Literal["train", "valid", "test"]
# Hugging Face names the validation split "validation"; the records keep "valid".
HF_SPLIT_NAMES = {TRAIN: "train", VALID: "validation", TEST: "test"}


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
