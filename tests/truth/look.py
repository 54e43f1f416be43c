"""A contact sheet for a human: random samples, their frames, the grid around the agent, the text.

    python -m tests.truth.look artifacts [--n 10] [--seed 0] [--source instruct] [--out look.png]

One row per sample: the sample's frames in order (the current view last, outlined; a reference's
frame read from the steps), the reachable grid around the agent (north up; grey: unreachable,
the agent a red triangle pointing where it faces, the recommended cell magenta), and, wrapped
beside them, the episode's facts and the assistant's answer, with the checker's false claims in
red. The samples are drawn with a
seeded generator, two per response shape when there are enough, so every kind of sentence shows.
Like the checker, it imports nothing from `pipeline`.
"""

from __future__ import annotations

import argparse
import io
import random
import textwrap
from pathlib import Path
from typing import Any

import pyarrow.parquet as pq
from PIL import Image, ImageDraw, ImageFont

from tests.truth.checker import (
    HEADINGS,
    Grid,
    Params,
    World,
    check_sample,
    load_world,
    read_frames,
    read_samples,
    text_of,
)

FRAME = 220
CELL = 22
RADIUS = 4
TEXT_W = 760
PAD = 10
WRAP = 92


def pick(samples: list[dict[str, Any]], n: int, seed: int) -> list[dict[str, Any]]:
    """n samples, seeded; round-robin over the scenarios so rare shapes are not missed."""
    rng = random.Random(seed)
    by_shape: dict[str, list[dict[str, Any]]] = {}
    for s in samples:
        by_shape.setdefault(s["scenario"], []).append(s)
    pools = [rng.sample(v, len(v)) for _, v in sorted(by_shape.items())]
    out: list[dict[str, Any]] = []
    while len(out) < n and any(pools):
        for pool in pools:
            if pool and len(out) < n:
                out.append(pool.pop())
    return out


def grid_picture(grid: Grid, x: float, z: float, heading: int, goal: tuple[float, float]
                 ) -> Image.Image:
    side = (2 * RADIUS + 1) * CELL
    img = Image.new("RGB", (side, side), "white")
    draw = ImageDraw.Draw(img)
    ci, cj = grid.cell_of(x, z) or (0, 0)
    gi, gj = grid.cell_of(*goal) or (None, None)
    for di in range(-RADIUS, RADIUS + 1):
        for dj in range(-RADIUS, RADIUS + 1):
            i, j = ci + di, cj + dj
            left, top = (di + RADIUS) * CELL, (RADIUS - dj) * CELL
            fill = (235, 245, 235) if (i, j) in grid.reachable else (90, 90, 90)
            if (i, j) == (gi, gj):
                fill = (230, 60, 200)
            draw.rectangle([left, top, left + CELL - 1, top + CELL - 1], fill=fill,
                           outline=(200, 200, 200))
    ux, uz, _ = HEADINGS[heading]
    cx, cy = RADIUS * CELL + CELL / 2, RADIUS * CELL + CELL / 2
    tip = (cx + ux * CELL * 0.45, cy - uz * CELL * 0.45)
    back = [(cx - ux * CELL * 0.35 + s * uz * CELL * 0.35,
             cy + uz * CELL * 0.35 + s * ux * CELL * 0.35) for s in (1, -1)]
    draw.polygon([tip, *back], fill=(220, 30, 30))
    return img


def frame_tile(data: bytes | None) -> Image.Image:
    """A frame at tile size; a frame the steps do not hold is a grey tile."""
    if data is None:
        return Image.new("RGB", (FRAME, FRAME), (128, 128, 128))
    return Image.open(io.BytesIO(data)).convert("RGB").resize((FRAME, FRAME))


def row_picture(sample: dict[str, Any], world: World, params: Params,
                font: ImageFont.ImageFont,
                stored: dict[tuple[str, str], bytes] | None = None) -> Image.Image:
    """`stored`: the steps' frames by (episode, path), for the sample's references (images
    without bytes)."""
    episode = world.episodes[sample["episode_id"]]
    step = next(s for s in world.steps[sample["episode_id"]] if s.step == sample["step"])
    grid = world.grids[episode.house_id]
    stored = stored or {}
    frames = [frame_tile(im["bytes"] if im.get("bytes") is not None
                         else stored.get((sample["episode_id"], im.get("path") or "")))
              for im in sample["images"]]
    minimap = grid_picture(grid, step.x, step.z, step.rotation, (episode.goal_x, episode.goal_z))
    answer = text_of(next(m for m in sample["messages"] if m["role"] == "assistant"))
    false = [c for c in check_sample(sample, world, params) if not c.ok]
    head = (f"{sample['sample_id']}  [{sample['scenario']}]  find: {episode.target_type} at "
            f"({episode.target_x:.2f}, {episode.target_z:.2f}); recommended "
            f"({episode.goal_x:.2f}, {episode.goal_z:.2f}) {episode.goal_rotation}; now "
            f"({step.x:.2f}, {step.z:.2f}) {step.rotation}; target visible: {step.visible}")
    lines = [(t, "black") for t in textwrap.wrap(head, WRAP)] + [("", "black")]
    for para in answer.split("\n"):
        lines += [(t, (20, 60, 160)) for t in textwrap.wrap(para, WRAP)]
    for c in false:
        first = c.detail.split("\n")[0]
        lines += [(t, (200, 0, 0)) for t in textwrap.wrap(f"FALSE {c.kind}: {first}", WRAP)]
    line_h = font.getbbox("Ag")[3] + 4
    height = max(FRAME, minimap.height, len(lines) * line_h) + 2 * PAD
    width = PAD + 4 * (FRAME + PAD) + minimap.width + PAD + TEXT_W
    img = Image.new("RGB", (width, height), "white")
    draw = ImageDraw.Draw(img)
    for k, frame in enumerate(frames):
        left = PAD + k * (FRAME + PAD)
        img.paste(frame, (left, PAD))
        if k == len(frames) - 1:
            draw.rectangle([left - 2, PAD - 2, left + FRAME + 1, PAD + FRAME + 1],
                           outline=(220, 30, 30), width=3)
    map_left = PAD + 4 * (FRAME + PAD)
    img.paste(minimap, (map_left, PAD))
    text_left = map_left + minimap.width + PAD
    for k, (text, colour) in enumerate(lines):
        draw.text((text_left, PAD + k * line_h), text, fill=colour, font=font)
    draw.line([0, height - 1, width, height - 1], fill=(180, 180, 180))
    return img


def contact_sheet(artifacts: Path, n: int = 10, seed: int = 0, source: str = "instruct",
                  params_path: Path | None = None) -> Image.Image:
    artifacts = Path(artifacts)
    params = Params.load(params_path or artifacts.parent / "params.yaml")
    world = load_world(artifacts)
    path = artifacts / source / "samples.parquet"
    light = [{k: r[k] for k in ("sample_id", "scenario")} for r in
             pq.read_table(path, columns=["sample_id", "scenario"]).to_pylist()]
    chosen = {s["sample_id"] for s in pick(light, n, seed)}
    samples = [s for s in read_samples(path) if s["sample_id"] in chosen]
    stored = read_frames(artifacts, ((s["episode_id"], im["path"]) for s in samples
                                     for im in s["images"] if im.get("bytes") is None))
    font = ImageFont.load_default(size=15)
    rows = [row_picture(s, world, params, font, stored) for s in samples]
    sheet = Image.new("RGB", (max(r.width for r in rows), sum(r.height for r in rows)), "white")
    top = 0
    for r in rows:
        sheet.paste(r, (0, top))
        top += r.height
    return sheet


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.truth.look",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("artifacts", type=Path)
    parser.add_argument("--n", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--source", choices=["instruct", "postprocess"], default="instruct")
    parser.add_argument("--params", type=Path, default=None)
    parser.add_argument("--out", type=Path, default=Path("truth-look.png"))
    args = parser.parse_args(argv)
    sheet = contact_sheet(args.artifacts, args.n, args.seed, args.source, args.params)
    sheet.save(args.out)
    print(args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
