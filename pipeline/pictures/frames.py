"""The contact sheet of Done frames (`divscene show frames`): the frame each episode ends on,
its target outlined and named, so anyone can judge the data by eye.

The frames are the stored step images; the outline comes from the target's segmentation, which
is not stored, so each house's world is rebuilt and the Done pose rendered again with its
mask (the renderer is deterministic: the same params give the same frame, which is checked,
and a frame that differs says so in its caption)."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import cv2
import numpy as np
import pyarrow as pa
from PIL import Image, ImageDraw, ImageFont

from pipeline.config import SimParams
from pipeline.hf_shards import shard_paths
from pipeline.parquet import RecordFileError, check_schema, iter_records
from pipeline.paths import Artifacts
from pipeline.pictures.show import load_house
from pipeline.progress import track
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from schemas.episode import Episode, Step
from schemas.vocab import DONE

OUTLINE_RGB = (255, 0, 255)
CAPTION_PX = 34
GAP_PX = 6


def pick_episodes(episodes: list[Episode], n: int, split: str | None) -> list[Episode]:
    """n episodes spread evenly over the (split's) episodes in id order."""
    pool = sorted((e for e in episodes if split is None or e.split == split),
                  key=lambda e: e.episode_id)
    if len(pool) <= n:
        return pool
    return [pool[round(k * (len(pool) - 1) / max(n - 1, 1))] for k in range(n)]


def done_steps(artifacts: Artifacts, episode_ids: set[str]) -> dict[str, Step]:
    """The Done step of each episode, streamed: a shard's ids and actions first (no frames),
    then only the row groups that hold a wanted Done step, one at a time, so memory holds one
    row group of frames and the steps kept, whatever the size of the shards."""
    out = {}
    for shard in shard_paths(artifacts.episodes / "steps"):
        pf = check_schema(shard, Step)
        for group in range(pf.metadata.num_row_groups):
            keys = pf.read_row_group(group, columns=["episode_id", "action"]).to_pydict()
            rows = [k for k, (episode, action) in enumerate(zip(keys["episode_id"],
                                                                keys["action"], strict=True))
                    if action == DONE and episode in episode_ids]
            if not rows:
                continue
            table = pf.read_row_group(group).take(rows)
            for row in table.to_pylist():
                out[row["episode_id"]] = Step.model_validate(row)
            del table
            pa.default_memory_pool().release_unused()  # the group's decoding buffers
    missing = sorted(episode_ids - set(out))
    if missing:
        raise RecordFileError(f"{artifacts.episodes / 'steps'}: no Done step for {missing[:3]}")
    return out


def outline(mask: np.ndarray, width: int = 2) -> np.ndarray:
    """The pixels within `width` of the mask's edge, outside it (so the object stays seen)."""
    grown = mask.copy()
    for _ in range(width):
        step = grown.copy()
        step[1:] |= grown[:-1]
        step[:-1] |= grown[1:]
        step[:, 1:] |= grown[:, :-1]
        step[:, :-1] |= grown[:, 1:]
        grown = step
    return grown & ~mask


def decode(step: Step) -> np.ndarray:
    bgr = cv2.imdecode(np.frombuffer(step.image.bytes or b"", np.uint8), cv2.IMREAD_COLOR)
    if bgr is None:
        raise RecordFileError(f"episode {step.episode_id}: the Done frame does not decode")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def outlined_frames(episodes: list[Episode], steps: dict[str, Step], artifacts: Artifacts,
                    sim: SimParams) -> list[tuple[Episode, np.ndarray, bool]]:
    """(episode, frame with its target outlined, whether the re-rendered frame matched)."""
    by_house: dict[str, list[Episode]] = defaultdict(list)
    for episode in episodes:
        by_house[episode.house_id].append(episode)
    drawn = {}
    for house_id, group in track(sorted(by_house.items()), "show frames: houses"):
        house = load_house(house_id, artifacts)
        with World(house, sim, assets=artifacts.run_assets(sim)) as world:
            camera = Camera(world)
            for episode in group:
                frame = camera.render(episode.goal, with_segmentation=True)
                stored = decode(steps[episode.episode_id])
                body = world.object_to_body[episode.target_object_id]
                picture = stored.copy()
                picture[outline(frame.segmentation == body)] = OUTLINE_RGB
                drawn[episode.episode_id] = (episode, picture,
                                             np.array_equal(frame.rgb, stored))
    return [drawn[e.episode_id] for e in episodes]


def contact_sheet(tiles: list[tuple[Episode, np.ndarray, bool]], columns: int) -> Image.Image:
    size = tiles[0][1].shape[0] if tiles else 300
    rows = max(1, -(-len(tiles) // columns))
    cell_w, cell_h = size + GAP_PX, size + CAPTION_PX + GAP_PX
    sheet = Image.new("RGB", (columns * cell_w, rows * cell_h), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    font = ImageFont.load_default(size=13)
    for k, (episode, picture, same) in enumerate(tiles):
        left, top = (k % columns) * cell_w, (k // columns) * cell_h
        sheet.paste(Image.fromarray(picture), (left, top))
        draw.text((left + 2, top + size + 2), episode.target_type[:40], fill=(0, 0, 0),
                  font=font)
        note = "" if same else "  (re-rendered frame differs)"
        draw.text((left + 2, top + size + 17), f"{episode.episode_id}{note}"[:48],
                  fill=(90, 90, 90), font=ImageFont.load_default(size=11))
    return sheet


def show_frames(artifacts: Artifacts, out_dir: Path, sim: SimParams, n: int = 24,
                split: str | None = None, columns: int = 6) -> list[Path]:
    """`divscene show frames`: frames.png, n Done frames with their targets outlined."""
    path = artifacts.episodes_file
    if not path.exists():
        raise RecordFileError(f"{path}: missing (run the episodes stage first)")
    episodes = pick_episodes(list(iter_records(path, Episode)), n, split)
    if not episodes:
        raise RecordFileError(f"{path}: no episodes" + (f" in split {split!r}" if split else ""))
    steps = done_steps(artifacts, {e.episode_id for e in episodes})
    tiles = outlined_frames(episodes, steps, artifacts, sim)
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / "frames.png"
    contact_sheet(tiles, columns).save(target)
    return [target]
