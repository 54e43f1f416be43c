"""Real houses for tests: built by the layout code, one per scene type in catalogue order."""

from __future__ import annotations

from pipeline.config import LayoutParams, load_params
from pipeline.layout.body import Body
from pipeline.layout.house import build_house
from pipeline.scene.catalogue import load_catalogue
from schemas.description import Description
from schemas.house import House


def real_houses(n: int, id_prefix: str) -> list[House]:
    """The first n multi-room houses with at least 50 objects (ids seed them: keep the prefix)."""
    catalogue = load_catalogue()
    body = Body.from_params(load_params())
    houses = []
    for i, scene_type in enumerate(catalogue.scene_types()):
        description = Description(
            description_id=f"desc-{i}", scene_type=scene_type,
            category=catalogue.category_of(scene_type), attributes=[], text=f"a {scene_type}",
            backend="test", model="test", raw_output="")
        house, _ = build_house(description, "train", LayoutParams(), 0, catalogue,
                               house_id=f"{id_prefix}-{i}", body=body)
        if house is not None and len(house.rooms) >= 2 and len(house.objects) >= 50:
            houses.append(house)
        if len(houses) == n:
            return houses
    raise AssertionError(f"the layout built fewer than {n} multi-room furnished houses")
