"""Why each library model that draws no placed object draws nothing, counted by reason, and
catalogue entries PROPOSED for the furnishable ones (a person judges each before it goes into
prompts/objects/).

Reads the built houses (artifacts/houses/houses.parquet), the library index
(artifacts/assets/index.parquet), the catalogue and the match params, builds the run's matcher
as layout does, and puts every unused model under the first reason that holds:

- `not_furnishable`: a door, window or opening model, a vehicle, a character, a staircase;
- `variant_choice`: one of the good matches of a type that the houses draw, but no object
  wore it (the per-object choice did not reach it);
- `type_not_built`: a good match only of types no house drew (their scene or room type is
  rare, or the room's draw left them out);
- `size_or_placement`: a catalogue type names it (text score at least the threshold) but
  its sizes or placement keep the whole score below the threshold or the type's good share;
- `no_type`: no catalogue type's name matches it well enough.

With `--propose`, the furnishable models no type draws (`size_or_placement`, `no_type`) are
grouped by name, each group a proposed entry: the name as a type, sizes spanning the group's
models (10% slack), the placement their library gives, and the scene types of the catalogue
type their names come nearest (a proposal to judge, not an entry to paste).

    python -m bench.unused_models [ARTIFACTS] [--json out.json] [--rows] [--propose]
"""

from __future__ import annotations

import argparse
import json
from collections import Counter, defaultdict
from pathlib import Path

import pyarrow.parquet as pq

from pipeline.config import load_params
from pipeline.layout.matching import load_matcher, rank, text_index
from pipeline.scene.catalogue import load_catalogue

NOT_FURNISHABLE = frozenset({"Doors and windows", "Vehicles", "Characters", "Staircases"})


def _houses(path: Path) -> list[dict]:
    return [json.loads(j) for j in pq.read_table(path, columns=["house_json"])
            .column("house_json").to_pylist()]


def diagnose(root: Path) -> dict:
    params = load_params().layout.match
    m = load_matcher(str(root / "assets"), params)
    assert m.library is not None
    houses = _houses(root / "houses" / "houses.parquet")
    used = Counter(o["asset_id"] for h in houses for o in h["objects"] if o.get("asset_id"))
    used |= Counter(d["asset_id"] for h in houses for d in (*h["doors"], *h["windows"])
                    if d.get("asset_id"))
    built = Counter(o["object_type"] for h in houses for o in h["objects"])
    good_of: dict[str, list[str]] = defaultdict(list)
    for t, ms in m.good.items():
        for x in ms:
            good_of[x.asset_id].append(t)
    cat = load_catalogue()
    entries = {o.type: o for s in cat.scene_types() for o in cat.scene(s).objects}
    best_text: dict[str, tuple[float, float, str]] = {}
    usable, index = text_index(m.library.models, m.context)
    for t, e in sorted(entries.items()):
        for x in rank(e, usable, index, m.max_stretch):
            if x.text > best_text.get(x.asset_id, (0.0, 0.0, ""))[0]:
                best_text[x.asset_id] = (x.text, x.score, t)
    reasons: Counter[str] = Counter()
    rows = []
    for model in m.library.models:
        if model.asset_id in used:
            continue
        reason, detail = _reason(model, good_of, built, best_text, params.threshold)
        reasons[reason] += 1
        rows.append({"asset_id": model.asset_id, "library": model.library,
                     "name": model.name, "category": model.category, "reason": reason,
                     "detail": detail, "size_cm": [round(100 * v) for v in
                                                   (model.width_m, model.height_m,
                                                    model.depth_m)],
                     "placement": model.placement})
    return {"models": len(m.library.models), "used": len(used), "unused": len(rows),
            "reasons": dict(reasons.most_common()),
            "by_library": dict(Counter(r["library"] for r in rows).most_common()),
            "rows": rows}


def _reason(model, good_of, built, best_text, threshold) -> tuple[str, str]:
    if model.door_or_window or model.placement == "opening" or \
            model.category in NOT_FURNISHABLE:
        return "not_furnishable", model.category
    types = good_of.get(model.asset_id, [])
    drawn = [t for t in types if built[t]]
    if drawn:
        return "variant_choice", ", ".join(f"{t} ({built[t]})" for t in drawn[:4])
    if types:
        return "type_not_built", ", ".join(types[:4])
    text, score, t = best_text.get(model.asset_id, (0.0, 0.0, ""))
    if text >= threshold:
        return "size_or_placement", f"{t}: text {text:.2f}, score {score:.2f}"
    return "no_type", f"best {t!r}: text {text:.2f}" if t else "no word shared"


PLACEMENTS = {"floor": "floor_wall", "wall": "wall", "surface": "on_surface"}


def propose(rows: list[dict]) -> list[dict]:
    """One proposed catalogue entry per name of the furnishable models no type draws."""
    scenes_of: dict[str, set[str]] = defaultdict(set)
    cat = load_catalogue()
    for s in cat.scene_types():
        for o in cat.scene(s).objects:
            scenes_of[o.type].add(s)
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in rows:
        if r["reason"] in ("size_or_placement", "no_type") and r["placement"] in PLACEMENTS:
            groups[(r["name"].strip().lower(), r["placement"])].append(r)
    out = []
    for (name, placement), rs in sorted(groups.items()):
        sides = list(zip(*(r["size_cm"] for r in rs), strict=True))
        near = rs[0]["detail"].split(":")[0].removeprefix("best ").strip("'\"")
        out.append({"type": name, "placement": PLACEMENTS[placement],
                    "size_cm": {k: [max(1, round(min(v) * 0.9)), max(1, round(max(v) * 1.1))]
                                for k, v in zip(("width", "height", "depth"), sides,
                                                strict=True)},
                    "models": [r["asset_id"] for r in rs], "category": rs[0]["category"],
                    "near": near, "scenes": sorted(scenes_of.get(near, ()))[:6]})
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("artifacts", nargs="?", default="artifacts", type=Path)
    parser.add_argument("--json", type=Path, help="also write every unused model's row here")
    parser.add_argument("--rows", action="store_true", help="print every row too")
    parser.add_argument("--propose", action="store_true",
                        help="print a proposed catalogue entry per unused furnishable name")
    args = parser.parse_args(argv)
    out = diagnose(args.artifacts)
    rows = out.pop("rows")
    print(json.dumps(out, indent=2))
    if args.rows:
        for r in sorted(rows, key=lambda r: (r["reason"], r["category"], r["asset_id"])):
            print(f"{r['reason']:18} {r['category']:18} {r['asset_id']:45} {r['placement']:8} "
                  f"{r['size_cm']} {r['detail']}")
    if args.propose:
        for p in propose(rows):
            print(json.dumps(p))
    if args.json:
        args.json.write_text(json.dumps({**out, "rows": rows}, indent=1) + "\n",
                             encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
