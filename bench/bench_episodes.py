"""The episodes stage's CPU per frame, this tree beside an older commit's code, on the same
houses.

Each side runs the stage as DVC runs it (`python -m stages.episodes`, its own process, one
worker, no pictures) on the first `--houses` houses of a built artifacts root (default: this
repository's `artifacts/`, the default build) and on the first `--small-houses` of them. Per
frame: the CPU time of the stage's processes (user + system) over the step frames it stored,
"all-in" (the process's start, each house's world and rasteriser, the goal search, the replay,
PNG encoding, colour counts, Parquet writing), and the marginal cost, the slope between the two
sample sizes (what a frame costs at full scale, where the process's start is negligible). CPU
time, not wall time: other work on the machine slows the wall clock (and, sharing the
cores' caches, adds to the CPU time too), so the two sides run at the same moment, each in
its own process, and the load hits both alike; each run is made `--repeats` times and the
least CPU kept (load only ever adds to it). The two sides' outputs are compared
byte for byte.

The figure issue 25 bounds (at most 7 ms of CPU a stored frame) is the marginal one of this
code: what each further frame costs, as at full scale (263,000 frames), where the process's
start (imports, numba's cache) is spread to nothing; the all-in figure of a 24-house sample
carries about 2-3 CPU s of it.

The older code is `git archive <ref>` extracted once under `.cache/bench/` (so its numba
cache is compiled once); each tree is warmed on one house before it is measured.

    .venv/bin/python -m bench.bench_episodes [--houses 24] [--small-houses 8] [--baseline REF]
        [--repeats 2]

Writes bench/results/episodes.json. `make bench` (bench/run.py) runs it.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import yaml

from bench.bench_pipeline import link_assets, subset_houses
from bench.common import machine_info, run_measured, stage_command, tree_digests
from pipeline.config import REPO_ROOT
from pipeline.hf_shards import shard_paths
from pipeline.parquet import count_rows
from pipeline.paths import Artifacts

RESULTS = Path(__file__).parent / "results" / "episodes.json"
# The committed code of this tree: beside the working tree, what an uncommitted change gains; on
# a clean tree, the same code twice (the measure's noise). An older commit (`--baseline REF`)
# must read the inputs' houses and grids (the fourth pass's baseline was f7cf05a, the third's
# 83023c2, the second's 4751e6b, the first's 4c1d28c).
BASELINE_REF = "HEAD"
TARGET_MS = 7.0  # issue 25: at most 7 ms of CPU a frame


def baseline_tree(ref: str) -> Path:
    """The commit's files, extracted once under .cache/bench/<sha>/."""
    sha = subprocess.run(["git", "rev-parse", "--verify", f"{ref}^{{commit}}"], cwd=REPO_ROOT,
                         check=True, capture_output=True, text=True).stdout.strip()
    tree = REPO_ROOT / ".cache" / "bench" / sha
    if not (tree / "stages").is_dir():
        tmp = tree.with_name(f".{sha}.{os.getpid()}.tmp")
        tmp.mkdir(parents=True)
        archive = subprocess.run(["git", "archive", sha], cwd=REPO_ROOT, check=True,
                                 capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(tmp)], input=archive, check=True)
        tmp.rename(tree)
    return tree


def stage_params(tree: Path) -> dict:
    """The tree's own params.yaml, as that tree's code reads it (not through this tree's
    Params, whose newer keys an older stage refuses), on one worker with no pictures (a
    fixed cost, not a per-frame one)."""
    params = yaml.safe_load((tree / "params.yaml").read_text())
    params["execution"]["workers"] = 1
    params["episodes"]["n_pictures"] = 0
    return params


def sample_root(source: Path, work: Path, n: int) -> Path:
    """An artifacts root with the source's first n houses and their grids, and its assets."""
    root = work / f"houses-{n}" / "artifacts"
    if not (root / "grid" / "grids.parquet").exists():
        subset_houses(source, root, n)
        link_assets(source, root)
    return root


def run_once(tree: Path, params: dict, inputs: Path, out: Path) -> dict:
    """The stage of `tree` on the inputs' houses, outputs under `out` (fresh)."""
    if out.exists():
        subprocess.run(["rm", "-rf", str(out)], check=True)
    out.mkdir(parents=True)
    for name in ("houses", "grid", "assets"):
        (out / name).symlink_to((inputs / name).resolve(), target_is_directory=True)
    params_path = out.parent / f"params-{out.name}.yaml"
    params_path.write_text(yaml.safe_dump(params, sort_keys=False))
    measurement = run_measured(stage_command("episodes", params_path, out), cwd=tree)
    episodes = Artifacts(out).episodes
    frames = sum(count_rows(p) for p in shard_paths(episodes / "steps"))
    return {"cpu_s": round(measurement.cpu_s, 3), "wall_s": round(measurement.wall_s, 2),
            "frames": frames, "episodes": count_rows(episodes / "episodes.parquet"),
            "digests": tree_digests(episodes)}


def differing_files(old: dict[str, str], new: dict[str, str]) -> list[str]:
    """The files whose digests differ between two trees' digests (or that one lacks)."""
    return [name for name in sorted(old.keys() | new.keys()) if old.get(name) != new.get(name)]


def per_frame(small: dict, big: dict) -> dict:
    """ms of CPU a frame: all-in at the larger sample, and the slope between the two."""
    slope = (big["cpu_s"] - small["cpu_s"]) / max(big["frames"] - small["frames"], 1)
    return {"all_in_ms": round(1000 * big["cpu_s"] / big["frames"], 2),
            "marginal_ms": round(1000 * slope, 2),
            "cpu_s": {"small": small["cpu_s"], "big": big["cpu_s"]},
            "frames": {"small": small["frames"], "big": big["frames"]}}


def run(houses: int, small_houses: int, baseline: str, source: Path, work: Path,
        repeats: int = 2) -> dict:
    trees = {"old": baseline_tree(baseline), "new": REPO_ROOT}
    params = {side: stage_params(tree) for side, tree in trees.items()}
    load_start = os.getloadavg()
    warm = sample_root(source, work, 1)
    for side, tree in trees.items():  # numba's cache, the OS's file cache
        run_once(tree, params[side], warm, work / f"warm-{side}")
    sizes = {"small": sample_root(source, work, small_houses),
             "big": sample_root(source, work, houses)}
    runs: dict[str, dict[str, dict]] = {"old": {}, "new": {}}
    for _ in range(repeats):
        for size, inputs in sizes.items():
            # both sides at once, so that the others' load on the machine hits both alike
            with ThreadPoolExecutor(max_workers=2) as pool:
                futures = {side: pool.submit(run_once, trees[side], params[side], inputs,
                                             work / f"{side}-{size}") for side in ("old", "new")}
                done = {side: future.result() for side, future in futures.items()}
            for side, got in done.items():
                kept = runs[side].get(size)
                if kept is not None and kept["digests"] != got["digests"]:
                    raise RuntimeError(f"{side} on {size}: two runs gave different outputs")
                if kept is None or got["cpu_s"] < kept["cpu_s"]:
                    runs[side][size] = got
    result = {side: per_frame(runs[side]["small"], runs[side]["big"]) for side in runs}
    differ = sorted({name for s in sizes
                     for name in differing_files(runs["old"][s]["digests"],
                                                 runs["new"][s]["digests"])})
    identical = not differ
    return {
        "machine": machine_info(), "baseline": baseline, "houses": houses,
        "small_houses": small_houses, "workers": 1, "source": str(source),
        **result,
        "ratio_marginal": round(result["old"]["marginal_ms"] / result["new"]["marginal_ms"], 2),
        "ratio_all_in": round(result["old"]["all_in_ms"] / result["new"]["all_in_ms"], 2),
        "outputs_identical": identical, "outputs_differing": differ,
        "target_ms": TARGET_MS, "repeats": repeats,
        # what issue 25 bounds: this code's marginal CPU a stored frame
        "cpu_ms_per_frame": result["new"]["marginal_ms"],
        "within_target": result["new"]["marginal_ms"] <= TARGET_MS,
        "load_average": {"start": [round(v, 2) for v in load_start],
                         "end": [round(v, 2) for v in os.getloadavg()]},
    }


def summary(result: dict) -> str:
    """The figure side by side: each code's CPU per stored frame, marginal and all-in."""
    old, new = result["old"], result["new"]
    met = "met" if result["within_target"] else "NOT met"
    load = result["load_average"]
    frames = new["frames"]
    lines = [
        f"episodes stage, CPU ms per stored frame (python -m stages.episodes, 1 worker, the "
        f"least of {result['repeats']} runs; {result['small_houses']} and {result['houses']} "
        f"houses: {frames['small']} and {frames['big']} frames)",
        f"  {'code':<22}{'marginal':>10}{'all-in':>10}   CPU s, small / big sample",
    ]
    for name, side in ((f"{result['baseline']} (before)", old), ("this tree", new)):
        lines.append(f"  {name:<22}{side['marginal_ms']:>10.2f}{side['all_in_ms']:>10.2f}   "
                     f"{side['cpu_s']['small']:.2f} / {side['cpu_s']['big']:.2f}")
    lines.append(f"  {'before / this tree':<22}{result['ratio_marginal']:>9.2f}x"
                 f"{result['ratio_all_in']:>9.2f}x")
    lines.append(f"  the bound: this tree's {result['cpu_ms_per_frame']} ms (marginal) <= "
                 f"{result['target_ms']:g} ms: {met}; outputs identical: "
                 f"{result['outputs_identical']}{_differing(result)}; load average "
                 f"{load['start'][0]} -> "
                 f"{load['end'][0]}")
    return "\n".join(lines)


def _differing(result: dict) -> str:
    differ = result["outputs_differing"]
    return f" (differing: {', '.join(differ)})" if differ else ""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--houses", type=int, default=24)
    parser.add_argument("--small-houses", type=int, default=8)
    parser.add_argument("--baseline", default=BASELINE_REF)
    parser.add_argument("--repeats", type=int, default=2, help="runs of each side and size")
    parser.add_argument("--from", dest="source", type=Path, default=Artifacts().root,
                        help="a built artifacts root (houses, grids, assets)")
    args = parser.parse_args()
    if not 1 <= args.small_houses < args.houses:
        parser.error("need 1 <= --small-houses < --houses")
    if not (args.source / "grid" / "grids.parquet").exists():
        parser.error(f"{args.source}: no grid/grids.parquet; build it first (make repro)")
    os.environ.setdefault("DIVSCENE_NO_PROGRESS", "1")
    import tempfile

    with tempfile.TemporaryDirectory(prefix="divscene-bench-episodes-") as tmp:
        result = run(args.houses, args.small_houses, args.baseline, args.source.resolve(),
                     Path(tmp), max(args.repeats, 1))
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    print(summary(result))
    print(f"wrote {RESULTS}")
    return 0 if result["outputs_identical"] else 1


if __name__ == "__main__":
    sys.exit(main())
