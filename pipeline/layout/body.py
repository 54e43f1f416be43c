"""The agent the layout makes room for and the grid it walks on, as one frozen value built from
params.yaml (sim.agent_radius_m, sim.agent_height_m, grid.step_over_m, grid.cell_size_m,
grid.min_room_cells): the same numbers the grid stage uses, so furniture is spaced for the agent
the grid then checks."""

from __future__ import annotations

from dataclasses import dataclass

from pipeline.config import Params


@dataclass(frozen=True)
class Body:
    agent_radius_m: float
    agent_height_m: float  # objects whose bottom is below this block the agent
    step_over_m: float  # floor objects at most this tall are walked over (rugs, mats)
    cell_size_m: float  # the grid's cell
    min_room_cells: int  # free cells each room keeps

    @classmethod
    def from_params(cls, params: Params) -> Body:
        return cls(agent_radius_m=params.sim.agent_radius_m,
                   agent_height_m=params.sim.agent_height_m,
                   step_over_m=params.grid.step_over_m,
                   cell_size_m=params.grid.cell_size_m,
                   min_room_cells=params.grid.min_room_cells)
