"""The shares of each planned part that came from the model, over the houses of a run."""

from __future__ import annotations

from dataclasses import dataclass, field

from schemas.house import House

PARTS = ("floor_plan", "doors", "windows", "materials", "objects", "constraints")


@dataclass
class PlannerShares:
    counts: dict[str, list[int]] = field(
        default_factory=lambda: {p: [0, 0] for p in PARTS})  # part -> [model, fallback]
    objects_model_named: int = 0  # placed objects whose type the model named
    objects: int = 0
    rejected: int = 0

    def add_house(self, house: House) -> None:
        src = house.planner
        if src is None:
            return
        self.counts["floor_plan"][0 if src.floor_plan_from_model else 1] += 1
        for part in PARTS[1:]:
            self.counts[part][0] += len(getattr(src, f"{part}_model"))
            self.counts[part][1] += len(getattr(src, f"{part}_fallback"))
        model_rooms = set(src.objects_model)
        self.objects += len(house.objects)
        self.objects_model_named += sum(o.room_id in model_rooms for o in house.objects)
        self.rejected += src.rejected

    def metrics(self) -> dict:
        out: dict = {}
        for part, (model, fallback) in self.counts.items():
            total = model + fallback
            out[f"{part}_from_model"] = model
            out[f"{part}_from_catalogue"] = fallback
            out[f"{part}_model_share"] = round(model / total, 4) if total else 0.0
        out["placed_objects_model_share"] = (
            round(self.objects_model_named / self.objects, 4) if self.objects else 0.0)
        out["rejected_answer_items"] = self.rejected
        return out
