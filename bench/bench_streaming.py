"""Peak memory of a pooled stage as its input grows: the grid stage on N and more houses (a
build's houses.parquet repeated under new ids), each run in its own process as DVC runs it.
map_ordered reads its houses a few per worker ahead of the results, so the stage process's
peak should not grow with the number of houses; `--code DIR` runs the same stage from another
checkout (e.g. `git archive` of an older commit) for comparison.

    .venv/bin/python -m bench.bench_streaming [--houses-from artifacts/houses/houses.parquet]
        [--sizes 100 600] [--workers 2] [--code DIR]

Writes bench/results/streaming.json (with --code: streaming-<DIR name>.json).
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
from itertools import cycle, islice
from pathlib import Path

import yaml

from bench.common import run_measured, stage_command, write_params
from pipeline.config import DEFAULT_PARAMS, REPO_ROOT, parse_params
from pipeline.parquet import RecordWriter, count_rows, iter_records
from pipeline.profile import deep_merge
from schemas.house import HouseRow

RESULTS = Path(__file__).parent / "results"


def repeated_houses(source: Path, n: int, out: Path) -> None:
    """n houses: the source's, then again under ids `<id>-r<k>`, in order."""
    rows = list(iter_records(source, HouseRow))
    with RecordWriter(out, HouseRow, rows_per_group=256) as writer:
        for k, row in enumerate(islice(cycle(rows), n)):
            if k >= len(rows):
                house = row.house()
                house = house.model_copy(update={"house_id": f"{house.house_id}-r{k}"})
                row = HouseRow.from_house(house)
            writer.write(row)


def measure(source: Path, n: int, workers: int, code: Path) -> dict:
    with tempfile.TemporaryDirectory(prefix="bench-streaming-") as tmp:
        root = Path(tmp) / "artifacts"
        repeated_houses(source, n, root / "houses" / "houses.parquet")
        params = parse_params(deep_merge(yaml.safe_load(DEFAULT_PARAMS.read_text()), {
            "execution": {"workers": workers}, "grid": {"n_pictures": 0}}))
        params_path = write_params(Path(tmp) / "params.yaml", params)
        env = {"PYTHONPATH": str(code)}
        m = run_measured(stage_command("grid", params_path, root), env=env, cwd=code)
        grids = count_rows(root / "grid" / "grids.parquet")
    return {"houses": n, "grids": grids, "wall_s": round(m.wall_s, 1),
            "cpu_s": round(m.cpu_s, 1), "peak_stage_process_mb": round(m.peak_main_mb, 1),
            "peak_tree_mb": round(m.peak_tree_mb, 1)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bench.bench_streaming")
    parser.add_argument("--houses-from", type=Path,
                        default=REPO_ROOT / "artifacts" / "houses" / "houses.parquet")
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 600])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--code", type=Path, default=REPO_ROOT,
                        help="the checkout whose stages.grid runs (default: this one)")
    args = parser.parse_args(argv)
    rows = [measure(args.houses_from, n, args.workers, args.code.resolve())
            for n in args.sizes]
    for row in rows:
        print(f"grid, {row['houses']} houses on {args.workers} workers: stage process "
              f"{row['peak_stage_process_mb']} MB, tree {row['peak_tree_mb']} MB, "
              f"{row['wall_s']} s")
    name = "streaming.json" if args.code.resolve() == REPO_ROOT else \
        f"streaming-{args.code.resolve().name}.json"
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / name).write_text(json.dumps({"workers": args.workers, "code": str(args.code),
                                            "load_average": os.getloadavg(), "runs": rows},
                                           indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
