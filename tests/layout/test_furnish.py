"""Selection, naming and placement on hand-made houses with a small hand-written catalogue, and
on the real catalogue: nothing interpenetrates (manifold3d on the meshes), nothing floats, doors
stay clear, coverage holds, the free floor stays connected to every door, named objects are in,
every unplaced object comes back as a rejection, and the same seed gives the same house."""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import manifold3d
import numpy as np
import pytest
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry import Polygon, box
from shapely.ops import unary_union

from pipeline.config import LayoutParams, load_params
from pipeline.layout.body import Body
from pipeline.layout.effects import Effects
from pipeline.layout.furnish import furnish, furnish_room, make_items
from pipeline.layout.naming import Namer
from pipeline.layout.place.relations import relation_holds
from pipeline.layout.select import select_objects
from pipeline.scene.meshes import object_mesh, support_surfaces
from schemas.catalogue import SceneCatalogue
from schemas.description import Attribute
from schemas.house import (
    Box2,
    Door,
    House,
    HouseObject,
    Point,
    Room,
    Vec3,
    Wall,
    Window,
)
from tests.support.tiny import make_params

REASONS = {"unplaceable", "blocks_path", "coverage_limit", "no_surface", "no_wall_space"}
T = 0.1  # wall thickness
AGENT_R = 0.2
TOL = 1e-4


# ----- a small hand-written catalogue -----------------------------------------------------------


def obj(type_: str, size: tuple, placement: str, shape: str, quantity=(1, 1), holds=(),
        relation=None, rooms=(), materials=(), colors=()) -> dict:
    w, h, d = size
    out = {"type": type_, "size_cm": {"width": w, "height": h, "depth": d},
           "placement": placement, "shape": shape, "quantity": quantity, "holds": list(holds),
           "rooms": list(rooms), "materials": list(materials), "colors": list(colors)}
    if relation:
        out["relation"] = {"kind": relation[0], "of": relation[1]}
    return out


SHOP = SceneCatalogue.model_validate({
    "rooms": ["test shop", "back room"],
    "objects": [
        obj("shop counter", ([150, 220], [90, 100], [60, 70]), "floor_wall", "counter",
            holds=["cup", "cash box", "jar"], rooms=["test shop"], materials=["oak", "marble"]),
        obj("tall shelf", ([80, 120], [170, 200], [35, 45]), "floor_wall", "shelf", (1, 2),
            holds=["book", "jar"], materials=["pine", "oak"]),
        obj("round table", ([70, 90], [72, 76], [70, 90]), "floor_middle", "table", (1, 2),
            holds=["cup", "jar"], materials=["oak", "marble"]),
        obj("cafe chair", ([42, 48], [80, 90], [44, 50]), "floor_middle", "chair", (2, 6),
            relation=("around", "round table"), materials=["oak", "rattan"]),
        obj("sofa", ([180, 220], [80, 90], [85, 95]), "floor_wall", "sofa",
            rooms=["test shop"], materials=["velvet", "leather"]),
        obj("coffee table", ([90, 110], [40, 45], [50, 60]), "floor_middle", "table",
            holds=["book"], relation=("in_front_of", "sofa"), rooms=["test shop"]),
        obj("armchair", ([75, 85], [80, 90], [75, 85]), "floor_middle", "sofa",
            relation=("facing", "sofa"), rooms=["test shop"], materials=["velvet"]),
        obj("side cabinet", ([60, 80], [80, 90], [40, 45]), "floor_wall", "cabinet",
            relation=("beside", "tall shelf"), holds=["jar"]),
        obj("floor lamp", ([35, 45], [150, 170], [35, 45]), "floor_corner", "lamp",
            relation=("near", "sofa"), rooms=["test shop"]),
        obj("waste bin", ([30, 35], [40, 50], [30, 35]), "floor_corner", "bin",
            relation=("far_from", "shop counter"), rooms=["test shop"]),
        obj("pedestal", ([40, 50], [90, 100], [40, 50]), "floor_middle", "box",
            relation=("aligned", "round table"), holds=["jar"], rooms=["test shop"]),
        obj("potted palm", ([50, 60], [140, 180], [50, 60]), "floor_corner", "plant", (1, 2)),
        obj("area rug", ([200, 240], [1, 2], [140, 170]), "floor_middle", "rug",
            rooms=["test shop"], materials=["wool"]),
        obj("storage crate", ([50, 70], [40, 60], [40, 50]), "floor_wall", "box", (2, 4),
            holds=["jar", "cash box"], rooms=["back room"], materials=["pine"]),
        obj("painting", ([50, 90], [40, 70], [3, 5]), "wall", "frame", (1, 3)),
        obj("wall mirror", ([40, 60], [60, 90], [3, 4]), "wall", "mirror"),
        obj("wall tv", ([90, 120], [55, 70], [5, 8]), "wall", "screen", rooms=["test shop"]),
        obj("wall shelf", ([60, 90], [20, 25], [20, 25]), "wall", "shelf", holds=["jar"]),
        obj("cup", ([8, 10], [9, 11], [8, 10]), "on_surface", "cylinder", (2, 6),
            materials=["ceramic"], colors=["white", "red"]),
        obj("book", ([15, 20], [3, 5], [22, 26]), "on_surface", "book", (3, 10)),
        obj("jar", ([10, 14], [14, 20], [10, 14]), "on_surface", "bottle", (1, 5),
            materials=["glass"]),
        obj("cash box", ([25, 30], [10, 12], [20, 25]), "on_surface", "box",
            materials=["brass", "pine"]),
    ],
})

BY_TYPE = {o.type: o for o in SHOP.objects}


@dataclass
class Material:
    rgb: tuple[float, float, float]
    family: str


@dataclass
class Style:
    materials: list[str]
    colors: list[str]


@dataclass
class Mods:
    materials: dict = field(default_factory=lambda: {
        "oak": Material((0.62, 0.45, 0.28), "wood"), "pine": Material((0.8, 0.65, 0.43), "wood"),
        "walnut": Material((0.36, 0.24, 0.15), "wood"),
        "marble": Material((0.92, 0.91, 0.89), "stone"),
        "rattan": Material((0.78, 0.63, 0.4), "wood"),
        "velvet": Material((0.45, 0.15, 0.25), "fabric"),
        "leather": Material((0.45, 0.28, 0.17), "leather"),
        "wool": Material((0.8, 0.76, 0.7), "fabric"),
        "ceramic": Material((0.93, 0.92, 0.88), "ceramic"),
        "glass": Material((0.8, 0.88, 0.9), "glass"),
        "brass": Material((0.71, 0.58, 0.26), "metal"),
        "wrought iron": Material((0.2, 0.2, 0.21), "metal"),
        "plastic": Material((0.9, 0.9, 0.9), "plastic")})
    colors: dict = field(default_factory=lambda: {
        "white": (0.97, 0.97, 0.97), "red": (0.8, 0.1, 0.1), "navy blue": (0.0, 0.0, 0.5),
        "sage green": (0.6, 0.7, 0.55), "cream": (0.99, 0.96, 0.82)})
    styles: dict = field(default_factory=lambda: {
        "rustic": Style(["walnut", "wrought iron", "wool"], ["cream", "sage green"]),
        "modern": Style(["glass", "marble", "plastic"], ["white", "navy blue"])})


@dataclass
class TinyCatalogue:
    scenes: dict
    modifiers: Mods = field(default_factory=Mods)

    def scene(self, scene_type: str) -> SceneCatalogue:
        return self.scenes[scene_type]

    def scene_types(self) -> list[str]:
        return list(self.scenes)

    def category_of(self, scene_type: str) -> str:
        return "test"


CATALOGUE = TinyCatalogue({"test shop": SHOP})


@dataclass(frozen=True)
class Knobs:
    style: str | None = None
    materials: list[str] = field(default_factory=list)
    colors: list[str] = field(default_factory=list)
    named_objects: list[str] = field(default_factory=list)
    borrowed: list = field(default_factory=list)
    accent_styles: list = field(default_factory=list)
    effects: Effects = field(default_factory=Effects)


# ----- hand-made houses -----------------------------------------------------------------------


def _walls_for(room_id: str, pts: list[tuple[float, float]], shared: dict) -> list[Wall]:
    walls = []
    for i, (a, b) in enumerate(zip(pts, pts[1:] + pts[:1], strict=True)):
        key = frozenset([a, b])
        walls.append(Wall(
            id=f"{room_id}-w{i}", room_id=room_id, start=Point(x=a[0], z=a[1]),
            end=Point(x=b[0], z=b[1]), height_m=2.7, thickness_m=T,
            exterior=key not in shared, neighbor_room_id=shared.get(key, {}).get(room_id),
            material="paint", rgb=(0.9, 0.9, 0.9), openings=[]))
    return walls


def _door(door_id: str, room0: str, room1: str | None, x0: float, z0: float, x1: float,
          z1: float, depth: float = 1.0) -> Door:
    """A door on the axis-aligned wall segment (x0, z0)-(x1, z1), clearance on both sides."""
    if z0 == z1:
        boxes = [Box2(min_x=x0, min_z=z0 - depth, max_x=x1, max_z=z0),
                 Box2(min_x=x0, min_z=z0, max_x=x1, max_z=z0 + depth)]
    else:
        boxes = [Box2(min_x=x0 - depth, min_z=z0, max_x=x0, max_z=z1),
                 Box2(min_x=x0, min_z=z0, max_x=x0 + depth, max_z=z1)]
    width = abs(x1 - x0) + abs(z1 - z0)
    return Door(id=door_id, kind="single" if width < 2 else "double", room0=room0, room1=room1,
                wall0="w", wall1=None, width_m=width, height_m=2.1,
                position=Vec3(x=(x0 + x1) / 2, y=0.0, z=(z0 + z1) / 2),
                hole_polygon=[Vec3(x=0, y=0, z=0), Vec3(x=width, y=2.1, z=0)],
                clearance_boxes=boxes)


def _window(win_id: str, room_id: str, x0: float, z0: float, x1: float, z1: float) -> Window:
    width = abs(x1 - x0) + abs(z1 - z0)
    return Window(id=win_id, room_id=room_id, wall_id="w", width_m=width, sill_m=0.9,
                  top_m=2.1, position=Vec3(x=(x0 + x1) / 2, y=1.5, z=(z0 + z1) / 2),
                  hole_polygon=[Vec3(x=0, y=0.9, z=0), Vec3(x=width, y=2.1, z=0)])


def make_house(rooms: list[tuple[str, str, list[tuple[float, float]]]], doors: list[Door],
               windows: list[Window], house_id: str = "test-house") -> House:
    edges: dict = {}
    for rid, _, pts in rooms:
        for a, b in zip(pts, pts[1:] + pts[:1], strict=True):
            edges.setdefault(frozenset([a, b]), []).append(rid)
    shared = {k: {v[0]: v[1], v[1]: v[0]} for k, v in edges.items() if len(v) == 2}
    walls = [w for rid, _, pts in rooms for w in _walls_for(rid, pts, shared)]
    return House(
        house_id=house_id, description_id="desc-0", scene_type="test shop", category="test",
        split="train", description="a test shop", attributes=[], unmatched_attributes=[],
        rooms=[Room(id=rid, room_type=rtype, floor_polygon=[Point(x=x, z=z) for x, z in pts],
                    floor_material="oak", floor_rgb=(0.6, 0.5, 0.4), wall_material="paint",
                    wall_rgb=(0.9, 0.9, 0.9)) for rid, rtype, pts in rooms],
        walls=walls, doors=doors, windows=windows, objects=[])


def two_room_house() -> House:
    """A 6 x 5 m shop and a 4 x 5 m back room side by side: a door between them, one to the
    outside, a window on the shop's north wall."""
    return make_house(
        [("room-0", "test shop", [(0, 0), (6, 0), (6, 5), (0, 5)]),
         ("room-1", "back room", [(6, 0), (10, 0), (10, 5), (6, 5)])],
        [_door("door-0", "room-0", "room-1", 6, 2, 6, 3),
         _door("door-1", "room-0", None, 1, 0, 2, 0)],
        [_window("win-0", "room-0", 3, 5, 4.5, 5)])


def l_shaped_house() -> House:
    """One L-shaped shop: 7 x 3 m along the south plus a 3 x 4 m wing to the north-west."""
    pts = [(0, 0), (7, 0), (7, 3), (3, 3), (3, 7), (0, 7)]
    return make_house([("room-0", "test shop", pts)],
                      [_door("door-0", "room-0", None, 5, 0, 6, 0)],
                      [_window("win-0", "room-0", 0, 4, 0, 5.5)])


PARAMS = LayoutParams()
BODY = Body.from_params(load_params())


# ----- independent checks -------------------------------------------------------------------


def footprint(o: HouseObject) -> Polygon:
    w, d = (o.size.x, o.size.z) if o.yaw_deg % 180 == 0 else (o.size.z, o.size.x)
    return box(o.position.x - w / 2, o.position.z - d / 2, o.position.x + w / 2,
               o.position.z + d / 2)


def bottom(o: HouseObject) -> float:
    return o.position.y - o.size.y / 2


def aabb(o: HouseObject) -> tuple[np.ndarray, np.ndarray]:
    b = footprint(o).bounds
    return (np.array([b[0], bottom(o), b[1]]), np.array([b[2], bottom(o) + o.size.y, b[3]]))


def manifold_of(o: HouseObject) -> manifold3d.Manifold:
    """The object's mesh as one solid: the union of its closed parts."""
    solids = []
    for part in object_mesh(o).split(only_watertight=False):
        mesh = manifold3d.Mesh(vert_properties=np.asarray(part.vertices, np.float32),
                               tri_verts=np.asarray(part.faces, np.uint32))
        solids.append(manifold3d.Manifold(mesh))
    return manifold3d.Manifold.batch_boolean(solids, manifold3d.OpType.Add)


def assert_no_interpenetration(objects: list[HouseObject]) -> int:
    """Meshes of objects whose boxes meet must not share volume; returns the pairs checked."""
    boxes = [aabb(o) for o in objects]
    solids: dict[int, manifold3d.Manifold] = {}
    checked = 0
    for i, j in itertools.combinations(range(len(objects)), 2):
        (lo1, hi1), (lo2, hi2) = boxes[i], boxes[j]
        if np.any(lo1 > hi2 + 1e-3) or np.any(lo2 > hi1 + 1e-3):
            continue
        a = solids.setdefault(i, manifold_of(objects[i]))
        b = solids.setdefault(j, manifold_of(objects[j]))
        volume = (a ^ b).volume()
        assert volume < 1e-6, (objects[i].id, objects[j].id, volume)
        checked += 1
    return checked


def inner_faces(room: Room) -> Polygon:
    return Polygon([(p.x, p.z) for p in room.floor_polygon]).buffer(-T / 2, join_style="mitre")


def assert_supported(house: House, objects: list[HouseObject]) -> None:
    by_id = {o.id: o for o in objects}
    rooms = {r.id: r for r in house.rooms}
    for o in objects:
        fp = footprint(o)
        inner = inner_faces(rooms[o.room_id])
        assert inner.buffer(TOL).contains(fp), f"{o.id} sticks into a wall"
        if o.support == "floor":
            assert bottom(o) == pytest.approx(0.0, abs=TOL), o.id
        elif o.support == "wall":
            assert bottom(o) > 0.2, o.id
            assert fp.distance(inner.exterior) < 0.005, f"{o.id} does not touch a wall"
            back = _back_edge(o)
            assert inner.exterior.buffer(0.005).contains(back), f"{o.id}: back not on the wall"
        else:
            s = by_id[o.support]
            assert s.room_id == o.room_id
            hits = [f for f in support_surfaces(s) if abs(f.y - bottom(o)) < TOL
                    and box(f.x0, f.z0, f.x1, f.z1).buffer(TOL).contains(fp)]
            assert hits, f"{o.id} floats above {s.id}"
            assert o.size.y <= hits[0].clearance + TOL


def _back_edge(o: HouseObject):
    from shapely.geometry import LineString

    x0, z0, x1, z1 = footprint(o).bounds
    return {0: LineString([(x0, z0), (x1, z0)]), 180: LineString([(x0, z1), (x1, z1)]),
            90: LineString([(x0, z0), (x0, z1)]), 270: LineString([(x1, z0), (x1, z1)])}[
        o.yaw_deg]


def assert_doors_clear(house: House, objects: list[HouseObject]) -> None:
    for door in house.doors:
        for b in door.clearance_boxes:
            zone = box(b.min_x, b.min_z, b.max_x, b.max_z)
            for o in objects:
                if o.support in ("floor", "wall") and bottom(o) < 2.0:
                    assert footprint(o).intersection(zone).area < 1e-9, (door.id, o.id)


def assert_coverage(house: House, objects: list[HouseObject], limit: float) -> None:
    for room in house.rooms:
        area = Polygon([(p.x, p.z) for p in room.floor_polygon]).area
        used = sum(o.size.x * o.size.z for o in objects if o.room_id == room.id
                   and o.support == "floor" and o.size.y > 0.05)
        assert used <= limit * area + 1e-6, room.id


def assert_floor_connected(house: House, objects: list[HouseObject],
                           radius: float = AGENT_R) -> None:
    """For each room: the free floor of an agent of `radius` around every door is one and the
    same piece."""
    blockers = unary_union([footprint(o).buffer(radius) for o in objects if bottom(o) < 1.8])
    probe_m = T / 2 + radius + 0.05
    for room in house.rooms:
        poly = Polygon([(p.x, p.z) for p in room.floor_polygon])
        free = poly.buffer(-(T / 2 + radius), join_style="mitre").difference(blockers)
        parts = list(getattr(free, "geoms", [free]))
        homes = set()
        for door in house.doors:
            if room.id not in (door.room0, door.room1):
                continue
            x, z = door.position.x, door.position.z
            probe = next(ShapelyPoint(x + dx * probe_m, z + dz * probe_m)
                         for dx, dz in ((0, 1), (0, -1), (1, 0), (-1, 0))
                         if poly.contains(ShapelyPoint(x + dx * probe_m, z + dz * probe_m)))
            home = [k for k, p in enumerate(parts) if p.intersects(probe)]
            assert home, f"{door.id} blocked in {room.id}"
            homes.add(home[0])
        assert len(homes) == 1, f"{room.id} is cut between its doors"
        big = [p for p in parts if p.area > 0.15]
        assert len(big) == 1, f"{room.id} has unreachable free floor"


def assert_valid(house: House, objects: list[HouseObject], rejections) -> None:
    ids = [o.id for o in objects]
    assert len(ids) == len(set(ids))
    assert {r.item_id for r in rejections}.isdisjoint(ids)
    assert all(o.yaw_deg in (0, 90, 180, 270) for o in objects)
    for r in rejections:
        assert r.stage == "layout" and r.reason in REASONS and r.house_id == house.house_id
    assert_supported(house, objects)
    assert_doors_clear(house, objects)
    assert_coverage(house, objects, PARAMS.max_floor_coverage)
    assert_floor_connected(house, objects)
    assert_no_interpenetration(objects)


def run(house: House, seed: int = 0, knobs: Knobs | None = None, params=PARAMS,
        catalogue=CATALOGUE, body: Body = BODY):
    return furnish(house, knobs or Knobs(), catalogue, np.random.default_rng(seed), params, body)


# ----- tests on the hand-made houses ------------------------------------------------------------


@pytest.mark.slow
def test_the_checks_catch_broken_layouts():
    house = two_room_house()
    objects, rejections = run(house, 0)
    assert_valid(house, objects, rejections)
    assert assert_no_interpenetration(objects) > 10  # small objects meet their supports
    small = next(o for o in objects if o.placement == "on_surface")
    lifted = small.model_copy(update={"position": small.position.model_copy(
        update={"y": small.position.y + 0.05})})
    with pytest.raises(AssertionError, match="floats"):
        assert_supported(house, [lifted if o is small else o for o in objects])
    table = next(o for o in objects if o.object_type == "round table")
    clash = table.model_copy(update={"id": "clash", "position": table.position.model_copy(
        update={"x": table.position.x + 0.2})})
    with pytest.raises(AssertionError):
        assert_no_interpenetration([table, clash])
    blocker = table.model_copy(update={"id": "blocker", "size": Vec3(x=0.6, y=0.7, z=9.0),
                                       "position": Vec3(x=3.0, y=0.35, z=2.5)})
    with pytest.raises(AssertionError):
        assert_floor_connected(house, [blocker])


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_two_room_house_is_valid(seed):
    house = two_room_house()
    objects, rejections = run(house, seed)
    assert len(objects) > 40
    assert {o.room_id for o in objects} == {"room-0", "room-1"}
    assert_valid(house, objects, rejections)
    placements = {o.placement for o in objects}
    assert placements == {"floor_wall", "floor_middle", "floor_corner", "on_surface", "wall"}


@pytest.mark.parametrize("seed", [0, 3])
def test_l_shaped_room_is_valid(seed):
    house = l_shaped_house()
    objects, rejections = run(house, seed)
    assert len(objects) > 25
    notch = box(3 + T / 2, 3 + T / 2, 7, 7)
    assert all(footprint(o).intersection(notch).area < 1e-9 for o in objects)
    assert_valid(house, objects, rejections)


def test_same_seed_same_objects_other_seed_other_objects():
    house = two_room_house()
    a = run(house, 7)
    b = run(house, 7)
    assert [o.model_dump() for o in a[0]] == [o.model_dump() for o in b[0]]
    assert [r.model_dump() for r in a[1]] == [r.model_dump() for r in b[1]]
    c = run(house, 8)
    assert [o.model_dump() for o in a[0]] != [o.model_dump() for o in c[0]]


def test_named_objects_are_included_in_the_main_room():
    house = two_room_house()
    knobs = Knobs(named_objects=["wall mirror", "cash box", "armchair"])
    for seed in range(4):
        objects, _ = run(house, seed, knobs)
        for t in knobs.named_objects:
            assert any(o.object_type == t and o.room_id == "room-0" for o in objects), (seed, t)


def test_the_agent_radius_param_spaces_the_furniture():
    """sim.agent_radius_m reaches placement: furnished for a 0.3 m agent, the room's free floor
    is one piece for that agent; furnished for the default 0.2 m, the same room is not."""
    wide = Body.from_params(make_params({"sim": {"agent_radius_m": 0.3}}))
    assert wide.agent_radius_m == 0.3 and BODY.agent_radius_m == AGENT_R
    house = l_shaped_house()
    for seed in (0, 1):
        objects, _ = run(house, seed, body=wide)
        assert len(objects) >= 20
        assert_floor_connected(house, objects, radius=0.3)
        narrow, _ = run(house, seed)
        assert_floor_connected(house, narrow)
        with pytest.raises(AssertionError, match="unreachable free floor"):
            assert_floor_connected(house, narrow, radius=0.3)


def test_every_selected_object_is_placed_or_rejected():
    house = two_room_house()
    rng = np.random.default_rng(5)
    namer = Namer(CATALOGUE.modifiers, None, [], [])
    picks = select_objects(house, SHOP, [], rng, PARAMS, BODY.step_over_m)
    for room in house.rooms:
        expected = {i.id for i in make_items(room, picks[room.id], namer,
                                             np.random.default_rng(9))}
        placed, rejected = furnish_room(house, room, picks[room.id], namer,
                                        np.random.default_rng(9), PARAMS, BODY)
        got = [o.id for o in placed] + [r.item_id for r in rejected]
        assert sorted(got) == sorted(expected)


def test_overfull_room_rejects_with_reasons():
    """A tight coverage limit and a small room: what does not fit is rejected, never lost."""
    house = make_house([("room-0", "test shop", [(0, 0), (3, 0), (3, 3), (0, 3)])],
                       [_door("door-0", "room-0", None, 1, 0, 2, 0)], [])
    params = PARAMS.model_copy(update={"max_floor_coverage": 0.15, "objects_per_m2": 6.0})
    objects, rejections = run(house, 0, Knobs(named_objects=["sofa", "shop counter"]),
                              params=params)
    assert rejections
    assert {r.reason for r in rejections} & {"coverage_limit", "unplaceable", "blocks_path"}
    assert all(r.reason in REASONS and r.detail for r in rejections)
    assert_coverage(house, objects, 0.15)
    assert_floor_connected(house, objects)


def test_no_holder_means_no_surface():
    scene = SceneCatalogue.model_validate({"rooms": ["test shop"], "objects": [
        obj("tall crate", ([60, 60], [280, 290], [40, 40]), "floor_wall", "box",
            holds=["cup"]),
        *[o.model_dump() for o in SHOP.objects if o.type in
          ("painting", "cup", "potted palm", "sofa", "waste bin", "wall mirror",
                        "floor lamp")]]})
    cat = TinyCatalogue({"test shop": scene})
    house = make_house([("room-0", "test shop", [(0, 0), (4, 0), (4, 4), (0, 4)])],
                       [_door("door-0", "room-0", None, 1, 0, 2, 0)], [])
    objects, rejections = run(house, 0, Knobs(named_objects=["cup"]), catalogue=cat)
    # the crate is taller than the room, so the cup has nowhere to stand
    assert not any(o.object_type == "cup" for o in objects)
    assert any(r.reason == "no_surface" and "cup" in r.item_id for r in rejections)


def test_relations_are_honoured():
    house = two_room_house()
    hits = {k: 0 for k in ("around", "in_front_of", "facing", "beside", "near", "far_from",
                           "aligned")}
    for seed in range(4):
        objects, _ = run(house, seed)
        for o in objects:
            rel = BY_TYPE[o.object_type].relation
            targets = [t for t in objects if rel and t.object_type == rel.of
                       and t.room_id == o.room_id]
            if not targets:
                continue
            ok = any(_holds(rel.kind, o, t) for t in targets)
            hits[rel.kind] += ok
    # each kind of relation is met at least once over a few seeds
    assert all(v > 0 for v in hits.values()), hits


def _holds(kind: str, o: HouseObject, t: HouseObject) -> bool:
    from pipeline.layout.place.state import Placed

    fp = np.array([footprint(o).bounds])
    placed = Placed(obj=t, entry=BY_TYPE[t.object_type], box=np.array(footprint(t).bounds),
                    y0=bottom(t), y1=bottom(t) + t.size.y)
    return bool(relation_holds(kind, fp, np.array([o.yaw_deg]), placed)[0])


def test_chairs_face_their_table():
    objects, _ = run(two_room_house(), 1)
    tables = [footprint(o) for o in objects if o.object_type == "round table"]
    chairs = [o for o in objects if o.object_type == "cafe chair"]
    assert tables and chairs
    for c in chairs:
        front = np.array([np.sin(np.radians(c.yaw_deg)), np.cos(np.radians(c.yaw_deg))])
        ahead = ShapelyPoint(c.position.x + front[0] * 0.5, c.position.z + front[1] * 0.5)
        near = min(tables, key=lambda t: t.distance(ShapelyPoint(c.position.x, c.position.z)))
        if near.distance(ShapelyPoint(c.position.x, c.position.z)) < 0.6:
            assert near.distance(ahead) < near.distance(
                ShapelyPoint(c.position.x, c.position.z))


def test_tall_objects_keep_off_windows_and_wall_objects_off_openings():
    house = two_room_house()
    zone = box(3 - 0.1, 5 - T / 2 - 0.5, 4.5 + 0.1, 5)  # in front of the window
    span = box(3, 5 - 0.2, 4.5, 5)
    for seed in range(3):
        objects, _ = run(house, seed)
        for o in objects:
            if o.support == "floor" and o.size.y > 0.88:
                assert footprint(o).intersection(zone).area < 1e-9, o.id
            if o.support == "wall":
                assert footprint(o).intersection(span).area < 1e-9, o.id


def test_wall_objects_hang_at_sensible_heights():
    for seed in range(3):
        objects, _ = run(two_room_house(), seed)
        for o in objects:
            if o.support != "wall":
                continue
            top = o.position.y + o.size.y / 2
            assert 0.3 <= bottom(o) and top <= 2.7 - 0.05 + TOL
            if o.shape == "frame":
                assert o.position.y == pytest.approx(1.5, abs=0.31)


def test_sizes_come_from_the_catalogue_ranges():
    objects, _ = run(two_room_house(), 2)
    for o in objects:
        s = BY_TYPE[o.object_type].size_cm
        for got, (lo, hi) in ((o.size.x, s.width), (o.size.y, s.height), (o.size.z, s.depth)):
            assert lo / 100 - TOL <= got <= hi / 100 + TOL, o.id


# ----- naming -------------------------------------------------------------------------------


def test_names_carry_the_style_materials_and_colours():
    mods = Mods()
    namer = Namer(mods, "rustic", ["walnut"], ["navy blue"])
    rng = np.random.default_rng(0)
    variants = [namer.variant(BY_TYPE[t], rng) for t in ("tall shelf", "sofa", "cup", "book")
                for _ in range(60)]
    names = [v.name for v in variants]
    assert all(any(n.endswith(t) for t in BY_TYPE) for n in names)
    assert any(n.startswith("rustic ") for n in names)
    assert any("walnut tall shelf" in n for n in names)  # a knob material of the same family
    assert any("navy blue" in n for n in names)
    assert len(set(names)) > 20
    for v in variants:
        named = [c for c in mods.colors if f" {c} " in f" {v.name} "]
        if named:
            assert v.rgb == mods.colors[named[0]]
        else:
            assert v.rgb == mods.materials[v.material].rgb
    # a book lists no materials: its name never claims one
    books = [v.name for v in variants if v.name.endswith("book")]
    assert not any(m in b for b in books for m in mods.materials)


def test_house_gets_one_style():
    objects, _ = run(two_room_house(), 4, Knobs(style="modern"))
    styled = [o.name for o in objects if o.name.split()[0] in ("rustic", "modern")]
    assert styled and all(n.startswith("modern ") for n in styled)


# ----- the real catalogue -------------------------------------------------------------------


REAL_SCENES = ["bakery", "bedroom", "office", "library"]


@pytest.fixture(scope="module")
def real_catalogue():
    from pipeline.scene.catalogue import load_catalogue

    return load_catalogue()


def _real_house(catalogue, scene_type: str, seed: int):
    from pipeline.layout.house import build_shell
    from pipeline.layout.knobs import map_attributes
    from schemas.description import Description

    attrs = [Attribute(name="Room Style", value="rustic farmhouse")]
    desc = Description(description_id=f"d-{scene_type}", scene_type=scene_type,
                       category=catalogue.category_of(scene_type), attributes=attrs,
                       text=f"a {scene_type}", backend="offline", model="test", raw_output="")
    knobs = map_attributes(attrs, scene_type, catalogue)
    rng = np.random.default_rng(seed)
    return build_shell(desc, f"h-{scene_type}", "train", knobs, catalogue, PARAMS, rng), knobs, rng


@pytest.mark.parametrize("scene_type", REAL_SCENES)
@pytest.mark.slow
def test_real_catalogue_houses_are_valid(real_catalogue, scene_type):
    if scene_type not in real_catalogue.scene_types():
        pytest.skip(f"{scene_type} not in the catalogue")
    house, knobs, rng = _real_house(real_catalogue, scene_type, 11)
    scene = real_catalogue.scene(scene_type)
    named = [o.type for o in scene.objects if o.placement == "floor_wall"][:1]
    knobs = knobs.__class__(**{**knobs.__dict__, "named_objects": named})
    objects, rejections = furnish(house, knobs, real_catalogue, rng, PARAMS, BODY)
    assert len(objects) >= 15
    assert len({o.object_type for o in objects}) >= 8
    assert all(any(o.object_type == t for o in objects) for t in named)
    assert_valid(house, objects, rejections)


def test_real_catalogue_yields_tens_of_thousands_of_names(real_catalogue):
    rng = np.random.default_rng(0)
    styles = sorted(real_catalogue.modifiers.styles)
    entries = [o for st in real_catalogue.scene_types() for o in real_catalogue.scene(st).objects]
    names = set()
    for k, style in enumerate(styles):
        namer = Namer(real_catalogue.modifiers, style, [], [])
        for entry in entries[k::4]:  # a quarter of the catalogue per style keeps this fast
            names.add(namer.variant(entry, rng).name)
    plain = Namer(real_catalogue.modifiers, None, [], [])
    names |= {plain.variant(e, rng).name for e in entries}
    assert len(names) > 20_000
