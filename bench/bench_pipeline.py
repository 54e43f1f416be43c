"""Every stage on a fixed sample, each in its own process (the stage's own entry point, as DVC
runs it, on a temporary params file and artifacts root), measured for wall time, CPU time and
peak memory; and the projected wall time of the full-scale profile (params-full.yaml).

The sample: `describe` and `assets` run at full scale (neither grows with the houses: the
asset library is the same for any number of them), every sample root reads that one library
(a link to it), and the other stages run on
`--houses` of its descriptions, evenly spaced, so the sample has the full run's mix of bare and
generated descriptions. The sample's split keeps a few valid/test houses, so that `eval` has
episodes. Pictures are off (a fixed cost of a few houses, not a per-item one).

Projection, at the same worker count, for a machine with no other load: each stage's CPU time
(all its processes) is fitted as fixed + per item x items through the two sample sizes
(`--small-houses` and `--houses`; the fixed part, the interpreter, imports and the pool's start,
is not scaled up), evaluated at the full-scale items and spread over the stage's workers. Items
at full scale come from params-full.yaml (houses; episodes = train houses x per_train_house +
eval houses x per_eval_house) and the sample's own ratios (frames per episode; samples =
frames). `describe` and `assets` are measured at full scale, not projected.

    .venv/bin/python -m bench.bench_pipeline [--houses 24] [--small-houses 8] [--workers 0]

Writes bench/results/pipeline.json. `make bench` (bench/run.py) runs this with the other
benchmarks and the 1-worker and memory comparisons.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

from bench.common import (
    Measurement,
    params_diff,
    run_measured,
    stage_command,
    tree_bytes,
    tree_digests,
    write_params,
)
from pipeline.config import REPO_ROOT, Params, load_params
from pipeline.hf_shards import shard_paths
from pipeline.local_backend import resolve_workers
from pipeline.parquet import count_rows, read_records, write_records
from pipeline.paths import Artifacts
from pipeline.profile import load_overlaid
from pipeline.publish.build import TIMINGS_ENV
from schemas.description import Description
from schemas.grid import GridRecord
from schemas.house import HouseRow

FULL_PROFILE = REPO_ROOT / "params-full.yaml"
RESULTS = Path(__file__).parent / "results" / "pipeline.json"
# dvc.yaml's order; describe and assets are measured at full scale, not on the sample
FULL_SCALE_STAGES = ("describe", "assets")
SAMPLE_STAGES = ("layout", "grid", "episodes", "instruct", "postprocess", "eval", "publish")
# Every sample stage is also run on a larger sample (--large-houses) and fitted through it and
# the sample: layout, grid and episodes warm per-process caches over their first houses (each
# library model is loaded, measured and prepared once per process), and the later stages' cost
# per item is below the noise of their fixed cost between 8 and 24 houses.
LARGE_STAGES = SAMPLE_STAGES
# layout alone on a still larger sample: its fixed CPU (about 25 s: the model matcher's
# candidate table, built by the stage and by each worker, the pictures, the imports) varies by
# several seconds run to run, and its cost a house (about 0.15 CPU s) moves the CPU by only
# about 10 s between 8 and 72 houses: a fit through those once gave 0.008 s a house and 36 s
# at full scale, where the real full build took 7.4 min
LAYOUT_HOUSES = 360
POOLED = {"layout", "grid", "episodes", "eval"}  # stages whose per-house work uses the pool
# publish runs each config in its own process (as many at once as workers): its projection is
# the serial rest plus the configs scheduled over the workers in the stage's order
SIDE_BY_SIDE = {"publish"}
# keys the full profile is meant to change; any other difference from params.yaml is reported
FULL_SCALE_KEYS = {"describe.n_houses", "layout.split.test_scene_types",
                   "layout.split.valid_houses", "episodes.per_train_house",
                   "episodes.per_eval_house"}
# valid/test houses in a sample of n: about one in eight, so eval has episodes at any size
EVAL_SHARE = {"test_scene_types": 12, "valid_houses": 24}
PAPER_FRAMES = 284_000


@dataclass
class StageRun:
    stage: str
    workers: int
    items: dict[str, int]  # what the stage produced (or consumed), by kind
    unit: str  # the kind of item the rate and the projection use
    measurement: Measurement
    output_bytes: int
    parts_cpu_s: dict[str, float] = field(default_factory=dict)  # publish: CPU s per config

    @property
    def rate(self) -> float:
        return self.items[self.unit] / max(self.measurement.wall_s, 1e-9)

    def as_dict(self) -> dict:
        return {"stage": self.stage, "workers": self.workers, "items": self.items,
                "unit": self.unit, "rate_per_s": round(self.rate, 3),
                "output_bytes": self.output_bytes, **asdict(self.measurement),
                **({"parts_cpu_s": self.parts_cpu_s} if self.parts_cpu_s else {})}


@dataclass
class PipelineRun:
    root: Path  # the artifacts root
    workers: int
    stages: list[StageRun] = field(default_factory=list)

    def get(self, name: str) -> StageRun | None:
        return next((s for s in self.stages if s.stage == name), None)

    def stage(self, name: str) -> StageRun:
        run = self.get(name)
        if run is None:
            raise KeyError(f"stage {name!r} was not run")
        return run


def full_profile() -> Params:
    return load_overlaid(REPO_ROOT / "params.yaml", FULL_PROFILE)


def profile_drift(full: Params, default: Params) -> dict[str, tuple[object, object]]:
    """Keys in which params-full.yaml differs from params.yaml beyond the full-scale ones."""
    return {k: v for k, v in params_diff(full, default).items() if k not in FULL_SCALE_KEYS}


def full_scale_counts(full: Params) -> dict[str, int]:
    """Houses by split and episodes of the full profile, if no house is rejected."""
    n = full.describe.n_houses
    eval_houses = full.layout.split.test_scene_types + full.layout.split.valid_houses
    train = n - eval_houses
    return {
        "descriptions": n, "houses": n, "train_houses": train, "eval_houses": eval_houses,
        "episodes": train * full.episodes.per_train_house
        + eval_houses * full.episodes.per_eval_house,
        "eval_episodes": eval_houses * full.episodes.per_eval_house,
    }


def with_workers(params: Params, workers: int) -> Params:
    return params.model_copy(update={
        "execution": params.execution.model_copy(update={"workers": workers})})


def sample_params(full: Params, n_houses: int, workers: int) -> Params:
    """The full profile on n_houses, a few of them valid/test, no pictures."""
    split = full.layout.split.model_copy(
        update={key: max(1, n_houses // per) for key, per in EVAL_SHARE.items()})
    return with_workers(full, workers).model_copy(update={
        "describe": full.describe.model_copy(update={"n_houses": n_houses}),
        "layout": full.layout.model_copy(update={"n_pictures": 0, "split": split}),
        "grid": full.grid.model_copy(update={"n_pictures": 0}),
        "episodes": full.episodes.model_copy(update={"n_pictures": 0}),
    })


def spaced(n_total: int, n: int) -> list[int]:
    """n evenly spaced indices of range(n_total), starting at 0."""
    if not 0 < n <= n_total:
        raise ValueError(f"cannot take {n} of {n_total} items")
    return [k * n_total // n for k in range(n)]


def sample_descriptions(full_root: Path, root: Path, n: int, spread: int | None = None) -> int:
    """Write the first n of `spread` (default n) evenly spaced descriptions of the full run
    under root; returns n. A smaller sample is thus the start of a larger one, and its houses
    (ids and seeds follow the index) are the larger sample's first n houses."""
    src = Artifacts(full_root).descriptions
    accepted = read_records(src / "accepted.parquet", Description)
    dst = Artifacts(root).stage_dir("descriptions")
    picks = spaced(len(accepted), spread or n)[:n]
    if len(picks) < n:
        raise ValueError(f"cannot take the first {n} of a sample of {spread}")
    write_records(dst / "accepted.parquet", Description, [accepted[i] for i in picks])
    for name in ("rejected.parquet", "metrics.json"):  # publish reads the describe metrics
        shutil.copyfile(src / name, dst / name)
    return n


def subset_houses(src_root: Path, dst_root: Path, n: int) -> None:
    """The first n houses of src_root and their grids (the episodes stage's inputs)."""
    src, dst = Artifacts(src_root), Artifacts(dst_root)
    rows = read_records(src.houses / "houses.parquet", HouseRow)[:n]
    keep = {r.house_id for r in rows}
    grids = [g for g in read_records(src.grid / "grids.parquet", GridRecord)
             if g.house_id in keep]
    write_records(dst.stage_dir("houses") / "houses.parquet", HouseRow, rows)
    write_records(dst.stage_dir("grid") / "grids.parquet", GridRecord, grids)


def count_items(stage: str, artifacts: Artifacts) -> tuple[dict[str, int], str]:
    """(items by kind, the unit of the rate) for a stage that has just run."""
    a = artifacts
    if stage == "describe":
        return {"descriptions": count_rows(a.descriptions / "accepted.parquet")}, "descriptions"
    if stage == "assets":
        return {"models": count_rows(a.assets / "index.parquet")}, "models"
    if stage == "layout":
        return {"houses": count_rows(a.houses / "houses.parquet")}, "houses"
    if stage == "grid":
        return {"grids": count_rows(a.grid / "grids.parquet")}, "grids"
    if stage == "episodes":
        frames = sum(count_rows(p) for p in shard_paths(a.episodes / "steps"))
        return {"episodes": count_rows(a.episodes / "episodes.parquet"),
                "frames": frames}, "episodes"
    if stage == "instruct":
        return {"samples": count_rows(a.instruct / "samples.parquet")}, "samples"
    if stage == "postprocess":
        return {"samples": count_rows(a.instruct / "samples.parquet"),
                "kept": count_rows(a.postprocess / "samples.parquet")}, "samples"
    if stage == "eval":
        runs = sum(count_rows(p) for p in sorted(a.eval.glob("*/episodes.parquet")))
        return {"eval_episodes": runs}, "eval_episodes"
    if stage == "publish":
        shards = sorted(a.publish.rglob("*.parquet"))
        frames = count_rows(a.instruct / "samples.parquet")
        return {"shards": len(shards), "samples": frames}, "samples"
    raise ValueError(f"unknown stage {stage!r}")


def _stage_output(stage: str, artifacts: Artifacts) -> Path:
    return {"describe": artifacts.descriptions, "assets": artifacts.assets,
            "layout": artifacts.houses,
            "grid": artifacts.grid}.get(stage, artifacts.root / stage)


def run_stage(stage: str, params: Params, root: Path) -> StageRun:
    """One stage in its own process on params (written beside root) and artifacts root."""
    params_path = write_params(root.parent / f"params-{stage}.yaml", params)
    timings = root.parent / f"timings-{stage}.json"
    timings.unlink(missing_ok=True)
    measurement = run_measured(stage_command(stage, params_path, root),
                               env={TIMINGS_ENV: str(timings)})
    artifacts = Artifacts(root)
    items, unit = count_items(stage, artifacts)
    pooled = stage in POOLED or stage in SIDE_BY_SIDE
    workers = resolve_workers(params.execution.workers) if pooled else 1
    parts = json.loads(timings.read_text())["config_cpu_s"] if timings.exists() else {}
    return StageRun(stage, workers, items, unit, measurement,
                    tree_bytes(_stage_output(stage, artifacts),
                               artifacts.episodes if stage == "publish" else None), parts)


def run_full_scale(full: Params, work: Path, workers: int) -> tuple[Path, list[StageRun]]:
    """describe and assets at full scale (their own root); returns the root and the measured
    runs. The samples link to this root's asset library (see `link_assets`)."""
    root = work / "full" / "artifacts"
    return root, [run_stage(stage, with_workers(full, workers), root)
                  for stage in FULL_SCALE_STAGES]


def link_assets(full_root: Path, root: Path) -> None:
    """The full-scale root's asset library under a sample root: layout matches against it and
    the renderer draws its models and textures, as in the full build."""
    link = Artifacts(root).assets
    link.parent.mkdir(parents=True, exist_ok=True)
    if not link.exists():
        link.symlink_to(Artifacts(full_root).assets.resolve(), target_is_directory=True)


def run_sample(full: Params, full_root: Path, root: Path, n_houses: int, workers: int,
               stages: tuple[str, ...] = SAMPLE_STAGES, spread: int | None = None
               ) -> PipelineRun:
    """The sample pipeline under root (a fresh directory whose parent holds the params), on
    the first n_houses of `spread` evenly spaced descriptions (see sample_descriptions)."""
    return run_side_by_side(full, full_root, [(root, workers)], n_houses, stages, spread)[0]


def larger_samples(full: Params, full_root: Path, work: Path, large_houses: int,
                   layout_houses: int, workers: int, say=lambda text: None
                   ) -> dict[str, PipelineRun]:
    """The larger samples some stages' fits go through, by their result key: LARGE_STAGES on
    `large_houses` ("large_stages"), layout alone on `layout_houses` ("layout_stages"); a
    size of 0 leaves its sample out. `say` is told each one as it starts."""
    runs = {}
    if large_houses:
        say(f"{', '.join(LARGE_STAGES)} on {large_houses} houses ...")
        runs["large_stages"] = run_sample(full, full_root, work / "large" / "artifacts",
                                          large_houses, workers, stages=LARGE_STAGES)
    if layout_houses:
        say(f"layout on {layout_houses} houses ...")
        runs["layout_stages"] = run_sample(full, full_root, work / "layout" / "artifacts",
                                           layout_houses, workers, stages=("layout",))
    return runs


def run_side_by_side(full: Params, full_root: Path, runs: list[tuple[Path, int]],
                     n_houses: int, stages: tuple[str, ...] = SAMPLE_STAGES,
                     spread: int | None = None) -> list[PipelineRun]:
    """The same sample under several (root, workers), stage by stage in turn, so that load
    from other processes on the machine hits them alike."""
    out = []
    for root, workers in runs:
        sample_descriptions(full_root, root, n_houses, spread)
        link_assets(full_root, root)
        out.append(PipelineRun(root, resolve_workers(workers)))
    for stage in stages:
        for (root, workers), run in zip(runs, out, strict=True):
            run.stages.append(run_stage(stage, sample_params(full, n_houses, workers), root))
    return out


def full_scale_items(full: Params, sample: PipelineRun) -> dict[str, int | None]:
    """Each stage's items (in its rate's unit) at full scale; frames from the sample's ratio."""
    counts = full_scale_counts(full)
    frames = full_scale_frames(full, sample)
    return {
        "describe": counts["descriptions"], "layout": counts["houses"],
        "assets": None,  # the library's models, whatever the houses: measured at full scale
        "grid": counts["houses"], "episodes": counts["episodes"], "instruct": frames,
        "postprocess": frames, "eval": counts["eval_episodes"] * len(full.eval.agents),
        "publish": frames,
    }


def full_scale_frames(full: Params, sample: PipelineRun) -> int:
    episodes = sample.stage("episodes").items
    return round(full_scale_counts(full)["episodes"] * episodes["frames"]
                 / max(1, episodes["episodes"]))


def fit(big: StageRun, small: StageRun | None, startup_cpu: float = 0.0
        ) -> tuple[float, float, str]:
    """(fixed CPU seconds, CPU seconds per item, how), from the stage's CPU time (all of its
    processes) at the two sample sizes: a line through both, so that the fixed cost
    (interpreter, imports, the pool's start) is not scaled up with the items. CPU time, not
    wall time: a small sample's wall time is dominated by load from other processes and by
    the last house's straggling. With one size, or a slope the noise made non-positive (the
    per-item cost is below the noise of the fixed one): the CPU time less `startup_cpu` (the
    stage process's own start, a part of the fixed cost), per item: an upper bound."""
    small_point = None if small is None else (small.items[small.unit], small.measurement.cpu_s)
    return fit_line((big.items[big.unit], big.measurement.cpu_s), small_point, startup_cpu)


def fit_line(big: tuple[int, float], small: tuple[int, float] | None,
             startup_cpu: float = 0.0) -> tuple[float, float, str]:
    """`fit` on (items, CPU seconds) points."""
    n2, c2 = big
    if small is not None:
        n1, c1 = small
        if n2 > n1 and c2 > c1:
            per_item = (c2 - c1) / (n2 - n1)
            return max(0.0, c2 - per_item * n2), per_item, "two sizes"
    fixed = min(startup_cpu, c2)
    return fixed, (c2 - fixed) / max(1, n2), "upper bound"


def startup_cpu(stage: str) -> float:
    """CPU seconds of a process that starts Python and imports the stage's module."""
    return run_measured([sys.executable, "-c", f"import stages.{stage}"]).cpu_s


def projected_seconds(fixed_cpu: float, per_item_cpu: float, items: int, workers: int) -> float:
    """Wall seconds on an otherwise idle machine: the CPU work spread over the stage's
    workers (a pool stage keeps them all busy: its CPU time is close to wall x workers)."""
    return (fixed_cpu + per_item_cpu * items) / workers


def side_by_side_seconds(big: StageRun, small: StageRun | None, items: int,
                         startup_cpu: float = 0.0) -> float:
    """Wall seconds of a stage whose parts (publish's configs) each run in their own process,
    as many at once as workers, handed out in the stage's order: the serial rest of its CPU
    (start, card, plots, manifest) plus the parts' makespan, each part's CPU and the rest
    fitted as `fit` fits a stage's."""
    n2 = big.items[big.unit]
    n1 = small.items[small.unit] if small is not None else 0
    small_parts = small.parts_cpu_s if small is not None else {}

    def at_full_scale(cpu_big: float, cpu_small: float | None, floor: float) -> float:
        fixed, per_item, _ = fit_line((n2, cpu_big),
                                      None if cpu_small is None else (n1, cpu_small), floor)
        return fixed + per_item * items

    rest_small = (small.measurement.cpu_s - sum(small_parts.values())
                  if small is not None and small_parts else None)
    seconds = at_full_scale(big.measurement.cpu_s - sum(big.parts_cpu_s.values()), rest_small,
                            startup_cpu)
    lanes = [0.0] * max(1, min(big.workers, len(big.parts_cpu_s)))
    for name, cpu in big.parts_cpu_s.items():  # the order the pool was handed them
        lanes[lanes.index(min(lanes))] += at_full_scale(cpu, small_parts.get(name), 0.0)
    return seconds + max(lanes)


def fit_pair(stage: str, sample: PipelineRun, small: PipelineRun | None,
             larger: Sequence[PipelineRun] = ()) -> tuple[StageRun, StageRun | None]:
    """(the larger run, the smaller run) a stage's fit goes through: the two largest of the
    samples that ran it (by its items)."""
    runs = [r.stage(stage) for r in (small, sample, *larger)
            if r is not None and r.get(stage) is not None]
    runs.sort(key=lambda run: run.items[run.unit])
    return runs[-1], (runs[-2] if len(runs) > 1 else None)


def projection(at_full_scale: list[StageRun], sample: PipelineRun, full: Params,
               small: PipelineRun | None = None, startup: dict[str, float] | None = None,
               larger: Sequence[PipelineRun] = ()) -> dict:
    """Each stage's projected full-scale seconds (see `fit` and `projected_seconds`); the
    `at_full_scale` runs (describe, assets) count as measured. `larger`: larger samples of
    some stages: of LARGE_STAGES, whose per-process caches (library models, match tables,
    textures) make a small sample's per-house cost too high, and of layout alone, whose cost a
    house is small beside its fixed cost (see LAYOUT_HOUSES); each stage's fit goes through
    its two largest samples."""
    items = full_scale_items(full, sample)
    rows = []
    pairs = [(run, None) for run in at_full_scale]
    pairs += [fit_pair(run.stage, sample, small, larger) for run in sample.stages]
    for run, smaller in pairs:
        fixed, per_item, how = fit(run, smaller, (startup or {}).get(run.stage, 0.0))
        n = items[run.stage]
        if n is None:
            n = run.items[run.unit]
        if n == run.items[run.unit]:
            how = "measured at full scale"
        scale = n / max(1, run.items[run.unit])
        if how == "measured at full scale":
            seconds = run.measurement.wall_s
        elif run.parts_cpu_s:
            seconds = side_by_side_seconds(run, smaller, n, (startup or {}).get(run.stage, 0.0))
            how += ", configs side by side"
        else:
            seconds = projected_seconds(fixed, per_item, n, run.workers)
        rows.append({
            "stage": run.stage, "unit": run.unit, "workers": run.workers,
            "full_scale_items": n, "fit": how, "fixed_cpu_s": round(fixed, 2),
            "cpu_s_per_item": round(per_item, 6),
            "projected_s": round(seconds, 1),
            "projected_output_gb": round(run.output_bytes * scale / 2**30, 2),
        })
    counts = full_scale_counts(full)
    episodes = sample.stage("episodes").items
    return {
        "counts": {**counts, "frames": full_scale_frames(full, sample),
                   "paper_frames": PAPER_FRAMES,
                   "frames_per_episode": round(episodes["frames"] / episodes["episodes"], 2)},
        "stages": rows,
        "total_s": round(sum(r["projected_s"] for r in rows), 1),
        "total_output_gb": round(sum(r["projected_output_gb"] for r in rows), 2),
    }


def compare_outputs(a: Path, b: Path) -> dict:
    """Files under two artifacts roots: which differ, which exist in only one."""
    da, db = tree_digests(a), tree_digests(b)
    return {
        "files": len(da),
        "identical": da == db,
        "different": sorted(k for k in da.keys() & db.keys() if da[k] != db[k]),
        "only_in_one": sorted(da.keys() ^ db.keys()),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--houses", type=int, default=24)
    parser.add_argument("--small-houses", type=int, default=8,
                        help="the second sample size, for each stage's fixed cost")
    parser.add_argument("--large-houses", type=int, default=72,
                        help="the larger sample of LARGE_STAGES (0: none)")
    parser.add_argument("--layout-houses", type=int, default=LAYOUT_HOUSES,
                        help="the sample of layout alone (0: none)")
    parser.add_argument("--workers", type=int, default=0, help="0: all cores")
    args = parser.parse_args()
    full = full_profile()
    with tempfile.TemporaryDirectory(prefix="divscene-bench-") as tmp:
        work = Path(tmp)
        full_root, at_full_scale = run_full_scale(full, work, args.workers)
        sample = run_sample(full, full_root, work / "sample" / "artifacts", args.houses,
                            args.workers)
        small = run_sample(full, full_root, work / "small" / "artifacts", args.small_houses,
                           args.workers, spread=args.houses)
        larger = list(larger_samples(full, full_root, work, args.large_houses,
                                     args.layout_houses, args.workers).values())
        startup = {stage: startup_cpu(stage) for stage in SAMPLE_STAGES}
    result = {
        "houses": args.houses,
        "small_houses": args.small_houses,
        "stages": [s.as_dict() for s in at_full_scale] + [s.as_dict() for s in sample.stages],
        "small_stages": [s.as_dict() for s in small.stages],
        "large_houses": args.large_houses,
        "large_stages": [s.as_dict() for r in larger for s in r.stages],
        "projection": projection(at_full_scale, sample, full, small, startup, larger),
        "profile_drift": profile_drift(full, load_params()),
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    print(json.dumps(result["projection"], indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
