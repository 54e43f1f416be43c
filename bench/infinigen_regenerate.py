"""Infinigen determinism as a user meets it: every Infinigen model params.yaml asks for,
generated again from nothing into OUT by the stage's own generator processes
(`pipeline.assets.factories.generate`, `--workers` of them, pinned as the stage pins them), and
compared byte for byte with the raw GLB the stage cached (`assets.cache_dir`/infinigen/).

    python -m bench.infinigen_regenerate OUT [--params params.yaml] [--reverse] [--workers 2]

`--reverse` generates in the reverse of the stage's order, so each model follows other models
in its process than it did in the stage's run. Prints one line per model whose bytes differ
and a summary; exits 1 when any differs or is missing. Needs the Infinigen venv (`make
infinigen`) and a built assets stage.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from pipeline.assets import factories
from pipeline.config import load_params


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--params", type=Path, default=Path("params.yaml"))
    parser.add_argument("--reverse", action="store_true")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    settings = load_params(args.params).assets
    budget = factories.TriangleBudget(settings.max_triangles, settings.min_triangles,
                                      settings.full_budget_side_m)
    cache = Path(settings.cache_dir).expanduser()
    sources = [s for s in settings.sources if s.kind == "infinigen"]
    same = bad = generated = failed = total = 0
    for source in sources:  # each with its own bake size (in the cache key) and time limit
        jobs = factories.plan_source(source, cache, factories.load_table(), budget).jobs
        if args.reverse:
            jobs.reverse()
        again = [dataclasses.replace(j, raw_dir=args.out / j.raw_dir.name) for j in jobs]
        report = factories.generate(again, factories.infinigen_venv(), args.workers,
                                    source.timeout_s, source.bake_px, args.out / "generate.log")
        generated, failed, total = (generated + report.generated, failed + len(report.failed),
                                    total + len(jobs))
        for job, new in zip(jobs, again, strict=True):
            if _same(job.asset_id, job.raw_dir / "model.glb", new.raw_dir / "model.glb"):
                same += 1
            else:
                bad += 1
    if not total:
        print("infinigen_regenerate: params ask for no Infinigen model", file=sys.stderr)
        return 1
    print(f"{same} of {total} models the same bytes as the stage's cache; {bad} not; "
          f"{generated} generated, {failed} failed")
    return 1 if bad else 0


def _same(asset_id: str, cached: Path, made: Path) -> bool:
    """Whether both GLBs exist with the same bytes; says why not."""
    if not cached.is_file() or not made.is_file():
        print(f"{asset_id}: missing (cached {cached.is_file()}, made {made.is_file()})")
        return False
    if cached.read_bytes() != made.read_bytes():
        print(f"{asset_id}: other bytes than {cached}")
        return False
    return True


if __name__ == "__main__":
    sys.exit(main())
