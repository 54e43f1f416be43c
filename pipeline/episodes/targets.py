"""Targets: the pool an episode's target is drawn from, and the draw by stratum."""

from __future__ import annotations

import functools
import re
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from pipeline.config import EpisodesParams
from pipeline.episodes.sight import VIEW_SIDES
from pipeline.paths import PROMPTS_DIR
from schemas.house import House, HouseObject

UNRECOGNISABLE_FILE = PROMPTS_DIR / "episodes" / "unrecognisable_targets.yaml"


class UnrecognisableListError(ValueError):
    """The list of unrecognisable models is malformed; the message names the file and key."""


@dataclass(frozen=True)
class ModelRule:
    """One listed model: the name words it does not read as (None: any name), what was
    seen, and the sides it reads from under those names (None: none, it is not a target)."""

    words: tuple[str, ...] | None
    seen: str
    sides: tuple[str, ...] | None = None

    def applies(self, name: str) -> bool:
        return self.words is None or bool(set(re.findall(r"[a-z0-9]+", name.lower()))
                                          & set(self.words))


@functools.cache
def unrecognisable_models(path: Path = UNRECOGNISABLE_FILE) -> Mapping[str, ModelRule]:
    """asset_id -> its `ModelRule`, from prompts/episodes/unrecognisable_targets.yaml."""
    data = yaml.safe_load(path.read_text()) or {}
    return {str(asset_id): _model_rule(path, str(asset_id), entry)
            for asset_id, entry in (data.get("models") or {}).items()}


def _model_rule(path: Path, asset_id: str, entry: object) -> ModelRule:
    where = f"{path}: models.{asset_id}"
    if not isinstance(entry, dict) or "names" not in entry or "seen" not in entry:
        raise UnrecognisableListError(f"{where}: needs 'names' (a list of words, or all) "
                                      f"and 'seen'")
    names, sides = entry["names"], entry.get("sides")
    if names != "all" and not (isinstance(names, list) and names
                               and all(isinstance(w, str) and w for w in names)):
        raise UnrecognisableListError(f"{where}.names: a list of words or all, not {names!r}")
    if sides is not None and not (isinstance(sides, list) and sides
                                  and set(sides) < set(VIEW_SIDES)):
        raise UnrecognisableListError(f"{where}.sides: some of {list(VIEW_SIDES)} (not all), "
                                      f"not {sides!r}")
    words = None if names == "all" else tuple(w.lower() for w in names)
    return ModelRule(words, str(entry["seen"]), None if sides is None else tuple(sides))


def unrecognisable(obj: HouseObject, models: Mapping[str, ModelRule]) -> str | None:
    """Why the object is not a target a viewer can name (its model does not read as its
    name from any side: `unrecognisable_models`), or None."""
    rule = models.get(obj.asset_id or "")
    if rule is None or rule.sides is not None or not rule.applies(obj.name):
        return None
    return f"{obj.name!r} drawn by {obj.asset_id}: {rule.seen}"


def readable_sides(obj: HouseObject, models: Mapping[str, ModelRule]) -> tuple[str, ...] | None:
    """The sides (`sight.view_side`) the object's model reads as its name from, when the list
    names only some; None: any side."""
    rule = models.get(obj.asset_id or "")
    if rule is None or rule.sides is None or not rule.applies(obj.name):
        return None
    return rule.sides


def object_overlaps_heights(obj: HouseObject, low: float, high: float) -> bool:
    """Whether the object's vertical extent [bottom, top] overlaps [low, high]."""
    bottom = obj.position.y - obj.size.y / 2.0
    top = obj.position.y + obj.size.y / 2.0
    return bottom <= high and top >= low


def alike_classes(house: House) -> dict[str, tuple[str, ...]]:
    """Each object's class, by id: the sorted ids of the house's objects a viewer cannot tell
    apart from it, those sharing its display name or its library model, connected (the union
    of both relations; schemas/episode.py `TARGET_RULE`)."""
    parent = {o.id: o.id for o in house.objects}

    def root(i: str) -> str:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    first: dict[tuple[str, str], str] = {}
    for o in sorted(house.objects, key=lambda o: o.id):
        keys = [("name", o.name)] + ([("model", o.asset_id)] if o.asset_id is not None else [])
        for key in keys:
            if key in first:
                parent[root(o.id)] = root(first[key])
            else:
                first[key] = o.id
    members: dict[str, list[str]] = {}
    for i in sorted(parent):
        members.setdefault(root(i), []).append(i)
    return {i: tuple(members[root(i)]) for i in parent}


def target_candidates(house: House, params: EpisodesParams,
                      models_only: bool = False) -> list[HouseObject]:
    """The house's objects that can be targets, by id: the release's rule (not a wall, and
    walls and floors are not objects; the box's vertical extent overlaps
    [target_min_height_m, target_max_height_m]); with `models_only`, of those only the ones
    drawn with a library model (every object of the release is a model; a procedural
    stand-in box is not a target a viewer can name), unless none is (a house built without
    a library); with `exclude_unrecognisable_models`, none whose model does not read as its
    name (`unrecognisable`)."""
    band = height_band(house, params)
    modelled = [o for o in band if o.asset_id is not None]
    pool = modelled if models_only and modelled else band
    if params.exclude_unrecognisable_models:
        models = unrecognisable_models()
        pool = [o for o in pool if unrecognisable(o, models) is None]
    return pool


def height_band(house: House, params: EpisodesParams) -> list[HouseObject]:
    """The house's objects whose box's vertical extent overlaps [target_min_height_m,
    target_max_height_m], by id."""
    low, high = params.target_min_height_m, params.target_max_height_m
    return sorted((o for o in house.objects if object_overlaps_heights(o, low, high)),
                  key=lambda o: o.id)


def unrecognisable_in_band(house: House, params: EpisodesParams) -> list[tuple[HouseObject, str]]:
    """The objects of the height band left out as targets because their model does not read
    as their name, with why (empty unless `exclude_unrecognisable_models`)."""
    if not params.exclude_unrecognisable_models:
        return []
    models = unrecognisable_models()
    found = [(o, unrecognisable(o, models)) for o in height_band(house, params)]
    return [(o, why) for o, why in found if why is not None]


SMALL_TARGET_M = 0.3  # a target whose box's largest side is under this is small (its stratum)
Stratum = tuple[str, bool]  # (floor / on top / wall, small)


def target_stratum(obj: HouseObject) -> Stratum:
    """The object's kind (what it stands on: the floor, a wall, or on top of another object)
    and whether it is small: the draw keeps the pool's shares of these."""
    kind = obj.support if obj.support in ("floor", "wall") else "on top"
    return kind, max(obj.size.x, obj.size.y, obj.size.z) < SMALL_TARGET_M


def target_order(candidates: Sequence[HouseObject],
                 rng: np.random.Generator) -> list[HouseObject]:
    """The candidates in a seeded uniform order (the release draws a target uniformly among the
    eligible objects, whatever its kind or size)."""
    ordered = sorted(candidates, key=lambda o: o.id)
    return [ordered[k] for k in rng.permutation(len(ordered))]


def next_target(order: Sequence[HouseObject], used_types: set[str], tried: set[str],
                stratum: Stratum | None = None) -> HouseObject | None:
    """The first untried object of a type not used in the house yet; failing that, of a used
    type (the release tries used types last); else None. Of `stratum` alone, when given."""
    for allow_used in (False, True):
        for obj in order:
            if ((obj.name in used_types) == allow_used and obj.id not in tried
                    and (stratum is None or target_stratum(obj) == stratum)):
                return obj
    return None


def stratum_counts(candidates: Iterable[HouseObject]) -> dict[Stratum, int]:
    """How many of the candidates each stratum holds."""
    return dict(Counter(target_stratum(o) for o in candidates))


class TargetDraw:
    """A house's targets, drawn so that the episodes keep the pool's shares of kind and size
    (`target_stratum`) whatever the Done view rejects and whatever types repeat: a stratum is
    drawn with probability proportional to `weights` (the pool's counts: the build's, or
    without them the house's own, which is the release's uniform draw) among the strata with
    untried objects, then its objects are tried in a seeded uniform order, types not yet used
    in the house first, until one gives an episode; a stratum none of whose objects does is
    counted (`exhausted`) and the draw is made again among the strata left."""

    def __init__(self, candidates: Sequence[HouseObject], rng: np.random.Generator,
                 weights: dict[Stratum, float] | None = None) -> None:
        self.order = target_order(candidates, rng)
        self.rng = rng
        self.weights = weights if weights is not None else stratum_counts(candidates)
        self.used_types: set[str] = set()
        self.tried: set[str] = set()
        self.stratum: Stratum | None = None  # kept until one of its objects gives an episode
        self.exhausted: list[Stratum] = []
        self.drawn: list[Stratum] = []  # every stratum drawn, in order

    def next(self) -> HouseObject | None:
        """The next target to try; None when every object was tried."""
        while True:
            if self.stratum is None:
                self.stratum = self._draw_stratum()
                if self.stratum is None:
                    return None
                self.drawn.append(self.stratum)
            target = next_target(self.order, self.used_types, self.tried, self.stratum)
            if target is not None:
                self.tried.add(target.id)
                return target
            self.exhausted.append(self.stratum)
            self.stratum = None

    def _draw_stratum(self) -> Stratum | None:
        left = sorted({target_stratum(o) for o in self.order if o.id not in self.tried})
        if not left:
            return None
        w = np.array([float(self.weights.get(s, 0)) for s in left])
        if w.sum() <= 0:  # strata the weights do not know: the house's own counts
            w = np.array([float(sum(target_stratum(o) == s for o in self.order)) for s in left])
        return left[int(self.rng.choice(len(left), p=w / w.sum()))]

    def gave_episode(self, target: HouseObject) -> None:
        self.used_types.add(target.name)
        self.stratum = None
