"""Placement's constants and the records it works on: the item to place, a failure, a wall's inner
face and a room's free space."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry import Polygon

from pipeline.layout.body import Body
from pipeline.layout.matching import Match
from pipeline.layout.shapes import load_shape_rules
from pipeline.scene.library import UnitSurface
from schemas.catalogue import CatalogueObject
from schemas.house import RGB, Room

PATH_MARGIN_M = 0.05  # passages stay at least 2 * (radius + margin) wide
APPROACH_GAP_M = 0.1  # door approach points: this far past the agent's clearance from the wall
GAP_M = 0.03  # between floor footprints
WALL_GAP_M = 0.01  # between a floor object's back and the wall
HANG_GAP_M = 0.002  # between a wall object's back and the wall
SMALL_GAP_M = 0.01  # between small objects, and from a surface's edge
FRONT_CLEAR_M = 0.35  # kept free in front of cabinets, shelves, counters ...
WINDOW_DEPTH_M = 0.5  # tall objects stay this far from a window's wall
WINDOW_SPAN_MARGIN_M = 0.1
DOOR_SPAN_MARGIN_M = 0.1  # wall objects stay this far from a door's frame
MIDDLE_MARGIN_M = 0.4  # "in the middle": this far from every wall
MIN_PART_M2 = 0.0625  # free-floor pieces smaller than one grid cell do not count
CONNECT_TRIES = 8
STEP_MAX_M, STEP_MIN_M = 0.25, 0.1
WALL_STEP_M = 0.1
CEILING_GAP_M = 0.05
MIN_HANG_BOTTOM_M = 0.3
TALL_SUPPORT_M = 1.8  # small objects prefer surfaces below this
MAX_SURFACES_TRIED = 8
SMALL_GRID = 9  # candidate positions per axis on a surface
NEAR_M, FAR_M = 1.5, 1.5  # near: footprint gap <= 1.5 m (centres >= 0.5 m apart); far: >= 1.5 m
NEAR_MIN_CENTRES_M = 0.5
ADJACENT_M = 0.35  # around / beside: footprints this close
FRONT_REACH_M = 1.2  # in_front_of: at most this far in front
FACING_REACH_M = 5.0
ALIGN_TOL_M = 0.02
EPS = 1e-9

W_RELATION, W_KIND, W_SPREAD, W_JITTER = 100.0, 10.0, 1.0, 0.6
W_BALANCE = 3.0  # per object already related to the same target
W_CENTRE = 0.5
W_SQUARE = 2.0  # a coffee table in front of a sofa lies along it
W_FRONT = 2.0  # for objects one faces: open floor ahead of the front
FRONT_REACH_SCORE_M = 2.0


@dataclass
class Item:
    """One object to place: the catalogue entry with its drawn size and look."""

    id: str
    entry: CatalogueObject
    size: tuple[float, float, float]  # width, height, depth (m)
    min_size: tuple[float, float, float]  # the catalogue's smallest, tried when size fails
    name: str
    material: str
    rgb: RGB
    named: bool = False
    front_clear: float = 0.0  # floor kept free in front (beyond the shape's default)
    match: Match | None = None  # the library model drawn instead of the procedural shape
    model_surfaces: tuple[UnitSurface, ...] | None = None  # the model's, when it holds things
    under_window: bool = False  # a window seat: only against a wall, centred under a window

    def front_depth(self) -> float:
        default = FRONT_CLEAR_M if self.entry.shape in load_shape_rules().front else 0.0
        return max(default, self.front_clear)


@dataclass(frozen=True)
class Failure:
    reason: str
    detail: str


@dataclass
class Edge:
    """A wall's inner face: `horizontal` edges run along x at z = line, others along z."""

    horizontal: bool
    line: float
    lo: float
    hi: float
    normal: tuple[int, int]  # into the room
    yaw: int  # facing into the room
    lo_convex: bool
    hi_convex: bool
    blocked: list[tuple[float, float]] = field(default_factory=list)  # doors, windows


@dataclass
class RoomSpace:
    room: Room
    usable: Polygon  # the floor inside the walls' inner faces
    is_rect: bool
    notches: np.ndarray | None  # (k, 4) rectangles of the bounds outside the floor
    bounds: tuple[float, float, float, float]
    area: float  # of the floor polygon (what coverage is measured against)
    edges: list[Edge]
    keep_free: np.ndarray  # (k, 4) door clearance boxes
    windows: np.ndarray  # (k, 4) zones in front of windows
    window_sills: np.ndarray  # (k,)
    walkable: Polygon  # where the agent's centre may be with no objects
    approach: list[ShapelyPoint]  # one per door of the room
    ceiling: float
    step: float
    body: Body
