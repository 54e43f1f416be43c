"""Train / validation / test splits, as the paper drew them: one house of each of
`test_scene_types` scene types is test, `valid_houses` houses of distinct scene types are
validation, the rest train (the names: schemas/vocab.py).
Decided from the built houses only (a rejected house is never in a split), seeded, and
independent of the order the houses are given in."""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from pipeline.config import SplitParams
from pipeline.seeding import item_rng
from schemas.vocab import TEST, TRAIN, VALIDATION

# Each evaluation split takes at most this share of the houses, so a small run keeps a training
# set (at full scale, 81 + 27 of 4,614 houses, the cap does not bite).
MAX_EVAL_SHARE = 0.25


def eval_cap(n_houses: int) -> int:
    """The most houses one evaluation split may take out of n_houses."""
    return int(n_houses * MAX_EVAL_SHARE)


def split_requests(n_houses: int, params: SplitParams) -> dict[str, int]:
    """What the params asked of each evaluation split and what the cap allowed, for the metrics
    (a small run gets fewer test and valid houses than asked: said, not silent)."""
    cap = eval_cap(n_houses)
    return {"test_scene_types_asked": params.test_scene_types,
            "valid_houses_asked": params.valid_houses, "eval_cap": cap,
            "capped": int(params.test_scene_types > cap or params.valid_houses > cap)}


def assign_splits(
    houses: list[tuple[str, str]], params: SplitParams, run_seed: int
) -> dict[str, str]:
    """house id -> TRAIN | VALIDATION | TEST, for (house_id, scene_type) pairs."""
    by_type: dict[str, list[str]] = defaultdict(list)
    for house_id, scene_type in sorted(houses):
        by_type[scene_type].append(house_id)
    if len({house_id for house_id, _ in houses}) != len(houses):
        raise ValueError("assign_splits: duplicate house ids")
    cap = eval_cap(len(houses))
    rng = item_rng(run_seed, "layout", "splits")
    split = {house_id: TRAIN for house_id, _ in houses}
    test = _one_per_type(by_type, min(params.test_scene_types, cap), rng)
    for house_id in test:
        split[house_id] = TEST
    left = {t: [h for h in ids if split[h] == TRAIN] for t, ids in by_type.items()}
    left = {t: ids for t, ids in left.items() if ids}
    for house_id in _one_per_type(left, min(params.valid_houses, cap), rng):
        split[house_id] = VALIDATION
    return split


def _one_per_type(
    by_type: dict[str, list[str]], n_types: int, rng: np.random.Generator
) -> list[str]:
    """One random house from each of n_types random scene types."""
    types = sorted(by_type)
    n = min(n_types, len(types))
    chosen = [types[i] for i in sorted(rng.choice(len(types), size=n, replace=False))]
    return [by_type[t][int(rng.integers(len(by_type[t])))] for t in chosen]
