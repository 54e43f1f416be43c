"""SR, SPL and SEL as the DivScene paper defines them (Evaluation Metrics).

SR = mean(S), SPL = mean(S * l / max(l, p)) with l the shortest path's length and p the agent's
own path length (DivScene's released code took p from the ground truth, a bug we do not repeat),
SEL = the same with action counts. Both counts leave out the final Done; the agent's count
includes blocked MoveAheads and no-ops for unparsable answers, since each spent a step. When
both l and p are 0 (start already at the goal) the ratio is 1.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Iterable, Sequence

from pipeline.paper import random_agent
from schemas.eval import EvalEpisode

LENGTH_DECIMALS = 6  # path lengths are sums of 0.25 m steps: round away float noise


def weighted_ratio(success: bool, shortest: float, taken: float) -> float:
    """S * shortest / max(shortest, taken): 1 for an optimal success, 0 for a failure."""
    if shortest < 0 or taken < 0:
        raise ValueError(f"lengths must be >= 0, got shortest={shortest}, taken={taken}")
    if not success:
        return 0.0
    shortest = round(shortest, LENGTH_DECIMALS)
    taken = round(taken, LENGTH_DECIMALS)
    longer = max(shortest, taken)
    return 1.0 if longer == 0 else shortest / longer


def spl(success: bool, shortest_m: float, agent_m: float) -> float:
    return weighted_ratio(success, shortest_m, agent_m)


def sel(success: bool, gt_actions: int, agent_actions: int) -> float:
    return weighted_ratio(success, float(gt_actions), float(agent_actions))


def _pct(values: Sequence[float]) -> float:
    return round(100.0 * sum(values) / len(values), 2) if values else 0.0


def scores(rows: Sequence[EvalEpisode]) -> dict:
    """SR, SPL, SEL in percent over these rows, with counts that explain them."""
    return {
        "episodes": len(rows),
        "sr": _pct([float(r.success) for r in rows]),
        "spl": _pct([r.spl for r in rows]),
        "sel": _pct([r.sel for r in rows]),
        "mean_actions": round(sum(r.agent_actions for r in rows) / len(rows), 2) if rows else 0.0,
        "n_unparsable": sum(r.n_unparsable for r in rows),
        "n_failed_moves": sum(r.n_failed_moves for r in rows),
        # episodes whose target is already in view at the start: Done there would succeed
        "start_visible": sum(r.start_visible for r in rows),
        "end_reasons": dict(sorted(Counter(r.end_reason for r in rows).items())),
    }


def _grouped(rows: Iterable[EvalEpisode], key: str) -> dict[str, list[EvalEpisode]]:
    groups: dict[str, list[EvalEpisode]] = defaultdict(list)
    for row in rows:
        groups[getattr(row, key)].append(row)
    return dict(sorted(groups.items()))


def summarise(agent: str, rows: Sequence[EvalEpisode], max_steps: int) -> dict:
    """The metrics.json of one agent: overall, per split and per scene-type category."""
    splits = {}
    for split, in_split in _grouped(rows, "split").items():
        entry = scores(in_split)
        entry["by_category"] = {c: scores(g) for c, g in _grouped(in_split, "category").items()}
        splits[split] = entry
    out = {"agent": agent, "max_steps": max_steps, "all": scores(rows), "splits": splits}
    if agent == "random":
        out["paper_random"] = random_agent()
    return out
