"""The house shell: floor plans, doors, windows, walls with real holes, splits, knobs, checks."""

from __future__ import annotations

import itertools
from collections import Counter

import numpy as np
import pytest
import trimesh
import yaml
from shapely.geometry import Polygon

from pipeline.config import LayoutParams, SplitParams, load_params
from pipeline.geometry import object_footprint as footprint
from pipeline.layout.body import Body
from pipeline.layout.floorplan import GRID_M, room_count_distribution
from pipeline.layout.house import (
    HouseInvalid,
    approach_point,
    build_shell,
    check_house,
    connected_rooms,
)
from pipeline.layout.knobs import LayoutKnobs, map_attributes, match_object, singular
from pipeline.layout.splits import assign_splits, split_requests
from pipeline.paths import PROMPTS_DIR
from pipeline.pictures.house import draw_top_down
from pipeline.scene.catalogue import Catalogue, CategoryEntry, Modifiers, SceneTypeIndex
from pipeline.scene.house import house_glb, house_meshes
from pipeline.scene.walls import FLOOR_THICKNESS_M, wall_length, wall_mesh
from pipeline.seeding import item_rng
from schemas.catalogue import CatalogueFile
from schemas.description import Attribute, Description
from schemas.house import House, HouseObject, Vec3, Wall

PARAMS = LayoutParams()
BODY = Body.from_params(load_params())

OBJECTS = [
    ("desktop computer", "on_surface"),
    ("office desk", "floor_wall"),
    ("office chair", "floor_middle"),
    ("server rack", "floor_wall"),
    ("filing cabinet", "floor_wall"),
    ("bookshelf", "floor_wall"),
    ("potted plant", "floor_corner"),
    ("wall clock", "wall"),
    ("water cooler", "floor_wall"),
]


def _scene(rooms: list[str]) -> dict:
    objects = []
    for name, placement in OBJECTS:
        obj = {
            "type": name,
            "size_cm": {"width": [40, 80], "height": [40, 120], "depth": [30, 60]},
            "placement": placement,
            "shape": "box",
        }
        if name == "office desk":
            obj["holds"] = ["desktop computer"]
        objects.append(obj)
    return {"rooms": rooms, "objects": objects}


@pytest.fixture(scope="module")
def catalogue() -> Catalogue:
    """A two-scene catalogue with the real modifier pools, independent of the real catalogue."""
    mods = Modifiers.model_validate(
        yaml.safe_load((PROMPTS_DIR / "objects" / "modifiers.yaml").read_text())
    )
    scenes = {
        "office": _scene(["office", "meeting room", "storage room"]),
        "bathroom": _scene(["bathroom"]),
    }
    file = CatalogueFile.model_validate({"category": "test", "scene_types": scenes})
    index = SceneTypeIndex(
        categories={"test": CategoryEntry(file="test.yaml", scene_types=list(scenes))}
    )
    return Catalogue(index=index, files={"test": file}, modifiers=mods)


def _description(i: int, scene_type: str, attributes: list[Attribute]) -> Description:
    return Description(
        description_id=f"desc-{i:06d}",
        scene_type=scene_type,
        category="test",
        attributes=attributes,
        text=f"a {scene_type}",
        backend="test",
        model="test",
        raw_output="",
    )


KNOB_CASES = [
    LayoutKnobs(),
    LayoutKnobs(n_rooms=1),
    LayoutKnobs(n_rooms=2, room_size="small"),
    LayoutKnobs(n_rooms=3, room_size="large"),
    LayoutKnobs(n_rooms=5),
    LayoutKnobs(n_rooms=5, room_size="large"),
]


@pytest.fixture(scope="module")
def shells(catalogue: Catalogue) -> list[House]:
    out = []
    for i in range(36):
        knobs = KNOB_CASES[i % len(KNOB_CASES)]
        scene_type = "bathroom" if i % 9 == 4 else "office"
        rng = item_rng(0, "test-shell", i)
        desc = _description(i, scene_type, [])
        out.append(build_shell(desc, f"house-{i:06d}", "train", knobs, catalogue, PARAMS, rng))
    return out


def _poly(room) -> Polygon:
    return Polygon([(p.x, p.z) for p in room.floor_polygon])


# --- floor plans -----------------------------------------------------------------------------


def test_room_counts_follow_the_knob_and_the_bounds(shells: list[House]) -> None:
    for i, house in enumerate(shells):
        wanted = KNOB_CASES[i % len(KNOB_CASES)].n_rooms
        assert 1 <= len(house.rooms) <= PARAMS.max_rooms
        if wanted is not None:
            assert len(house.rooms) == wanted


def test_room_count_distribution_averages_the_paper() -> None:
    probs = room_count_distribution(2.35, 5)
    assert probs.sum() == pytest.approx(1.0)
    assert float(probs @ np.arange(1, 6)) == pytest.approx(2.35, abs=1e-3)
    assert room_count_distribution(1.0, 5)[0] == pytest.approx(1.0)


def test_rooms_do_not_overlap(shells: list[House]) -> None:
    for house in shells:
        for a, b in itertools.combinations(house.rooms, 2):
            assert _poly(a).intersection(_poly(b)).area < 1e-9, (house.house_id, a.id, b.id)


def test_room_polygons_are_ccw_sides_in_bounds_corners_on_grid(shells: list[House]) -> None:
    for house in shells:
        for room in house.rooms:
            poly = _poly(room)
            assert poly.is_valid and poly.exterior.is_ccw
            assert len(room.floor_polygon) in (4, 6)
            pts = [(p.x, p.z) for p in room.floor_polygon]
            for (x0, z0), (x1, z1) in zip(pts, pts[1:] + pts[:1], strict=True):
                side = abs(x1 - x0) + abs(z1 - z0)
                assert x0 == x1 or z0 == z1  # axis-aligned
                assert PARAMS.min_side_m - 1e-9 <= side <= PARAMS.max_side_m + 1e-9
            for x, z in pts:
                assert x / GRID_M == pytest.approx(round(x / GRID_M), abs=1e-9)
                assert z / GRID_M == pytest.approx(round(z / GRID_M), abs=1e-9)


def test_l_shapes_and_main_room_type_appear(shells: list[House]) -> None:
    assert any(len(r.floor_polygon) == 6 for h in shells for r in h.rooms)
    for house in shells:
        assert house.rooms[0].room_type == house.scene_type


def test_rooms_connected_through_doors_with_an_entrance(shells: list[House]) -> None:
    for house in shells:
        assert connected_rooms(house) == {r.id for r in house.rooms}
        entrances = [d for d in house.doors if d.room1 is None]
        assert entrances and all(d.wall1 is None for d in entrances)
        check_house(house, PARAMS, BODY)  # an empty shell is valid


# --- openings --------------------------------------------------------------------------------


def test_windows_only_on_exterior_walls(shells: list[House]) -> None:
    assert sum(len(h.windows) for h in shells) > 0
    for house in shells:
        walls = {w.id: w for w in house.walls}
        for window in house.windows:
            wall = walls[window.wall_id]
            assert wall.exterior and wall.room_id == window.room_id
            assert window.sill_m < window.top_m <= wall.height_m


def test_openings_inside_their_walls_and_apart(shells: list[House]) -> None:
    for house in shells:
        for wall in house.walls:
            length = wall_length(wall)
            spans = sorted((o.offset_m, o.offset_m + o.width_m) for o in wall.openings)
            for lo, hi in spans:
                assert 0.25 <= lo and hi <= length - 0.25 + 1e-9, (wall.id, lo, hi, length)
            for (_, hi0), (lo1, _) in itertools.pairwise(spans):
                assert lo1 - hi0 >= 0.25, wall.id


def test_doors_match_their_walls(shells: list[House]) -> None:
    for house in shells:
        walls = {w.id: w for w in house.walls}
        for door in house.doors:
            w0 = walls[door.wall0]
            hole = next(o for o in w0.openings if o.id == door.id)
            assert door.width_m in (1.0, 2.0) and hole.width_m == door.width_m
            assert door.hole_polygon[0].x == pytest.approx(hole.offset_m)
            assert door.hole_polygon[1].x - door.hole_polygon[0].x == pytest.approx(door.width_m)
            assert door.hole_polygon[1].y == pytest.approx(door.height_m)
            assert len(door.clearance_boxes) == 2
            for box in door.clearance_boxes:
                dims = sorted([box.max_x - box.min_x, box.max_z - box.min_z])
                assert dims == pytest.approx(sorted([door.width_m, PARAMS.door_clearance_m]))
            if door.room1 is not None:
                w1 = walls[door.wall1]
                assert (w1.start, w1.end) == (w0.end, w0.start)
                assert w1.room_id == door.room1 and w0.neighbor_room_id == door.room1
                back = next(o for o in w1.openings if o.id == door.id)
                assert back.offset_m == pytest.approx(
                    wall_length(w0) - hole.offset_m - hole.width_m
                )


# --- geometry --------------------------------------------------------------------------------


def _hits(mesh: trimesh.Trimesh, origin: np.ndarray, direction: np.ndarray) -> int:
    """Triangles a ray crosses (Moller-Trumbore; trimesh's ray module needs rtree)."""
    tri = mesh.triangles
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    pvec = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, pvec)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    tvec = origin - tri[:, 0]
    u = np.einsum("ij,ij->i", tvec, pvec) * inv
    qvec = np.cross(tvec, e1)
    v = (qvec @ direction) * inv
    t = np.einsum("ij,ij->i", e2, qvec) * inv
    return int(np.sum(ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)))


def _through(wall: Wall, offset: float, height: float) -> tuple[np.ndarray, np.ndarray]:
    """A ray crossing the wall perpendicularly at (offset along it, height)."""
    d = np.array([wall.end.x - wall.start.x, wall.end.z - wall.start.z]) / wall_length(wall)
    n = np.array([-d[1], d[0]])
    p = np.array([wall.start.x, wall.start.z]) + d * offset - n * 1.0
    return np.array([p[0], height, p[1]]), np.array([n[0], 0.0, n[1]])


def test_wall_meshes_have_real_holes(shells: list[House]) -> None:
    doors = windows = 0
    for house in shells[:12]:
        for wall in house.walls:
            mesh = wall_mesh(wall)
            assert mesh.is_watertight
            for o in wall.openings:
                mid = o.offset_m + o.width_m / 2
                y = 1.0 if o.kind == "door" else (o.bottom_m + o.top_m) / 2
                assert _hits(mesh, *_through(wall, mid, y)) == 0, (wall.id, o.id)
                assert _hits(mesh, *_through(wall, mid, o.top_m + 0.2)) >= 2
                if o.kind == "window":
                    assert _hits(mesh, *_through(wall, mid, o.bottom_m / 2)) >= 2
                    windows += 1
                else:
                    doors += 1
            solid = [
                t
                for t in np.linspace(0.1, wall_length(wall) - 0.1, 15)
                if all(
                    not (o.offset_m - 0.05 <= t <= o.offset_m + o.width_m + 0.05)
                    for o in wall.openings
                )
            ]
            for t in solid:
                assert _hits(mesh, *_through(wall, t, 1.0)) >= 2
    assert doors > 0 and windows > 0


def test_house_meshes_and_glb(shells: list[House]) -> None:
    house = shells[3]
    meshes = house_meshes(house)
    kinds = Counter(m.kind for m in meshes)
    assert kinds["floor"] == len(house.rooms) and kinds["wall"] == len(house.walls)
    for m in meshes:
        assert len(m.mesh.faces) > 0 and m.mesh.visual.face_colors.shape[1] == 4
    floors = [m.mesh for m in meshes if m.kind == "floor"]
    for room, mesh in zip(house.rooms, floors, strict=True):
        assert mesh.bounds[1][1] == pytest.approx(0.0) and mesh.bounds[0][1] == pytest.approx(
            -FLOOR_THICKNESS_M
        )
        assert mesh.area > 2 * _poly(room).area - 1e-6
    glb = house_glb(house)
    assert glb[:4] == b"glTF" and glb == house_glb(house)
    loaded = trimesh.load(trimesh.util.wrap_as_stream(glb), file_type="glb")
    assert len(loaded.geometry) == len(meshes)
    # glTF is right-handed: z is negated, and the faces still point outward
    zs = [p.z for r in house.rooms for p in r.floor_polygon]
    assert loaded.bounds[0][2] == pytest.approx(-max(zs) - PARAMS.wall_thickness_m / 2, abs=1e-4)
    assert loaded.bounds[1][2] == pytest.approx(-min(zs) + PARAMS.wall_thickness_m / 2, abs=1e-4)
    floor = loaded.geometry[house.rooms[0].id]
    assert floor.volume > 0 and floor.is_winding_consistent


# --- validity --------------------------------------------------------------------------------


def _box_object(house: House, room_id: str, x: float, z: float, w: float, d: float) -> HouseObject:
    return HouseObject(
        id=f"obj-{len(house.objects)}",
        object_type="crate",
        name="crate",
        room_id=room_id,
        position=Vec3(x=x, y=0.5, z=z),
        yaw_deg=0,
        size=Vec3(x=w, y=1.0, z=d),
        support="floor",
        placement="floor_middle",
        shape="box",
        material="pine",
        rgb=(0.8, 0.6, 0.4),
    )


def test_check_house_rejects_blocked_doors_and_rooms(shells: list[House]) -> None:
    house = next(h for h in shells if len(h.rooms) == 1)
    room, door = house.rooms[0], house.doors[0]
    blocker = _box_object(house, room.id, door.position.x, door.position.z, 1.2, 1.2)
    with pytest.raises(HouseInvalid) as err:
        check_house(house.model_copy(update={"objects": [blocker]}), PARAMS, BODY)
    assert err.value.invalid.reason == "door_blocked"

    # three walls of objects boxing in the doorway's approach point: a pocket of < 5 cells
    p = approach_point(door, room, PARAMS, BODY)
    u = np.array([p.x - door.position.x, p.y - door.position.z])
    u = u / np.linalg.norm(u)
    v = np.array([-u[1], u[0]])
    gap = 0.15 + 0.2  # pocket half-width plus the agent's radius
    boxes = []
    for centre, along_u, along_v in [
        (u * (gap + 0.5), 1.0, 20.0),
        (v * (gap + 0.5) + u * 0.5, 2.0, 1.0),
        (-v * (gap + 0.5) + u * 0.5, 2.0, 1.0),
    ]:
        w, d = (along_u, along_v) if abs(u[0]) > 0.5 else (along_v, along_u)
        boxes.append(_box_object(house, room.id, p.x + centre[0], p.y + centre[1], w, d))
    with pytest.raises(HouseInvalid) as err:
        check_house(house.model_copy(update={"objects": boxes}), PARAMS, BODY)
    assert err.value.invalid.reason == "room_blocked"
    # without the far wall the pocket opens onto the room
    check_house(house.model_copy(update={"objects": boxes[1:]}), PARAMS, BODY)


def test_footprint_turns_with_yaw(shells: list[House]) -> None:
    obj = _box_object(shells[0], "room-0", 2.0, 3.0, 2.0, 0.5)
    b0 = footprint(obj).bounds
    b90 = footprint(obj.model_copy(update={"yaw_deg": 90})).bounds
    assert b0 == pytest.approx((1.0, 2.75, 3.0, 3.25))
    assert b90 == pytest.approx((1.75, 2.0, 2.25, 4.0))


def test_top_down_picture(shells: list[House]) -> None:
    image = draw_top_down(shells[4])
    assert image.ndim == 3 and image.shape[2] == 3 and image.dtype == np.uint8
    assert min(image.shape[:2]) > 300
    packed = (image[..., 0].astype(np.uint32) << 16) | (image[..., 1].astype(np.uint32) << 8)
    assert len(np.unique(packed | image[..., 2])) > 10  # not blank


# --- splits ----------------------------------------------------------------------------------


def _fake_houses(n: int, n_types: int) -> list[tuple[str, str]]:
    return [(f"house-{i:06d}", f"type-{i % n_types}") for i in range(n)]


def test_full_scale_splits_match_the_paper() -> None:
    houses = _fake_houses(4614, 81)
    split = assign_splits(houses, SplitParams(test_scene_types=81, valid_houses=27), 0)
    counts = Counter(split.values())
    assert counts == {"train": 4506, "validation": 27, "test": 81}
    types = dict(houses)
    test_types = [types[h] for h, s in split.items() if s == "test"]
    valid_types = [types[h] for h, s in split.items() if s == "validation"]
    assert len(set(test_types)) == 81 and len(set(valid_types)) == 27


def test_splits_are_deterministic_and_order_free() -> None:
    houses = _fake_houses(300, 30)
    params = SplitParams(test_scene_types=16, valid_houses=8)
    a = assign_splits(houses, params, 7)
    assert a == assign_splits(list(reversed(houses)), params, 7)
    assert a != assign_splits(houses, params, 8)
    assert Counter(a.values()) == {"train": 276, "validation": 8, "test": 16}


def test_small_runs_keep_a_training_set() -> None:
    split = assign_splits(_fake_houses(10, 10), SplitParams(test_scene_types=16, valid_houses=8), 0)
    assert Counter(split.values()) == {"train": 6, "test": 2, "validation": 2}
    with pytest.raises(ValueError, match="duplicate"):
        assign_splits([("h", "a"), ("h", "b")], SplitParams(), 0)


# --- knobs -----------------------------------------------------------------------------------


def test_knobs_from_free_text(catalogue: Catalogue) -> None:
    attrs = [
        Attribute(name="Number of Rooms", value="two connected rooms"),
        Attribute(name="Room Size", value="spacious and airy"),
        Attribute(name="Room Style", value="Victorian"),
        Attribute(name="Objects in the Room", value="computers, desks, chairs and a grand piano"),
        Attribute(name="Users of the Room", value="children of various ages"),
        Attribute(name="Configurations", value="individual cubicles"),
        Attribute(name="Flooring", value="polished oak"),
    ]
    knobs = map_attributes(attrs, "office", catalogue)
    assert knobs.n_rooms == 2 and knobs.room_size == "large"
    assert knobs.style == "victorian"  # Room Style outranks the users' "children" -> playful
    assert "oak" in knobs.materials
    assert knobs.named_objects == ["desktop computer", "office desk", "office chair"]
    unmatched = {(a.name, a.value) for a in knobs.unmatched}
    assert ("Objects in the Room", "grand piano") in unmatched
    assert ("Configurations", "individual cubicles") in unmatched


@pytest.mark.parametrize(
    ("value", "n_rooms"),
    [
        ("single room", 1),
        ("open-plan studio", 1),
        ("3 rooms", 3),
        ("several rooms", 3),
        ("a pair of adjoining rooms", 2),
        ("four", 4),
        ("who knows", None),
    ],
)
def test_room_count_words(catalogue: Catalogue, value: str, n_rooms: int | None) -> None:
    knobs = map_attributes([Attribute(name="Number of Rooms", value=value)], "office", catalogue)
    assert knobs.n_rooms == n_rooms
    assert bool(knobs.unmatched) == (n_rooms is None)


@pytest.mark.parametrize(
    ("value", "size"),
    [
        ("compact", "small"),
        ("cozy and intimate", "small"),
        ("spacious, medium-sized", "large"),
        ("moderately sized", "medium"),
        ("hard to say", None),
    ],
)
def test_room_size_words(catalogue: Catalogue, value: str, size: str | None) -> None:
    knobs = map_attributes([Attribute(name="Room Size", value=value)], "office", catalogue)
    assert knobs.room_size == size


def test_plurals_and_object_matching() -> None:
    assert [singular(w) for w in ["chairs", "shelves", "boxes", "benches", "glass", "series"]] == [
        "chair",
        "shelf",
        "box",
        "bench",
        "glass",
        "series",
    ]
    types = ["office chair", "server rack", "desktop computer", "chair"]
    assert match_object("chairs", types) == "chair"
    assert match_object("ergonomic office chairs", types) == "office chair"
    assert match_object("computers", types) == "desktop computer"
    assert match_object("servers", types) == "server rack"
    assert match_object("pianos", types) is None


def test_the_eval_cap_is_reported_when_it_bites() -> None:
    params = SplitParams(test_scene_types=16, valid_houses=8)
    small = split_requests(10, params)
    assert small == {"test_scene_types_asked": 16, "valid_houses_asked": 8, "eval_cap": 2,
                     "capped": 1}
    assert split_requests(100, params)["capped"] == 0
