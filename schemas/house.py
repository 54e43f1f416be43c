"""Houses: the output of the `layout` stage, shaped like the AI2-THOR / Holodeck house JSON.

Coordinates: x (east) and z (north) on the floor, y up, metres. Yaw and rotations are degrees,
0 facing north (+z), 90 facing east (+x), clockwise seen from above.
"""

from __future__ import annotations

from typing import Literal

from pydantic import ConfigDict, ValidationError, model_serializer, model_validator

from schemas.base import InputError, Part, Record
from schemas.description import Attribute
from schemas.vocab import Split

RGB = tuple[float, float, float]
MAX_COORDINATE_M = 10_000.0  # no house reaches 10 km from its origin; a coordinate past it is
# a damaged file (x1e7), whose grid would not fit in memory


class HouseJsonError(InputError):
    """A house_json that is not a valid house (cut short, NaN or far-off geometry)."""


class Geometry(Part):
    """A part of a house's geometry: every number finite (NaN and inf refused)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


def _within(values: dict[str, float]) -> None:
    far = {k: v for k, v in values.items() if abs(v) > MAX_COORDINATE_M}
    if far:
        raise ValueError(f"coordinates {far} lie more than {MAX_COORDINATE_M:g} m from the "
                         "house's origin")


class Point(Geometry):
    x: float
    z: float

    @model_validator(mode="after")
    def _near(self) -> Point:
        _within({"x": self.x, "z": self.z})
        return self


class Vec3(Geometry):
    x: float
    y: float
    z: float

    @model_validator(mode="after")
    def _near(self) -> Vec3:
        _within({"x": self.x, "y": self.y, "z": self.z})
        return self


class Box2(Geometry):
    """An axis-aligned floor rectangle."""

    min_x: float
    min_z: float
    max_x: float
    max_z: float


class Room(Geometry):
    id: str
    room_type: str
    floor_polygon: list[Point]  # counter-clockwise seen from above; rectangles and L-shapes
    floor_material: str
    floor_rgb: RGB
    wall_material: str
    wall_rgb: RGB


class WallOpening(Geometry):
    id: str  # the door or window id
    kind: Literal["door", "window"]
    offset_m: float  # from the wall's start to the opening's near edge, along the wall
    width_m: float
    bottom_m: float
    top_m: float


class Wall(Geometry):
    """One wall per room edge (a shared edge has two, one per room, as in AI2-THOR)."""

    id: str
    room_id: str
    start: Point
    end: Point
    height_m: float
    thickness_m: float
    exterior: bool
    neighbor_room_id: str | None = None
    material: str
    rgb: RGB
    openings: list[WallOpening]


class Door(Geometry):
    id: str
    kind: Literal["single", "double"]
    room0: str
    room1: str | None  # None: the door leads outside
    wall0: str
    wall1: str | None
    width_m: float
    height_m: float
    position: Vec3  # centre of the opening at floor level (y = 0)
    hole_polygon: list[Vec3]  # two corners in wall0's local frame (x along the wall, y up)
    clearance_boxes: list[Box2]  # floor kept free on each side of the door
    # the library door frame drawn in the opening (layout.match.openings), scaled to it;
    # the opening stays open: the agent walks through
    asset_id: str | None = None
    asset_library: str | None = None


class Window(Geometry):
    id: str
    room_id: str
    wall_id: str
    width_m: float
    sill_m: float
    top_m: float
    position: Vec3  # centre of the opening
    hole_polygon: list[Vec3]  # two corners in the wall's local frame
    asset_id: str | None = None  # the library window model drawn in the opening, scaled to it
    asset_library: str | None = None


class HouseObject(Geometry):
    id: str
    object_type: str  # the catalogue's base type, e.g. "bread rack"
    name: str  # the open-vocabulary display name, e.g. "rustic oak bread rack"
    room_id: str
    position: Vec3  # centre of the object's bounding box
    yaw_deg: int  # the object's front faces this way: 0, 90, 180 or 270
    size: Vec3  # width (x), height (y), depth (z) in the object's own frame
    support: str  # "floor", "wall", or the id of the object it stands on
    placement: str  # the catalogue's placement kind
    shape: str  # the procedural mesh kind
    material: str
    rgb: RGB
    # the library model drawn instead of the procedural shape (pipeline/layout/matching.py),
    # scaled to `size`; None: the procedural mesh of `shape`
    asset_id: str | None = None
    asset_library: str | None = None
    match_score: float | None = None  # text x size x placement score of the match, in [0, 1]
    # the model turned before scaling: which of its axes become the object's x, y, z ("zyx":
    # a stapler turned a quarter about the vertical; "xzy": a lying book stood up); None: as
    # its library has it (pipeline/scene/library.py `turned`)
    asset_axes: str | None = None


class RealisedAttribute(Part):
    """How one attribute value of the description shaped the house."""

    attribute: str  # the feature name, e.g. "Window"
    value: str  # the value as the description gives it, e.g. "no windows"
    effect: str  # what the layout did, e.g. "windows: none" or "fixtures: pendant lamp x3"
    matched: bool  # False: no rule took the value and the house ignores it


class Lighting(Geometry):
    """The house's light, read by the renderer. The sun is a directional light from
    `sun_direction` (a unit vector pointing from the house towards the sun, y up); the ambient
    term lights every face evenly. Colours follow the colour temperature."""

    sun_intensity: float = 1.0  # multiplies the sun's colour (0: no sun reaches in)
    ambient_intensity: float = 0.35  # multiplies the ambient colour
    colour_temperature_k: float = 5500.0  # of the interior light (warm ~2700, cool ~6500)
    rgb: RGB = (1.0, 1.0, 1.0)  # the colour of that temperature, max channel 1
    sun_direction: Vec3 = Vec3(x=0.36, y=0.8, z=0.48)
    source: str = "default"  # the Lighting value it came from, or "default"


class PlannerSource(Part):
    """Which parts of a house the language-model planner chose (layout.planner: llm) and which
    the catalogue filled in; room ids, and room/object-name keys for constraints."""

    model: str
    floor_plan_from_model: bool = False  # False: the catalogue's floor plan
    doors_model: list[str] = []  # "room-0|room-1": interior doors where the model put them
    doors_fallback: list[str] = []  # doors the catalogue placed (or added to join all rooms)
    windows_model: list[str] = []  # rooms whose window count the model chose
    windows_fallback: list[str] = []
    materials_model: list[str] = []
    materials_fallback: list[str] = []
    objects_model: list[str] = []  # rooms furnished with the model's objects
    objects_fallback: list[str] = []  # rooms the catalogue furnished
    constraints_model: list[str] = []
    constraints_fallback: list[str] = []
    rejected: int = 0  # answer items rejected (rejected.parquet, reason planner_*)


class House(Part):
    house_id: str
    description_id: str
    scene_type: str
    category: str
    split: Split
    description: str
    attributes: list[Attribute]
    unmatched_attributes: list[Attribute]  # values the layout could not map onto a knob
    style: str | None = None
    realised_attributes: list[RealisedAttribute] = []  # one entry per attribute value
    lighting: Lighting = Lighting()
    rooms: list[Room]
    walls: list[Wall]
    doors: list[Door]
    windows: list[Window]
    objects: list[HouseObject]
    planner: PlannerSource | None = None  # None (and left out of the JSON): the catalogue's

    @model_serializer(mode="wrap")
    def _without_absent_planner(self, handler):  # catalogue houses keep their exact JSON
        data = handler(self)
        if isinstance(data, dict) and data.get("planner", 0) is None:
            del data["planner"]
        return data


class HouseRow(Record):
    """One row of houses.parquet: summary columns plus the whole house as JSON."""

    SCHEMA_NAME = "house"
    SCHEMA_VERSION = 1
    ROWS_PER_READ = 64  # each row holds the whole house as JSON

    house_id: str
    description_id: str
    scene_type: str
    category: str
    split: Split
    n_rooms: int
    floor_area_m2: float
    n_objects: int
    n_object_types: int
    house_json: str

    @classmethod
    def from_house(cls, house: House) -> HouseRow:
        from shapely.geometry import Polygon

        area = sum(Polygon([(p.x, p.z) for p in r.floor_polygon]).area for r in house.rooms)
        return cls(
            house_id=house.house_id,
            description_id=house.description_id,
            scene_type=house.scene_type,
            category=house.category,
            split=house.split,
            n_rooms=len(house.rooms),
            floor_area_m2=round(area, 4),
            n_objects=len(house.objects),
            n_object_types=len({o.object_type for o in house.objects}),
            house_json=house.model_dump_json(),
        )

    def house(self) -> House:
        """The house its JSON holds; a damaged one is one line naming the house and the
        first thing wrong (HouseJsonError)."""
        try:
            return House.model_validate_json(self.house_json)
        except ValidationError as exc:
            err = exc.errors()[0]
            where = ".".join(str(p) for p in err["loc"]) or "the JSON"
            more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
            raise HouseJsonError(f"houses.parquet: house {self.house_id}: house_json is not a "
                                 f"valid house: {where}: {err['msg']}{more}") from None
