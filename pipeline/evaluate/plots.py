"""The eval stage's plot: SR, SPL and SEL of every agent per evaluation split, beside the paper's
Random row, as data for `dvc plots` (sr.json) and as a picture drawn here (sr.png), which
`dvc plots show` embeds as an image and so renders with no network (its vega plots load their
scripts from a CDN). Pillow's bundled font, plain rectangles: the same data, the same bytes."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from PIL import Image, ImageDraw, ImageFont

from pipeline.io import write_bytes, write_json
from pipeline.paper import random_agent
from schemas.vocab import EVAL_SPLITS

SCORES = ("sr", "spl", "sel")
OURS, PAPER = "#4C72B0", "#DD8452"
WIDTH, BAR_H, MARGIN, LABEL_W = 760, 18, 14, 230


def sr_rows(per_agent: Mapping[str, Mapping[str, Any]]) -> list[dict[str, Any]]:
    """One row per agent, split and score (ours), then the paper's Random row on the same
    splits: {agent, split, score, source, label, pct}."""
    rows = []
    paper = random_agent()
    for agent, metrics in sorted(per_agent.items()):
        for split in EVAL_SPLITS:
            entry = metrics.get("splits", {}).get(split)
            if entry is None:
                continue
            for score in SCORES:
                rows.append(_row(agent, split, score, "ours", entry[score]))
            if agent == "random" and split in paper:
                rows += [_row(agent, split, s, "paper", paper[split][s]) for s in SCORES]
    return rows


def _row(agent: str, split: str, score: str, source: str, pct: float) -> dict[str, Any]:
    label = f"{agent} {split} {score.upper()} ({'paper' if source == 'paper' else 'this run'})"
    return {"agent": agent, "split": split, "score": score, "source": source, "label": label,
            "pct": pct}


def draw(rows: list[dict[str, Any]], title: str) -> bytes:
    """Horizontal bars on a 0-100 scale, ours blue and the paper's orange, as PNG bytes."""
    import io

    font, title_font = ImageFont.load_default(size=13), ImageFont.load_default(size=15)
    top = MARGIN * 2 + 40
    image = Image.new("RGB", (WIDTH, top + BAR_H * max(len(rows), 1) + MARGIN), "white")
    d = ImageDraw.Draw(image)
    d.text((MARGIN, MARGIN), title, fill="black", font=title_font)
    for k, (name, colour) in enumerate((("this run", OURS), ("paper", PAPER))):
        x = MARGIN + k * 110
        d.rectangle([x, MARGIN + 24, x + 12, MARGIN + 36], fill=colour)
        d.text((x + 16, MARGIN + 22), name, fill="black", font=font)
    room = WIDTH - LABEL_W - MARGIN - 50
    for k, row in enumerate(rows):
        y = top + k * BAR_H
        d.text((MARGIN, y + 2), row["label"], fill="black", font=font)
        length = room * min(max(row["pct"], 0.0), 100.0) / 100.0
        colour = PAPER if row["source"] == "paper" else OURS
        d.rectangle([LABEL_W, y + 2, LABEL_W + max(length, 1), y + BAR_H - 3], fill=colour)
        d.text((LABEL_W + length + 6, y + 2), f"{row['pct']:g}", fill="black", font=font)
    out = io.BytesIO()
    image.save(out, format="PNG", optimize=False)
    return out.getvalue()


def write_eval_plots(directory: Path, per_agent: Mapping[str, Mapping[str, Any]]) -> None:
    """directory/sr.json (the rows) and directory/sr.png (their picture)."""
    rows = sr_rows(per_agent)
    write_json(Path(directory) / "sr.json", rows)
    write_bytes(Path(directory) / "sr.png",
                draw(rows, "Success (SR), SPL and SEL per split (%), beside the paper's Random"))
