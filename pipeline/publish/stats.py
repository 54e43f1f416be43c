"""Statistics for the card and the plots, gathered while the shards stream past.

Memory is bounded by vocabularies (scene types, target types, actions) and histogram bins, never by
the number of rows.
"""

from __future__ import annotations

import json
from collections import Counter, defaultdict
from dataclasses import dataclass, field

import pyarrow as pa

from pipeline.frames import check_step_images
from schemas.vocab import TRAIN, action_table

MAX_EXAMPLE_FRAMES = 64


@dataclass
class HouseStats:
    per_split: Counter[str] = field(default_factory=Counter)
    rooms: int = 0
    floor_area_m2: float = 0.0
    objects: int = 0
    object_types_per_house: int = 0
    object_types: set[str] = field(default_factory=set)  # catalogue base types
    object_names: set[str] = field(default_factory=set)  # open-vocabulary names
    scene_types: Counter[tuple[str, str]] = field(default_factory=Counter)  # (category, type)
    first_house_json: str | None = None

    @property
    def houses(self) -> int:
        return sum(self.per_split.values())


@dataclass
class EpisodeStats:
    path_bin_m: float  # the agent's step (sim.step_m): path lengths are multiples of it
    per_split: Counter[str] = field(default_factory=Counter)
    actions_per_split: Counter[str] = field(default_factory=Counter)
    length_m_per_split: defaultdict[str, float] = field(default_factory=lambda: defaultdict(float))
    path_bins: Counter[int] = field(default_factory=Counter)  # bin index -> episodes
    target_types: Counter[str] = field(default_factory=Counter)
    scene_targets: Counter[tuple[str, str]] = field(default_factory=Counter)

    @property
    def episodes(self) -> int:
        return sum(self.per_split.values())


@dataclass
class StepStats:
    per_split: Counter[str] = field(default_factory=Counter)
    example_episode: str | None = None  # preset, or the first training episode seen
    example_frames: list[tuple[int, bytes]] = field(default_factory=list)  # (step, image bytes)


@dataclass
class SampleStats:
    per_split: Counter[str] = field(default_factory=Counter)
    actions: Counter[str] = field(default_factory=Counter)
    actions_per_split: dict[str, Counter[str]] = field(default_factory=lambda: defaultdict(Counter))


def _columns(table: pa.Table, *names: str) -> list[list]:
    return [table.column(n).to_pylist() for n in names]


@dataclass
class RunStats:
    path_bin_m: float  # the episodes' path-length histogram bin: sim.step_m
    houses: HouseStats = field(default_factory=HouseStats)
    episodes: EpisodeStats = field(init=False)
    steps: StepStats = field(default_factory=StepStats)
    samples: dict[str, SampleStats] = field(
        default_factory=lambda: {"sft": SampleStats(), "sft_full": SampleStats()})

    def __post_init__(self) -> None:
        self.episodes = EpisodeStats(self.path_bin_m)

    def observe(self, config: str, table: pa.Table) -> None:
        if config == "houses":
            self._houses(table)
        elif config == "episodes":
            self._episodes(table)
        elif config == "steps":
            self._steps(table)
        else:
            self._samples(self.samples[config], table)

    def take(self, seen: RunStats, config: str) -> None:
        """What `config` observed into `seen` (a pool worker's copy), as `observe` dispatches."""
        if config in ("houses", "episodes", "steps"):
            setattr(self, config, getattr(seen, config))
        else:
            self.samples[config] = seen.samples[config]

    def _houses(self, table: pa.Table) -> None:
        h = self.houses
        splits, rooms, area, objects, types, categories, scenes, house_json = _columns(
            table, "split", "n_rooms", "floor_area_m2", "n_objects", "n_object_types",
            "category", "scene_type", "house_json")
        h.per_split.update(splits)
        h.rooms += sum(rooms)
        h.floor_area_m2 += sum(area)
        h.objects += sum(objects)
        h.object_types_per_house += sum(types)
        h.scene_types.update(zip(categories, scenes, strict=True))
        for text in house_json:
            objects = json.loads(text)["objects"]
            h.object_types.update(o["object_type"] for o in objects)
            h.object_names.update(o["name"] for o in objects)
        if h.first_house_json is None and house_json:
            h.first_house_json = house_json[0]

    def _episodes(self, table: pa.Table) -> None:
        e = self.episodes
        splits, n_actions, length, targets, scenes = _columns(
            table, "split", "n_actions", "shortest_path_length_m", "target_type", "scene_type")
        for split, n, metres in zip(splits, n_actions, length, strict=True):
            e.per_split[split] += 1
            e.actions_per_split[split] += n
            e.length_m_per_split[split] += metres
            e.path_bins[round(metres / e.path_bin_m)] += 1
        e.target_types.update(targets)
        e.scene_targets.update(zip(scenes, targets, strict=True))

    def _steps(self, table: pa.Table) -> None:
        check_step_images(table, "episodes/steps")  # no bytes published as an image unless one
        s = self.steps
        splits, episodes, steps = _columns(table, "split", "episode_id", "step")
        s.per_split.update(splits)
        if s.example_episode is None:
            s.example_episode = episodes[splits.index(TRAIN)] if TRAIN in splits \
                else episodes[0]
        if len(s.example_frames) >= MAX_EXAMPLE_FRAMES:
            return
        images = None
        for row, (episode, step) in enumerate(zip(episodes, steps, strict=True)):
            if episode == s.example_episode and len(s.example_frames) < MAX_EXAMPLE_FRAMES:
                images = images if images is not None else table.column("image")
                data = images[row].as_py()["bytes"]
                if data:
                    s.example_frames.append((step, data))

    @staticmethod
    def _samples(s: SampleStats, table: pa.Table) -> None:
        splits, actions = _columns(table, "split", "action")
        for split, action in zip(splits, actions, strict=True):
            s.per_split[split] += 1
            s.actions[action] += 1
            s.actions_per_split[split][action] += 1


def action_rows(counts: Counter[str]) -> list[tuple[str, int, float]]:
    """(action, count, share %) in the paper's order, then any other action by name."""
    return [(a, int(row["count"]), float(row["share_pct"]))
            for a, row in action_table(counts).items()]


def top_scene_types(h: HouseStats, per_category: int = 10) -> list[tuple[str, str, int]]:
    """(category, scene type, houses): the top scene types under each category, as in the paper."""
    by_category: dict[str, list[tuple[str, int]]] = defaultdict(list)
    for (category, scene), n in h.scene_types.items():
        by_category[category].append((scene, n))
    rows = []
    for category in sorted(by_category):
        ranked = sorted(by_category[category], key=lambda t: (-t[1], t[0]))[:per_category]
        rows.extend((category, scene, n) for scene, n in ranked)
    return rows


def top_targets(e: EpisodeStats, n: int = 20) -> list[tuple[str, int]]:
    return sorted(e.target_types.items(), key=lambda t: (-t[1], t[0]))[:n]


def path_histogram(e: EpisodeStats) -> list[tuple[float, int]]:
    """(bin start in metres, episodes), every bin from the shortest to the longest path."""
    if not e.path_bins:
        return []
    lo, hi = min(e.path_bins), max(e.path_bins)
    return [(round(b * e.path_bin_m, 2), e.path_bins.get(b, 0)) for b in range(lo, hi + 1)]
