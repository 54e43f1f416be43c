"""The exact planner against independent oracles on seeded random grids, and hand examples."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest

from pipeline.planning import (
    DONE,
    HEADING_STEP,
    HEADINGS,
    LEFT,
    MOVE,
    RIGHT,
    Pose,
    cells_within_steps,
    derive_actions,
    heading_towards,
    paper_algorithm1,
    plan_shortest_path,
    simulate_actions,
)
from pipeline.reference.planning import bfs_reference


def grid_from_rows(rows: list[str]) -> np.ndarray:
    """Rows drawn north at the top, '.' free and '#' blocked; returns reachable[i, j]."""
    return np.array([[ch == "." for ch in row] for row in reversed(rows)]).T


def random_grid(rng: np.random.Generator, lo: int = 5, hi: int = 30) -> np.ndarray:
    shape = (int(rng.integers(lo, hi + 1)), int(rng.integers(lo, hi + 1)))
    return rng.random(shape) >= rng.uniform(0.1, 0.4)


def random_query(rng: np.random.Generator, grid: np.ndarray):
    free = np.argwhere(grid)
    a = free[rng.integers(len(free))]
    start = Pose(int(a[0]), int(a[1]), int(rng.choice(HEADINGS)))
    roll = rng.random()
    if roll < 0.1:
        goal = (start.i, start.j)
    elif roll < 0.2:  # any cell, blocked ones included: those must give None
        goal = (int(rng.integers(grid.shape[0])), int(rng.integers(grid.shape[1])))
    else:
        b = free[rng.integers(len(free))]
        goal = (int(b[0]), int(b[1]))
    goal_heading = None if rng.random() < 0.25 else int(rng.choice(HEADINGS))
    return start, goal, goal_heading


def step(grid: np.ndarray, pose: tuple[int, int, int], action: str) -> tuple[int, int, int] | None:
    i, j, h = pose
    if action == RIGHT:
        return i, j, (h + 90) % 360
    if action == LEFT:
        return i, j, (h - 90) % 360
    di, dj = HEADING_STEP[h]
    ok = 0 <= i + di < grid.shape[0] and 0 <= j + dj < grid.shape[1] and grid[i + di, j + dj]
    return (i + di, j + dj, h) if ok else None


def at_goal(pose, goal, goal_heading) -> bool:
    return pose[:2] == tuple(goal) and (goal_heading is None or pose[2] == goal_heading)


def fewest_actions_then_turns(grid, start, goal, goal_heading) -> tuple[int, int] | None:
    """Oracle: BFS in layers of action count, keeping the fewest turns to each state."""
    best = {tuple(start): (0, 0)}
    queue = deque([tuple(start)])
    found = None
    while queue:
        pose = queue.popleft()
        n, turns = best[pose]
        if found is not None and n > found[0]:
            break
        if at_goal(pose, goal, goal_heading):
            found = min(found or (n, turns), (n, turns))
            continue
        for action in (MOVE, RIGHT, LEFT):
            nxt = step(grid, pose, action)
            if nxt is None:
                continue
            label = (n + 1, turns + (action != MOVE))
            if nxt not in best:
                best[nxt] = label
                queue.append(nxt)
            elif best[nxt][0] == n + 1 and label < best[nxt]:
                best[nxt] = label  # same layer, still queued: fewer turns wins
    return found


def brute_force(grid, start, goal, goal_heading, max_len: int) -> tuple[int, int] | None:
    """Oracle: every action sequence up to max_len, shortest first, then fewest turns."""
    layer = [(tuple(start), 0)]
    for n in range(max_len + 1):
        hits = [turns for pose, turns in layer if at_goal(pose, goal, goal_heading)]
        if hits:
            return n, min(hits)
        nxt_layer = []
        for pose, turns in layer:
            for action in (MOVE, RIGHT, LEFT):
                nxt = step(grid, pose, action)
                if nxt is not None:
                    nxt_layer.append((nxt, turns + (action != MOVE)))
        layer = nxt_layer
    return None


def check_plan(grid, start, goal, goal_heading, plan) -> None:
    n_moves = plan.actions.count(MOVE)
    assert plan.actions[-1] == DONE and DONE not in plan.actions[:-1]
    assert plan.cells[0] == (start.i, start.j) and plan.cells[-1] == tuple(goal)
    assert len(set(plan.cells)) == len(plan.cells) == n_moves + 1
    assert plan.n_turns == plan.n_actions - n_moves
    assert plan.length_m == pytest.approx(0.25 * n_moves)
    replay = simulate_actions(grid, start, plan.actions)
    assert replay.failed == []
    assert at_goal(replay.poses[-1], goal, goal_heading)
    assert plan.poses == [start, *replay.poses[:-1]]
    visited = list(dict.fromkeys((p.i, p.j) for p in [*plan.poses, replay.poses[-1]]))
    assert visited == plan.cells
    final = replay.poses[-1].heading
    assert plan.actions == derive_actions(plan.cells, start.heading, final)


def test_random_grids_match_bfs_and_fewest_turns():
    rng = np.random.default_rng(20240601)
    n_found = n_none = 0
    for _ in range(250):
        grid = random_grid(rng)
        for _ in range(2):
            start, goal, goal_heading = random_query(rng, grid)
            plan = plan_shortest_path(grid, start, goal, goal_heading)
            expected = bfs_reference(grid, start, goal, goal_heading)
            oracle = fewest_actions_then_turns(grid, start, goal, goal_heading)
            if plan is None:
                assert expected is None and oracle is None
                n_none += 1
                continue
            n_found += 1
            assert plan.n_actions == expected == oracle[0]
            assert plan.n_turns == oracle[1]
            check_plan(grid, start, goal, goal_heading, plan)
    assert n_found > 300 and n_none > 10  # both outcomes exercised


def test_tiny_grids_against_brute_force():
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(300):
        grid = random_grid(rng, 2, 5)
        if not grid.any():
            continue
        start, goal, goal_heading = random_query(rng, grid)
        plan = plan_shortest_path(grid, start, goal, goal_heading)
        truth = brute_force(grid, start, goal, goal_heading, max_len=9)
        if plan is None:
            assert truth is None
            continue
        if plan.n_actions > 9:
            continue
        assert (plan.n_actions, plan.n_turns) == truth
        checked += 1
    assert checked > 200


def test_start_is_goal():
    grid = np.ones((5, 5), dtype=bool)
    plan = plan_shortest_path(grid, Pose(2, 2, 90), (2, 2), None)
    assert plan.actions == [DONE] and plan.cells == [(2, 2)] and plan.poses == [Pose(2, 2, 90)]
    plan = plan_shortest_path(grid, Pose(2, 2, 90), (2, 2), 270)
    assert plan.actions == [RIGHT, RIGHT, DONE] and plan.n_turns == 2 and plan.length_m == 0
    assert plan_shortest_path(grid, Pose(2, 2, 90), (2, 2), 0).actions == [LEFT, DONE]


def test_unreachable_goals_give_none():
    grid = grid_from_rows(["..#..", "..#..", "..#.."])
    assert plan_shortest_path(grid, Pose(0, 0, 0), (4, 0), None) is None  # walled off
    assert plan_shortest_path(grid, Pose(0, 0, 0), (2, 1), 90) is None  # the goal is blocked
    assert bfs_reference(grid, Pose(0, 0, 0), (4, 0), None) is None
    assert paper_algorithm1(grid, Pose(0, 0, 0), (4, 0)) is None


def test_determinism():
    rng = np.random.default_rng(3)
    grid = random_grid(rng, 25, 25)
    queries = [random_query(rng, grid) for _ in range(20)]
    first = [plan_shortest_path(grid, *q) for q in queries]
    again = [plan_shortest_path(grid.copy(), *q) for q in queries]
    assert first == again
    sided = [plan_shortest_path(grid, *q, rng=np.random.default_rng(5)) for q in queries]
    assert sided == [plan_shortest_path(grid, *q, rng=np.random.default_rng(5)) for q in queries]
    for (start, _, _), plan in zip(queries, sided, strict=True):
        if plan is not None:
            heading = simulate_actions(grid, start, plan.actions).poses[-1].heading
            derived = derive_actions(plan.cells, start.heading, heading, np.random.default_rng(5))
            assert plan.actions == derived


def test_fewest_turns_among_shortest():
    # From the south-west corner facing north to the north-east corner facing east: every
    # monotone path is 6 moves; one turn (up the west side, then east) beats any staircase.
    grid = np.ones((4, 4), dtype=bool)
    plan = plan_shortest_path(grid, Pose(0, 0, 0), (3, 3), 90)
    assert plan.actions == [MOVE] * 3 + [RIGHT] + [MOVE] * 3 + [DONE]
    assert plan.n_turns == 1 and plan.length_m == pytest.approx(1.5)


def test_fewest_turns_beats_an_equally_short_u_turn():
    grid = grid_from_rows([".....", "..#..", ".....", "...#."])
    start, goal = Pose(1, 2, 0), (3, 1)
    # Eight actions with five turns: U-turn, south, east two cells, U-turn to face west.
    u_turn = [RIGHT, RIGHT, MOVE, LEFT, MOVE, MOVE, RIGHT, RIGHT, DONE]
    replay = simulate_actions(grid, start, u_turn)
    assert replay.failed == [] and replay.poses[-1] == Pose(*goal, 270)
    plan = plan_shortest_path(grid, start, goal, 270)
    assert plan.n_actions == 8 and plan.n_turns == 3
    assert plan.actions == [MOVE, RIGHT, MOVE, MOVE, RIGHT, MOVE, MOVE, RIGHT, DONE]


def test_planner_counts_a_u_turn_as_two_actions():
    grid = np.ones((1, 5), dtype=bool)  # a corridor along j
    plan = plan_shortest_path(grid, Pose(0, 3, 0), (0, 0), None)
    assert plan.actions == [RIGHT, RIGHT, MOVE, MOVE, MOVE, DONE]
    left = plan_shortest_path(grid, Pose(0, 3, 0), (0, 0), None, rng=np.random.default_rng(0))
    assert left.n_actions == 5 and left.actions[0] == left.actions[1]


def test_paper_algorithm1_is_not_optimal_here():
    # Start in the north-east corner facing east, goal on the west side, one row down.
    grid = grid_from_rows(["#..", "...", "..."])
    start, goal = Pose(2, 2, 90), (0, 1)
    paper_cells = paper_algorithm1(grid, start, goal)
    # It reaches (1, 1) from (1, 2) and (2, 1) at the same per-cell cost 4, keeps the first (heading
    # south), drops the one heading west, and then pays a turn there; it also charges the opening
    # U-turn as one extra where it takes two.
    assert paper_cells == [(2, 2), (1, 2), (1, 1), (0, 1)]
    paper_actions = derive_actions(paper_cells, start.heading, None)
    assert paper_actions == [RIGHT, RIGHT, MOVE, LEFT, MOVE, RIGHT, MOVE, DONE]
    plan = plan_shortest_path(grid, start, goal, None)
    assert plan.cells == [(2, 2), (2, 1), (1, 1), (0, 1)]
    assert plan.actions == [RIGHT, MOVE, RIGHT, MOVE, MOVE, DONE]
    assert len(paper_actions) - len(plan.actions) == 2


def test_paper_algorithm1_paths_are_valid_but_never_shorter():
    rng = np.random.default_rng(11)
    worse = 0
    for _ in range(150):
        grid = random_grid(rng, 5, 15)
        start, goal, _ = random_query(rng, grid)
        plan = plan_shortest_path(grid, start, goal, None)
        cells = paper_algorithm1(grid, start, goal)
        assert (plan is None) == (cells is None)
        if plan is None:
            continue
        actions = derive_actions(cells, start.heading, None)
        assert simulate_actions(grid, start, actions).failed == []
        assert len(actions) >= len(plan.actions)
        worse += len(actions) > len(plan.actions)
    assert worse > 0


def test_derive_actions_hand_examples():
    straight = [(0, 0), (0, 1), (0, 2)]
    assert derive_actions(straight, 0, None) == [MOVE, MOVE, DONE]
    assert derive_actions(straight, 0, 0) == [MOVE, MOVE, DONE]
    ell = [(0, 0), (0, 1), (1, 1), (2, 1)]  # north, then east
    assert derive_actions(ell, 0, None) == [MOVE, RIGHT, MOVE, MOVE, DONE]
    back = [(2, 1), (1, 1), (0, 1), (0, 0)]  # west, west, south
    assert derive_actions(back, 90, None) == [RIGHT, RIGHT, MOVE, MOVE, LEFT, MOVE, DONE]
    assert derive_actions(back, 0, None) == [LEFT, MOVE, MOVE, LEFT, MOVE, DONE]
    # Final facing: south then turn to face east (a left turn from south) or west (right).
    assert derive_actions([(0, 1), (0, 0)], 180, 90) == [MOVE, LEFT, DONE]
    assert derive_actions([(0, 1), (0, 0)], 180, 270) == [MOVE, RIGHT, DONE]
    assert derive_actions([(0, 1), (0, 0)], 180, 0) == [MOVE, RIGHT, RIGHT, DONE]
    assert derive_actions([(3, 3)], 0, None) == [DONE]


def test_derive_actions_rng_picks_u_turn_sides():
    cells = [(0, 1), (0, 0)]
    sides = {
        tuple(derive_actions(cells, 0, 0, np.random.default_rng(seed))[:2]) for seed in range(20)
    }
    assert sides == {(RIGHT, RIGHT), (LEFT, LEFT)}


def test_derive_actions_rejects_bad_input():
    with pytest.raises(ValueError, match=r"cells\[2\]"):
        derive_actions([(0, 0), (0, 1), (1, 2)], 0, None)
    with pytest.raises(ValueError, match=r"cells\[1\]"):
        derive_actions([(0, 0), (0, 0)], 0, None)
    with pytest.raises(ValueError, match="start_heading"):
        derive_actions([(0, 0)], 45, None)
    with pytest.raises(ValueError, match="cells"):
        derive_actions([], 0, None)


def test_simulate_actions_reports_failed_moves():
    grid = grid_from_rows(["...", ".#.", "..."])
    replay = simulate_actions(grid, Pose(1, 0, 0), [MOVE, RIGHT, MOVE, MOVE, MOVE, DONE])
    assert replay.failed == [0, 3, 4]  # into the pillar, then twice off the east edge
    assert replay.poses == [
        Pose(1, 0, 0), Pose(1, 0, 90), Pose(2, 0, 90), Pose(2, 0, 90), Pose(2, 0, 90),
        Pose(2, 0, 90),
    ]
    with pytest.raises(ValueError, match=r"actions\[1\]"):
        simulate_actions(grid, Pose(0, 0, 0), [MOVE, "Jump"])


def test_bad_inputs_name_the_field():
    grid = grid_from_rows(["..", ".#"])
    with pytest.raises(ValueError, match="start"):
        plan_shortest_path(grid, Pose(1, 0, 0), (0, 0), None)  # the start cell is blocked
    with pytest.raises(ValueError, match="start"):
        plan_shortest_path(grid, Pose(0, 0, 45), (0, 1), None)
    with pytest.raises(ValueError, match="goal_heading"):
        plan_shortest_path(grid, Pose(0, 0, 0), (0, 1), 360)
    with pytest.raises(ValueError, match="goal_cell"):
        plan_shortest_path(grid, Pose(0, 0, 0), (5, 1), None)
    with pytest.raises(ValueError, match="reachable"):
        plan_shortest_path(grid.astype(int), Pose(0, 0, 0), (0, 1), None)


def test_heading_towards():
    assert heading_towards((0, 0), (0.1, 2.0)) == 0
    assert heading_towards((0, 0), (2.0, -0.1)) == 90
    assert heading_towards((1, 1), (1.0, -3.0)) == 180
    assert heading_towards((1, 1), (-3.0, 1.5)) == 270
    assert heading_towards((0, 0), (1.0, 1.0)) == 0  # diagonal: the z axis wins
    assert heading_towards((0, 0), (-1.0, -1.0)) == 180
    assert heading_towards((2, 2), (2, 2)) == 0


def python_bfs(grid, goal):
    dist = {tuple(goal): 0}
    queue = deque([tuple(goal)])
    while queue:
        i, j = queue.popleft()
        for di, dj in HEADING_STEP.values():
            n = (i + di, j + dj)
            inside = 0 <= n[0] < grid.shape[0] and 0 <= n[1] < grid.shape[1]
            if inside and grid[n] and n not in dist:
                dist[n] = dist[(i, j)] + 1
                queue.append(n)
    return dist


def test_cells_within_steps_matches_python_bfs():
    rng = np.random.default_rng(2)
    for _ in range(30):
        grid = random_grid(rng, 5, 25)
        free = np.argwhere(grid)
        goal = tuple(int(v) for v in free[rng.integers(len(free))])
        lo, hi = sorted(int(v) for v in rng.integers(0, 15, size=2))
        dist = python_bfs(grid, goal)
        expected = sorted(c for c, d in dist.items() if lo <= d <= hi)
        got = cells_within_steps(grid, goal, lo, hi)
        assert got.shape == (len(expected), 2)
        assert [tuple(map(int, row)) for row in got] == expected


def test_cells_within_steps_goes_around_walls():
    grid = grid_from_rows([".#.", ".#.", "..."])
    # (2, 2) is 2 cells from (0, 2) as the crow flies, but 6 steps around the wall.
    assert [tuple(r) for r in cells_within_steps(grid, (0, 2), 6, 6)] == [(2, 2)]
    assert cells_within_steps(grid, (0, 2), 0, 0).tolist() == [[0, 2]]
    with pytest.raises(ValueError, match="goal_cell"):
        cells_within_steps(grid, (1, 2), 1, 3)
    with pytest.raises(ValueError, match="min_steps"):
        cells_within_steps(grid, (0, 2), 4, 3)
