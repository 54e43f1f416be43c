"""The episode picture: the path, start, goal and target on the grid picture, beside a strip of
the episode's frames."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from pipeline.episodes.base import EpisodeError
from pipeline.geometry import object_footprint
from pipeline.grid import ReachableGrid
from pipeline.pictures.grid import grid_picture
from pipeline.pictures.projection import plan_canvas
from pipeline.sim.coords import heading_xz
from schemas.episode import Episode, Step
from schemas.house import House

PATH_RGB = (230, 120, 0)
START_RGB = (0, 90, 255)
GOAL_RGB = (200, 0, 200)
TARGET_RGB = (230, 0, 0)
THUMB_PX = 200
THUMB_COLUMNS = 4
CAPTION_PX = 18


def _arrow(draw, to_px, x: float, z: float, rotation: int, length: float, rgb, width: int):
    dx, dz = heading_xz(rotation)
    x0, y0 = to_px(x, z)
    x1, y1 = to_px(x + dx * length, z + dz * length)
    draw.line([(x0, y0), (x1, y1)], fill=rgb, width=width)
    draw.ellipse([x1 - width, y1 - width, x1 + width, y1 + width], fill=rgb)


def episode_map(house: House, grid: ReachableGrid, episode: Episode,
                base: np.ndarray | None = None) -> np.ndarray:
    """The grid picture (`base`, when the house's is already drawn) with the target's
    footprint, the path, the start and the goal poses."""
    picture = Image.fromarray(grid_picture(house, grid) if base is None else base)
    canvas = plan_canvas(house)
    to_px = canvas.px
    draw = ImageDraw.Draw(picture)
    cell_px = grid.cell_size * canvas.scale
    width = max(2, int(cell_px / 5))
    target = next((o for o in house.objects if o.id == episode.target_object_id), None)
    if target is not None:
        corners = [to_px(x, z) for x, z in object_footprint(target).exterior.coords]
        draw.line(corners, fill=TARGET_RGB, width=width + 1)
    points = [to_px(*grid.position_of(c.i, c.j)) for c in episode.path]
    if len(points) > 1:
        draw.line(points, fill=PATH_RGB, width=width, joint="curve")
    for pose, rgb in ((episode.start, START_RGB), (episode.goal, GOAL_RGB)):
        cx, cy = to_px(pose.x, pose.z)
        r = max(4.0, cell_px * 0.35)
        draw.ellipse([cx - r, cy - r, cx + r, cy + r], fill=rgb)
        _arrow(draw, to_px, pose.x, pose.z, pose.rotation, grid.cell_size * 1.6, rgb, width)
    return np.asarray(picture.convert("RGB"))


def actions_text(n_actions: int) -> str:
    """How every picture counts actions: the final Done included, as `Episode.n_actions` and
    `EvalEpisode.actions` do (SEL's counts leave it out; the pictures say what was done)."""
    return f"{n_actions} actions (Done counted)"


def episode_title(episode: Episode) -> str:
    return (f"{episode.episode_id}  |  find: {episode.target_type}  |  "
            f"{actions_text(episode.n_actions)}, {episode.shortest_path_length_m:g} m  |  "
            "start blue, goal magenta, target red")


def frames_strip(steps: Sequence[Step], columns: int = THUMB_COLUMNS) -> np.ndarray:
    """The episode's frames as thumbnails in rows, each captioned with its step and action."""
    rows = max(1, -(-len(steps) // columns))
    cell_h = THUMB_PX + CAPTION_PX
    sheet = Image.new("RGB", (columns * THUMB_PX, rows * cell_h), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    font = ImageFont.load_default(size=13)
    for k, step in enumerate(steps):
        bgr = cv2.imdecode(np.frombuffer(step.image.bytes or b"", np.uint8), cv2.IMREAD_COLOR)
        if bgr is None:
            raise EpisodeError(f"episode {step.episode_id}: step {step.step} has no decodable "
                               "image")
        thumb = Image.fromarray(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)).resize(
            (THUMB_PX, THUMB_PX), Image.Resampling.BILINEAR)
        left, top = (k % columns) * THUMB_PX, (k // columns) * cell_h
        sheet.paste(thumb, (left, top + CAPTION_PX))
        seen = "  [target visible]" if step.target_visible else ""
        draw.text((left + 4, top + 2), f"{step.step}: {step.action}{seen}", fill=(0, 0, 0),
                  font=font)
    return np.asarray(sheet)


def episode_picture(house: House, grid: ReachableGrid, episode: Episode,
                    steps: Sequence[Step]) -> np.ndarray:
    """The map and the frame strip side by side, with a title line."""
    left = Image.fromarray(episode_map(house, grid, episode))
    right = Image.fromarray(frames_strip(steps))
    title_h = 30
    sheet = Image.new("RGB", (left.width + right.width + 20,
                                 title_h + max(left.height, right.height)), (255, 255, 255))
    sheet.paste(left, (0, title_h))
    sheet.paste(right, (left.width + 20, title_h))
    title = episode_title(episode)
    ImageDraw.Draw(sheet).text((10, 6), title, fill=(0, 0, 0),
                               font=ImageFont.load_default(size=16))
    return np.asarray(sheet)


def write_episode_picture(house: House, grid: ReachableGrid, episode: Episode,
                          steps: Sequence[Step], out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{episode.episode_id}.png"
    Image.fromarray(episode_picture(house, grid, episode, steps)).save(path)
    return path
