"""How varied and how dense the built houses are, measured from the built files alone.

Independent of the writer on purpose: it imports nothing from `pipeline`, `schemas` or
`stages`, reads artifacts/houses/houses.parquet (every object's `asset_id` and `shape` in
`house_json`) and artifacts/episodes/episodes.parquet (the targets' names and object ids) with
pyarrow and json, and counts:

- objects and distinct object types (`object_type`) per house;
- the look of each placed object: its library model (`asset_id`) or, without one, its
  procedural shape (`procedural:<shape>`); the procedural share of placed objects;
- distinct models drawing objects, the largest single model's share of placed objects and the
  10 most used models' share (shares of all placed objects, as the issue states them; also of
  the model-drawn ones);
- target names per drawing look: the episodes' distinct target names over the distinct looks
  drawing their target objects (`names_per_look`), and the mean over those looks of the
  distinct target names each draws (`mean_names_per_look`: 1.0 when every look draws one name).

    python -m bench.variety [ARTIFACTS] [--json out.json] [--houses-only]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter, defaultdict
from pathlib import Path

import pyarrow.parquet as pq


def _houses(path: Path) -> dict[str, dict]:
    table = pq.read_table(path, columns=["house_id", "house_json"])
    return {h: json.loads(j) for h, j in zip(table.column("house_id").to_pylist(),
                                             table.column("house_json").to_pylist(),
                                             strict=True)}


def _look(obj: dict) -> str:
    return obj["asset_id"] if obj.get("asset_id") else f"procedural:{obj['shape']}"


def house_measures(houses: dict[str, dict]) -> dict:
    looks: Counter[str] = Counter()
    n_objects = n_types = 0
    for house in houses.values():
        objects = house["objects"]
        n_objects += len(objects)
        n_types += len({o["object_type"] for o in objects})
        looks.update(_look(o) for o in objects)
    total = sum(looks.values())
    models = Counter({k: v for k, v in looks.items() if not k.startswith("procedural:")})
    drawn = sum(models.values())
    top = [n for _, n in models.most_common(10)]
    n = max(len(houses), 1)
    return {
        "houses": len(houses),
        "objects_per_house": round(n_objects / n, 2),
        "types_per_house": round(n_types / n, 2),
        "placed_objects": total,
        "model_drawn_objects": drawn,
        "procedural_share": round(1 - drawn / total, 4) if total else 0.0,
        "distinct_models_drawing": len(models),
        "max_model_share": round(top[0] / total, 4) if top else 0.0,
        "top10_share": round(sum(top) / total, 4) if top else 0.0,
        "max_model_share_of_drawn": round(top[0] / drawn, 4) if top else 0.0,
        "top10_share_of_drawn": round(sum(top) / drawn, 4) if top else 0.0,
        "most_used": [[k, v] for k, v in models.most_common(5)],
    }


def target_measures(houses: dict[str, dict], episodes: Path) -> dict:
    table = pq.read_table(episodes, columns=["house_id", "target_object_id", "target_type"])
    by_id = {(h, o["id"]): o for h, house in houses.items() for o in house["objects"]}
    names_of: dict[str, set[str]] = defaultdict(set)
    names: set[str] = set()
    for h, oid, name in zip(table.column("house_id").to_pylist(),
                            table.column("target_object_id").to_pylist(),
                            table.column("target_type").to_pylist(), strict=True):
        obj = by_id.get((h, oid))
        if obj is None:
            raise SystemExit(f"{episodes}: target {oid} of {h} is not in houses.parquet")
        names.add(name)
        names_of[_look(obj)].add(name)
    models = {k: v for k, v in names_of.items() if not k.startswith("procedural:")}
    n_looks = max(len(names_of), 1)
    return {
        "episodes": table.num_rows,
        "target_names": len(names),
        "target_looks": len(names_of),
        "target_models": len(models),
        "names_per_look": round(len(names) / n_looks, 3),
        "mean_names_per_look": round(sum(len(v) for v in names_of.values()) / n_looks, 3),
        "mean_names_per_model": round(sum(len(v) for v in models.values())
                                      / max(len(models), 1), 3),
        "most_names_per_model": max((len(v) for v in models.values()), default=0),
    }


def measure(root: Path, targets: bool = True) -> dict:
    houses = _houses(root / "houses" / "houses.parquet")
    out = house_measures(houses)
    episodes = root / "episodes" / "episodes.parquet"
    if targets and episodes.is_file():
        out["targets"] = target_measures(houses, episodes)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("artifacts", nargs="?", default="artifacts", type=Path)
    parser.add_argument("--json", type=Path, help="also write the measures here")
    parser.add_argument("--houses-only", action="store_true",
                        help="leave the episodes out (they may be older than the houses)")
    args = parser.parse_args(argv)
    if not (args.artifacts / "houses" / "houses.parquet").is_file():
        print(f"{args.artifacts / 'houses' / 'houses.parquet'}: missing", file=sys.stderr)
        return 2
    result = measure(args.artifacts, not args.houses_only)
    text = json.dumps(result, indent=2)
    print(text)
    if args.json:
        args.json.write_text(text + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
