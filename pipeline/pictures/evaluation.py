"""`divscene show eval AGENT EPISODE_ID`: the agent's path beside the shortest path, each drawn
on the house's top-down reachable grid (pipeline/pictures/grid.py's picture)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from pipeline.grid import ReachableGrid
from pipeline.pictures.episode import actions_text
from pipeline.pictures.grid import grid_picture
from pipeline.pictures.projection import plan_canvas
from pipeline.sim.coords import heading_xz
from schemas.episode import Episode, Pose
from schemas.eval import EvalEpisode
from schemas.house import House

SHORTEST_RGB = (30, 100, 230)
AGENT_RGB = (220, 60, 30)
START_RGB = (0, 0, 0)
TARGET_RGB = (250, 200, 0)
CAPTION_PX = 94
KEY = "black triangle: start pose; coloured triangle: end pose; yellow dot: the target"
GAP_PX = 20


def _polyline(draw: ImageDraw.ImageDraw, to_px: Callable, points: Sequence[tuple[float, float]],
              rgb: tuple[int, int, int], width: int) -> None:
    pixels = [to_px(x, z) for x, z in points]
    if len(pixels) > 1:
        draw.line(pixels, fill=rgb, width=width, joint="curve")


def _pose_marker(draw: ImageDraw.ImageDraw, to_px: Callable, pose: Pose,
                 rgb: tuple[int, int, int], size: float,
                 outline: tuple[int, int, int] | None = None) -> None:
    """A triangle at the pose pointing along its heading."""
    cx, cy = to_px(pose.x, pose.z)
    dx, dz = heading_xz(pose.rotation)
    fx, fy = dx, -dz  # image rows grow southwards
    tip = (cx + fx * size, cy + fy * size)
    left = (cx - fx * size * 0.6 - fy * size * 0.6, cy - fy * size * 0.6 + fx * size * 0.6)
    right = (cx - fx * size * 0.6 + fy * size * 0.6, cy - fy * size * 0.6 - fx * size * 0.6)
    draw.polygon([tip, left, right], fill=rgb, outline=outline)


def path_panel(base: Image.Image, to_px: Callable, cell_px: float,
               points: Sequence[tuple[float, float]], start: Pose, end: Pose,
               target_xz: tuple[float, float], rgb: tuple[int, int, int], caption: str
               ) -> Image.Image:
    """The base picture under a caption, with a path, its start and end poses and the target."""
    panel = Image.new("RGB", (base.width, base.height + CAPTION_PX), (255, 255, 255))
    panel.paste(base, (0, CAPTION_PX))
    draw = ImageDraw.Draw(panel)

    def shifted(x: float, z: float) -> tuple[float, float]:
        px, py = to_px(x, z)
        return px, py + CAPTION_PX

    _polyline(draw, shifted, points, rgb, max(3, int(cell_px * 0.25)))
    tx, ty = shifted(*target_xz)
    r = max(5.0, cell_px * 0.35)
    draw.ellipse([tx - r, ty - r, tx + r, ty + r], fill=TARGET_RGB, outline=(0, 0, 0), width=2)
    _pose_marker(draw, shifted, start, START_RGB, max(8.0, cell_px * 0.6))
    _pose_marker(draw, shifted, end, rgb, max(8.0, cell_px * 0.6), outline=(0, 0, 0))
    font = ImageFont.load_default(size=18)
    lines = [*caption.splitlines(), KEY]
    for k, line in enumerate(lines):
        draw.text((20, 10 + 24 * k), line, fill=rgb if k < len(lines) - 1 else (0, 0, 0),
                  font=font)
    return panel


def eval_captions(episode: Episode, result: EvalEpisode) -> tuple[str, str]:
    """The two panels' captions, counting actions as `show episode` does (Done counted)."""
    verdict = "success" if result.success else "failure"
    return (f"{episode.episode_id}: find the {episode.target_type}\nshortest path: "
            f"{actions_text(episode.n_actions)}, {episode.shortest_path_length_m:.2f} m",
            f"{result.agent}: {verdict} ({result.end_reason}), SPL {result.spl:.2f}, SEL "
            f"{result.sel:.2f}\n{actions_text(len(result.actions))}, "
            f"{result.agent_path_m:.2f} m, {result.n_failed_moves} blocked, "
            f"{result.n_unparsable} unparsable, {result.final_distance_m:.2f} m from the target")


def eval_picture(house: House, grid: ReachableGrid, episode: Episode, result: EvalEpisode
                 ) -> np.ndarray:
    """Two panels on the grid picture: the shortest path (left) and the agent's (right)."""
    base = Image.fromarray(grid_picture(house, grid))
    canvas = plan_canvas(house)
    to_px = canvas.px
    cell_px = grid.cell_size * canvas.scale
    shortest = [grid.position_of(c.i, c.j) for c in episode.path]
    agent = [(p.x, p.z) for p in result.trajectory]
    target = (episode.target_position.x, episode.target_position.z)
    shortest_caption, agent_caption = eval_captions(episode, result)
    gt = path_panel(base, to_px, cell_px, shortest, episode.start, episode.goal, target,
                    SHORTEST_RGB, shortest_caption)
    mine = path_panel(base, to_px, cell_px, agent, result.trajectory[0], result.final_pose,
                      target, AGENT_RGB, agent_caption)
    out = Image.new("RGB", (gt.width + GAP_PX + mine.width, gt.height), (255, 255, 255))
    out.paste(gt, (0, 0))
    out.paste(mine, (gt.width + GAP_PX, 0))
    return np.asarray(out)


def write_eval_picture(house: House, grid: ReachableGrid, episode: Episode, result: EvalEpisode,
                       out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{episode.episode_id}_{result.agent}.png"
    Image.fromarray(eval_picture(house, grid, episode, result)).save(path)
    return path
