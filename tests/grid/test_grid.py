"""The reachable grid on hand-built houses: exact cells by hand, an independent brute-force
distance check, islands, room assignment, record round trips, and the grid stage."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pipeline.geometry import object_footprint
from pipeline.grid import (
    GridError,
    ReachableGrid,
    compute_grid,
    object_blocks,
)
from schemas.house import (
    Door,
    House,
    HouseObject,
    Point,
    Room,
    Vec3,
    Wall,
    WallOpening,
    Window,
)
from tests.support.tiny import make_params

RADIUS, HEIGHT, CELL, STEP_OVER = 0.2, 1.8, 0.25, 0.05
THICK = 0.1


# ---------------------------------------------------------------------------------------------
# Hand-built houses (shared with tests/sim/test_sim.py)


def room(room_id: str, x0: float, z0: float, x1: float, z1: float) -> Room:
    corners = [(x0, z0), (x1, z0), (x1, z1), (x0, z1)]  # counter-clockwise from above
    return Room(
        id=room_id, room_type="kitchen", floor_polygon=[Point(x=x, z=z) for x, z in corners],
        floor_material="oak", floor_rgb=(0.6, 0.5, 0.4), wall_material="paint",
        wall_rgb=(0.9, 0.9, 0.85),
    )


def room_walls(r: Room, openings: dict[int, list[WallOpening]] | None = None,
               neighbours: dict[int, str] | None = None) -> list[Wall]:
    """One wall per edge; edge k runs from corner k to corner k+1."""
    openings, neighbours = openings or {}, neighbours or {}
    pts = r.floor_polygon
    walls = []
    for k in range(len(pts)):
        a, b = pts[k], pts[(k + 1) % len(pts)]
        walls.append(Wall(
            id=f"{r.id}-wall-{k}", room_id=r.id, start=a, end=b, height_m=2.7,
            thickness_m=THICK, exterior=k not in neighbours, neighbor_room_id=neighbours.get(k),
            material="paint", rgb=(0.9, 0.9, 0.85), openings=openings.get(k, []),
        ))
    return walls


def door_opening(door_id: str, offset: float, width: float = 1.0) -> WallOpening:
    return WallOpening(id=door_id, kind="door", offset_m=offset, width_m=width, bottom_m=0.0,
                       top_m=2.1)


def box_object(obj_id: str, room_id: str, x: float, z: float, size: tuple[float, float, float],
               yaw: int = 0, bottom: float = 0.0, rgb: tuple[float, float, float] = (0.5, 0.5, 0.5),
               support: str = "floor", shape: str = "box") -> HouseObject:
    w, h, d = size
    return HouseObject(
        id=obj_id, object_type=obj_id.split("-")[0], name=obj_id, room_id=room_id,
        position=Vec3(x=x, y=bottom + h / 2, z=z), yaw_deg=yaw, size=Vec3(x=w, y=h, z=d),
        support=support, placement="floor_middle", shape=shape, material="wood", rgb=rgb,
    )


def two_room_house(objects: list[HouseObject] | None = None, extra_rooms: list[Room] = ()) -> House:
    """Room A [0,4]x[0,4] and room B [4,7]x[0,4]; a 1 m door between them at z in [1.5, 2.5]
    (both walls of the shared edge x = 4 have the hole), an exterior door in A's south wall at
    x in [1.5, 2.5], a window in B's north wall."""
    a, b = room("room-a", 0, 0, 4, 4), room("room-b", 4, 0, 7, 4)
    # A's east edge (k=1) runs (4,0)->(4,4): the hole is at offset 1.5; B's west edge (k=3)
    # runs (4,4)->(4,0): the same hole at offset 4 - 2.5 = 1.5.
    walls = room_walls(a, {0: [door_opening("door-out", 1.5)], 1: [door_opening("door-ab", 1.5)]},
                       {1: "room-b"})
    window = WallOpening(id="window-0", kind="window", offset_m=1.0, width_m=1.0, bottom_m=0.9,
                         top_m=2.1)
    walls += room_walls(b, {3: [door_opening("door-ab", 1.5)], 2: [window]}, {3: "room-a"})
    rooms = [a, b, *extra_rooms]
    for r in extra_rooms:
        walls += room_walls(r)
    doors = [
        Door(id="door-ab", kind="single", room0="room-a", room1="room-b", wall0="room-a-wall-1",
             wall1="room-b-wall-3", width_m=1.0, height_m=2.1, position=Vec3(x=4, y=0, z=2),
             hole_polygon=[Vec3(x=1.5, y=0, z=0), Vec3(x=2.5, y=2.1, z=0)], clearance_boxes=[]),
        Door(id="door-out", kind="single", room0="room-a", room1=None, wall0="room-a-wall-0",
             wall1=None, width_m=1.0, height_m=2.1, position=Vec3(x=2, y=0, z=0),
             hole_polygon=[Vec3(x=1.5, y=0, z=0), Vec3(x=2.5, y=2.1, z=0)], clearance_boxes=[]),
    ]
    windows = [Window(id="window-0", room_id="room-b", wall_id="room-b-wall-2", width_m=1.0,
                      sill_m=0.9, top_m=2.1, position=Vec3(x=6.0, y=1.5, z=4.0),
                      hole_polygon=[Vec3(x=1, y=0.9, z=0), Vec3(x=2, y=2.1, z=0)])]
    return House(
        house_id="house-test", description_id="desc-0", scene_type="kitchen", category="home",
        split="train", description="a test kitchen", attributes=[], unmatched_attributes=[],
        rooms=rooms, walls=walls, doors=doors, windows=windows, objects=objects or [],
    )


def furnished_objects() -> list[HouseObject]:
    return [
        # table in A: footprint x [1.0, 2.0], z [2.2, 2.8]
        box_object("table-0", "room-a", 1.5, 2.5, (1.0, 0.75, 0.6), rgb=(0.8, 0.1, 0.1),
                   shape="table"),
        # a cup on the table
        box_object("cup-0", "room-a", 1.5, 2.5, (0.1, 0.1, 0.1), bottom=0.75,
                   rgb=(0.1, 0.1, 0.8), support="table-0"),
        # a shelf against B's east wall facing west: footprint x [6.55, 6.95], z [1.4, 2.6]
        box_object("shelf-0", "room-b", 6.75, 2.0, (1.2, 1.8, 0.4), yaw=270,
                   rgb=(0.1, 0.7, 0.1), shape="shelf"),
        # a painting hung above the agent's head on A's north wall: never blocks
        box_object("painting-0", "room-a", 2.0, 3.93, (0.8, 0.5, 0.04), yaw=180, bottom=1.9,
                   shape="frame", support="wall"),
        # a rug in B: walked over
        box_object("rug-0", "room-b", 5.5, 1.0, (1.5, 0.01, 1.0), shape="rug"),
        # a lamp in B: round, but its footprint is its box
        box_object("lamp-0", "room-b", 5.0, 3.2, (0.4, 1.6, 0.4), shape="lamp"),
    ]


def grid_of(house: House) -> tuple[ReachableGrid, object]:
    return compute_grid(house, CELL, RADIUS, HEIGHT, STEP_OVER)


# ---------------------------------------------------------------------------------------------
# Footprints


def test_footprint_of_a_rotated_object_swaps_width_and_depth():
    shelf = box_object("shelf-0", "r", 6.75, 2.0, (1.2, 1.8, 0.4), yaw=270)
    assert object_footprint(shelf).bounds == pytest.approx((6.55, 1.4, 6.95, 2.6))
    table = box_object("table-0", "r", 1.5, 2.5, (1.0, 0.75, 0.6), yaw=180)
    assert object_footprint(table).bounds == pytest.approx((1.0, 2.2, 2.0, 2.8))
    tilted = box_object("t-0", "r", 0.0, 0.0, (2.0, 1.0, 0.0001), yaw=45)
    assert object_footprint(tilted).bounds == pytest.approx(
        (-math.sqrt(0.5), -math.sqrt(0.5), math.sqrt(0.5), math.sqrt(0.5)), abs=1e-3)


def test_height_band_decides_which_objects_block():
    objs = {o.id: o for o in furnished_objects()}
    assert object_blocks(objs["table-0"], HEIGHT, 0.05)
    assert object_blocks(objs["cup-0"], HEIGHT, 0.05)
    assert not object_blocks(objs["painting-0"], HEIGHT, 0.05)
    assert not object_blocks(objs["rug-0"], HEIGHT, 0.05)
    low_painting = box_object("painting-1", "r", 0, 0, (0.8, 0.5, 0.04), bottom=1.2)
    assert object_blocks(low_painting, HEIGHT, 0.05)


# ---------------------------------------------------------------------------------------------
# The grid, cell by cell


def cell(grid: ReachableGrid, x: float, z: float) -> bool:
    return grid.is_reachable(*grid.cell_of(x, z))


def test_empty_two_room_house_by_hand():
    grid, stats = grid_of(two_room_house())
    assert (grid.origin_x, grid.origin_z, grid.cell_size) == (0.0, 0.0, CELL)
    assert grid.shape == (29, 17)  # x 0..7, z 0..4 inclusive
    # a wall face 0.05 from the edge leaves cells 0.25 from it reachable (touching, not
    # overlapping), cells on the edge not
    assert cell(grid, 0.25, 0.25) and not cell(grid, 0.0, 2.0) and not cell(grid, 2.0, 4.0)
    # room A: 15 x 15 interior cells; room B: 11 x 15; the doorway between them: z = 1.75,
    # 2.0, 2.25 on x = 4; the exterior doorway: x = 1.75, 2.0, 2.25 on z = 0
    assert [cell(grid, 4.0, z) for z in (1.5, 1.75, 2.0, 2.25, 2.5)] == [
        False, True, True, True, False]
    assert [cell(grid, x, 0.0) for x in (1.5, 1.75, 2.0, 2.25, 2.5)] == [
        False, True, True, True, False]
    assert not cell(grid, 2.0, -0.25)  # outside the house
    assert stats.n_reachable == 15 * 15 + 11 * 15 + 3 + 3
    assert stats.cells_per_room == {"room-a": 15 * 15 + 3 + 3, "room-b": 11 * 15}
    assert stats.n_islands_dropped == 0
    # the window's sill blocks like a wall
    assert not cell(grid, 6.0, 4.0)


def test_objects_block_their_footprint_dilated_by_the_radius():
    empty, _ = grid_of(two_room_house())
    grid, stats = grid_of(two_room_house(furnished_objects()))
    blocked = empty.reachable & ~grid.reachable
    got = {grid.position_of(i, j) for i, j in np.argwhere(blocked)}
    # table: x 1.0..2.0 (0.25 from the box is free), z 2.25..2.75 (2.0 and 3.0 touch: free)
    table = {(x, z) for x in (1.0, 1.25, 1.5, 1.75, 2.0) for z in (2.25, 2.5, 2.75)}
    # shelf: x [6.55, 6.95] -> 6.5, 6.75 (6.25 is 0.3 away; 7.0 is the wall); z [1.4, 2.6]
    shelf = {(x, z) for x in (6.5, 6.75) for z in (1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75)}
    # lamp: x [4.8, 5.2], z [3.0, 3.4]
    lamp = {(x, z) for x in (4.75, 5.0, 5.25) for z in (3.0, 3.25, 3.5)}
    assert got == table | shelf | lamp
    assert stats.n_reachable == empty.n_reachable - len(table | shelf | lamp)


def test_cells_agree_with_a_brute_force_distance_check():
    house = two_room_house(furnished_objects() + [
        box_object("crate-0", "room-a", 3.1, 0.9, (0.7, 0.5, 0.5), yaw=45),
        box_object("lamp-1", "room-b", 5.9, 3.3, (0.3, 1.7, 0.3), yaw=90),
    ])
    grid, _ = grid_of(house)
    boxes = [o for o in house.objects if object_blocks(o, HEIGHT, 0.05)]
    for i in range(grid.shape[0]):
        for j in range(grid.shape[1]):
            x, z = grid.position_of(i, j)
            inside = -1e-9 <= x <= 7 + 1e-9 and -1e-9 <= z <= 4 + 1e-9
            clear = min(_box_distance(o, x, z) for o in boxes) >= RADIUS - 1e-3
            walls = _wall_clear(x, z)
            assert grid.reachable[i, j] == (inside and clear and walls), (x, z)


def _box_distance(obj: HouseObject, x: float, z: float) -> float:
    """Point to rotated rectangle, by projecting onto the box's own axes."""
    rad = math.radians(obj.yaw_deg)
    dx, dz = x - obj.position.x, z - obj.position.z
    u = dx * math.cos(rad) - dz * math.sin(rad)  # along the object's width
    v = dx * math.sin(rad) + dz * math.cos(rad)  # along its depth (front)
    ou, ov = max(abs(u) - obj.size.x / 2, 0.0), max(abs(v) - obj.size.z / 2, 0.0)
    return math.hypot(ou, ov)


def _wall_clear(x: float, z: float) -> bool:
    """The hand house's wall slabs as rectangles (x0, x1, z0, z1), doorways cut out: exterior
    walls centred and stretched by half the thickness at the ends, the shared wall two
    half-slabs, one on each room's side."""
    h = THICK / 2
    slabs = [
        (-h, h, -h, 4 + h), (7 - h, 7 + h, -h, 4 + h),  # west, east
        (-h, 4 + h, 4 - h, 4 + h), (4 - h, 7 + h, 4 - h, 4 + h),  # north: A's and B's
        (-h, 1.5, -h, h), (2.5, 4 + h, -h, h), (4 - h, 7 + h, -h, h),  # south, with the doorway
        (4 - h, 4, 0, 1.5), (4 - h, 4, 2.5, 4),  # A's half of the shared wall
        (4, 4 + h, 0, 1.5), (4, 4 + h, 2.5, 4),  # B's half
    ]
    for x0, x1, z0, z1 in slabs:
        if math.hypot(max(x0 - x, 0, x - x1), max(z0 - z, 0, z - z1)) < RADIUS - 1e-3:
            return False
    return True


# ---------------------------------------------------------------------------------------------
# Components


def test_a_closed_room_is_an_island_and_dropped():
    closed = room("room-c", 0, 4, 4, 7)  # north of A, no door
    house = two_room_house(extra_rooms=[closed])
    grid, stats = grid_of(house)
    assert stats.n_islands_dropped == 1
    assert stats.n_island_cells_dropped == 15 * 11
    assert stats.cells_per_room["room-c"] == 0
    assert not grid.reachable[grid.cell_of(2.0, 5.5)]
    assert stats.n_free_cells == stats.n_reachable + stats.n_island_cells_dropped


def test_the_component_covering_most_rooms_wins_over_a_bigger_one():
    big = room("room-big", 10, 0, 18, 8)  # 8 x 8 m, no door: more cells than A and B together
    house = two_room_house(extra_rooms=[big])
    grid, stats = grid_of(house)
    assert stats.cells_per_room["room-big"] == 0
    assert stats.cells_per_room["room-a"] > 0 and stats.cells_per_room["room-b"] > 0
    assert stats.n_island_cells_dropped == 31 * 31


def test_room_of_each_cell():
    grid, _ = grid_of(two_room_house())
    assert grid.room_of[grid.cell_of(1.0, 1.0)] == "room-a"
    assert grid.room_of[grid.cell_of(6.0, 1.0)] == "room-b"
    assert grid.room_of[grid.cell_of(4.0, 2.0)] == "room-a"  # on the shared edge: the first room
    assert grid.room_of[grid.cell_of(0.0, 0.0)] == ""  # not reachable


def test_bad_geometry_is_named():
    house = two_room_house()
    house.rooms[1].floor_polygon = house.rooms[1].floor_polygon[:2]
    with pytest.raises(GridError, match="room-b"):
        grid_of(house)
    with pytest.raises(GridError, match="agent_height"):
        compute_grid(two_room_house(), CELL, RADIUS, 0.01, STEP_OVER)


# ---------------------------------------------------------------------------------------------
# Records


def test_record_round_trip():
    house = two_room_house(furnished_objects())
    grid, stats = grid_of(house)
    record = grid.to_record(house.house_id, house.split, stats)
    assert record.n_reachable == stats.n_reachable == len(record.cells_i)
    pairs = list(zip(record.cells_i, record.cells_j, strict=True))
    assert pairs == sorted(pairs)
    back = ReachableGrid.from_record(record)
    assert np.array_equal(back.reachable, grid.reachable)
    assert np.array_equal(back.room_of, grid.room_of)
    assert (back.origin_x, back.origin_z, back.cell_size) == (0.0, 0.0, CELL)


def test_a_damaged_record_is_refused():
    house = two_room_house()
    grid, stats = grid_of(house)
    record = grid.to_record(house.house_id, house.split, stats)
    bad = record.model_copy(update={"cells_i": [*record.cells_i[:-1], 999]})
    with pytest.raises(GridError, match="outside the shape"):
        ReachableGrid.from_record(bad)
    bad = record.model_copy(update={"room_of_cell": record.room_of_cell[:-1]})
    with pytest.raises(GridError, match="disagree"):
        ReachableGrid.from_record(bad)


# ---------------------------------------------------------------------------------------------
# The footprints are the geometry the layout builds


def _slice(mesh, y: float):
    """The mesh's cross-section at height y, as a shapely (multi)polygon in (x, z)."""
    import shapely
    import trimesh

    lines = np.round(trimesh.intersections.mesh_plane(mesh, [0, 1, 0], [0, y, 0]), 5)
    return shapely.union_all(list(shapely.polygonize(
        [shapely.LineString(seg[:, [0, 2]]) for seg in lines]).geoms))


def test_wall_footprints_match_the_wall_meshes():
    import shapely

    from pipeline.grid import wall_footprints
    from pipeline.scene.walls import wall_mesh

    for wall in two_room_house().walls:
        ours = shapely.union_all(wall_footprints(wall, HEIGHT, 0.05))
        section = _slice(wall_mesh(wall), 0.5)  # below the window sill, through the doors
        assert ours.symmetric_difference(section).area < 1e-6, wall.id


def test_object_footprints_match_the_object_meshes():
    import shapely

    from pipeline.scene.meshes import object_mesh

    for obj in furnished_objects():
        bounds = object_mesh(obj).bounds
        ours = object_footprint(obj)
        box = shapely.box(bounds[0][0], bounds[0][2], bounds[1][0], bounds[1][2])
        assert ours.symmetric_difference(box).area < 1e-6, obj.id


# ---------------------------------------------------------------------------------------------
# The stage


def _stage_houses() -> list[House]:
    good = two_room_house(furnished_objects())
    closed = two_room_house(extra_rooms=[room("room-c", 0, 4, 4, 7)])
    closed.house_id = "house-closed"
    other = two_room_house()
    other.house_id = "house-empty"
    return [good, closed, other]


def _run_stage(tmp_path, workers: int, n_pictures: int = 1) -> tuple[dict, object]:
    from pipeline.parquet import write_records
    from pipeline.paths import Artifacts
    from schemas.house import HouseRow
    from stages import grid as grid_stage

    artifacts = Artifacts(tmp_path / f"artifacts-{workers}")
    write_records(artifacts.houses / "houses.parquet", HouseRow,
                  [HouseRow.from_house(h) for h in _stage_houses()])
    params = make_params({"execution": {"workers": workers}, "grid": {"n_pictures": n_pictures}})
    return grid_stage.run(params, artifacts), artifacts


def test_grid_stage_writes_grids_rejections_pictures_and_metrics(tmp_path, monkeypatch):
    from pipeline.parquet import read_records
    from schemas.grid import GridRecord
    from schemas.rejection import Rejection

    monkeypatch.setenv("DIVSCENE_NO_PROGRESS", "1")
    metrics, artifacts = _run_stage(tmp_path, workers=1)
    grids = read_records(artifacts.grid / "grids.parquet", GridRecord)
    assert [g.house_id for g in grids] == ["house-test", "house-empty"]
    rejected = read_records(artifacts.grid / "rejected.parquet", Rejection)
    assert [(r.house_id, r.reason) for r in rejected] == [("house-closed", "room_too_few_cells")]
    assert "room-c: 0 cells" in rejected[0].detail
    assert sorted(p.name for p in (artifacts.grid / "pictures").iterdir()) == [
        "house-test_grid.png"]
    assert metrics["grids"] == 2 and metrics["rejected_by_reason"] == {"room_too_few_cells": 1}
    assert metrics["houses_with_a_small_room"] == 1  # metrics hold numbers only
    assert metrics["islands_dropped"] == 1
    assert metrics["cells_per_house"]["max"] == grids[1].n_reachable
    assert metrics["reachable_area_m2_per_house"]["max"] == pytest.approx(
        grids[1].n_reachable * CELL * CELL)
    assert (artifacts.grid / "metrics.json").exists()


@pytest.mark.slow
def test_grid_stage_bytes_do_not_depend_on_workers(tmp_path, monkeypatch):
    monkeypatch.setenv("DIVSCENE_NO_PROGRESS", "1")
    _, one = _run_stage(tmp_path, workers=1, n_pictures=0)
    _, two = _run_stage(tmp_path, workers=2, n_pictures=0)
    for name in ("grids.parquet", "rejected.parquet", "metrics.json"):
        assert (one.grid / name).read_bytes() == (two.grid / name).read_bytes(), name
    assert (two.grid / "pictures").is_dir() and not any((two.grid / "pictures").iterdir())


def test_show_grid_reads_the_artifacts(tmp_path, monkeypatch):
    from pipeline.parquet import RecordFileError
    from pipeline.pictures.show import show_grid

    monkeypatch.setenv("DIVSCENE_NO_PROGRESS", "1")
    _, artifacts = _run_stage(tmp_path, workers=1, n_pictures=0)
    paths = show_grid("house-empty", artifacts, tmp_path / "out")
    assert [p.name for p in paths] == ["house-empty_grid.png"] and paths[0].stat().st_size > 0
    with pytest.raises(RecordFileError, match="room_too_few_cells"):
        show_grid("house-closed", artifacts, tmp_path / "out")


def test_grid_picture_puts_dots_on_the_cells():
    from pipeline.pictures.grid import grid_picture
    from pipeline.pictures.projection import plan_canvas

    house = two_room_house()
    grid, _ = grid_of(house)
    image = grid_picture(house, grid).astype(int)
    to_px = plan_canvas(house).px
    green = (image[..., 1] > image[..., 0] + 60) & (image[..., 1] > image[..., 2] + 40)
    for x, z, reachable in [(1.0, 1.0, True), (4.0, 2.0, True), (0.0, 2.0, False),
                            (4.0, 1.0, False)]:
        c, r = (int(round(v)) for v in to_px(x, z))
        assert green[r - 1 : r + 2, c - 1 : c + 2].all() == reachable, (x, z)


def test_layout_redoes_a_house_by_the_grid_stage_rule_and_reason():
    from pipeline.grid import grid_rejection
    from pipeline.layout.body import Body
    from pipeline.layout.house import HouseInvalid, verify_grid

    body = Body(agent_radius_m=0.2, agent_height_m=1.8, step_over_m=0.05, cell_size_m=CELL,
                min_room_cells=4)
    closed = _stage_houses()[1]
    _, stats = compute_grid(closed, CELL, 0.2, 1.8, 0.05)
    rule = grid_rejection(stats, min_room_cells=4)
    assert rule is not None and rule.reason == "room_too_few_cells"
    with pytest.raises(HouseInvalid) as caught:
        verify_grid(closed, body)
    assert caught.value.invalid.reason == rule.reason and caught.value.invalid.detail == rule.detail
    verify_grid(_stage_houses()[2], body)  # a usable house passes
