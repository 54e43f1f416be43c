"""Benchmark: fast greedy ROUGE-L filter against the plain rouge-score loop.

Run: .venv/bin/python -m bench.bench_rouge [--n 10000] [--ref-n 2000]

The corpus imitates the describe stage: the 81 bare scene types are pre-accepted, then n phrases
"a <value> <scene type> with <value> and <value>" built from 1-3 attribute values. The plain loop
is run on prefixes of the corpus (a prefix of a greedy run is itself a greedy run); beyond
--ref-n its time is extrapolated by pair count and labelled as such.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

from pipeline.reference.rouge import greedy_filter_reference
from pipeline.text.rouge import RougeLFilter

SCENE_TYPES = (
    "bakery", "grocery store", "clothing store", "deli", "laundromat", "jewellery shop",
    "bookstore", "video store", "florist shop", "shoe shop", "toy store", "furniture store",
    "electronics store", "craft store", "music store", "sporting goods store", "bedroom",
    "nursery", "closet", "pantry", "children room", "lobby", "dining room", "corridor",
    "living room", "bathroom", "kitchen", "wine cellar", "garage", "sunroom", "cabinet",
    "study room", "apartment", "home office", "basement", "attic", "laundry room", "prison cell",
    "library", "waiting room", "museum", "locker room", "town hall", "community center",
    "convention center", "recreation center", "buffet", "fast-food restaurant", "restaurant",
    "bar", "game room", "casino", "gym", "hair salon", "arcade", "spa", "concert hall",
    "ski lodge", "lounge", "club", "hospital room", "kindergarten", "restaurant kitchen",
    "art studio", "classroom", "laboratory", "music studio", "operating room", "office",
    "computer room", "warehouse", "greenhouse", "dental office", "TV studio", "meeting room",
    "school room", "conference room", "factory floor", "call center", "reception area",
    "nursing station",
)
ADJECTIVES = (
    "victorian", "rustic", "industrial", "contemporary", "modern", "spacious", "medium-sized",
    "small", "bright", "cozy", "minimalist", "vintage", "single-room", "two-room", "warm",
)
FEATURES = (
    "warm ambient lighting", "bright lighting", "soft and cushioned flooring", "hard flooring",
    "small windows", "slightly slanted windows", "artistic paintings", "calming colors",
    "individual cubicles", "computers and desks", "a pool table", "wooden shelves",
    "tile-patterned walls", "exposed brick walls", "large windows", "children of various ages",
    "an open layout", "marble floors", "velvet curtains", "potted plants", "neon signs",
    "a fireplace", "floor-to-ceiling windows", "leather armchairs", "a high ceiling",
)
TEMPLATES = (
    "a {adj} {scene}",
    "a {adj} {scene} with {f1}",
    "a {scene} with {f1} and {f2}",
    "a {adj} {scene} with {f1} and {f2}",
    "a {adj} {scene} featuring {f1}, {f2} and {f3}",
    "{adj} {scene} for {f1}",
)


def make_corpus(rng: np.random.Generator, n: int) -> list[str]:
    """n describe-stage-like candidate phrases."""
    texts = []
    for _ in range(n):
        features = rng.choice(FEATURES, size=3, replace=False)
        texts.append(str(rng.choice(TEMPLATES)).format(
            adj=rng.choice(ADJECTIVES), scene=rng.choice(SCENE_TYPES),
            f1=features[0], f2=features[1], f3=features[2],
        ))
    return texts


def run_ours(texts: list[str], threshold: float) -> tuple[float, list[bool]]:
    start = time.perf_counter()
    rouge_filter = RougeLFilter(threshold)
    for scene in SCENE_TYPES:
        rouge_filter.add(scene)
    kept = [rouge_filter.consider(text).accepted for text in texts]
    return time.perf_counter() - start, kept


def run_reference(texts: list[str], threshold: float) -> tuple[float, list[bool]]:
    start = time.perf_counter()
    kept = greedy_filter_reference(texts, threshold, preaccepted=SCENE_TYPES)
    return time.perf_counter() - start, kept


def pair_counts(kept: list[bool]) -> np.ndarray:
    """pairs[k]: candidate/accepted pairs the plain loop faces over the first k candidates."""
    accepted_before = len(SCENE_TYPES) + np.concatenate([[0], np.cumsum(kept)[:-1]])
    return np.concatenate([[0], np.cumsum(accepted_before)])


def row(n: int, ours: float, reference: float, extrapolated: bool, kept: list[bool],
        pairs: int) -> dict[str, object]:
    return {
        "n": n, "ours_s": round(ours, 4), "reference_s": round(reference, 3),
        "reference_extrapolated": extrapolated, "speedup": round(reference / ours, 1),
        "accepted": int(sum(kept[:n])), "pairs": pairs,
    }


def benchmark(n: int, ref_n: int, threshold: float, seed: int) -> dict[str, object]:
    texts = make_corpus(np.random.default_rng(seed), n)
    ours_full, kept = run_ours(texts, threshold)
    pairs = pair_counts(kept)
    rows = []
    measured = []
    for size in sorted({max(1, ref_n // 2), min(ref_n, n)}):
        ours_s, _ = run_ours(texts[:size], threshold)
        ref_s, ref_kept = run_reference(texts[:size], threshold)
        if ref_kept != kept[:size]:
            raise AssertionError(f"accepted sets differ from rouge-score on the first {size}")
        measured.append((size, ref_s))
        rows.append(row(size, ours_s, ref_s, False, kept, int(pairs[size])))
    size, ref_s = measured[-1]
    check = None
    if len(measured) == 2:
        small, small_s = measured[0]
        check = {"from_n": small, "to_n": size, "measured_s": round(ref_s, 3),
                 "predicted_s": round(small_s * pairs[size] / pairs[small], 3)}
    if n > size:
        estimate = ref_s * pairs[n] / pairs[size]
        rows.append(row(n, ours_full, estimate, True, kept, int(pairs[n])))
    return {
        "threshold": threshold, "seed": seed, "preaccepted": len(SCENE_TYPES),
        "extrapolation": "reference seconds scaled by candidate/accepted pair count",
        "extrapolation_check": check, "rows": rows,
        "python": platform.python_version(), "numpy": np.__version__, "cpus": os.cpu_count(),
    }


def print_table(result: dict[str, object]) -> None:
    print(f"{'n':>7} {'accepted':>8} {'ours s':>8} {'reference s':>12} {'speed-up':>9}  reference")
    for r in result["rows"]:
        kind = "extrapolated" if r["reference_extrapolated"] else "measured"
        print(f"{r['n']:>7} {r['accepted']:>8} {r['ours_s']:>8.3f} {r['reference_s']:>12.1f} "
              f"{r['speedup']:>8.0f}x  {kind}")
    check = result["extrapolation_check"]
    if check:
        print(f"extrapolation check: n={check['from_n']} -> n={check['to_n']} predicts "
              f"{check['predicted_s']:.1f}s, measured {check['measured_s']:.1f}s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10_000, help="number of candidate phrases")
    parser.add_argument("--ref-n", type=int, default=2_000,
                        help="largest prefix the plain rouge-score loop is run on")
    parser.add_argument("--threshold", type=float, default=0.8)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("bench/results/rouge.json"))
    args = parser.parse_args()
    if args.n < 1 or args.ref_n < 1:
        parser.error("--n and --ref-n must be positive")
    result = benchmark(args.n, args.ref_n, args.threshold, args.seed)
    print_table(result)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
