"""Exact shortest-path planning on a reachable grid, and the actions that follow a path.

The grid is a 2-D bool array `reachable[i, j]`: i indexes x (east), j indexes z (north). A pose is
a cell plus a heading in degrees: 0 faces north (+j), 90 east (+i), 180 south, 270 west. The agent
has four actions: MoveAhead (one cell in the heading, only into a reachable cell), RotateRight
(+90, clockwise), RotateLeft (-90) and Done.

`plan_shortest_path` is a Dijkstra search over (cell, heading) states where every action costs one,
so it is exact: the DivScene paper's Algorithm 1 (`paper_algorithm1`, kept for comparison) keeps
one cost per cell and charges any heading change one extra, so it under-counts 180-degree turns and
can throw away the state that leads to the optimum. Among equally short plans ours takes the one
with the fewest turns, with ties broken by the order of (i, j, heading): same input, same plan.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from schemas.vocab import ACTIONS, DONE, HEADING_STEP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT

MOVE, LEFT, RIGHT = MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT  # the planner's short names

HEADINGS = tuple(HEADING_STEP)  # 0, 90, 180, 270
STEP_HEADING: dict[tuple[int, int], int] = {step: h for h, step in HEADING_STEP.items()}


class Pose(NamedTuple):
    i: int
    j: int
    heading: int


class Replay(NamedTuple):
    poses: list[Pose]  # the pose after each action
    failed: list[int]  # indices of the MoveAhead actions that were blocked


@dataclass(frozen=True)
class Plan:
    actions: list[str]  # ends with "Done"
    cells: list[tuple[int, int]]  # start to goal inclusive, one entry per visited cell
    poses: list[Pose]  # the pose before each action; len(poses) == len(actions)
    n_turns: int
    length_m: float  # MoveAhead count * cell size

    @property
    def n_actions(self) -> int:
        """Actions excluding the final Done."""
        return len(self.actions) - 1


# ---------------------------------------------------------------------------------------------
# Validation


def _check_grid(reachable: np.ndarray) -> np.ndarray:
    if not isinstance(reachable, np.ndarray) or reachable.ndim != 2 or reachable.dtype != bool:
        got = getattr(reachable, "dtype", type(reachable).__name__)
        shape = getattr(reachable, "shape", "?")
        raise ValueError(f"reachable: need a 2-D numpy bool array, got {got} with shape {shape}")
    return reachable


def _check_heading(heading: int, name: str) -> int:
    if heading not in HEADING_STEP:
        raise ValueError(f"{name}: heading must be one of {HEADINGS}, got {heading!r}")
    return int(heading)


def _check_cell(reachable: np.ndarray, cell: Sequence[int], name: str) -> tuple[int, int]:
    i, j = int(cell[0]), int(cell[1])
    if not (0 <= i < reachable.shape[0] and 0 <= j < reachable.shape[1]):
        raise ValueError(f"{name}: cell ({i}, {j}) is outside the grid of shape {reachable.shape}")
    return i, j


def _check_start(reachable: np.ndarray, start: Pose) -> Pose:
    i, j = _check_cell(reachable, start[:2], "start")
    heading = _check_heading(start[2], "start")
    if not reachable[i, j]:
        raise ValueError(f"start: cell ({i}, {j}) is not reachable")
    return Pose(i, j, heading)


# ---------------------------------------------------------------------------------------------
# The state graph: state s = (i * n_j + j) * 4 + k, k the index of the heading in HEADINGS, so
# comparing states as ints compares (i, j, heading).


def _move_table(reachable: np.ndarray) -> list[int]:
    """For every state, the state one MoveAhead leads to, or -1 if the move is blocked."""
    n_i, n_j = reachable.shape
    table = np.full((n_i, n_j, 4), -1, dtype=np.int64)
    index = np.arange(n_i * n_j, dtype=np.int64).reshape(n_i, n_j) * 4
    for k, heading in enumerate(HEADINGS):
        di, dj = HEADING_STEP[heading]
        src = (slice(max(0, -di), n_i - max(0, di)), slice(max(0, -dj), n_j - max(0, dj)))
        dst = (slice(max(0, di), n_i - max(0, -di)), slice(max(0, dj), n_j - max(0, -dj)))
        ok = reachable[src] & reachable[dst]
        table[src][..., k] = np.where(ok, index[dst] + k, -1)
    return table.ravel().tolist()


def _state(n_j: int, i: int, j: int, heading: int) -> int:
    return (i * n_j + j) * 4 + HEADINGS.index(heading)


def _pose_of(n_j: int, s: int) -> Pose:
    cell, k = divmod(s, 4)
    return Pose(cell // n_j, cell % n_j, HEADINGS[k])


def _turn_tables(n_states: int) -> tuple[list[int], list[int]]:
    """For every state, the state after RotateRight and after RotateLeft."""
    s = np.arange(n_states, dtype=np.int64)
    base, k = s & ~3, s & 3
    return (base | ((k + 1) & 3)).tolist(), (base | ((k - 1) & 3)).tolist()


# ---------------------------------------------------------------------------------------------
# Action derivation


def _turn_actions(current: int, target: int, rng: np.random.Generator | None) -> list[str]:
    diff = (target - current) % 360
    if diff == 0:
        return []
    if diff == 90:
        return [RIGHT]
    if diff == 270:
        return [LEFT]
    # 180 degrees: two turns of one side; the rng picks the side, without one it is always right.
    side = RIGHT if rng is None or rng.integers(2) == 0 else LEFT
    return [side, side]


def derive_actions(
    cells: Sequence[tuple[int, int]],
    start_heading: int,
    final_heading: int | None,
    rng: np.random.Generator | None = None,
) -> list[str]:
    """The paper's Algorithm 2: turns before each change of direction, MoveAhead per cell.

    A 90-degree change is one turn; a 180-degree change is two turns of the same side, the side
    drawn from `rng` (one draw per 180-degree change) or RotateRight twice when `rng` is None.
    After the last cell the agent turns to `final_heading` (no turns if None); ends with Done.
    """
    if len(cells) == 0:
        raise ValueError("cells: need at least the start cell")
    heading = _check_heading(start_heading, "start_heading")
    actions: list[str] = []
    for n in range(1, len(cells)):
        step = (cells[n][0] - cells[n - 1][0], cells[n][1] - cells[n - 1][1])
        if step not in STEP_HEADING:
            raise ValueError(
                f"cells[{n}]: {tuple(cells[n])} is not a 4-neighbour of {tuple(cells[n - 1])}"
            )
        path_heading = STEP_HEADING[step]
        actions += _turn_actions(heading, path_heading, rng)
        actions.append(MOVE)
        heading = path_heading
    if final_heading is not None:
        actions += _turn_actions(heading, _check_heading(final_heading, "final_heading"), rng)
    actions.append(DONE)
    return actions


def _apply(reachable: np.ndarray, pose: Pose, action: str) -> tuple[Pose, bool]:
    """The pose after one action and whether it succeeded."""
    if action == MOVE:
        di, dj = HEADING_STEP[pose.heading]
        i, j = pose.i + di, pose.j + dj
        if 0 <= i < reachable.shape[0] and 0 <= j < reachable.shape[1] and reachable[i, j]:
            return Pose(i, j, pose.heading), True
        return pose, False
    if action == RIGHT:
        return Pose(pose.i, pose.j, (pose.heading + 90) % 360), True
    if action == LEFT:
        return Pose(pose.i, pose.j, (pose.heading - 90) % 360), True
    return pose, True  # Done


def simulate_actions(reachable: np.ndarray, start: Pose, actions: Sequence[str]) -> Replay:
    """Replay actions on the grid: the pose after each action, and which MoveAheads failed.

    A MoveAhead into an unreachable or out-of-bounds cell fails and leaves the pose unchanged.
    """
    reachable = _check_grid(reachable)
    pose = _check_start(reachable, start)
    poses: list[Pose] = []
    failed: list[int] = []
    for n, action in enumerate(actions):
        if action not in ACTIONS:
            raise ValueError(f"actions[{n}]: unknown action {action!r}, expected one of {ACTIONS}")
        pose, ok = _apply(reachable, pose, action)
        poses.append(pose)
        if not ok:
            failed.append(n)
    return Replay(poses, failed)


# ---------------------------------------------------------------------------------------------
# Planners


def _goal_states(n_j: int, goal_cell: tuple[int, int], goal_heading: int | None):
    """The goal states as an inclusive range: one state, or all four headings of the cell."""
    first = (goal_cell[0] * n_j + goal_cell[1]) * 4
    if goal_heading is None:
        return first, first + 3
    goal_state = first + HEADINGS.index(goal_heading)
    return goal_state, goal_state


def _prepare(reachable, start, goal_cell, goal_heading):
    reachable = _check_grid(reachable)
    start = _check_start(reachable, start)
    goal_cell = _check_cell(reachable, goal_cell, "goal_cell")
    if goal_heading is not None:
        goal_heading = _check_heading(goal_heading, "goal_heading")
    return reachable, start, goal_cell, goal_heading


def _dijkstra(
    reachable: np.ndarray, start: Pose, goal_cell: tuple[int, int], goal_heading: int | None
) -> tuple[list[int], int] | None:
    """The cheapest state path under cost (actions, turns), with its action count."""
    n_j = reachable.shape[1]
    move_to = _move_table(reachable)
    n_states = len(move_to)
    big = n_states + 1  # turns <= actions <= n_states, so actions * big + turns is lexicographic
    right, left = _turn_tables(n_states)
    goal_lo, goal_hi = _goal_states(n_j, goal_cell, goal_heading)
    source = _state(n_j, *start)
    dist = [n_states * big * 2] * n_states
    parent = [-1] * n_states
    dist[source] = 0
    heap = [(0, source)]  # (cost, state) orders by (actions, turns, i, j, heading)
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        cost, s = pop(heap)
        if cost > dist[s]:
            continue
        if goal_lo <= s <= goal_hi:
            path = [s]
            while path[-1] != source:
                path.append(parent[path[-1]])
            return path[::-1], cost // big
        t = move_to[s]
        moved = cost + big
        if t >= 0 and moved < dist[t]:
            dist[t] = moved
            parent[t] = s
            push(heap, (moved, t))
        turned = moved + 1
        for t in (right[s], left[s]):
            if turned < dist[t]:
                dist[t] = turned
                parent[t] = s
                push(heap, (turned, t))
    return None


def plan_shortest_path(
    reachable: np.ndarray,
    start: Pose,
    goal_cell: tuple[int, int],
    goal_heading: int | None,
    cell_size: float = 0.25,
    rng: np.random.Generator | None = None,
) -> Plan | None:
    """The shortest action sequence from `start` to `goal_cell` facing `goal_heading`.

    Fewest actions (final turns included), then fewest turns. None if the goal cell is blocked or
    not connected to the start. The actions are `derive_actions(plan.cells, start.heading,
    final_heading, rng)`, so the side of each 180-degree turn follows `rng` (always right without
    one); both sides cost two actions, so the search's optimum holds for any side.
    """
    reachable, start, goal_cell, goal_heading = _prepare(reachable, start, goal_cell, goal_heading)
    found = _dijkstra(reachable, start, goal_cell, goal_heading)
    if found is None:
        return None
    states, n_actions = found
    n_j = reachable.shape[1]
    state_poses = [_pose_of(n_j, s) for s in states]
    cells = [(state_poses[0].i, state_poses[0].j)]
    for pose in state_poses[1:]:
        if (pose.i, pose.j) != cells[-1]:
            cells.append((pose.i, pose.j))
    actions = derive_actions(cells, start.heading, state_poses[-1].heading, rng)
    if len(actions) - 1 != n_actions:
        raise RuntimeError(f"planner bug: derived {len(actions) - 1} actions, search {n_actions}")
    poses = [start, *simulate_actions(reachable, start, actions[:-1]).poses]
    n_moves = len(cells) - 1
    return Plan(
        actions=actions,
        cells=cells,
        poses=poses,
        n_turns=n_actions - n_moves,
        length_m=n_moves * cell_size,
    )


def paper_algorithm1(
    reachable: np.ndarray, start: Pose, goal_cell: tuple[int, int]
) -> list[tuple[int, int]] | None:
    """The paper's Algorithm 1 as written: one cost per cell, +1 per step, +1 more on a turn.

    Kept to show where it is not optimal. The pseudocode leaves the distance map's start value
    implicit; it is set to 0 here, else a neighbour could re-parent the start and loop the path.
    """
    reachable = _check_grid(reachable)
    start = _check_start(reachable, start)
    end = _check_cell(reachable, goal_cell, "goal_cell")
    begin = (start.i, start.j)
    d_map = {begin: 0}
    p_map: dict[tuple[int, int], tuple[int, int]] = {}
    queue = [(0, begin, start.heading)]
    while queue:
        cost, current, rotation = heapq.heappop(queue)
        if current == end:
            path = [current]
            while path[-1] != begin:
                path.append(p_map[path[-1]])
            return path[::-1]
        for r in HEADINGS:  # North, East, South, West
            di, dj = HEADING_STEP[r]
            neighbor = (current[0] + di, current[1] + dj)
            inside = 0 <= neighbor[0] < reachable.shape[0] and 0 <= neighbor[1] < reachable.shape[1]
            if not inside or not reachable[neighbor]:
                continue
            new_cost = cost + (1 if r == rotation else 2)
            if neighbor not in d_map or new_cost < d_map[neighbor]:
                d_map[neighbor] = new_cost
                p_map[neighbor] = current
                heapq.heappush(queue, (new_cost, neighbor, r))
    return None


# ---------------------------------------------------------------------------------------------
# Helpers for the episodes stage


def heading_towards(from_xz: Sequence[float], to_xz: Sequence[float]) -> int:
    """The bearing from one world point to another, quantised to 90 degrees.

    0 if the target is mostly north (+z), 90 mostly east (+x), 180 south, 270 west. On an exact
    diagonal the z axis wins (north or south); a target at the same point gives 0.
    """
    dx = float(to_xz[0]) - float(from_xz[0])
    dz = float(to_xz[1]) - float(from_xz[1])
    if abs(dz) >= abs(dx):
        return 0 if dz >= 0 else 180
    return 90 if dx > 0 else 270


def grid_distances(reachable: np.ndarray, goal_cell: tuple[int, int], max_steps: int) -> np.ndarray:
    """4-connected BFS distance from the goal over reachable cells, -1 beyond max_steps."""
    reachable = _check_grid(reachable)
    gi, gj = _check_cell(reachable, goal_cell, "goal_cell")
    if not reachable[gi, gj]:
        raise ValueError(f"goal_cell: cell ({gi}, {gj}) is not reachable")
    dist = np.full(reachable.shape, -1, dtype=np.int64)
    dist[gi, gj] = 0
    frontier = np.zeros(reachable.shape, dtype=bool)
    frontier[gi, gj] = True
    for step in range(1, max_steps + 1):
        grown = np.zeros_like(frontier)
        grown[1:, :] |= frontier[:-1, :]
        grown[:-1, :] |= frontier[1:, :]
        grown[:, 1:] |= frontier[:, :-1]
        grown[:, :-1] |= frontier[:, 1:]
        frontier = grown & reachable & (dist < 0)
        if not frontier.any():
            break
        dist[frontier] = step
    return dist


def cells_within_steps(
    reachable: np.ndarray, goal_cell: tuple[int, int], min_steps: int, max_steps: int
) -> np.ndarray:
    """Reachable cells whose grid distance from the goal is in [min_steps, max_steps].

    An (n, 2) int array of (i, j) rows sorted by (i, j).
    """
    if not 0 <= min_steps <= max_steps:
        raise ValueError(f"min_steps/max_steps: need 0 <= min <= max, got {min_steps}, {max_steps}")
    dist = grid_distances(reachable, goal_cell, max_steps)
    return np.argwhere((dist >= min_steps) & (dist <= max_steps))


# ---------------------------------------------------------------------------------------------
# Plans every turn of which the chain-of-thought templates explain truthfully (the DivScene
# release's filters: `check_reverse_move`, `get_init_rotation`, `check_rotation`)


def goalward_headings(start: tuple[int, int], goal: tuple[int, int]) -> tuple[int, ...]:
    """The headings that bring the agent nearer the goal from `start`: at most one per axis."""
    di, dj = goal[0] - start[0], goal[1] - start[1]
    headings = []
    if dj:
        headings.append(0 if dj > 0 else 180)
    if di:
        headings.append(90 if di > 0 else 270)
    return tuple(headings)


def axis_remaining(cell: tuple[int, int], heading: int, goal: tuple[int, int]) -> int:
    """Grid steps still to go toward the goal along `heading` (negative: the goal is behind)."""
    di, dj = HEADING_STEP[heading]
    return (goal[0] - cell[0]) * di + (goal[1] - cell[1]) * dj


def blocked_ahead(reachable: np.ndarray, cell: tuple[int, int], heading: int) -> bool:
    """Whether the cell in front is unreachable (off the grid counts as unreachable)."""
    di, dj = HEADING_STEP[heading]
    i, j = cell[0] + di, cell[1] + dj
    inside = 0 <= i < reachable.shape[0] and 0 <= j < reachable.shape[1]
    return not (inside and reachable[i, j])


def turn_explained(reachable: np.ndarray, cell: tuple[int, int], heading: int,
                   goal: tuple[int, int]) -> bool:
    """A turn away from the goal cell is explained when the difference on the current axis is
    zero or the cell ahead is unreachable (at the goal only the last turn, the view
    adjustment, is explained)."""
    return axis_remaining(cell, heading, goal) == 0 or blocked_ahead(reachable, cell, heading)


def _turn_to(current: int, target: int) -> str:
    return RIGHT if (target - current) % 360 == 90 else LEFT


def _monotone_search(
    reachable: np.ndarray, start: Pose, goal_cell: tuple[int, int], goal_heading: int,
    explained: bool,
) -> list[str] | None:
    """The fewest-action plan (Done excluded) that only moves toward the goal, from `start`.

    With `explained`, a turn away from the goal is taken only where `turn_explained` holds,
    and at the goal only a single final turn (the release rejects two turns before Done)."""
    toward = goalward_headings((start.i, start.j), goal_cell)
    heap: list[tuple[int, int, tuple[int, int, int], tuple[str, ...]]] = []
    order = 0
    heapq.heappush(heap, (0, order, (start.i, start.j, start.heading), ()))
    best: dict[tuple[int, int, int], int] = {}
    while heap:
        cost, _, state, actions = heapq.heappop(heap)
        if best.get(state, cost + 1) <= cost:
            continue
        best[state] = cost
        i, j, heading = state
        if (i, j) == goal_cell:
            diff = (goal_heading - heading) % 360
            if diff == 0:
                return list(actions)
            if diff != 180 or not explained:
                final = (_turn_to(heading, goal_heading),) if diff != 180 else (RIGHT, RIGHT)
                order += 1
                heapq.heappush(heap, (cost + len(final), order, (i, j, goal_heading),
                                      actions + final))
            continue
        moves: list[tuple[tuple[int, int, int], tuple[str, ...]]] = []
        if heading in toward and axis_remaining((i, j), heading, goal_cell) > 0 \
                and not blocked_ahead(reachable, (i, j), heading):
            di, dj = HEADING_STEP[heading]
            moves.append(((i + di, j + dj, heading), (MOVE,)))
        if not explained or turn_explained(reachable, (i, j), heading, goal_cell):
            for other in toward:
                if other != heading:
                    turns = _turn_actions(heading, other, None)
                    moves.append(((i, j, other), tuple(turns)))
        for next_state, step in moves:
            if next_state not in best:
                order += 1
                heapq.heappush(heap, (cost + len(step), order, next_state, actions + step))
    return None


def _plan_from_actions(reachable: np.ndarray, start: Pose, actions: Sequence[str],
                       cell_size: float) -> Plan:
    replay = simulate_actions(reachable, start, actions)
    if replay.failed:
        raise RuntimeError(f"planner bug: MoveAhead blocked at {replay.failed}")
    poses = [start, *replay.poses]
    cells = [(start.i, start.j)]
    for pose in replay.poses:
        if (pose.i, pose.j) != cells[-1]:
            cells.append((pose.i, pose.j))
    n_moves = len(cells) - 1
    return Plan(actions=[*actions, DONE], cells=cells, poses=poses,
                n_turns=len(actions) - n_moves, length_m=n_moves * cell_size)


class ExplainedPlanFailure(ValueError):
    """No plan that every template explains: `reason` is a rejection reason code."""

    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail


def plan_explained_path(
    reachable: np.ndarray,
    start_cell: tuple[int, int],
    goal_cell: tuple[int, int],
    goal_heading: int,
    cell_size: float = 0.25,
    rng: np.random.Generator | None = None,
) -> Plan:
    """A shortest plan from `start_cell` whose every action the chain of thought states truly.

    As the DivScene release: every MoveAhead brings the agent nearer the goal (so each
    position lies in the rectangle of start and goal), the agent starts facing its first step
    (so no episode opens with a turn), a turn away from the goal is taken only where the
    difference on the current axis is zero or the cell ahead is unreachable, and at the goal
    at most one turn, the view adjustment. Of the goal-ward start headings, the one with the
    fewest actions is taken (a tie drawn from `rng`, else the first); the plan must be as short
    as the exact shortest plan from that very pose (`plan_shortest_path`).

    Raises `ExplainedPlanFailure` with reason `not_monotone` (no path only moves toward the
    goal), `unexplained_turn` (every such path needs a turn no template explains) or
    `not_shortest` (the explained plan is longer than the shortest one from its start pose).
    """
    reachable = _check_grid(reachable)
    i, j = _check_cell(reachable, start_cell, "start_cell")
    goal_cell = _check_cell(reachable, goal_cell, "goal_cell")
    goal_heading = _check_heading(goal_heading, "goal_heading")
    toward = goalward_headings((i, j), goal_cell)
    if not toward:
        raise ValueError(f"start_cell: {start_cell} is the goal cell")
    found = []
    for heading in toward:
        actions = _monotone_search(reachable, Pose(i, j, heading), goal_cell, goal_heading, True)
        if actions is not None and (not actions or actions[0] == MOVE):
            found.append((len(actions), heading, actions))
    if not found:
        relaxed = any(_monotone_search(reachable, Pose(i, j, h), goal_cell, goal_heading, False)
                      is not None for h in toward)
        if relaxed:
            raise ExplainedPlanFailure("unexplained_turn", f"every path from {(i, j)} toward "
                                       f"{goal_cell} needs a turn no template explains")
        raise ExplainedPlanFailure("not_monotone", f"no path from {(i, j)} to {goal_cell} "
                                   "moves only toward the goal")
    fewest = min(n for n, _, _ in found)
    ties = [f for f in found if f[0] == fewest]
    _, heading, actions = ties[int(rng.integers(len(ties)))] if rng is not None and \
        len(ties) > 1 else ties[0]
    start = Pose(i, j, heading)
    shortest = _dijkstra(reachable, start, goal_cell, goal_heading)
    if shortest is None or shortest[1] < len(actions):
        best = "none" if shortest is None else shortest[1]
        raise ExplainedPlanFailure("not_shortest", f"the explained plan from {start} has "
                                   f"{len(actions)} actions, the shortest {best}")
    return _plan_from_actions(reachable, start, actions, cell_size)
