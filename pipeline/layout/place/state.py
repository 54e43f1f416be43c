"""The state of one room while it is furnished: what is placed, the free floor, fronts kept
clear; committing a pose."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import Polygon, box

from pipeline.layout.place.base import MIN_PART_M2, PATH_MARGIN_M, Item, RoomSpace
from pipeline.layout.place.boxes import _front_zone
from pipeline.layout.place.space import is_flat
from pipeline.scene.library import AXES
from pipeline.scene.meshes import Surface, support_surfaces
from schemas.catalogue import CatalogueObject
from schemas.house import HouseObject, Vec3


@dataclass
class Placed:
    obj: HouseObject
    entry: CatalogueObject
    box: np.ndarray  # (4,) world footprint
    y0: float
    y1: float
    surfaces: list[Surface] = field(default_factory=list)  # where small objects may stand


@dataclass
class RoomState:
    space: RoomSpace
    max_coverage: float
    placed: list[Placed] = field(default_factory=list)
    coverage_m2: float = 0.0
    # where the agent's centre may still be, with and without the path margin (shapely)
    free: tuple[object, object] | None = None
    fronts: list[tuple[np.ndarray, int]] = field(default_factory=list)  # (zone, owner index)
    related: dict[str, int] = field(default_factory=dict)  # target id -> objects related
    surface_use: dict[tuple[str, float], float] = field(default_factory=dict)  # m2 taken

    _boxes: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    _heights: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    def add(self, placed: Placed) -> None:
        self.placed.append(placed)
        self._boxes = np.vstack([self._boxes, placed.box[None, :]])
        self._heights = np.vstack([self._heights, [[placed.y0, placed.y1]]])

    def boxes(self, idx: list[int] | None = None) -> np.ndarray:
        """(n, 4) footprints of all placed objects, or of those at `idx`."""
        return self._boxes if idx is None else self._boxes[np.asarray(idx, int)]

    def heights(self) -> np.ndarray:
        return self._heights

    def floor_idx(self) -> list[int]:
        return [i for i, p in enumerate(self.placed) if p.obj.support == "floor"]

    def of_type(self, obj_type: str) -> list[int]:
        return [i for i, p in enumerate(self.placed) if p.entry.type == obj_type
                and p.obj.support in ("floor", "wall")]


def new_state(space: RoomSpace, max_coverage: float) -> RoomState:
    return RoomState(space=space, max_coverage=max_coverage)


def _grown(b: np.ndarray, r: float) -> Polygon:
    return box(b[0] - r, b[1] - r, b[2] + r, b[3] + r)


def _connected(space: RoomSpace, strict: object, loose: object) -> bool:
    """The strict free floor (obstacles grown by radius + margin) is one piece reaching every
    door, and the loose one (grown by the radius only) has no piece apart from it: no pocket
    the agent fits in but cannot reach."""
    parts = [g for g in getattr(strict, "geoms", [strict]) if g.area > MIN_PART_M2]
    if len(parts) != 1 or not all(parts[0].intersects(p) for p in space.approach):
        return False
    pieces = [g for g in getattr(loose, "geoms", [loose]) if g.area > MIN_PART_M2]
    return all(g.intersects(parts[0]) for g in pieces)


def _keeps_floor(state: RoomState, b: np.ndarray) -> tuple[bool, tuple[object, object]]:
    """Whether the free floor stays connected (see _connected) with a new obstacle at
    footprint b; and the free floor with it, (strict, loose)."""
    space = state.space
    strict, loose = state.free or (space.walkable, space.walkable)
    radius = space.body.agent_radius_m
    grown = _grown(b, radius + PATH_MARGIN_M)
    after = (strict.difference(grown), loose.difference(_grown(b, radius)))
    # an obstacle strictly inside the free floor only punches a hole in it
    if shapely.contains_properly(strict, grown) and not any(grown.intersects(p)
                                                            for p in space.approach):
        return True, after
    return _connected(space, *after), after


def _commit(state: RoomState, item: Item, entry: CatalogueObject, b: np.ndarray, yaw: int,
            y0: float, size: tuple[float, float, float], support: str,
            free: tuple[object, object] | None = None) -> HouseObject:
    w, h, d = size
    obj = HouseObject(
        id=item.id, object_type=entry.type, name=item.name, room_id=state.space.room.id,
        position=Vec3(x=_r((b[0] + b[2]) / 2), y=_r(y0 + h / 2), z=_r((b[1] + b[3]) / 2)),
        yaw_deg=int(yaw) % 360, size=Vec3(x=_r(w), y=_r(h), z=_r(d)), support=support,
        placement=entry.placement, shape=entry.shape, material=item.material, rgb=item.rgb,
        asset_id=item.match.asset_id if item.match else None,
        asset_library=item.match.library if item.match else None,
        match_score=item.match.score if item.match else None,
        asset_axes=item.match.axes if item.match and item.match.axes != AXES else None)
    surfaces = support_surfaces(obj, item.model_surfaces) if entry.holds else []
    state.add(Placed(obj=obj, entry=entry, box=b, y0=y0, y1=y0 + h, surfaces=surfaces))
    if free is not None:
        state.free = free
    if support == "floor" and not is_flat(entry, state.space.body.step_over_m):
        state.coverage_m2 += w * d
        if item.front_depth() > 0:
            zone = _front_zone(b[None, :], np.array([yaw]), item.front_depth())[0]
            state.fronts.append((zone, len(state.placed) - 1))
    return obj


def _r(v: float) -> float:
    return round(float(v), 5)
