"""The top-down plan's projection: north (+z) up, east (+x) right, a title band above the map.

`plan_canvas(house)` is the one place the plan's scale and offsets are decided; every picture
drawn over the plan maps world (x, z) to pixels with the same `PlanCanvas.px`.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass

import numpy as np

from schemas.house import House

MARGIN_PX = 30
MAP_PX = 1400  # the longer side of the house is drawn about this long
MIN_SCALE, MAX_SCALE = 40.0, 110.0  # pixels per metre
MIN_WIDTH_PX = 900
TITLE_WIDTH_CHARS = 110
TITLE_LINE_PX = 22


@dataclass(frozen=True)
class PlanCanvas:
    """Where the map sits in the picture: `px(x, z)` is the pixel of a world point."""

    min_x: float
    max_z: float
    scale: float  # pixels per metre
    top: int  # the map's first row (below the title)
    width: int
    map_bottom: int  # the map's last row

    def px(self, x: float, z: float) -> tuple[float, float]:
        return (MARGIN_PX + (x - self.min_x) * self.scale, self.top + (self.max_z - z) * self.scale)


def title_lines(house: House) -> list[str]:
    n_types = len({o.object_type for o in house.objects})
    head = (
        f"{house.house_id}  |  {house.scene_type} ({house.category})  |  {house.split}  |  "
        f"{len(house.rooms)} rooms, {len(house.objects)} objects of {n_types} types"
    )
    lines = [head, *textwrap.wrap(f'"{house.description}"', TITLE_WIDTH_CHARS)]
    if house.style:
        lines.append(f"style: {house.style}")
    return lines


def plan_canvas(house: House) -> PlanCanvas:
    xs = [p.x for r in house.rooms for p in r.floor_polygon]
    zs = [p.z for r in house.rooms for p in r.floor_polygon]
    extent = max(max(xs) - min(xs), max(zs) - min(zs), 1.0)
    scale = float(np.clip(MAP_PX / extent, MIN_SCALE, MAX_SCALE))
    top = MARGIN_PX + TITLE_LINE_PX * len(title_lines(house)) + 10
    width = max(int(2 * MARGIN_PX + (max(xs) - min(xs)) * scale), MIN_WIDTH_PX)
    map_bottom = int(top + (max(zs) - min(zs)) * scale)
    return PlanCanvas(min(xs), max(zs), scale, top, width, map_bottom)
