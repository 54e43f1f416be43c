"""The card's plots, drawn with Pillow (no plotting library in the environment), and their data.

Each plot is a PNG under `images/` and a JSON list of rows for `dvc plots`. Drawing is plain
rectangles and text with Pillow's bundled font, so identical data gives identical bytes.
"""

from __future__ import annotations

from pathlib import Path

from PIL import Image, ImageDraw, ImageFont

from pipeline.io import write_json
from pipeline.publish.stats import (
    RunStats,
    action_rows,
    path_histogram,
    top_scene_types,
    top_targets,
)
from schemas.vocab import TRAIN

PALETTE = ["#4C72B0", "#DD8452", "#55A868", "#C44E52", "#8172B3", "#937860", "#DA8BC3",
           "#8C8C8C", "#CCB974", "#64B5CD"]
WIDTH = 900
BAR_H = 18
MARGIN = 16


def _font(size: int) -> ImageFont.FreeTypeFont:
    return ImageFont.load_default(size=size)


def _text_w(draw: ImageDraw.ImageDraw, text: str, font: ImageFont.FreeTypeFont) -> float:
    return draw.textlength(text, font=font)


def _fit(draw: ImageDraw.ImageDraw, text: str, font: ImageFont.FreeTypeFont, px: float) -> str:
    if _text_w(draw, text, font) <= px:
        return text
    while text and _text_w(draw, text + "...", font) > px:
        text = text[:-1]
    return text + "..."


def _save(image: Image.Image, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    image.save(path, format="PNG", optimize=False)


def horizontal_bars(rows: list[tuple[str, float]], title: str, path: Path,
                    colours: list[str] | None = None, legend: list[tuple[str, str]] | None = None,
                    fmt: str = "{:g}") -> None:
    """One labelled bar per row; `colours` per row, `legend` as (label, colour)."""
    font, title_font = _font(13), _font(16)
    legend = legend or []
    height = MARGIN * 3 + 24 + BAR_H * max(len(rows), 1) + (22 if legend else 0)
    image = Image.new("RGB", (WIDTH, height), "white")
    draw = ImageDraw.Draw(image)
    draw.text((MARGIN, MARGIN), title, fill="black", font=title_font)
    label_w = 300
    top = MARGIN * 2 + 24
    if legend:
        x = MARGIN
        for label, colour in legend:
            draw.rectangle([x, top + 3, x + 12, top + 15], fill=colour)
            draw.text((x + 16, top + 1), label, fill="black", font=font)
            x += 28 + _text_w(draw, label, font)
        top += 22
    peak = max((v for _, v in rows), default=0) or 1
    bar_room = WIDTH - label_w - MARGIN * 2 - 60
    for k, (label, value) in enumerate(rows):
        y = top + k * BAR_H
        draw.text((MARGIN, y + 2), _fit(draw, label, font, label_w - 8), fill="black", font=font)
        length = bar_room * value / peak
        colour = colours[k] if colours else PALETTE[0]
        draw.rectangle([label_w, y + 2, label_w + max(length, 1), y + BAR_H - 3], fill=colour)
        draw.text((label_w + length + 6, y + 2), fmt.format(value), fill="black", font=font)
    _save(image, path)


def vertical_bars(labels: list[str], series: dict[str, list[float]], title: str, y_label: str,
                  path: Path) -> None:
    """Grouped vertical bars: one group per label, one bar per series."""
    font, title_font = _font(13), _font(16)
    height = 420
    image = Image.new("RGB", (WIDTH, height), "white")
    draw = ImageDraw.Draw(image)
    draw.text((MARGIN, MARGIN), title, fill="black", font=title_font)
    x = MARGIN
    for k, name in enumerate(series if len(series) > 1 else []):
        draw.rectangle([x, 48, x + 12, 60], fill=PALETTE[k % len(PALETTE)])
        draw.text((x + 16, 46), name, fill="black", font=font)
        x += 28 + _text_w(draw, name, font)
    left, right, top, bottom = 60, WIDTH - MARGIN, 80, height - 50
    draw.line([left, top, left, bottom], fill="black")
    draw.line([left, bottom, right, bottom], fill="black")
    draw.text((MARGIN, top - 18), y_label, fill="black", font=font)
    peak = max((v for values in series.values() for v in values), default=0) or 1
    group_w = (right - left) / max(len(labels), 1)
    bar_w = group_w * 0.8 / max(len(series), 1)
    for g, label in enumerate(labels):
        x0 = left + g * group_w + group_w * 0.1
        for k, values in enumerate(series.values()):
            h = (bottom - top - 16) * values[g] / peak
            bx = x0 + k * bar_w
            draw.rectangle([bx, bottom - h, bx + bar_w - 2, bottom], fill=PALETTE[k % 10])
            if len(labels) * len(series) <= 24:
                draw.text((bx, bottom - h - 15), f"{values[g]:g}", fill="black", font=_font(10))
        text = _fit(draw, label, font, group_w - 4)
        draw.text((x0 + (group_w * 0.8 - _text_w(draw, text, font)) / 2, bottom + 6), text,
                  fill="black", font=font)
    _save(image, path)


def write_plots(stats: RunStats, images_dir: Path, data_dir: Path,
                paper_actions: dict[str, dict[str, float]]) -> dict[str, str]:
    """Draw every plot; returns {name: PNG file name under images_dir}."""
    files = {}
    scenes = top_scene_types(stats.houses)
    categories = sorted({c for c, _, _ in scenes})
    colour_of = {c: PALETTE[k % len(PALETTE)] for k, c in enumerate(categories)}
    horizontal_bars([(s, n) for _, s, n in scenes],
                    "Top scene types under each category (houses)",
                    images_dir / "plot-scene-types.png",
                    colours=[colour_of[c] for c, _, _ in scenes],
                    legend=[(c, colour_of[c]) for c in categories])
    write_json(data_dir / "scene_types.json",
               [{"category": c, "scene_type": s, "houses": n} for c, s, n in scenes])
    files["scene_types"] = "plot-scene-types.png"

    targets = top_targets(stats.episodes)
    horizontal_bars([(t, n) for t, n in targets], "Most common target types (episodes)",
                    images_dir / "plot-target-types.png")
    write_json(data_dir / "target_types.json",
               [{"target_type": t, "episodes": n} for t, n in targets])
    files["target_types"] = "plot-target-types.png"

    before = {a: p for a, _, p in action_rows(stats.samples["sft_full"].actions)}
    # after post-processing: the train split, as the paper's (only train is downsampled)
    after = {a: p for a, _, p in action_rows(stats.samples["sft"].actions_per_split[TRAIN])}
    actions = list(dict.fromkeys([*before, *after]))
    series = {
        "before (this run)": [before.get(a, 0.0) for a in actions],
        "before (paper)": [paper_actions["before"].get(a, 0.0) for a in actions],
        "after, train (this run)": [after.get(a, 0.0) for a in actions],
        "after, train (paper)": [paper_actions["after"].get(a, 0.0) for a in actions],
    }
    vertical_bars(actions, series, "Action distribution before and after post-processing",
                  "% of samples", images_dir / "plot-actions.png")
    write_json(data_dir / "actions.json",
               [{"action": a, "series": name, "label": f"{a} ({name})", "share_pct": values[k]}
                for name, values in series.items() for k, a in enumerate(actions)])
    files["actions"] = "plot-actions.png"

    bins = path_histogram(stats.episodes)
    vertical_bars([f"{m:g}" for m, _ in bins], {"episodes": [float(n) for _, n in bins]},
                  "Shortest-path length (m)", "episodes", images_dir / "plot-path-length.png")
    write_json(data_dir / "path_length.json",
               [{"path_length_m": m, "episodes": n} for m, n in bins])
    files["path_length"] = "plot-path-length.png"
    return files
