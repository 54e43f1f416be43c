"""A house's picture files, as the layout stage and `divscene show` write them: the top-down plan
(pipeline/pictures/house.py) as PNG and the whole house as GLB (pipeline/scene/house.py)."""

from __future__ import annotations

from pathlib import Path

from PIL import Image

from pipeline.pictures.house import draw_top_down
from pipeline.scene.house import house_glb
from schemas.house import House


def write_pictures(house: House, out_dir: Path, assets_dir: str | None = None) -> list[Path]:
    """<house_id>.png (top-down) and <house_id>.glb (the whole house) in out_dir."""
    out_dir.mkdir(parents=True, exist_ok=True)
    png = out_dir / f"{house.house_id}.png"
    Image.fromarray(draw_top_down(house)).save(png, optimize=False)
    glb = out_dir / f"{house.house_id}.glb"
    glb.write_bytes(house_glb(house, assets_dir))
    return [png, glb]
