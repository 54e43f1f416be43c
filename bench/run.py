"""`make bench`: every stage on a fixed sample, the full-scale projection, and the side-by-side
ratios, in one run.

1. The pipeline on the sample (bench/bench_pipeline.py): `describe` and `assets` at full scale
   (every sample reads that asset library), then the
   other stages on `--houses` houses, each stage in its own process, all cores; items per
   second and peak memory per stage; the projected wall time of params-full.yaml.
2. The same pipeline on 1 worker, on the same sample, each stage run right after its
   all-cores run (so that load from others hits both alike); the outputs compared byte for
   byte.
3. The pipeline on the sample's first `--small-houses` houses (all cores): the second point of each
   stage's fixed + per-item fit the projection uses, and the memory-flatness check (every
   stage's peak memory at both sample sizes; the episodes stage is the heaviest).
3b. every sample stage on `--large-houses` houses: the other point of their fit (layout, grid
   and episodes prepare each library model once per process, which a small sample pays per
   house; the later stages' per-item cost hides in the noise of their fixed cost at 8 houses).
3c. layout alone on `--layout-houses` houses: its fit goes through them and the large sample
   (its cost a house is small beside the noise of its fixed cost at 72 houses).
4. The episodes stage on the other renderer (if `sim.renderer` offers `raster`), on the small
   sample (the other is the slow one).
4b. The episodes stage's CPU per frame, this code beside the code of
   `bench_episodes.BASELINE_REF` on the sample's houses, one worker (bench/bench_episodes.py).
5. The ROUGE-L filter against the plain rouge-score loop (bench/bench_rouge.py), the planner
   against a plain BFS on the same graph (bench/bench_planner.py), and TinyRenderer against
   the rasteriser on a few sample houses (bench/bench_renderers.py, if present).
6. layout, grid and episodes on a few sample houses on the local backend and on a 2-node Ray
   cluster started with `ray start`, side by side: Ray's overhead per house
   (bench/bench_ray.py).

    .venv/bin/python -m bench.run [--houses 24] [--small-houses 8] [--large-houses 72]
        [--layout-houses 360]

Prints rich tables and writes bench/results/bench.json and bench/results/bench.md (the table
docs/benchmarks.md carries). Timings on a shared machine are noisy: ratios are measured in the
same run.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import get_args

import numpy as np
from rich.console import Console
from rich.table import Table

from bench import bench_episodes, bench_planner, bench_ray, bench_rouge
from bench.bench_pipeline import (
    LARGE_STAGES,
    LAYOUT_HOUSES,
    SAMPLE_STAGES,
    PipelineRun,
    StageRun,
    compare_outputs,
    fit,
    full_profile,
    full_scale_counts,
    larger_samples,
    link_assets,
    profile_drift,
    projected_seconds,
    projection,
    run_full_scale,
    run_sample,
    run_side_by_side,
    run_stage,
    sample_params,
    startup_cpu,
    subset_houses,
)
from bench.common import machine_info, machine_line
from pipeline.config import Params, SimParams, load_params
from pipeline.parquet import read_records
from pipeline.paths import Artifacts
from pipeline.planning import plan_shortest_path
from pipeline.reference.planning import bfs_reference
from schemas.house import House, HouseRow

RESULTS_DIR = Path(__file__).parent / "results"
ROUGE_N = 2_000  # candidates for our filter; the plain loop is measured on ROUGE_REF_N
ROUGE_REF_N = 1_000
RENDER_HOUSES = 3
RAY_HOUSES = 8  # the local backend beside a 2-node Ray cluster (bench/bench_ray.py)
RENDER_FRAMES = 20


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--houses", type=int, default=24)
    parser.add_argument("--small-houses", type=int, default=8)
    parser.add_argument("--large-houses", type=int, default=72,
                        help="the larger sample every sample stage is fitted through (0: none)")
    parser.add_argument("--layout-houses", type=int, default=LAYOUT_HOUSES,
                        help="the sample of layout alone, its fit's larger point (0: none)")
    args = parser.parse_args()
    if not 4 <= args.small_houses < args.houses:  # 4: the split's cap leaves an eval house
        parser.error("need 4 <= --small-houses < --houses")
    os.environ.setdefault("DIVSCENE_NO_PROGRESS", "1")
    console = Console(width=None if sys.stdout.isatty() else 150)
    result = run_all(args.houses, args.small_houses, console, args.large_houses,
                     args.layout_houses)
    RESULTS_DIR.mkdir(parents=True, exist_ok=True)
    (RESULTS_DIR / "bench.json").write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    (RESULTS_DIR / "bench.md").write_text(markdown(result))
    print_tables(result, console)
    console.print(f"wrote {RESULTS_DIR / 'bench.json'} and {RESULTS_DIR / 'bench.md'}")
    return 0 if result["workers_comparison"]["outputs"]["identical"] else 1


def run_all(houses: int, small_houses: int, console: Console, large_houses: int = 0,
            layout_houses: int = 0) -> dict:
    started = time.perf_counter()
    load_before = os.getloadavg()
    full = full_profile()
    result: dict = {"machine": machine_info(), "houses": houses, "small_houses": small_houses,
                    "large_houses": large_houses, "layout_houses": layout_houses,
                    "full_scale_counts": full_scale_counts(full),
                    "profile_drift": profile_drift(full, load_params())}
    with tempfile.TemporaryDirectory(prefix="divscene-bench-") as tmp:
        work = Path(tmp)
        console.print("describe and assets at full scale ...")
        full_root, at_full_scale = run_full_scale(full, work, 0)
        console.print(f"the pipeline on {houses} houses, all cores and 1 worker in turn ...")
        fast, slow = run_side_by_side(full, full_root, [(work / "all" / "artifacts", 0),
                                                        (work / "one" / "artifacts", 1)], houses)
        console.print(f"the pipeline on {small_houses} houses ...")
        small = run_sample(full, full_root, work / "small" / "artifacts", small_houses, 0,
                           spread=houses)
        result["stages"] = ([s.as_dict() for s in at_full_scale]
                            + [s.as_dict() for s in fast.stages])
        result["small_stages"] = [s.as_dict() for s in small.stages]
        by_key = larger_samples(full, full_root, work, large_houses, layout_houses, 0,
                                say=console.print)
        for key, run in by_key.items():
            result[key] = [s.as_dict() for s in run.stages]
        larger = list(by_key.values())
        startup = {stage: startup_cpu(stage) for stage in SAMPLE_STAGES}
        result["startup_cpu_s"] = {k: round(v, 2) for k, v in startup.items()}
        result["projection"] = projection(at_full_scale, fast, full, small, startup, larger)
        result["workers_comparison"] = workers_comparison(fast, slow)
        result["memory"] = memory_flatness(small, fast)
        console.print("episodes on the other renderer ...")
        result["renderer_episodes"] = renderer_episodes(full, fast, small, result["projection"],
                                                        work / "render")
        console.print("episodes CPU per frame, beside the code of "
                      f"{bench_episodes.BASELINE_REF} ...")
        result["episodes_cpu"] = bench_episodes.run(
            houses, small_houses, bench_episodes.BASELINE_REF, fast.root, work / "episodes-cpu")
        sample_houses = [r.house() for r in
                         read_records(fast.root / "houses" / "houses.parquet", HouseRow)]
        console.print(f"local backend and a 2-node Ray cluster on {RAY_HOUSES} houses ...")
        result["ray"] = bench_ray.run(RAY_HOUSES, Artifacts(full_root).assets)
        console.print("ROUGE-L filter, planner and renderers ...")
        result["rouge"] = rouge_ratio()
        result["planner"] = planner_ratio()
        # the sample's houses wear the full profile's library, kept until here
        result["renderers"] = renderer_ratio(sample_houses[:RENDER_HOUSES], Artifacts(full_root))
    result["bench_s"] = round(time.perf_counter() - started, 1)
    result["load_average"] = {"start": [round(v, 2) for v in load_before],
                              "end": [round(v, 2) for v in os.getloadavg()]}
    return result


def workers_comparison(fast: PipelineRun, slow: PipelineRun) -> dict:
    """Wall time per stage on all cores and on 1 worker, and the cores each run actually got
    (CPU seconds / wall seconds: under load from others, fewer than its workers)."""
    rows = []
    for a, b in zip(fast.stages, slow.stages, strict=True):
        rows.append({"stage": a.stage, "workers": a.workers,
                     "wall_s": round(a.measurement.wall_s, 2),
                     "one_worker_wall_s": round(b.measurement.wall_s, 2),
                     "speedup": round(b.measurement.wall_s / a.measurement.wall_s, 2),
                     "cores_used": _cores([a]), "one_worker_cores_used": _cores([b])})
    total_fast = sum(s.measurement.wall_s for s in fast.stages)
    total_slow = sum(s.measurement.wall_s for s in slow.stages)
    return {"workers": fast.workers, "stages": rows, "wall_s": round(total_fast, 2),
            "one_worker_wall_s": round(total_slow, 2),
            "speedup": round(total_slow / total_fast, 2),
            "cores_used": _cores(fast.stages), "one_worker_cores_used": _cores(slow.stages),
            "outputs": compare_outputs(fast.root, slow.root)}


def _cores(runs: list[StageRun]) -> float:
    cpu = sum(r.measurement.cpu_s for r in runs)
    return round(cpu / max(sum(r.measurement.wall_s for r in runs), 1e-9), 2)


def memory_flatness(small: PipelineRun, big: PipelineRun) -> dict:
    """Peak memory of every stage at the two sample sizes (the episodes stage, the heaviest,
    first): the stage's own process and the whole tree (its pool's workers hold one house
    each)."""
    n_small, n_big = (len(read_records(run.root / "houses" / "houses.parquet", HouseRow))
                      for run in (small, big))
    order = ["episodes", *(s.stage for s in big.stages if s.stage != "episodes")]
    return {"houses": [n_small, n_big],
            "stages": [{"stage": name, "workers": big.stage(name).workers,
                        "runs": [_memory_row(small.stage(name)), _memory_row(big.stage(name))]}
                       for name in order]}


def _memory_row(run: StageRun) -> dict:
    m = run.measurement
    return {"items": run.items, "peak_main_mb": round(m.peak_main_mb, 1),
            "peak_process_mb": round(m.peak_process_mb, 1),
            "peak_tree_mb": round(m.peak_tree_mb, 1), "processes": m.processes}


def renderer_episodes(full: Params, fast: PipelineRun, small: PipelineRun, proj: dict,
                      work: Path) -> dict | None:
    """The episodes stage on the other renderer, same inputs, and the full-scale projection
    with it (the stage's fixed cost taken from the current renderer's fit); None if
    `sim.renderer` offers no other."""
    choices = get_args(SimParams.model_fields["renderer"].annotation)
    current = full.sim.renderer
    other = "raster" if current != "raster" else "tiny"
    if other not in choices:
        return None
    base = small.stage("episodes")  # the small sample: the other renderer is the slow one
    houses = len(read_records(small.root / "houses" / "houses.parquet", HouseRow))
    root = work / "artifacts"
    subset_houses(small.root, root, houses)
    link_assets(small.root, root)
    params = sample_params(full, houses, 0)
    params = params.model_copy(update={"sim": params.sim.model_copy(update={"renderer": other})})
    run = run_stage("episodes", params, root)
    fixed, _, _ = fit(fast.stage("episodes"), base)
    per_item = max(run.measurement.cpu_s - fixed, 0.0) / run.items["episodes"]
    row = next(r for r in proj["stages"] if r["stage"] == "episodes")
    episodes_s = projected_seconds(fixed, per_item, row["full_scale_items"], run.workers)
    fps = {current: base.items["frames"] / base.measurement.wall_s,
           other: run.items["frames"] / run.measurement.wall_s}
    cpu = {current: base.measurement.cpu_s, other: run.measurement.cpu_s}
    return {"renderer": current, "other": other,
            "frames_per_s": {k: round(v, 2) for k, v in fps.items()},
            "cpu_s": {k: round(v, 2) for k, v in cpu.items()},
            "raster_speedup": round(fps["raster"] / fps["tiny"], 2),
            "raster_speedup_cpu": round(cpu["tiny"] / cpu["raster"], 2),
            "other_projected_episodes_s": round(episodes_s, 1),
            "other_projected_total_s": round(proj["total_s"] - row["projected_s"] + episodes_s,
                                             1)}


def rouge_ratio() -> dict:
    out = bench_rouge.benchmark(ROUGE_N, ROUGE_REF_N, 0.8, 0)
    measured = [r for r in out["rows"] if not r["reference_extrapolated"]]
    return {"rows": out["rows"], "measured": measured[-1],
            "extrapolation_check": out["extrapolation_check"]}


def planner_ratio() -> dict:
    """bench_planner's queries and best-of-repeats timing, the planner and BFS only."""
    queries = bench_planner.make_queries(np.random.default_rng(bench_planner.SEED))
    times, answers = bench_planner.best_times(
        {"planner": plan_shortest_path, "bfs": bfs_reference}, queries)
    ours = [None if p is None else p.n_actions for p in answers["planner"]]
    if ours != answers["bfs"]:
        raise RuntimeError("planner and BFS disagree on some query's action count")
    n = len(queries)
    return {"queries": n, "grid": f"{bench_planner.SIZE}x{bench_planner.SIZE}",
            "planner_qps": round(n / times["planner"], 1), "bfs_qps": round(n / times["bfs"], 1),
            "planner_over_bfs_time": round(times["planner"] / times["bfs"], 2),
            "same_action_counts": True}


def renderer_ratio(houses: list[House], artifacts: Artifacts) -> dict | None:
    """bench_renderers on a few sample houses (laid out from `artifacts`' library), if that
    benchmark exists."""
    if not (Path(__file__).parent / "bench_renderers.py").exists():
        return None
    from bench import bench_renderers

    sim = SimParams(renderer="tiny")  # bench_renderers compares it with raster
    rows = [bench_renderers.measure_house(h, sim, RENDER_FRAMES, artifacts) for h in houses]
    summary = bench_renderers.summarise(rows)
    keys = ("tiny_fps_with_mask", "raster_fps_with_mask", "textured_fps_with_mask",
            "speedup_with_mask", "textured_vs_flat_with_mask", "triangles",
            "mask_objects_min", "visible_sets_equal", "textured_masks_equal")
    return {"houses": len(rows), "frames_per_house": RENDER_FRAMES,
            **{k: summary[k]["mean"] for k in keys if k in summary}}


# ---------------------------------------------------------------------------------------------
# Output


def _fmt_s(seconds: float) -> str:
    if seconds >= 3600:
        return f"{seconds / 3600:.2f} h"
    if seconds >= 60:
        return f"{seconds / 60:.1f} min"
    return f"{seconds:.1f} s"


def _items(stage: dict) -> tuple[str, str]:
    wall = max(stage["wall_s"], 1e-9)
    kinds = [k for k in stage["items"] if k != "kept"]
    counts = ", ".join(f"{stage['items'][k]:,} {k}" for k in kinds)
    rates = ", ".join(f"{stage['items'][k] / wall:,.1f} {k}/s" for k in kinds)
    return counts, rates


def stage_rows(result: dict) -> list[list[str]]:
    projected = {r["stage"]: r for r in result["projection"]["stages"]}
    rows = []
    for s in result["stages"]:
        p = projected[s["stage"]]
        counts, rates = _items(s)
        rows.append([s["stage"], counts, f"{s['wall_s']:.1f}", rates, str(s["workers"]),
                     f"{s['peak_process_mb']:.0f} / {s['peak_tree_mb']:.0f}",
                     f"{s['cpu_s']:.1f}", f"{p['full_scale_items']:,} {p['unit']}",
                     ("<= " if p["fit"] == "upper bound" else "") + _fmt_s(p["projected_s"])])
    total = result["projection"]["total_s"]
    rows.append(["total", "", f"{sum(s['wall_s'] for s in result['stages']):.1f}", "", "", "",
                 "", "", _fmt_s(total)])
    return rows


STAGE_HEADER = ["stage", "sample items", "wall s", "items/s", "workers",
                "peak RSS MB (process / tree)", "CPU s", "full-scale items", "projected"]


def ratio_rows(result: dict) -> list[list[str]]:
    rows = []
    r = result["rouge"]["measured"]
    rows.append(["ROUGE-L filter vs plain rouge-score loop",
                 f"{r['n']:,} candidates: {r['ours_s']:.3f} s vs {r['reference_s']:.1f} s",
                 f"{r['speedup']:.0f}x faster, same accepted set"])
    p = result["planner"]
    rows.append(["planner vs plain BFS (same graph)",
                 f"{p['queries']} queries on {p['grid']} grids: {p['planner_qps']:.0f} vs "
                 f"{p['bfs_qps']:.0f} queries/s",
                 f"{p['planner_over_bfs_time']:.2f}x BFS's time, same action counts"])
    w = result["workers_comparison"]
    same = "identical" if w["outputs"]["identical"] else "DIFFERENT"
    rows.append([f"pipeline on {w['workers']} workers vs 1",
                 f"{w['wall_s']:.1f} s vs {w['one_worker_wall_s']:.1f} s, using "
                 f"{w['cores_used']:.2f} vs {w['one_worker_cores_used']:.2f} cores",
                 f"{w['speedup']:.2f}x as fast, outputs {same} ({w['outputs']['files']} files)"])
    e = next(s for s in w["stages"] if s["stage"] == "episodes")
    rows.append([f"episodes stage on {w['workers']} workers vs 1",
                 f"{e['wall_s']:.1f} s vs {e['one_worker_wall_s']:.1f} s, using "
                 f"{e['cores_used']:.2f} vs {e['one_worker_cores_used']:.2f} cores",
                 f"{e['speedup']:.2f}x as fast"])
    e = result.get("renderer_episodes")
    if e:
        f = e["frames_per_s"]
        rows.append(["episodes stage, raster vs tiny renderer (the small sample)",
                     f"{f['raster']:.1f} vs {f['tiny']:.1f} frames/s",
                     f"{e['raster_speedup']:.2f}x faster ({e['raster_speedup_cpu']:.2f}x in CPU "
                     f"time); full scale with {e['other']}: "
                     f"{_fmt_s(e['other_projected_total_s'])}"])
    c = result.get("episodes_cpu")
    if c:
        same = "identical" if c["outputs_identical"] else "DIFFERENT"
        met = "met" if c["new"]["marginal_ms"] <= c["target_ms"] else "not met"
        rows.append([f"episodes CPU per stored frame (marginal, the bound's figure), this code "
                     f"vs {c['baseline']} (1 worker)",
                     f"{c['new']['marginal_ms']:.2f} vs {c['old']['marginal_ms']:.2f} ms a frame "
                     f"marginal, {c['new']['all_in_ms']:.2f} vs {c['old']['all_in_ms']:.2f} ms "
                     "all-in",
                     f"{c['ratio_marginal']:.2f}x less CPU a frame (bound <= "
                     f"{c['target_ms']:g} ms: {met}), outputs {same}"])
    g = result.get("renderers")
    if g and "speedup_with_mask" in g:
        rows.append(["rasteriser vs TinyRenderer, frames with mask",
                     f"{g['raster_fps_with_mask']:.0f} vs {g['tiny_fps_with_mask']:.0f} "
                     f"frames/CPU s ({g['houses']} houses)",
                     f"{g['speedup_with_mask']:.1f}x faster"])
    return rows


def memory_header(result: dict) -> list[str]:
    a, b = result["memory"]["houses"]
    return ["stage", "workers", f"stage process MB, {a} / {b} houses",
            f"whole tree MB, {a} / {b} houses"]


def memory_rows(result: dict) -> list[list[str]]:
    rows = []
    for s in result["memory"]["stages"]:
        small, big = s["runs"]
        rows.append([s["stage"], str(s["workers"]),
                     f"{small['peak_main_mb']:.0f} / {big['peak_main_mb']:.0f}",
                     f"{small['peak_tree_mb']:.0f} / {big['peak_tree_mb']:.0f}"])
    return rows


def print_tables(result: dict, console: Console) -> None:
    console.print(machine_line(result["machine"]))
    tables = [
        ("Stages on the sample, and the full-scale projection", STAGE_HEADER, stage_rows(result)),
        ("Side by side, same run", ["comparison", "measured", "ratio"], ratio_rows(result)),
        ("Peak memory at the two sample sizes", memory_header(result), memory_rows(result)),
    ]
    for title, header, rows in tables:
        table = Table(title=title)
        for name in header:
            table.add_column(name)
        for row in rows:
            table.add_row(*row)
        console.print(table)
    for line in _notes(result):
        console.print(line)


def _notes(result: dict) -> list[str]:
    counts = result["projection"]["counts"]
    load = result["load_average"]
    notes = [
        f"Full scale (params-full.yaml): {counts['houses']:,} houses "
        f"({counts['train_houses']:,} train, {counts['eval_houses']} validation/test), "
        f"{counts['episodes']:,} episodes, about {counts['frames']:,} frames "
        f"({counts['frames_per_episode']} per episode in the sample; the paper: about "
        f"{counts['paper_frames']:,}); projected {_fmt_s(result['projection']['total_s'])} on "
        f"this machine with no other load, and {result['projection']['total_output_gb']} GB "
        f"of stage outputs (each file once: publish's steps are the episodes stage's files, "
        f"and DVC's hardlink cache adds no copy). A projection marked <= is an "
        f"upper bound: that stage's per-item cost was below the noise of its fixed cost at "
        f"these sample sizes.",
        f"Load average (1/5/15 min) at the start {load['start']}, at the end {load['end']}: "
        f"other work shares these cores, so absolute rates are noisy; the ratios above are "
        f"measured in one run. The whole bench took {_fmt_s(result['bench_s'])}.",
    ]
    a, b = result["memory"]["houses"]
    notes.append(f"Memory: {b - a} more houses resolve a growth of about 0.5 MB a house or "
                 f"more (the peaks vary by a few MB run to run); smaller per-house state held "
                 f"by a stage's own process shows only at full scale.")
    startup = result["startup_cpu_s"]
    notes.append(f"Starting a stage process costs {min(startup.values()):.1f}-"
                 f"{max(startup.values()):.1f} CPU s (Python and the imports), and each pool "
                 f"worker about as much again: a large part of the small sample's layout, grid "
                 f"and eval time and of its workers ratios, a negligible part at full scale.")
    w = result["workers_comparison"]
    pooled = [r for r in w["stages"] if r["workers"] > 1]
    cores = sum(r["cores_used"] * r["wall_s"] for r in pooled) / sum(r["wall_s"] for r in pooled)
    if cores < 0.75 * w["workers"]:
        notes.append(f"The machine was busy: the pool stages' all-cores runs got {cores:.2f} of "
                     f"their {w['workers']} cores, so the workers ratios above understate what "
                     f"the pool gives on an idle machine; the projection counts CPU time, not "
                     f"the wall time of this run.")
    if result["profile_drift"]:
        notes.append(f"params-full.yaml differs from params.yaml beyond the scale keys: "
                     f"{sorted(result['profile_drift'])}")
    return notes


def _md_table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell.replace("|", "/") for cell in row) + " |" for row in rows]
    return lines


def _fit_text(result: dict) -> str:
    """How the projection's per-stage fit was made, in words."""
    small, large = result["small_houses"], result.get("large_houses")
    why = ("layout, grid and episodes warm per-process caches of the library models over their "
           "first houses and the later stages' per-item cost is small beside their fixed cost")
    layout = result.get("layout_houses")
    also = (f"; layout's through that one and one of {layout} houses, as its cost a house is "
            "small beside the noise of its fixed cost" if layout else "")
    if large and set(LARGE_STAGES) == set(SAMPLE_STAGES):
        return (f"each stage's CPU time fitted as fixed + per item through this sample and one "
                f"of {large} houses, not the memory table's {small}, as {why}{also}")
    text = ("each stage's CPU time fitted as fixed + per item through this sample and one of "
            f"{small} houses")
    if large:
        text += f"; as {why}, {', '.join(LARGE_STAGES)} through this sample and one of {large}"
    return text + also


def markdown(result: dict) -> str:
    lines = [f"Measured with `make bench` on {machine_line(result['machine'])}.", "",
             f"Stages on a sample of {result['houses']} houses (`describe` and `assets` at "
             "full scale), each in its own process, and the projected wall time of the "
             "full-scale profile "
             f"(same workers, no other load: {_fit_text(result)}"
             + ", evaluated at the full-scale items and spread over the workers; publish, "
               "whose configs each run in their own process, as its serial rest plus each "
               "config's fitted CPU scheduled over the workers in the stage's order):",
             ""]
    lines += _md_table(STAGE_HEADER, stage_rows(result))
    lines += ["", "Side by side, measured in the same run:", ""]
    lines += _md_table(["comparison", "measured", "ratio"], ratio_rows(result))
    lines += ["", "Peak resident memory at the two sample sizes (streaming writes; a pool "
              "worker holds one house's world at a time):", ""]
    lines += _md_table(memory_header(result), memory_rows(result))
    if "ray" in result:
        lines += ["", "The same sample on the local backend and on a 2-node Ray cluster "
                  "(bench/bench_ray.py):", "", bench_ray.table(result["ray"])]
    lines += [""] + [line + "\n" for line in _notes(result)]
    return "\n".join(lines).rstrip() + "\n"


if __name__ == "__main__":
    raise SystemExit(main())
