"""The layout stage's per-house unit, in an importable module: a stage module runs as `__main__`
under `python -m stages.layout`, and a Ray worker would get a by-value copy of its functions
with a fresh planner for every house (the planner counts failed answers in a row, per process).
"""

from __future__ import annotations

from pipeline.config import LayoutParams
from pipeline.layout.body import Body
from pipeline.layout.house import build_house
from pipeline.layout.matching import Matcher, load_matcher
from pipeline.layout.planner.plan import Planner
from pipeline.llm.openai_client import OpenAIChatBackend
from pipeline.scene.catalogue import load_catalogue
from schemas.description import Description
from schemas.house import HouseRow
from schemas.rejection import Rejection
from schemas.vocab import TRAIN


def build_one(
    item: tuple[str, Description], params: LayoutParams, run_seed: int, body: Body,
    assets_dir: str | None = None,
) -> tuple[HouseRow | None, list[Rejection]]:
    """Per-house work in the pool or a Ray task; the split is a placeholder until
    assign_splits, which needs every house built. A planner that keeps failing raises
    PlannerStopped."""
    house_id, description = item
    house, rejected = build_house(
        description, TRAIN, params, run_seed, load_catalogue(), house_id=house_id,
        body=body, grid_check=True, matcher=matcher(params, assets_dir),
        planner=_planner(params, run_seed),
    )
    return (HouseRow.from_house(house) if house else None), rejected


_PLANNERS: dict[str, Planner] = {}


def _planner(params: LayoutParams, run_seed: int) -> Planner | None:
    """The process's planner (it counts failed answers in a row), None for the catalogue's."""
    if params.planner != "llm":
        return None
    key = f"{run_seed}/{params.model_dump_json()}"
    if key not in _PLANNERS:
        _PLANNERS[key] = Planner(OpenAIChatBackend(params.llm), params, run_seed)
    return _PLANNERS[key]


def matcher(params: LayoutParams, assets_dir: str | None) -> Matcher | None:
    if assets_dir is None:
        return None
    return load_matcher(assets_dir, params.match)
