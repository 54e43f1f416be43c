"""The dataset card, README.md: the Hub's YAML header and a body generated from the run."""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Iterator
from pathlib import Path, PurePosixPath
from string import Template
from typing import Any

import pyarrow as pa
import yaml

from pipeline.hf_features import yaml_features
from pipeline.paper import card_numbers
from pipeline.paths import METRICS_FILE
from pipeline.publish.shards import DEFAULT_CONFIG, SPLIT_ORDER, ConfigResult
from pipeline.publish.stats import RunStats, action_rows
from pipeline.publish.views import View
from schemas.vocab import TRAIN

TEMPLATES = Path(__file__).parent / "templates"
NA = "n/a"
MAX_METRIC_ROWS = 40


def card_data() -> dict[str, Any]:
    return {**yaml.safe_load((TEMPLATES / "card.yaml").read_text()), "paper": card_numbers()}


def fmt(value: Any) -> str:
    """A table cell: numbers with separators, floats to 2 decimals, missing as n/a."""
    if value is None:
        return NA
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return f"{value:,}"
    if isinstance(value, float):
        return f"{value:,.2f}"
    return str(value).replace("|", "\\|").replace("\n", " ")


def _ratio(total: float, n: int) -> float | None:
    return total / n if n else None


def _size_category(n: int) -> str:
    for limit, name in [(1_000, "n<1K"), (10_000, "1K<n<10K"), (100_000, "10K<n<100K"),
                        (1_000_000, "100K<n<1M"), (10_000_000, "1M<n<10M")]:
        if n < limit:
            return name
    return "10M<n<100M" if n < 100_000_000 else "n>1T"


def data_files(result: ConfigResult, split: str) -> str:
    """The glob of a config's split: `data/<config>/<split>-*.parquet`, or the folder of the
    config it shares its files with (`share_identical_splits`)."""
    folder = PurePosixPath(result.shards[split][0].path).parent
    return f"{folder}/{split}-*.parquet"


def front_matter(results: list[ConfigResult], file_sizes: dict[str, int],
                 license_id: str | list[str], data: dict[str, Any]) -> dict[str, Any]:
    """The YAML header: configs with their data files, and dataset_info per config."""
    configs, infos = [], []
    for r in results:
        name = r.spec.name
        entry: dict[str, Any] = {"config_name": name}
        if name == DEFAULT_CONFIG:
            entry["default"] = True
        entry["data_files"] = [{"split": s, "path": data_files(r, s)} for s in r.splits]
        if r.view is not None:  # a view or its base: neither shows the view's flag
            entry["columns"] = r.columns
        if r.is_view:
            entry["filters"] = r.view.filters
        configs.append(entry)
        splits = [{"name": s, "num_bytes": r.num_bytes(s), "num_examples": r.rows(s)}
                  for s in r.splits]
        infos.append({
            "config_name": name,
            "features": yaml_features(pa.schema([r.schema.field(c) for c in r.columns])),
            "splits": splits,
            "download_size": file_sizes.get(name, 0),
            "dataset_size": sum(s["num_bytes"] for s in splits),
        })
    largest = max((sum(r.rows(s) for s in r.splits) for r in results), default=0)
    return {
        "license": license_id,
        "language": data["language"],
        "pretty_name": data["pretty_name"],
        "task_categories": data["task_categories"],
        "tags": data["tags"],
        "size_categories": [_size_category(largest)],
        "configs": configs,
        "dataset_info": infos,
    }


def _lookup(tree: dict[str, Any], dotted: str) -> Any:
    node: Any = tree
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def read_metrics(path: Path) -> dict[str, Any] | None:
    """A stage's metrics.json, or None when it is missing or unreadable (the card says n/a)."""
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _flatten(data: dict[str, Any], prefix: str = "") -> Iterator[tuple[str, Any]]:
    for key in sorted(data, key=str):
        value = data[key]
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            yield from _flatten(value, name + ".")
        elif isinstance(value, list):
            yield name, f"list of {len(value)}"
        else:
            yield name, value


def stage_metrics_section(artifacts_root: Path, stages: list[list[str]]) -> str:
    """One collapsed table per stage; the paper's reference numbers some stages repeat are left
    out (the tables above show them)."""
    parts = []
    for directory, title in stages:
        data = read_metrics(artifacts_root / directory / METRICS_FILE)
        if data is None:
            parts.append(f"- {title}: {NA} (no readable `{directory}/metrics.json`)")
            continue
        rows = [(k, v) for k, v in _flatten(data) if not k.split(".")[0].startswith("paper")]
        lines = [f"<details><summary>{title}</summary>\n", "| metric | value |", "|---|---|"]
        lines += [f"| {fmt(k)} | {fmt(v)} |" for k, v in rows[:MAX_METRIC_ROWS]]
        if len(rows) > MAX_METRIC_ROWS:
            lines.append(f"| ... | {len(rows) - MAX_METRIC_ROWS} more in metrics.json |")
        parts.append("\n".join(lines) + "\n\n</details>")
    return "\n\n".join(parts)


def _houses_table(stats: RunStats, paper: dict[str, Any]) -> str:
    h = stats.houses
    per_split = " / ".join(fmt(h.per_split.get(s, 0)) for s in SPLIT_ORDER)
    paper_split = " / ".join(fmt(paper["houses_per_split"].get(s)) for s in SPLIT_ORDER)
    rows = [
        ("houses", fmt(h.houses), fmt(paper["houses"])),
        ("houses per split (train / validation / test)", per_split, paper_split),
        ("scene types", fmt(len({s for _, s in h.scene_types})), fmt(paper["scene_types"])),
        ("rooms per house", fmt(_ratio(h.rooms, h.houses)), fmt(paper["rooms_per_house"])),
        ("room size (m²)", fmt(_ratio(h.floor_area_m2, h.rooms)), fmt(paper["room_size_m2"])),
        ("object types per house", fmt(_ratio(h.object_types_per_house, h.houses)),
         fmt(paper["object_types_per_house"])),
        ("objects per house", fmt(_ratio(h.objects, h.houses)), fmt(paper["objects_per_house"])),
        ("object types (distinct names)", fmt(len(h.object_names)),
         fmt(paper["distinct_object_types"])),
        ("catalogue base types", fmt(len(h.object_types)), NA),
    ]
    return "\n".join(f"| {a} | {b} | {c} |" for a, b, c in rows)


def _episodes_table(stats: RunStats) -> str:
    e, steps = stats.episodes, stats.steps
    lines = []
    for split in [*SPLIT_ORDER, "all"]:
        if split == "all":
            n, n_steps = e.episodes, sum(steps.per_split.values())
            actions, metres = sum(e.actions_per_split.values()), sum(e.length_m_per_split.values())
        else:
            n, n_steps = e.per_split.get(split, 0), steps.per_split.get(split, 0)
            actions, metres = e.actions_per_split.get(split, 0), e.length_m_per_split.get(split, 0)
        lines.append(f"| {split} | {fmt(n)} | {fmt(n_steps)} | {fmt(_ratio(actions, n))} | "
                     f"{fmt(_ratio(metres, n))} |")
    return "\n".join(lines)


def _actions_table(stats: RunStats, paper: dict[str, Any]) -> str:
    """Before post-processing over every split; after it, the train split only, as the paper's
    after-column is (only train is downsampled; validation and test keep every MoveAhead)."""
    before = {a: (n, p) for a, n, p in action_rows(stats.samples["sft_full"].actions)}
    after = {a: (n, p) for a, n, p in
             action_rows(stats.samples["sft"].actions_per_split.get(TRAIN, Counter()))}
    lines = []
    for action in dict.fromkeys([*before, *after]):
        nb, pb = before.get(action, (0, 0.0))
        na, pa = after.get(action, (0, 0.0))
        lines.append(f"| {action} | {fmt(nb)} | {fmt(pb)} | {fmt(paper['before'].get(action))} | "
                     f"{fmt(na)} | {fmt(pa)} | {fmt(paper['after'].get(action))} |")
    return "\n".join(lines)


def _configs_table(results: list[ConfigResult], data: dict[str, Any]) -> str:
    lines = []
    for r in results:
        counts = " | ".join(fmt(r.rows(s)) for s in SPLIT_ORDER)
        files = sum(len(v) for v in r.shards.values())
        lines.append(f"| `{r.spec.name}` | {fmt(data['configs'].get(r.spec.name))} | {counts} | "
                     f"{files} |")
    return "\n".join(lines)


def _shared_note(results: list[ConfigResult]) -> str:
    """One sentence per split published once for two configs (`share_identical_splits`), or
    per view read from its base's files (`pipeline/publish/views.py`)."""
    notes = []
    for r in results:
        if r.is_view:
            assert r.view is not None
            notes.append(_view_note(r.view))
            continue
        for split in r.splits:
            owner = PurePosixPath(r.shards[split][0].path).parent.name
            if owner != r.spec.name:
                notes.append(f"`{r.spec.name}`'s `{split}` is byte for byte `{owner}`'s, so it "
                             f"is stored once: the header's `data_files` name "
                             f"`{data_files(r, split)}` for both configs.")
    return "".join(f" {n}" for n in notes)


def _view_note(view: View) -> str:
    return (f"`{view.config}`'s rows are `{view.base}`'s rows that post-processing kept, in the "
            f"same order, so `{view.config}` has no files of its own: `{view.base}`'s files "
            f"carry one more boolean column, `{view.column}`, and the header's `{view.config}` "
            f"entry names `{view.base}`'s files with `filters: [[{view.column}, ==, true]]`; "
            f"both entries list their `columns`, so `datasets` shows neither config the flag "
            f"(`filters` needs `datasets` 3.2.0 or later: an older one ignores the key and "
            f"streams `{view.base}`'s rows as `{view.config}`'s). "
            f"A reader that takes the files without the header (pyarrow, polars, DuckDB) sees "
            f"`{view.base}`'s rows and the `{view.column}` column: `WHERE {view.column}` gives "
            f"`{view.config}`'s rows.")


def _polars_example(results: list[ConfigResult]) -> str:
    """The card's polars lines for sft's train split: its own files, or its base's filtered."""
    view = next((r.view for r in results if r.is_view and r.spec.name == DEFAULT_CONFIG), None)
    if view is None:
        return (f'samples = pl.scan_parquet("divscene/data/{DEFAULT_CONFIG}/train-*.parquet")\n'
                'samples.group_by("action").len().collect()')
    return (f'samples = pl.scan_parquet("divscene/data/{view.base}/train-*.parquet")\n'
            f'samples.filter(pl.col("{view.column}")).group_by("action").len().collect()'
            f'  # {view.config}\'s rows')


def _param(value: Any) -> str:
    """A param as written in params.yaml: floats without padding, missing as n/a."""
    if isinstance(value, float):
        return f"{value:g}"
    return fmt(value)


def _params_table(hashed: dict[str, Any], summary: list[list[str]]) -> str:
    return "\n".join(f"| {label} | `{key}` | {_param(_lookup(hashed, key))} |"
                     for key, label in summary)


def pictures_section(frames: list[tuple[int, str]], episode_id: str | None,
                     episode_picture: tuple[str, str] | None,
                     house_picture: tuple[str, str] | None) -> str:
    """Markdown for the example frames and the (id, file name) of the episode and house pictures."""
    parts = []
    if frames:
        cells = " ".join(f"![step {step}](images/{name})" for step, name in frames)
        parts.append(f"Frames of episode `{episode_id}` (steps "
                     f"{', '.join(str(s) for s, _ in frames)}):\n\n{cells}")
    if episode_picture:
        shown, name = episode_picture
        parts.append(f"Episode `{shown}` on the top-down grid:\n\n"
                     f"![Episode {shown}](images/{name})")
    if house_picture:
        shown, name = house_picture
        parts.append(f"House `{shown}` from above:\n\n![House {shown}](images/{name})")
    return "\n\n".join(parts) if parts else f"{NA} (no frames or pictures in this run)"


def render_card(*, results: list[ConfigResult], stats: RunStats, file_sizes: dict[str, int],
                hashed: dict[str, Any], params_digest: str, version: str,
                license_id: str | list[str], image_rows: str, rows: int, plots: dict[str, str],
                pictures: str, artifacts_root: Path, licence_text: str = "",
                project: str = "divscene") -> str:
    data = card_data()
    paper = data["paper"]
    header = yaml.safe_dump(front_matter(results, file_sizes, license_id, data), sort_keys=False,
                            allow_unicode=True, width=1000)
    totals = {r.spec.name: sum(r.rows(s) for s in r.splits) for r in results}
    body = Template((TEMPLATES / "card.md").read_text()).substitute(
        pretty_name=data["pretty_name"],
        houses=fmt(totals.get("houses", 0)),
        episodes=fmt(totals.get("episodes", 0)),
        steps=fmt(totals.get("steps", 0)),
        sft=fmt(totals.get("sft", 0)),
        sft_full=fmt(totals.get("sft_full", 0)),
        split_header=" | ".join(SPLIT_ORDER),
        split_rule="|".join(["---"] * len(SPLIT_ORDER)),
        configs_table=_configs_table(results, data),
        shared_note=_shared_note(results),
        polars_example=_polars_example(results),
        image_rows=image_rows,
        rows=fmt(rows),
        params_hash=params_digest,
        code_version=version,
        params_table=_params_table(hashed, data["params_summary"]),
        params_yaml=yaml.safe_dump(hashed, sort_keys=True, allow_unicode=True),
        houses_table=_houses_table(stats, paper["houses"]),
        episodes_table=_episodes_table(stats),
        target_types=fmt(len(stats.episodes.target_types)),
        paper_target_types=fmt(paper["episodes"]["target_types"]),
        paper_episodes=fmt(paper["episodes"]["episodes"]),
        actions_table=_actions_table(stats, paper["actions"]),
        plot_actions=plots["actions"],
        plot_scene_types=plots["scene_types"],
        plot_target_types=plots["target_types"],
        plot_path_length=plots["path_length"],
        stage_metrics=stage_metrics_section(artifacts_root, data["stage_metrics"]),
        pictures=pictures,
        licence_section=licence_text,
        project=project,
        citation=(TEMPLATES / "citation.bib").read_text(),
    )
    return f"---\n{header}---\n\n{body}"
