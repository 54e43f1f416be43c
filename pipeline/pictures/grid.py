"""The grid picture: the top-down plan with a dot on every reachable cell."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from pipeline.grid import ReachableGrid
from pipeline.pictures.house import draw_top_down
from pipeline.pictures.projection import plan_canvas
from schemas.house import House

CELL_RGBA = (20, 150, 60, 200)
CELL_OUTLINE = (255, 255, 255, 255)


def grid_picture(house: House, grid: ReachableGrid) -> np.ndarray:
    """The top-down plan with a dot on every reachable cell (RGB, uint8)."""
    base = Image.fromarray(draw_top_down(house)).convert("RGBA")
    canvas = plan_canvas(house)
    radius = max(2.0, 0.22 * grid.cell_size * canvas.scale)
    overlay = Image.new("RGBA", base.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(overlay)
    for i, j in grid.cells():
        cx, cy = canvas.px(*grid.position_of(int(i), int(j)))
        draw.ellipse([cx - radius, cy - radius, cx + radius, cy + radius], fill=CELL_RGBA,
                     outline=CELL_OUTLINE)
    return np.asarray(Image.alpha_composite(base, overlay).convert("RGB"))


def write_grid_picture(house: House, grid: ReachableGrid, out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{house.house_id}_grid.png"
    Image.fromarray(grid_picture(house, grid)).save(path)
    return path
