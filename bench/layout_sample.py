"""Lay out a sample of the built descriptions in this process, one house after another (no
pictures, no files written), and print bench.variety's house measures, the rejection reasons
and the CPU seconds: a quick before/after of a layout change, at the default or at a profile's
params.

    python -m bench.layout_sample [--every N] [--overlay params-full.yaml]
        [--descriptions artifacts/descriptions/accepted.parquet] [--assets artifacts/assets]

`--every 46 --overlay params-full.yaml` with the full profile's descriptions (`python -m
stages.describe --params <merged> --artifacts <elsewhere>`) lays out every 46th of its 4,614
houses. The houses are those the stage builds (`pipeline/layout_task.build_one`, the grid check
and the retries included), so on the default descriptions `--every 1` gives the stage's figures.
"""

from __future__ import annotations

import argparse
import json
import time
from collections import Counter
from pathlib import Path

import yaml

from bench.variety import house_measures
from pipeline.config import Params
from pipeline.layout.body import Body
from pipeline.layout.house import house_id_for
from pipeline.layout_task import build_one
from pipeline.parquet import iter_records
from schemas.description import Description


def _merge(base: dict, over: dict) -> dict:
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            _merge(base[k], v)
        else:
            base[k] = v
    return base


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--every", type=int, default=1)
    parser.add_argument("--overlay", type=Path, help="params merged over params.yaml")
    parser.add_argument("--descriptions", type=Path,
                        default=Path("artifacts/descriptions/accepted.parquet"))
    parser.add_argument("--assets", default="artifacts/assets")
    args = parser.parse_args(argv)
    raw = yaml.safe_load(Path("params.yaml").read_text(encoding="utf-8"))
    if args.overlay:
        _merge(raw, yaml.safe_load(args.overlay.read_text(encoding="utf-8")))
    params = Params.model_validate(raw)
    descriptions = list(iter_records(args.descriptions, Description))
    items = [(house_id_for(i), d) for i, d in enumerate(descriptions)]
    items = items[:params.describe.n_houses:args.every]
    start = time.process_time()
    houses, reasons = {}, Counter()
    for item in items:
        row, rejected = build_one(item, params.layout, params.seed, Body.from_params(params),
                                  args.assets)
        reasons.update(r.reason for r in rejected)
        if row is not None:
            houses[row.house_id] = json.loads(row.house_json)
    out = house_measures(houses)
    out["rejections"] = dict(sorted(reasons.items()))
    out["cpu_s"] = round(time.process_time() - start, 1)
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
