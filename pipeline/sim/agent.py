"""The paper's agent: MoveAhead (`sim.step_m`), RotateLeft / RotateRight (90 degrees), Done.

Positions live on the reachable grid. A MoveAhead whose target cell (or a cell on the way, when
the step spans several cells) is not reachable fails and leaves the agent where it was, as
AI2-THOR reports `lastActionSuccess = False`. RotateRight adds 90 degrees (clockwise seen from
above), RotateLeft subtracts 90.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from pipeline.sim.camera import Camera, Frame, PoseLike
from pipeline.sim.world import World
from schemas.episode import Pose
from schemas.vocab import ACTIONS, DONE, HEADING_STEP, MOVE_AHEAD, ROTATE_LEFT, ROTATE_RIGHT


class CellGrid(Protocol):
    """The cells an agent may stand on (pipeline/grid.py's ReachableGrid is one)."""

    cell_size: float

    def cell_of(self, x: float, z: float) -> tuple[int, int]: ...

    def position_of(self, i: int, j: int) -> tuple[float, float]: ...

    def is_reachable(self, i: int, j: int) -> bool: ...


@dataclass(frozen=True)
class StepResult:
    action: str
    pose: Pose  # the pose after the action
    success: bool


class Agent:
    def __init__(
        self,
        world: World,
        grid: CellGrid,
        start_pose: PoseLike,
        camera: Camera | None = None,
    ) -> None:
        self.world = world
        self.grid = grid
        self.camera = camera or Camera(world)
        ratio = world.sim.step_m / grid.cell_size
        self.cells_per_step = round(ratio)
        if self.cells_per_step < 1 or abs(ratio - self.cells_per_step) > 1e-6:
            raise ValueError(
                f"sim.step_m ({world.sim.step_m}) must be a whole number of grid cells "
                f"({grid.cell_size} m)"
            )
        rotation = int(start_pose.rotation) % 360
        if rotation not in HEADING_STEP:
            raise ValueError(f"start_pose.rotation must be a multiple of 90, got {rotation}")
        i, j = grid.cell_of(start_pose.x, start_pose.z)
        if not grid.is_reachable(i, j):
            raise ValueError(
                f"start_pose ({start_pose.x}, {start_pose.z}) is not on a reachable cell"
            )
        self.cell = (i, j)
        self.rotation = rotation
        self.done = False

    @property
    def pose(self) -> Pose:
        x, z = self.grid.position_of(*self.cell)
        return Pose(x=x, z=z, rotation=self.rotation)

    def observe(self, with_segmentation: bool = False) -> Frame:
        return self.camera.render(self.pose, with_segmentation)

    def is_visible(self, object_id: str) -> bool:
        return self.camera.is_visible(object_id, self.pose)

    def step(self, action: str) -> StepResult:
        if action not in ACTIONS:
            raise ValueError(f"unknown action {action!r}; choose one of {', '.join(ACTIONS)}")
        if self.done:
            raise RuntimeError(f"{action}: the episode is over (Done was taken)")
        success = True
        if action == MOVE_AHEAD:
            success = self._move_ahead()
        elif action == ROTATE_RIGHT:
            self.rotation = (self.rotation + 90) % 360
        elif action == ROTATE_LEFT:
            self.rotation = (self.rotation - 90) % 360
        elif action == DONE:
            self.done = True
        return StepResult(action=action, pose=self.pose, success=success)

    def _move_ahead(self) -> bool:
        di, dj = HEADING_STEP[self.rotation]
        i, j = self.cell
        for k in range(1, self.cells_per_step + 1):
            if not self.grid.is_reachable(i + k * di, j + k * dj):
                return False
        self.cell = (i + self.cells_per_step * di, j + self.cells_per_step * dj)
        return True
