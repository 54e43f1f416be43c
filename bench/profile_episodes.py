"""Where the episodes stage's CPU goes, in one process: the first `--houses` houses of a built
artifacts root through `house_episodes_from_rows` (what a pool worker runs per house), after one
house to warm the process (numba's cache, the library models), with cProfile on or off.

Prints the CPU (process time) per stored frame, and a digest of everything the houses gave
(episodes, steps with their frames' bytes, rejections, colour counts): the same digest before
and after a change means the same outputs.

    .venv/bin/python -m bench.profile_episodes [--houses 16] [--profile] [--top 40]
"""

from __future__ import annotations

import argparse
import cProfile
import hashlib
import io
import itertools
import pstats
import time
from pathlib import Path

from pipeline.config import load_params
from pipeline.episodes.house import build_strata_plan, house_episodes_from_rows
from pipeline.episodes_run import grids_by_house, house_grid_pairs
from pipeline.parquet import iter_records
from pipeline.paths import Artifacts
from schemas.grid import GridRecord
from schemas.house import HouseRow


def pairs(artifacts: Artifacts, n: int) -> list:
    grids = grids_by_house(iter_records(artifacts.grids_file, GridRecord), artifacts.grids_file)
    return list(itertools.islice(
        house_grid_pairs(iter_records(artifacts.houses_file, HouseRow), grids, []), n))


def digest_of(results: list) -> str:
    h = hashlib.sha256()
    for r in results:
        for e in r.episodes:
            h.update(e.model_dump_json().encode())
        for s in r.steps:
            h.update(s.model_dump_json(exclude={"image"}).encode())
            h.update(s.image.bytes)
        for j in r.rejections:
            h.update(j.model_dump_json().encode())
        h.update(repr(r.frame_colours).encode())
        h.update(repr((r.frames_rendered, r.done_target_pixels, r.done_target_share)).encode())
    return h.hexdigest()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--houses", type=int, default=16)
    parser.add_argument("--skip", type=int, default=1, help="houses to warm with first")
    parser.add_argument("--warm-all", action="store_true",
                        help="run the measured houses once first too (library models warm, "
                             "as at full scale)")
    parser.add_argument("--profile", action="store_true")
    parser.add_argument("--top", type=int, default=45)
    parser.add_argument("--sort", default="tottime")
    parser.add_argument("--from", dest="source", type=Path, default=Artifacts().root)
    args = parser.parse_args()
    params = load_params()
    artifacts = Artifacts(args.source)
    items = pairs(artifacts, args.skip + args.houses)
    # the first wave's weights: a house on its own draws as the stage's first wave
    weights = build_strata_plan((row.house() for row, _ in items), params).weights(0)
    assets = artifacts.run_assets(params.sim)
    warm, measured = items[:args.skip], items[args.skip:]
    for item in warm + (measured if args.warm_all else []):
        house_episodes_from_rows(item, params, assets, weights)
    profiler = cProfile.Profile() if args.profile else None
    start = time.process_time()
    if profiler:
        profiler.enable()
    results = [house_episodes_from_rows(item, params, assets, weights) for item in measured]
    if profiler:
        profiler.disable()
    cpu = time.process_time() - start
    frames = sum(len(r.steps) for r in results)
    rendered = sum(r.frames_rendered for r in results)
    print(f"{len(measured)} houses, {frames} frames stored ({rendered} views rendered): "
          f"{cpu:.2f} CPU s, {1000 * cpu / max(frames, 1):.2f} ms a frame")
    print(f"digest {digest_of(results)}")
    if profiler:
        out = io.StringIO()
        pstats.Stats(profiler, stream=out).sort_stats(args.sort).print_stats(args.top)
        print(out.getvalue())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
