"""The layout stage's statistics (metrics.json), next to the paper's dataset comparison table."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from pipeline.geometry import room_polygon
from pipeline.layout.matching import Matcher
from pipeline.paper import dataset_comparison
from schemas.house import House
from schemas.rejection import Rejection
from schemas.vocab import SPLITS

PROCEDURAL = "procedural:"  # the look of an object without a model: its procedural shape
TOP_MODELS = 10
COMPARED = ("rooms_per_house", "room_size_m2", "objects_per_house", "object_types_per_house")


@dataclass
class SplitStats:
    houses: int = 0
    rooms: int = 0
    area_m2: float = 0.0
    objects: int = 0
    object_types: int = 0  # sum over houses of the distinct base types in each
    scene_types: set[str] = field(default_factory=set)
    names: set[str] = field(default_factory=set)
    base_types: set[str] = field(default_factory=set)
    rejects: Counter[str] = field(default_factory=Counter)
    attribute_values: int = 0  # entries of realised_attributes (object items one by one)
    attribute_values_realised: int = 0
    unmatched_values: Counter[str] = field(default_factory=Counter)  # "attribute: value"

    def add(self, house: House) -> None:
        self.attribute_values += len(house.realised_attributes)
        self.attribute_values_realised += sum(r.matched for r in house.realised_attributes)
        self.unmatched_values.update(f"{r.attribute}: {r.value}"
                                     for r in house.realised_attributes if not r.matched)
        self.houses += 1
        self.rooms += len(house.rooms)
        self.area_m2 += sum(
            room_polygon(r).area for r in house.rooms
        )
        self.objects += len(house.objects)
        types = {o.object_type for o in house.objects}
        self.object_types += len(types)
        self.scene_types.add(house.scene_type)
        self.names.update(o.name for o in house.objects)
        self.base_types.update(types)

    def summary(self) -> dict[str, object]:
        n = max(self.houses, 1)
        return {
            "houses": self.houses,
            "scene_types": len(self.scene_types),
            "rooms_per_house": round(self.rooms / n, 4),
            "room_size_m2": round(self.area_m2 / max(self.rooms, 1), 4),
            "objects_per_house": round(self.objects / n, 4),
            "object_types_per_house": round(self.object_types / n, 4),
            "distinct_object_types": len(self.names),
            "distinct_base_types": len(self.base_types),
            "rejects_by_reason": dict(sorted(self.rejects.items())),
            "attribute_values": self.attribute_values,
            "attribute_values_realised": self.attribute_values_realised,
            "attribute_values_unmatched_share": round(
                1 - self.attribute_values_realised / self.attribute_values, 4)
            if self.attribute_values else 0.0,
            "unmatched_values_top": dict(sorted(self.unmatched_values.items(),
                                                key=lambda kv: (-kv[1], kv[0]))[:20]),
        }


@dataclass
class LayoutStats:
    """Accumulates houses and rejections; `metrics()` is what metrics.json holds."""

    splits: dict[str, SplitStats] = field(default_factory=lambda: {s: SplitStats() for s in SPLITS})
    overall: SplitStats = field(default_factory=SplitStats)
    rejected_houses: Counter[str] = field(default_factory=Counter)
    object_types_placed: Counter[tuple[str, bool]] = field(default_factory=Counter)
    looks: Counter[str] = field(default_factory=Counter)  # asset id or procedural:<shape>
    names_of_look: dict[str, set[str]] = field(default_factory=dict)

    def add_house(self, house: House) -> None:
        self.splits[house.split].add(house)
        self.overall.add(house)
        self.object_types_placed.update((o.object_type, o.asset_id is not None)
                                        for o in house.objects)
        for o in house.objects:
            look = o.asset_id or f"{PROCEDURAL}{o.shape}"
            self.looks[look] += 1
            self.names_of_look.setdefault(look, set()).add(o.name)

    def add_rejection(self, rejection: Rejection, split: str | None) -> None:
        """An unplaceable object (split: its house's) or a rejected house (split None)."""
        self.overall.rejects[rejection.reason] += 1
        if split is None:
            self.rejected_houses[rejection.reason] += 1
        else:
            self.splits[split].rejects[rejection.reason] += 1

    def variety(self) -> dict[str, float | int]:
        """How many looks the placed objects wear: the models drawing them, the largest
        single model's and the 10 most used models' shares of all placed objects, the
        procedural shapes' share, and the display names each look draws (mean)."""
        total = sum(self.looks.values())
        models = Counter({k: n for k, n in self.looks.items() if not k.startswith(PROCEDURAL)})
        top = [n for _, n in models.most_common(TOP_MODELS)]
        share = (lambda n: round(n / total, 4)) if total else (lambda n: 0.0)
        looks = max(len(self.names_of_look), 1)
        with_model = [len(v) for k, v in self.names_of_look.items() if k in models]
        return {
            "models_drawing": len(models),
            "max_model_share": share(top[0] if top else 0),
            "top10_model_share": share(sum(top)),
            "procedural_share": share(total - sum(models.values())),
            "names_per_look": round(sum(len(v) for v in self.names_of_look.values()) / looks,
                                    4),
            "names_per_model": round(sum(with_model) / max(len(with_model), 1), 4),
        }

    def metrics(self) -> dict[str, object]:
        overall = self.overall.summary()
        table = dataset_comparison()
        paper = table["DivScene"]
        return {
            "overall": overall,
            "variety": self.variety(),
            "splits": {name: s.summary() for name, s in self.splits.items()},
            "rejected_houses": sum(self.rejected_houses.values()),
            "rejected_houses_by_reason": dict(sorted(self.rejected_houses.items())),
            "paper": table,
            "vs_paper": {
                key: {
                    "ours": overall[key],
                    "divscene": paper[key],
                    "ratio": round(float(overall[key]) / paper[key], 4),
                }
                for key in COMPARED
            },
        }


UNMATCHED_LISTED = 30


def library_metrics(matcher: Matcher | None, placed: Counter[tuple[str, bool]]) -> dict:
    """How many placed objects are drawn with a library model, and the most frequent types
    that are not (with their counts)."""
    total = sum(placed.values())
    drawn = sum(n for (_, matched), n in placed.items() if matched)
    unmatched = Counter({t: n for (t, matched), n in placed.items() if not matched})
    table = matcher.table if matcher is not None else {}
    return {
        "models": len(matcher.library.models) if matcher and matcher.library else 0,
        "catalogue_types_matched": sum(m is not None for m in table.values()),
        # of those, matched by a fallback query (matching.py fallback_queries)
        "catalogue_types_matched_by_fallback": len(matcher.fallbacks) if matcher else 0,
        "catalogue_types": len(table),
        "placed_objects": total,
        "placed_objects_with_model": drawn,
        "placed_with_model_share": round(drawn / total, 4) if total else 0.0,
        # the vocabulary the preference for library types narrows (layout.match.prefer_library)
        "placed_types": len({t for t, _ in placed}),
        "placed_types_with_model": len({t for t, matched in placed if matched}),
        "top_unmatched_types": dict(sorted(unmatched.items(),
                                           key=lambda kv: (-kv[1], kv[0]))[:UNMATCHED_LISTED]),
    }
