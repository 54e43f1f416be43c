"""Which renders of the episodes stage end as a stored frame, counted by cause, in one
process: the first `--houses` houses of a built artifacts root through
`house_episodes_from_rows` (after one to warm the process), with the renderer's passes
wrapped to count them and their CPU time by the episodes code that asked for them.

Passes: whole-frame z-buffers, frames drawn inside a rectangle (a scissor), textured shading,
silhouettes (the frame's and the wide frame's) and those the box alone settled. Causes: the
replay's step frames (kept or stopped by the start check), the goal search's contrast frames
(the Done frame of a kept episode, beaten by a later view of the same search, or the Done
frame of a target that gave no episode: no start, every attempt rejected).

    .venv/bin/python -m bench.render_causes [--houses 16] [--from artifacts]
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path

from bench.profile_episodes import digest_of, pairs
from pipeline.config import load_params
from pipeline.episodes import goal as goal_module
from pipeline.episodes import house as house_module
from pipeline.episodes.house import build_strata_plan, house_episodes_from_rows
from pipeline.paths import Artifacts
from pipeline.sim.raster import render as render_module
from pipeline.sim.raster.render import Rasterizer

# the episodes code a pass is asked for by (the innermost caller named here wins)
CALLERS = ("contrast_view", "record_steps", "is_visible", "target_view", "done_frame",
           "candidate_view", "refine_bound", "candidate_bound")


class Counts:
    """Calls and CPU seconds per (pass, cause); the goal search's contrast frames by fate."""

    def __init__(self) -> None:
        self.calls: Counter[tuple[str, str]] = Counter()
        self.cpu: Counter[tuple[str, str]] = Counter()
        self.fates: Counter[str] = Counter()
        self.search_contrast = 0  # contrast frames of the find_goal call under way
        self.by_outcome: Counter[tuple[str, str]] = Counter()  # passes per search outcome

    def cause(self) -> str:
        frame = sys._getframe(2)
        for _ in range(12):
            if frame is None:
                break
            name = frame.f_code.co_qualname
            hit = next((c for c in CALLERS if c in name), None)
            if hit is not None:
                return hit
            frame = frame.f_back
        return "other"

    def wrap(self, cls: type, name: str, kind) -> None:
        original = getattr(cls, name)
        counts = self

        def wrapped(self, *args, **kwargs):
            what = kind(self, args, kwargs)
            cause = counts.cause()
            start = time.process_time()
            try:
                return original(self, *args, **kwargs)
            finally:
                counts.calls[what, cause] += 1
                counts.cpu[what, cause] += time.process_time() - start

        setattr(cls, name, wrapped)

    def wrap_function(self, module: object, name: str, what: str) -> None:
        original = getattr(module, name)
        counts = self

        def wrapped(*args, **kwargs):
            cause = counts.cause()
            start = time.process_time()
            try:
                return original(*args, **kwargs)
            finally:
                counts.calls[what, cause] += 1
                counts.cpu[what, cause] += time.process_time() - start

        setattr(module, name, wrapped)


def _draw_kind(raster, args, kwargs) -> str:
    rect = kwargs.get("rect", args[2] if len(args) > 2 else None)
    only = kwargs.get("only", args[1] if len(args) > 1 else None)
    if only is not None:
        return "body z-buffer"
    return "whole z-buffer" if rect is None else "scissored z-buffer"


def install(counts: Counts) -> None:
    counts.wrap(Rasterizer, "_fill_and_draw", _draw_kind)
    counts.wrap(Rasterizer, "_shade", lambda r, a, k: "shading")
    counts.wrap_function(render_module, "_cover", "silhouette drawn")
    counts.wrap(Rasterizer, "silhouette_extent", lambda r, a, k: "silhouette" if r.width <= 400
                else "wide silhouette")
    find_goal, episode_for_target = house_module.find_goal, house_module.episode_for_target
    contrast_view = goal_module.contrast_view

    def counted_contrast(*args, **kwargs):
        counts.search_contrast += 1
        return contrast_view(*args, **kwargs)

    goal_module.contrast_view = counted_contrast

    def counted_find_goal(*args, **kwargs):
        counts.search_contrast = 0
        before = dict(counts.calls)
        goal, seen = find_goal(*args, **kwargs)
        outcome = "goal" if goal is not None else "no goal"
        for key, n in counts.calls.items():
            counts.by_outcome[outcome, key[0]] += n - before.get(key, 0)
        counts.by_outcome[outcome, "searches"] += 1
        drawn = counts.search_contrast
        if goal is None:
            counts.fates["contrast views of targets with no goal"] += drawn
        else:
            counts.fates["contrast views beaten within the search"] += max(drawn - 1, 0)
            counts.fates["_winner"] = drawn > 0
        return goal, seen

    def counted_episode(*args, **kwargs):
        counts.fates.pop("_winner", None)
        got = episode_for_target(*args, **kwargs)
        won = counts.fates.pop("_winner", None)
        if won:
            fate = ("contrast views: the Done view of a kept episode" if got[0] is not None
                    else "contrast views: the Done view of a goal with no episode")
            counts.fates[fate] += 1
        return got

    house_module.find_goal = counted_find_goal
    house_module.episode_for_target = counted_episode


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--houses", type=int, default=16)
    parser.add_argument("--from", dest="source", type=Path, default=Artifacts().root)
    args = parser.parse_args()
    params = load_params()
    artifacts = Artifacts(args.source)
    items = pairs(artifacts, 1 + args.houses)
    # the first wave's weights: a house on its own draws as the stage's first wave
    weights = build_strata_plan((row.house() for row, _ in items), params).weights(0)
    assets = artifacts.run_assets(params.sim)
    house_episodes_from_rows(items[0], params, assets, weights)
    counts = Counts()
    install(counts)
    results = [house_episodes_from_rows(item, params, assets, weights) for item in items[1:]]
    frames = sum(len(r.steps) for r in results)
    episodes = sum(len(r.episodes) for r in results)
    reasons = Counter(j.reason for r in results for j in r.rejections)
    print(f"{args.houses} houses: {episodes} episodes, {frames} stored frames, "
          f"{sum(r.frames_rendered for r in results)} views counted (frames_rendered)")
    print(f"digest {digest_of(results)}")
    print(f"{'pass':<22}{'cause':<16}{'calls':>8}{'CPU s':>9}{'ms/stored':>11}")
    for key in sorted(counts.calls):
        print(f"{key[0]:<22}{key[1]:<16}{counts.calls[key]:>8}{counts.cpu[key]:>9.2f}"
              f"{1000 * counts.cpu[key] / max(frames, 1):>11.2f}")
    for fate, n in sorted(counts.fates.items()):
        print(f"  {fate}: {n}")
    for key, n in sorted(counts.by_outcome.items()):
        print(f"  searches with {key[0]}: {key[1]} {n}")
    print("rejections:", dict(sorted(reasons.items())))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
