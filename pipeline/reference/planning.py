"""The plain BFS the episode planner (pipeline/planning.py) is tested and benchmarked against."""

from __future__ import annotations

from collections import deque

import numpy as np

from pipeline.planning import Pose, _goal_states, _move_table, _prepare, _state, _turn_tables


def bfs_reference(
    reachable: np.ndarray, start: Pose, goal_cell: tuple[int, int], goal_heading: int | None
) -> int | None:
    """Plain BFS over the same (cell, heading) graph: the fewest actions (Done excluded)."""
    reachable, start, goal_cell, goal_heading = _prepare(reachable, start, goal_cell, goal_heading)
    n_j = reachable.shape[1]
    move_to = _move_table(reachable)
    right, left = _turn_tables(len(move_to))
    goal_lo, goal_hi = _goal_states(n_j, goal_cell, goal_heading)
    source = _state(n_j, *start)
    dist = [-1] * len(move_to)
    dist[source] = 0
    queue = deque([source])
    while queue:
        s = queue.popleft()
        if goal_lo <= s <= goal_hi:
            return dist[s]
        for t in (move_to[s], right[s], left[s]):
            if t >= 0 and dist[t] < 0:
                dist[t] = dist[s] + 1
                queue.append(t)
    return None
