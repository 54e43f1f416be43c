"""Publishing a run: shards, pictures, plots, the card and the manifest, built in a staging dir.

The dataset root (`artifacts/publish`) and the plot data (`artifacts/publish_plots`) are built
beside their targets and swapped in only when everything succeeded, so a failed run leaves the
previous publication (or none), never a mix.
"""

from __future__ import annotations

import copy
import json
import multiprocessing
import os
import shutil
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import pyarrow.compute as pc
import pyarrow.parquet as pq
from PIL import Image

from pipeline.config import Params
from pipeline.frames import StepFrames
from pipeline.hf_shards import shard_paths, split_shards
from pipeline.io import fresh_temp_dir, replace_dir, sha256_file, write_json
from pipeline.local_backend import resolve_workers
from pipeline.manifest import MANIFEST_NAME, Manifest
from pipeline.paths import PublishSources
from pipeline.pictures.house import draw_top_down
from pipeline.progress import track
from pipeline.publish.card import card_data, pictures_section, render_card
from pipeline.publish.licences import licence_ids, licence_section, model_uses, used_textures
from pipeline.publish.manifest import build_manifest, code_version, hashed_params, params_hash
from pipeline.publish.plots import write_plots
from pipeline.publish.shards import (
    CONFIGS,
    STEPS,
    ConfigResult,
    ConfigSpec,
    config_layout,
    reuse_config,
    write_config,
)
from pipeline.publish.stats import RunStats, action_rows
from pipeline.publish.views import View, plan_view
from pipeline.scene.assets import source_checksums
from schemas.house import House

METRICS_NAME = "publish_metrics.json"
# a file to write each config's CPU seconds to (make bench's projection runs the configs side by
# side as the pool does); never under artifacts: times are not outputs
TIMINGS_ENV = "DIVSCENE_PUBLISH_TIMINGS"
PLOTS_DIR = "publish_plots"
N_EXAMPLE_FRAMES = 4
GITATTRIBUTES = "*.parquet filter=lfs diff=lfs merge=lfs -text\n" \
                "*.png filter=lfs diff=lfs merge=lfs -text\n" \
                "*.jpg filter=lfs diff=lfs merge=lfs -text\n"


class PublishError(RuntimeError):
    """The run cannot be published; the message names the config or file."""


def sources(spec: ConfigSpec, run: PublishSources) -> list[Path]:
    """The record files each config is published from."""
    return {
        "houses": lambda: [run.houses],
        "episodes": lambda: [run.episodes],
        "steps": lambda: shard_paths(run.steps),  # split after split
        "sft": lambda: [run.sft],
        "sft_full": lambda: [run.sft_full],
    }[spec.name]()


def _image_rows(params: Params) -> str:
    """The rows of a frames config's row group, as the card states them: `steps` has the
    episodes stage's (`episodes.steps_rows_per_group`), `sft` and `sft_full` publish's."""
    steps, samples = params.episodes.steps_rows_per_group, params.publish.image_rows_per_group
    return str(samples) if steps == samples else f"{steps} (`steps`) and {samples} (`sft`)"


def _step_files(run: PublishSources) -> dict[str, list[Path]]:
    """The steps' files per split; none when they are not one file set per split."""
    files = split_shards(run.steps)
    return {} if None in files else {str(k): v for k, v in files.items()}


def _image_ext(data: bytes) -> str:
    if data.startswith(b"\x89PNG"):
        return "png"
    if data.startswith(b"\xff\xd8"):
        return "jpg"
    return "bin"


def _example_frames(stats: RunStats, images: Path) -> list[tuple[int, str]]:
    frames = sorted(stats.steps.example_frames)
    if not frames:
        return []
    picks = sorted({round(k * (len(frames) - 1) / max(N_EXAMPLE_FRAMES - 1, 1))
                    for k in range(N_EXAMPLE_FRAMES)})
    written = []
    for k, index in enumerate(picks):
        step, data = frames[index]
        name = f"frame-{k}.{_image_ext(data)}"
        (images / name).write_bytes(data)
        written.append((step, name))
    return written


def _first_png(directory: Path) -> Path | None:
    found = sorted(directory.glob("*.png")) if directory.is_dir() else []
    return found[0] if found else None


def _house_picture(stats: RunStats, run: PublishSources, images: Path
                   ) -> tuple[str, str] | None:
    """(house id, file): the layout stage's first top-down picture, or one drawn from the
    first house when the stage wrote none."""
    name = "house-top-down.png"
    picture = _first_png(run.house_pictures)
    if picture is not None:
        shutil.copyfile(picture, images / name)
        return picture.stem, name
    if stats.houses.first_house_json is None:
        return None
    house = House.model_validate_json(stats.houses.first_house_json)
    Image.fromarray(draw_top_down(house)).save(images / name, format="PNG", optimize=False)
    return house.house_id, name


def _pictures(stats: RunStats, run: PublishSources, images: Path) -> str:
    images.mkdir(parents=True, exist_ok=True)
    frames = _example_frames(stats, images)
    episode = _first_png(run.episode_pictures)
    shown = None
    if episode is not None:
        shown = (episode.stem, "episode.png")
        shutil.copyfile(episode, images / "episode.png")
    house = _house_picture(stats, run, images)
    return pictures_section(frames, stats.steps.example_episode, shown, house)


def _parquet_info(results: list[ConfigResult]) -> dict[str, dict[str, Any]]:
    """Rows, config, split and schema of every shard; a file that several configs read is
    listed for the config that wrote it, `shared_with` the others (views after their base)."""
    info: dict[str, dict[str, Any]] = {}
    for r in sorted(results, key=lambda r: r.is_view):
        for split, shards in r.shards.items():
            for s in shards:
                if s.path in info:  # a split published once for several configs
                    info[s.path].setdefault("shared_with", []).append(r.spec.name)
                    continue
                info[s.path] = {"rows": s.rows, "config": r.spec.name, "split": split,
                                "schema_name": r.spec.model.SCHEMA_NAME,
                                "schema_version": r.spec.model.SCHEMA_VERSION}
    return info


def _metrics(results: list[ConfigResult], manifest: Manifest, stats: RunStats) -> dict[str, Any]:
    sizes = {f.path: f.size for f in manifest.files}
    configs = {
        r.spec.name: {split: {"rows": r.rows(split), "shards": len(shards),
                              "bytes": sum(sizes[s.path] for s in shards)}
                      for split, shards in r.shards.items()}
        for r in results
    }
    return {
        "params_hash": manifest.params_hash,
        "code_version": manifest.code_version,
        "files": len(manifest.files) + 1,
        # files that are the episodes stage's own (steps), linked, not written again
        "linked_files": sum(len(shards) for r in results if r.reused
                            for shards in r.shards.values()),
        "bytes": sum(sizes.values()),
        "configs": configs,
        "houses": stats.houses.houses,
        "episodes": stats.episodes.episodes,
        "target_types": len(stats.episodes.target_types),
        "actions_before_pct": {a: p for a, _, p in action_rows(stats.samples["sft_full"].actions)},
        "actions_after_pct": {a: p for a, _, p in action_rows(stats.samples["sft"].actions)},
    }


def _licences(params: Params, run: PublishSources) -> tuple[list[str], str]:
    """The card's `license` list and licence text: the project's own licence and that of every
    library model (credited one by one) and texture the published houses and frames show."""
    uses = model_uses(run.houses, run.assets)
    textures = used_textures(run.assets,
                             params.sim.draws_textures and bool(params.sim.textures_dir))
    own = params.publish.license
    return licence_ids(own, uses, textures), licence_section(own, _project(params), uses,
                                                             textures)


def _project(params: Params) -> str:
    url = params.publish.project_url
    return f"[divscene]({url})" if url else "divscene"


def _config(spec: ConfigSpec, params: Params, run: PublishSources, root: Path,
            stats: RunStats, view: View | None = None) -> tuple[ConfigResult, RunStats, float]:
    """One config's shards under root, observed into `stats`; (its result, the stats, the CPU
    seconds its process spent on it). A view's rows are counted, not written."""
    start = time.process_time()
    paths = sources(spec, run)
    layout = config_layout(spec, params)
    result = None
    if spec.name == STEPS:  # the episodes stage's files, when they are the published ones
        before = copy.deepcopy(stats.steps)
        result = reuse_config(spec, _step_files(run), root, layout, stats.observe)
        if result is None:  # other files: written here, their rows observed once
            stats.steps = before
    if result is None:
        frames = StepFrames(run.steps) if spec.references else None
        result = write_config(spec, paths, root, layout, stats.observe, frames, view)
    if not result.splits:
        names = ", ".join(str(p) for p in paths) or "no files"
        raise PublishError(f"config {spec.name}: no rows to publish ({names})")
    for shards in result.shards.values():  # hashed here, in the config's own process
        for shard in shards:
            shard.sha256 = sha256_file(root / shard.path)
    return result, stats, time.process_time() - start


def _config_quietly(*args: Any) -> tuple[ConfigResult, RunStats, float]:
    """`_config` in a pool worker: the parent shows one bar over the configs."""
    os.environ["DIVSCENE_NO_PROGRESS"] = "1"
    return _config(*args)


# the configs with frames first: with two workers, steps and sft_full (the largest) run side
# by side
LONGEST_FIRST = ("steps", "sft_full", "sft", "episodes", "houses")


def _write_configs(params: Params, run: PublishSources, root: Path,
                   stats: RunStats) -> list[ConfigResult]:
    """Every config's shards, each config in its own process when there are several workers
    (each writes its own files, so the bytes do not depend on the workers); the stats each
    config observed are taken back into `stats`. Results in CONFIGS order."""
    workers = min(resolve_workers(params.execution.workers), len(CONFIGS))
    specs = sorted(CONFIGS, key=lambda c: LONGEST_FIRST.index(c.name))
    views = plan_views(run)
    done: dict[str, ConfigResult] = {}
    cpu: dict[str, float] = {}
    if workers == 1:
        for c in specs:
            done[c.name], _, cpu[c.name] = _config(c, params, run, root, stats,
                                                   views.get(c.name))
    else:
        context = multiprocessing.get_context("forkserver")
        with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
            futures = {c.name: pool.submit(_config_quietly, c, params, run, root, stats,
                                           views.get(c.name))
                       for c in specs}
            for name in track([c.name for c in specs], "publish: configs"):
                done[name], seen, cpu[name] = futures[name].result()
                stats.take(seen, name)
    _write_timings(cpu)
    results = [done[c.name] for c in CONFIGS]
    share_identical_splits(results, root)
    attach_views(results, root)
    return results


def plan_views(run: PublishSources) -> dict[str, View]:
    """Each view that holds (pipeline/publish/views.py), under the names of both configs it
    joins: the view, whose rows are counted and not written, and its base, whose rows carry
    the flag."""
    views: dict[str, View] = {}
    names = {c.name: c for c in CONFIGS}
    for spec in CONFIGS:
        if spec.view_of is None:
            continue
        base = names[spec.view_of]
        view = plan_view(spec.name, sources(spec, run)[0], base.name, sources(base, run)[0],
                         spec.model)
        if view is not None:
            views[spec.name] = views[base.name] = view
    return views


def attach_views(results: list[ConfigResult], root: Path) -> None:
    """A view reads its base's files: each split of it gets the base's shards, after checking
    that the flag the base's files carry selects as many rows as the view counted."""
    by_name = {r.spec.name: r for r in results}
    for result in results:
        if not result.is_view:
            continue
        assert result.view is not None
        base = by_name[result.view.base]
        for split, own in result.sizes.items():
            shards = base.shards.get(split, [])
            flagged = sum(pc.sum(pq.read_table(root / s.path, columns=[result.view.column])
                                 .column(0)).as_py() or 0 for s in shards)
            if flagged != own.rows:
                raise PublishError(f"config {result.spec.name}: {split}: {base.spec.name}'s "
                                   f"files flag {flagged} rows `{result.view.column}`, the "
                                   f"config has {own.rows}")
            result.shards[split] = shards


def share_identical_splits(results: list[ConfigResult], root: Path) -> None:
    """A split whose shards are byte for byte those of the same split of an earlier config
    (sft_full's validation and test are sft's: post-processing changes train only) is published
    once: its own copies are deleted and it points at the earlier config's files, which the
    card's `data_files` and the manifest then name for both configs."""
    for k, result in enumerate(results):
        for split, shards in result.shards.items():
            digests = [s.sha256 for s in shards]
            owner = next((r for r in results[:k]
                          if [s.sha256 for s in r.shards.get(split, [])] == digests), None)
            if owner is None:
                continue
            for shard in shards:
                (root / shard.path).unlink()
            result.shards[split] = owner.shards[split]
        directory = root / "data" / result.spec.name
        if directory.is_dir() and not any(directory.iterdir()):
            directory.rmdir()


def _write_timings(cpu: dict[str, float]) -> None:
    """Each config's CPU seconds, in pool order, to the file TIMINGS_ENV names (if set)."""
    path = os.environ.get(TIMINGS_ENV)
    if path:
        Path(path).write_text(json.dumps({"order": list(cpu), "config_cpu_s": cpu}))


def _build(params: Params, run: PublishSources, root: Path, plots_dir: Path,
           version: str) -> dict[str, Any]:
    stats = RunStats(path_bin_m=params.sim.step_m)
    pictured = _first_png(run.episode_pictures)
    if pictured is not None:  # show the frames of the episode that has a picture
        stats.steps.example_episode = pictured.stem
    results = _write_configs(params, run, root, stats)
    data = card_data()
    images = root / "images"
    pictures = _pictures(stats, run, images)
    plots = write_plots(stats, images, plots_dir, data["paper"]["actions"])
    file_sizes = {r.spec.name: sum((root / s.path).stat().st_size
                                   for shards in r.shards.values() for s in shards)
                  for r in results}
    digest = params_hash(params)
    licence_list, licence_text = _licences(params, run)
    card = render_card(
        results=results, stats=stats, file_sizes=file_sizes, hashed=hashed_params(params),
        params_digest=digest, version=version, license_id=licence_list,
        image_rows=_image_rows(params), rows=params.publish.rows_per_group,
        plots=plots, pictures=pictures, artifacts_root=run.stages_root,
        licence_text=licence_text, project=_project(params),
    )
    (root / "README.md").write_text(card)
    (root / ".gitattributes").write_text(GITATTRIBUTES)
    manifest = build_manifest(root, digest, version, _parquet_info(results),
                              source_checksums(run.assets),
                              {s.path: s.sha256 for r in results
                               for shards in r.shards.values() for s in shards})
    write_json(root / MANIFEST_NAME, manifest.model_dump(mode="json", exclude_none=True))
    return _metrics(results, manifest, stats)


def publish_dataset(params: Params, run: PublishSources, root: Path, plots_dir: Path,
                    version: str | None = None) -> dict[str, Any]:
    """Publish the run's records under `root` (artifacts/publish) and the plots' data under
    `plots_dir` (artifacts/publish_plots); returns the stage metrics.

    `version` is the code version recorded in the manifest and card (default: `code_version()`,
    a digest of the code the stage declares).
    """
    version = version if version is not None else code_version()
    staging, plots_staging = fresh_temp_dir(root), fresh_temp_dir(plots_dir)
    try:
        metrics = _build(params, run, staging, plots_staging, version)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        shutil.rmtree(plots_staging, ignore_errors=True)
        raise
    replace_dir(staging, root)
    replace_dir(plots_staging, plots_dir)
    return metrics
