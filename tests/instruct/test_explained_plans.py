"""Plans whose every action the chain of thought explains truly, checked on seeded random grids
by recomputing each rule here from the grid and the poses, and on hand examples."""

from __future__ import annotations

import numpy as np
import pytest

from pipeline.planning import (
    DONE,
    LEFT,
    MOVE,
    RIGHT,
    ExplainedPlanFailure,
    Pose,
    plan_explained_path,
)
from pipeline.reference.planning import bfs_reference
from tests.episodes.test_planning import grid_from_rows

STEP = {0: (0, 1), 90: (1, 0), 180: (0, -1), 270: (-1, 0)}


def _falsehoods(grid: np.ndarray, poses: list[Pose], actions: list[str],
                goal: tuple[int, int]) -> list[str]:
    """Every action whose explanation would be false, recomputed from scratch."""
    wrong = []
    for n, (pose, action) in enumerate(zip(poses, actions, strict=True)):
        di, dj = STEP[pose.heading]
        remaining = (goal[0] - pose.i) * di + (goal[1] - pose.j) * dj
        ahead = (pose.i + di, pose.j + dj)
        free_ahead = (0 <= ahead[0] < grid.shape[0] and 0 <= ahead[1] < grid.shape[1]
                      and bool(grid[ahead]))
        at_goal = (pose.i, pose.j) == goal
        if action == MOVE and remaining <= 0:
            wrong.append(f"{n}: MoveAhead with difference {remaining}")
        if action in (LEFT, RIGHT):
            last = n == len(actions) - 2
            if at_goal and not last:
                wrong.append(f"{n}: a turn at the goal that is not the last before Done")
            if not at_goal and remaining != 0 and free_ahead:
                wrong.append(f"{n}: a turn with difference {remaining} and the way ahead free")
    return wrong


def test_random_plans_are_true_shortest_monotone_and_open_with_a_move() -> None:
    rng = np.random.default_rng(7)
    made = reasons = 0
    for _ in range(400):
        grid = rng.random((int(rng.integers(6, 16)), int(rng.integers(6, 16)))) >= 0.25
        free = np.argwhere(grid)
        a, b = free[rng.integers(len(free))], free[rng.integers(len(free))]
        if (a == b).all():
            continue
        goal = (int(b[0]), int(b[1]))
        heading = int(rng.choice([0, 90, 180, 270]))
        try:
            plan = plan_explained_path(grid, (int(a[0]), int(a[1])), goal, heading, 0.25, rng)
        except ExplainedPlanFailure as failure:
            assert failure.reason in {"not_monotone", "unexplained_turn", "not_shortest"}
            reasons += 1
            continue
        made += 1
        assert plan.actions[-1] == DONE and plan.actions[0] == MOVE
        assert not _falsehoods(grid, plan.poses, plan.actions, goal)
        manhattan = abs(goal[0] - int(a[0])) + abs(goal[1] - int(a[1]))
        assert len(plan.cells) - 1 == manhattan  # monotone: never a step away from the goal
        assert plan.n_actions == bfs_reference(grid, plan.poses[0], goal, heading)
        end = plan.poses[-1]
        assert (end.i, end.j, end.heading) == (*goal, heading)
    assert made > 100 and reasons > 10


def test_turns_only_where_blocked_or_aligned() -> None:
    grid = grid_from_rows([
        ".....",
        ".....",
        "..#..",
        ".....",
    ])
    # From (2, 0) to (4, 3): north is blocked at (2, 1), so the agent starts facing its first
    # step, east, and turns north where the east difference is zero (i = 4).
    plan = plan_explained_path(grid, (2, 0), (4, 3), 0)
    assert plan.actions == [MOVE, MOVE, LEFT, MOVE, MOVE, MOVE, DONE]
    assert plan.poses[0] == Pose(2, 0, 90)


def test_a_turn_in_open_floor_is_never_taken() -> None:
    # Open floor: the plan goes straight until the difference on its axis is zero, then turns
    # once; a staircase would turn with the way ahead free and the difference not zero.
    grid = grid_from_rows(["....", "....", "....", "...."])
    plan = plan_explained_path(grid, (0, 0), (3, 3), 90)
    turns = [n for n, a in enumerate(plan.actions) if a in (LEFT, RIGHT)]
    assert len(turns) == 1 and plan.n_turns == 1
    assert not _falsehoods(grid, plan.poses, plan.actions, (3, 3))


def test_two_turns_before_done_are_refused() -> None:
    # A corridor north: the agent arrives facing north and would need a U-turn to face south.
    grid = grid_from_rows([".", ".", ".", "."])
    with pytest.raises(ExplainedPlanFailure) as failure:
        plan_explained_path(grid, (0, 0), (0, 3), 180)
    assert failure.value.reason == "unexplained_turn"


def test_a_detour_is_not_monotone() -> None:
    grid = grid_from_rows([
        "...",
        "##.",
        "...",
    ])
    with pytest.raises(ExplainedPlanFailure) as failure:
        plan_explained_path(grid, (0, 0), (0, 2), 0)
    assert failure.value.reason == "not_monotone"
