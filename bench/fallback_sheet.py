"""A contact sheet of the catalogue types that take their models by a fallback query
(pipeline/layout/matching.py fallback_queries), each labelled with the type and drawn as its
best model, so a wrong look shows at a glance.

    python -m bench.fallback_sheet [ARTIFACTS] [--out sheet.png] [--n 30]

Prints one line per type (type, query, its good models) and writes the sheet (default
bench/results/fallback_sheet.png): the types most placed in the built houses first.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import pyarrow.parquet as pq

from pipeline.assets.sheet import write_sheet
from pipeline.config import MatchParams
from pipeline.layout.matching import build_matcher
from pipeline.scene.catalogue import load_catalogue
from pipeline.scene.library import open_library


def placed_types(houses: Path) -> Counter[str]:
    table = pq.read_table(houses, columns=["house_json"])
    return Counter(o["object_type"] for j in table.column("house_json").to_pylist()
                   for o in json.loads(j)["objects"])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("artifacts", nargs="?", default="artifacts", type=Path)
    parser.add_argument("--out", type=Path, default=Path("bench/results/fallback_sheet.png"))
    parser.add_argument("--n", type=int, default=30)
    args = parser.parse_args(argv)
    library = open_library(args.artifacts / "assets")
    matcher = build_matcher(library, load_catalogue(), MatchParams())
    houses = args.artifacts / "houses" / "houses.parquet"
    placed = placed_types(houses) if houses.is_file() else Counter()
    order = sorted(matcher.fallbacks, key=lambda t: (-placed[t], t))
    tiles = []
    for t in order:
        good = matcher.good[t]
        print(f"{placed[t]:4d}  {t!r} as {matcher.fallbacks[t]!r}: "
              + ", ".join(f"{m.name} ({m.score:.2f})" for m in good[:4]))
        if len(tiles) < args.n:
            mesh = library.load(good[0].asset_id)
            tiles.append((f"{t} = {good[0].name}", mesh))
    print(f"{len(matcher.fallbacks)} types by a fallback; sheet of {len(tiles)}: {args.out}")
    write_sheet(tiles, args.out, columns=6)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
