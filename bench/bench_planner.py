"""The exact planner against a plain BFS over the same (cell, heading) graph, side by side.

Both answer the same random queries on house-like 40x40 grids (10 m x 10 m at 0.25 m: two or three
rooms, doorways, furniture). The paper's Algorithm 1 runs on the same queries too, to count how
often its path needs more actions than the optimum.

    .venv/bin/python -m bench.bench_planner
"""

from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

from pipeline.planning import (
    HEADINGS,
    Pose,
    _dijkstra,
    derive_actions,
    paper_algorithm1,
    plan_shortest_path,
)
from pipeline.reference.planning import bfs_reference

SIZE = 40
N_GRIDS = 12
QUERIES_PER_GRID = 40
REPEATS = 5
SEED = 20240601
RESULTS = Path(__file__).parent / "results" / "planner.json"


def house_grid(rng: np.random.Generator, size: int = SIZE) -> np.ndarray:
    """Outer walls, one or two inner walls with 1 m doorways, furniture; the largest component."""
    blocked = np.zeros((size, size), dtype=bool)
    blocked[[0, -1], :] = blocked[:, [0, -1]] = True
    wall_i = int(rng.integers(size // 3, 2 * size // 3))
    blocked[wall_i, :] = True
    door = int(rng.integers(2, size - 6))
    blocked[wall_i, door : door + 4] = False
    if rng.random() < 0.6:  # a third room: split one side along j
        wall_j = int(rng.integers(size // 3, 2 * size // 3))
        side = slice(wall_i + 1, size) if rng.random() < 0.5 else slice(0, wall_i)
        blocked[side, wall_j] = True
        lo = side.start + 1
        door = int(rng.integers(lo, max(lo + 1, side.stop - 5)))
        blocked[door : door + 4, wall_j] = False
    for _ in range(int(rng.integers(6, 13))):
        w, d = (int(v) for v in rng.integers(2, 9, size=2))
        i, j = (int(v) for v in rng.integers(1, size - 2, size=2))
        blocked[i : i + w, j : j + d] = True
    labels, n = ndimage.label(~blocked)
    if n == 0:
        return np.zeros_like(blocked)
    sizes = ndimage.sum_labels(np.ones_like(labels), labels, index=np.arange(1, n + 1))
    return labels == 1 + int(np.argmax(sizes))


def make_queries(rng: np.random.Generator):
    queries = []
    for _ in range(N_GRIDS):
        grid = house_grid(rng)
        free = np.argwhere(grid)
        for _ in range(QUERIES_PER_GRID):
            a, b = free[rng.integers(len(free), size=2)]
            start = Pose(int(a[0]), int(a[1]), int(rng.choice(HEADINGS)))
            queries.append((grid, start, (int(b[0]), int(b[1])), int(rng.choice(HEADINGS))))
    return queries


def best_times(methods: dict, queries) -> tuple[dict[str, float], dict[str, list]]:
    """Best-of-REPEATS wall time per method, the methods interleaved within each repeat so that
    load from other processes on the machine hits them alike."""
    best = dict.fromkeys(methods, float("inf"))
    answers: dict[str, list] = {}
    for _ in range(REPEATS):
        for name, fn in methods.items():
            t0 = time.perf_counter()
            answers[name] = [fn(*q) for q in queries]
            best[name] = min(best[name], time.perf_counter() - t0)
    return best, answers


def paper_actions(grid, start, goal, goal_heading) -> int | None:
    cells = paper_algorithm1(grid, start, goal)
    return None if cells is None else len(derive_actions(cells, start.heading, goal_heading)) - 1


def main() -> None:
    queries = make_queries(np.random.default_rng(SEED))
    methods = {
        "planner": plan_shortest_path,
        "search": _dijkstra,  # the planner's search alone, no path or actions built
        "bfs": bfs_reference,
        "paper": paper_actions,
    }
    times, answers = best_times(methods, queries)
    t_plan, t_search, t_bfs, t_paper = (times[k] for k in methods)
    plans, lengths, paper = answers["planner"], answers["bfs"], answers["paper"]
    ours = [None if p is None else p.n_actions for p in plans]
    if ours != lengths:
        raise SystemExit("planner and BFS disagree on some query's action count")
    solved = [(o, p) for o, p in zip(ours, paper, strict=True) if o is not None]
    extra = np.array([p - o for o, p in solved])
    n = len(queries)
    result = {
        "grid": f"{SIZE}x{SIZE} house-like, {N_GRIDS} grids",
        "queries": n,
        "solved": len(solved),
        "mean_actions": float(np.mean([o for o, _ in solved])),
        "mean_turns": float(np.mean([p.n_turns for p in plans if p is not None])),
        "planner_qps": n / t_plan,
        "planner_search_only_qps": n / t_search,
        "bfs_qps": n / t_bfs,
        "planner_over_bfs_time": t_plan / t_bfs,
        "paper_alg1_qps": n / t_paper,
        "paper_alg1_suboptimal_fraction": float(np.mean(extra > 0)),
        "paper_alg1_mean_extra_actions": float(extra.mean()),
        "paper_alg1_max_extra_actions": int(extra.max()),
        "repeats": REPEATS,
        "seed": SEED,
        "python": platform.python_version(),
        "machine": platform.machine(),
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{n} queries on {result['grid']}, {len(solved)} solved")
    print(f"  exact planner (Dijkstra + derive): {result['planner_qps']:8.1f} queries/s")
    print(f"  its Dijkstra search alone:         {n / t_search:8.1f} queries/s")
    print(f"  plain BFS (action count only):     {result['bfs_qps']:8.1f} queries/s")
    print(f"  planner time / BFS time:           {result['planner_over_bfs_time']:8.2f}")
    print(
        f"  paper Algorithm 1: {result['paper_alg1_qps']:.1f} queries/s, longer than optimal on "
        f"{100 * result['paper_alg1_suboptimal_fraction']:.1f}% of queries "
        f"(mean +{result['paper_alg1_mean_extra_actions']:.2f}, max "
        f"+{result['paper_alg1_max_extra_actions']} actions)"
    )
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
