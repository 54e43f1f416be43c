"""Metrics: the houses' results folded into the stage's metrics."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence

import numpy as np

from pipeline.episodes.base import HouseEpisodes
from pipeline.paper import action_share_pct
from pipeline.planning import DONE, MOVE
from schemas.rejection import Rejection
from schemas.vocab import action_table


def _stats(values: Sequence[float]) -> dict[str, float]:
    if not values:
        return {"mean": 0.0, "min": 0.0, "max": 0.0}
    return {"mean": round(float(np.mean(values)), 4), "min": round(float(min(values)), 4),
            "max": round(float(max(values)), 4)}


def distribution(values: Sequence[float]) -> dict[str, float]:
    """Mean, min, max and the 10th, 50th and 90th percentiles (numpy's linear rule)."""
    out = _stats(values)
    for name, q in (("p10", 10), ("median", 50), ("p90", 90)):
        out[name] = round(float(np.percentile(values, q)), 4) if values else 0.0
    return out


class MetricsAccumulator:
    """Folds the houses' results into the stage's metrics without keeping the episodes."""

    def __init__(self) -> None:
        self.per_split: Counter[str] = Counter()
        self.houses_per_split: Counter[str] = Counter()
        self.types: set[str] = set()
        self.types_per_split: dict[str, set[str]] = {}
        self.n_actions: list[int] = []
        self.lengths: list[float] = []
        self.turns: list[int] = []
        self.start_steps: list[int] = []
        self.opening_turns = 0
        self.done_pixels: list[int] = []
        self.done_cut = 0
        self.done_share: list[float] = []
        self.done_contrast: list[float] = []
        self.pool_in_band = 0
        self.pool_classes = 0
        self.actions: Counter[str] = Counter()
        self.reasons: Counter[str] = Counter()
        self.frames = 0
        self.library_targets = 0
        self.short_houses = 0
        self.houses_skipped = 0
        self.visible_steps = 0
        self.steps = 0
        self.frame_colours: list[int] = []
        self.frame_white: list[float] = []

    def add(self, result: HouseEpisodes) -> None:
        self.houses_per_split[result.split] += 1
        self.short_houses += len(result.episodes) < result.wanted
        self.frames += result.frames_rendered
        for episode in result.episodes:
            self.per_split[episode.split] += 1
            self.types.add(episode.target_type)
            self.types_per_split.setdefault(episode.split, set()).add(episode.target_type)
            self.n_actions.append(episode.n_actions)
            self.lengths.append(episode.shortest_path_length_m)
            self.turns.append(sum(a not in (MOVE, DONE) for a in episode.actions))
            self.start_steps.append(len(episode.path) - 1)
            self.opening_turns += episode.actions[0] not in (MOVE, DONE)
            self.actions.update(episode.actions)
        self.library_targets += result.library_targets
        self.done_pixels += result.done_target_pixels
        self.done_cut += sum(result.done_target_cut)
        self.done_share += result.done_target_share
        self.done_contrast += result.done_target_contrast
        self.pool_in_band += result.pool_in_band
        self.pool_classes += result.pool_classes
        self.steps += len(result.steps)
        self.visible_steps += sum(s.target_visible for s in result.steps)
        self.frame_colours += [n for n, _ in result.frame_colours]
        self.frame_white += [w for _, w in result.frame_colours]
        self.add_rejections(result.rejections)

    def add_rejections(self, rejections: Iterable[Rejection]) -> None:
        self.reasons.update(r.reason for r in rejections)

    def metrics(self) -> dict:
        n_episodes = sum(self.per_split.values())
        return {
            "episodes": n_episodes,
            "episodes_per_split": dict(sorted(self.per_split.items())),
            "houses_per_split": dict(sorted(self.houses_per_split.items())),
            "houses_skipped_no_grid": self.houses_skipped,
            "houses_short_of_episodes": self.short_houses,
            "distinct_target_types": len(self.types),
            "targets_with_library_model": self.library_targets,
            "targets_with_library_model_share": round(self.library_targets / n_episodes, 4)
            if n_episodes else 0.0,
            "distinct_target_types_per_split": {
                s: len(t) for s, t in sorted(self.types_per_split.items())},
            "actions_per_episode": _stats(self.n_actions),
            "turns_per_episode": _stats(self.turns),
            "episodes_opening_with_a_turn": self.opening_turns,
            # grid steps from start to goal (the paths are monotone: the Manhattan distance)
            "start_distance_steps": distribution(self.start_steps),
            "done_target_pixels": distribution(self.done_pixels),
            "done_target_cut_at_edge": self.done_cut,
            "done_target_silhouette_share": distribution(self.done_share),
            # the share of the target's outline seen as an edge (sight.outline_contrast)
            "done_target_outline_contrast": distribution(self.done_contrast),
            # objects in the height band (the targets' pool) and the classes they fall in
            "target_pool": {"in_height_band": self.pool_in_band,
                            "classes_in_height_band": self.pool_classes},
            "action_distribution": action_table(self.actions, action_share_pct("before")),
            "shortest_path_length_m": _stats(self.lengths),
            "steps": self.steps,
            "steps_target_visible": self.visible_steps,
            "rejects_by_reason": dict(sorted(self.reasons.items())),
            "frames_rendered": self.frames,
            "frame_colours": self.colour_metrics(),
        }

    def colour_metrics(self) -> dict[str, float]:
        """Of the steps' frames: distinct colours and pure-white pixels (the white void)."""
        if not self.frame_colours:
            return {"frames": 0}
        white = np.asarray(self.frame_white)
        return {
            "frames": len(self.frame_colours),
            "distinct_colours_median": float(np.median(self.frame_colours)),
            "distinct_colours_min": int(min(self.frame_colours)),
            "white_pixels_mean_pct": round(float(white.mean()) * 100, 4),
            "frames_over_1pct_white_pct": round(float((white > 0.01).mean()) * 100, 2),
        }
