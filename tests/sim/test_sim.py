"""The simulator on hand-built houses: facing conventions, colours under the segmentation mask,
visibility, the agent's actions, one world for many frames, and the reachable grid against
pybullet's own collision query."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

from pipeline.config import SimParams
from pipeline.grid import ReachableGrid, compute_grid, free_space
from pipeline.planning import DONE, LEFT, MOVE, RIGHT
from pipeline.sim.agent import Agent
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from schemas.episode import Pose
from schemas.house import House
from tests.grid.test_grid import (
    CELL,
    HEIGHT,
    RADIUS,
    box_object,
    furnished_objects,
    two_room_house,
)
from tests.support.houses import real_houses as build_real_houses

SIM = SimParams()
STEP_OVER = 0.05

def make_world(house: House, sim: SimParams = SIM) -> World:
    # meshes from pipeline/scene/house.py's house_meshes; the pybullet scene too, which the
    # grid is checked against below (the raster renderer itself needs none)
    return World(house, sim, physics=True)


# ---------------------------------------------------------------------------------------------
# Fixtures: one furnished world for the whole module (built once, many frames)


def markers() -> list:
    """Coloured boxes around the agent's spot (2.0, 1.0) in room A."""
    return [
        box_object("east-0", "room-a", 3.0, 1.0, (0.3, 0.6, 0.3), rgb=(1.0, 0.0, 0.0)),
        box_object("west-0", "room-a", 0.6, 1.0, (0.3, 0.6, 0.3), rgb=(0.0, 0.0, 1.0)),
        box_object("far-0", "room-a", 2.0, 3.5, (0.4, 0.8, 0.4), rgb=(1.0, 1.0, 0.0)),
        # in room B just behind the shared wall, east of the agent's second spot (3.5, 3.25)
        box_object("hidden-0", "room-b", 4.4, 3.25, (0.3, 1.0, 0.3), rgb=(0.0, 1.0, 0.0)),
    ]


@pytest.fixture(scope="module")
def house() -> House:
    return two_room_house(furnished_objects() + markers())


@pytest.fixture(scope="module")
def world(house):
    with make_world(house) as w:
        yield w


@pytest.fixture(scope="module")
def camera(world) -> Camera:
    return Camera(world)


@pytest.fixture(scope="module")
def grid(house):
    return compute_grid(house, CELL, RADIUS, HEIGHT, STEP_OVER)[0]


def centroid_column(frame, world: World, object_id: str) -> float | None:
    cols = np.nonzero(frame.segmentation == world.object_to_body[object_id])[1]
    return float(cols.mean()) if cols.size else None


# ---------------------------------------------------------------------------------------------
# The world and the camera


def test_every_object_is_a_body_and_maps_back(world, house):
    assert sorted(world.body_to_object.values()) == sorted(o.id for o in house.objects)
    assert len(world.structure_bodies) == len(house.rooms) + len(house.walls)
    n_bodies = p.getNumBodies(physicsClientId=world.client)
    assert n_bodies == len(house.objects) + len(house.rooms) + len(house.walls)


def test_a_raster_world_without_pybullet_has_the_same_bodies_and_frames(world, camera, house):
    with World(house, SIM) as bare:
        assert not bare.physics and bare.client == -1
        assert bare.body_to_object == world.body_to_object
        assert bare.structure_bodies == world.structure_bodies
        pose = Pose(x=2.0, z=1.0, rotation=90)
        a, b = camera.render(pose, with_segmentation=True), Camera(bare).render(pose, True)
        assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.segmentation, b.segmentation)
    assert bare.closed
    with pytest.raises(ValueError, match="physics=False"):
        Camera(World(house, SIM.model_copy(update={"renderer": "tiny"}), physics=False))


def test_facing_east_looks_toward_plus_x(world, camera):
    frame = camera.render(Pose(x=2.0, z=1.0, rotation=90), with_segmentation=True)
    assert frame.rgb.shape == (SIM.height, SIM.width, 3) and frame.rgb.dtype == np.uint8
    col = centroid_column(frame, world, "east-0")
    assert col is not None and abs(col - SIM.width / 2) < SIM.width * 0.05
    assert centroid_column(frame, world, "west-0") is None
    # facing west the other way round
    frame = camera.render(Pose(x=2.0, z=1.0, rotation=270), with_segmentation=True)
    assert centroid_column(frame, world, "east-0") is None
    col = centroid_column(frame, world, "west-0")
    assert col is not None and abs(col - SIM.width / 2) < SIM.width * 0.05


def test_facing_north_puts_east_on_the_right(world, camera):
    frame = camera.render(Pose(x=2.0, z=0.5, rotation=0), with_segmentation=True)
    far = centroid_column(frame, world, "far-0")
    east = centroid_column(frame, world, "east-0")
    west = centroid_column(frame, world, "west-0")
    assert far is not None and abs(far - SIM.width / 2) < SIM.width * 0.05
    assert east is not None and west is not None and west < SIM.width / 2 < east


def test_eye_height_fov_and_horizon_place_the_image_rows(world, camera):
    # east-0's top face ends 1.15 m ahead, 0.9 m below the 1.5 m eye: 38.0 degrees below the
    # horizontal, so 8.0 below the centre of the view tilted down 30 degrees, 38.0 below the
    # centre of a level one; a 90-degree view puts angle a at row 150 + 150 * tan(a)
    pose = Pose(x=2.0, z=1.0, rotation=90)
    below = math.degrees(math.atan2(0.9, 1.15))
    frame = camera.render(pose, with_segmentation=True)
    rows = np.nonzero(frame.segmentation == world.object_to_body["east-0"])[0]
    assert rows.min() == pytest.approx(150 + 150 * math.tan(math.radians(below - 30)), abs=2)
    level_sim = SIM.model_copy(update={"horizon_deg": 0.0})
    with make_world(world.house, level_sim) as level:
        frame = Camera(level).render(pose, with_segmentation=True)
        rows = np.nonzero(frame.segmentation == level.object_to_body["east-0"])[0]
        assert rows.min() == pytest.approx(150 + 150 * math.tan(math.radians(below)), abs=2)


def test_the_mask_shows_what_the_rgb_shows(world, camera):
    frame = camera.render(Pose(x=2.0, z=1.0, rotation=90), with_segmentation=True)
    red = frame.rgb[frame.segmentation == world.object_to_body["east-0"]].astype(int)
    assert len(red) > 100
    assert np.mean((red[:, 0] > 2 * red[:, 1] + 20) & (red[:, 0] > 2 * red[:, 2] + 20)) > 0.98
    frame = camera.render(Pose(x=2.0, z=1.0, rotation=270), with_segmentation=True)
    blue = frame.rgb[frame.segmentation == world.object_to_body["west-0"]].astype(int)
    assert len(blue) > 100
    assert np.mean((blue[:, 2] > 2 * blue[:, 0] + 20) & (blue[:, 2] > 2 * blue[:, 1] + 20)) > 0.98
    # and no pure blue pixel lies outside the blue object's mask
    rest = frame.rgb[frame.segmentation != world.object_to_body["west-0"]].astype(int)
    assert not np.any((rest[:, 2] > 50) & (rest[:, 0] < 10) & (rest[:, 1] < 10))


def test_render_without_mask_gives_the_same_image(camera):
    pose = Pose(x=2.0, z=1.0, rotation=90)
    a = camera.render(pose, with_segmentation=True)
    b = camera.render(pose, with_segmentation=False)
    assert b.segmentation is None
    assert np.array_equal(a.rgb, b.rgb)


def test_one_world_renders_many_frames(world, camera):
    client = world.client
    poses = [Pose(x=2.0, z=1.0, rotation=r) for r in (0, 90, 180, 270)]
    frames = [camera.render(pose).rgb for pose in poses]
    assert world.client == client
    assert len({f.tobytes() for f in frames}) == 4


def test_egl_renders_the_same_scene_or_falls_back(house):
    # here the EGL plugin loads (on Mesa's software GL) unless the machine has no EGL at all;
    # either way the frame follows the same conventions
    with make_world(house, SIM.model_copy(update={"renderer": "egl"})) as world:
        frame = Camera(world).render(Pose(x=2.0, z=1.0, rotation=90), with_segmentation=True)
        col = centroid_column(frame, world, "east-0")
        assert col is not None and abs(col - SIM.width / 2) < SIM.width * 0.05
        assert centroid_column(frame, world, "west-0") is None


def test_egl_missing_falls_back_to_tinyrenderer(house, monkeypatch, caplog):
    import pipeline.sim.world as world_module

    monkeypatch.setattr(world_module.pkgutil, "get_loader", lambda name: None)
    world_module._warn_no_egl.cache_clear()
    with make_world(house, SIM.model_copy(update={"renderer": "egl"})) as world:
        assert world.renderer == p.ER_TINY_RENDERER
        assert Camera(world).is_visible("east-0", Pose(x=2.0, z=1.0, rotation=90))
    assert "TinyRenderer" in caplog.text


def test_closed_world_refuses_to_render(house):
    world = make_world(house)
    camera = Camera(world)
    world.close()
    world.close()  # twice is fine
    with pytest.raises(RuntimeError, match="closed"):
        camera.render(Pose(x=2.0, z=1.0, rotation=0))


def test_missing_or_unknown_meshes_are_named(house):
    from pipeline.scene.house import house_meshes
    from pipeline.sim.world import WorldError

    meshes = house_meshes(house)
    with pytest.raises(WorldError, match="no mesh for objects"):
        World(house, SIM, meshes=[m for m in meshes if m.id != "east-0"])
    stray = [m for m in meshes if m.id == "east-0"][0]
    other = two_room_house()
    with pytest.raises(WorldError, match="east-0.*no such object"):
        World(other, SIM, meshes=[stray])


# ---------------------------------------------------------------------------------------------
# Visibility


def test_visible_in_front_and_within_reach(camera):
    pose = Pose(x=2.0, z=1.0, rotation=90)
    assert camera.distance("east-0", 2.0, 1.0) == pytest.approx(0.85)
    assert camera.is_visible("east-0", pose)
    frame = camera.render(pose, with_segmentation=True)
    visible = camera.visible_objects(frame, pose)
    assert "east-0" in visible and visible["east-0"] >= SIM.min_visible_pixels
    assert "west-0" not in visible


def test_not_visible_behind_the_agent(camera):
    assert not camera.is_visible("west-0", Pose(x=2.0, z=1.0, rotation=90))
    assert camera.is_visible("west-0", Pose(x=2.0, z=1.0, rotation=270))


def test_not_visible_beyond_the_distance_though_in_view(world, camera):
    pose = Pose(x=2.0, z=0.5, rotation=0)
    frame = camera.render(pose, with_segmentation=True)
    assert camera.object_pixels(frame)["far-0"] > 100  # clearly in the frame
    assert camera.distance("far-0", 2.0, 0.5) == pytest.approx(2.8)
    assert not camera.is_visible("far-0", pose)
    # the distance is to the box's nearest point: 1.4 m from its south face counts
    near = Pose(x=2.0, z=1.9, rotation=0)
    assert camera.distance("far-0", 2.0, 1.9) == pytest.approx(1.4)
    assert camera.is_visible("far-0", near)


def test_not_visible_behind_a_wall(world, camera):
    pose = Pose(x=3.5, z=3.25, rotation=90)  # facing the shared wall, north of the doorway
    assert camera.distance("hidden-0", 3.5, 3.25) < SIM.visibility_distance_m
    frame = camera.render(pose, with_segmentation=True)
    assert camera.object_pixels(frame).get("hidden-0", 0) == 0
    assert not camera.is_visible("hidden-0", pose)


def test_unknown_object_is_named(camera):
    with pytest.raises(KeyError, match="nope"):
        camera.is_visible("nope", Pose(x=2.0, z=1.0, rotation=0))


# ---------------------------------------------------------------------------------------------
# The agent


def test_move_ahead_into_a_wall_fails_and_stays(world, grid):
    agent = Agent(world, grid, Pose(x=0.25, z=1.0, rotation=270))  # next to A's west wall
    result = agent.step(MOVE)
    assert not result.success
    assert (result.pose.x, result.pose.z, result.pose.rotation) == (0.25, 1.0, 270)
    assert agent.pose == result.pose


def test_move_ahead_into_an_object_fails(world, grid):
    agent = Agent(world, grid, Pose(x=0.75, z=2.5, rotation=90))  # west of the table
    assert not agent.step(MOVE).success
    assert agent.pose.x == 0.75


def test_actions_move_and_turn_on_the_grid(world, grid):
    agent = Agent(world, grid, Pose(x=2.05, z=0.98, rotation=0))  # snaps to (2.0, 1.0)
    assert (agent.pose.x, agent.pose.z) == (2.0, 1.0)
    r = agent.step(MOVE)
    assert r.success and (r.pose.x, r.pose.z, r.pose.rotation) == (2.0, 1.25, 0)
    assert agent.step(RIGHT).pose.rotation == 90
    r = agent.step(MOVE)
    assert r.success and (r.pose.x, r.pose.z) == (2.25, 1.25)
    assert agent.step(LEFT).pose.rotation == 0
    assert agent.step(LEFT).pose.rotation == 270
    assert agent.step(DONE).success and agent.done
    with pytest.raises(RuntimeError, match="over"):
        agent.step(MOVE)


def test_moving_through_the_doorway(world, grid):
    agent = Agent(world, grid, Pose(x=3.5, z=2.0, rotation=90))
    for _ in range(4):
        assert agent.step(MOVE).success
    assert agent.pose.x == 4.5 and grid.room_of[grid.cell_of(4.5, 2.0)] == "room-b"


def test_bad_start_and_action_are_refused(world, grid):
    with pytest.raises(ValueError, match="not on a reachable cell"):
        Agent(world, grid, Pose(x=0.0, z=1.0, rotation=0))
    with pytest.raises(ValueError, match="multiple of 90"):
        Agent(world, grid, Pose(x=2.0, z=1.0, rotation=45))
    agent = Agent(world, grid, Pose(x=2.0, z=1.0, rotation=0))
    with pytest.raises(ValueError, match="unknown action"):
        agent.step("Jump")


def test_agent_observes_with_its_camera(world, grid):
    agent = Agent(world, grid, Pose(x=2.0, z=1.0, rotation=90))
    assert agent.is_visible("east-0")
    agent.step(RIGHT)
    assert not agent.is_visible("east-0")
    assert agent.observe().rgb.shape == (SIM.height, SIM.width, 3)


# ---------------------------------------------------------------------------------------------
# The grid against pybullet's collision query


def clearance(world: World, probe: int, x: float, z: float) -> float:
    """Signed distance from the agent's cylinder at (x, z) to the nearest body."""
    mid = (STEP_OVER + HEIGHT) / 2
    p.resetBasePositionAndOrientation(probe, (x, z, mid), (0, 0, 0, 1),
                                      physicsClientId=world.client)
    best = math.inf
    for body in [*world.body_to_object, *world.structure_bodies]:
        for point in p.getClosestPoints(probe, body, distance=0.5, physicsClientId=world.client):
            best = min(best, point[8])
    return best


def make_probe(world: World) -> int:
    shape = p.createCollisionShape(p.GEOM_CYLINDER, radius=RADIUS, height=HEIGHT - STEP_OVER,
                                   physicsClientId=world.client)
    return p.createMultiBody(0, shape, -1, (0, 0, -10), physicsClientId=world.client)


def shifted(house: House, dx: float, dz: float, rng: np.random.Generator) -> House:
    """The house moved off the 0.25 m lattice (so cells sample new spots), plus random boxes."""
    house = House.model_validate_json(house.model_dump_json())  # no shared Point objects
    for r in house.rooms:
        for pt in r.floor_polygon:
            pt.x, pt.z = pt.x + dx, pt.z + dz
    for w in house.walls:
        w.start.x, w.start.z, w.end.x, w.end.z = (w.start.x + dx, w.start.z + dz,
                                                  w.end.x + dx, w.end.z + dz)
    for o in house.objects:
        o.position.x, o.position.z = o.position.x + dx, o.position.z + dz
    for k in range(8):
        x, z = rng.uniform(0.5, 6.5) + dx, rng.uniform(0.5, 3.5) + dz
        size = tuple(rng.uniform(0.2, 0.9, 3))
        yaw = int(rng.choice([0, 90, 180, 270, 30, 45]))
        house.objects.append(box_object(f"box-{k}", "room-a", x, z, size, yaw=yaw,
                                        bottom=float(rng.choice([0.0, 0.0, 1.0, 1.85]))))
    return house


def compare_with_pybullet(world: World, grid, x0: float, z0: float) -> dict[bool, int]:
    probe = make_probe(world)
    compared = {True: 0, False: 0}
    try:
        for i in range(grid.shape[0]):
            for j in range(grid.shape[1]):
                x, z = grid.position_of(i, j)
                if not (x0 <= x <= x0 + 7 and z0 <= z <= z0 + 4):
                    continue
                d = clearance(world, probe, x, z)
                if abs(d) < 0.03:
                    continue  # the boundary band: the disc grazes something
                assert grid.reachable[i, j] == (d > 0), (x, z, d)
                compared[d > 0] += 1
    finally:
        p.removeBody(probe, physicsClientId=world.client)
    return compared


def test_grid_agrees_with_pybullet_collisions(world, grid, house):
    assert compute_grid(house, CELL, RADIUS, HEIGHT, STEP_OVER)[1].n_islands_dropped == 0
    compared = compare_with_pybullet(world, grid, 0.0, 0.0)
    assert compared[True] > 200 and compared[False] > 100


@pytest.mark.parametrize("seed", [1, 2])
def test_free_space_agrees_with_pybullet_off_the_lattice(house, seed):
    rng = np.random.default_rng(seed)
    dx, dz = rng.uniform(0.01, 0.24, 2)
    moved = shifted(house, dx, dz, rng)
    # random boxes may wall off islands, which the grid drops but pybullet sees as free: compare
    # the free space before islands are dropped
    space = free_space(moved, CELL, RADIUS, HEIGHT, STEP_OVER)
    as_grid = ReachableGrid(space.origin_x, space.origin_z, CELL, space.free,
                            np.full(space.free.shape, "", dtype=object))
    with make_world(moved) as world:
        compared = compare_with_pybullet(world, as_grid, dx, dz)
    assert compared[True] > 150 and compared[False] > 100


# ---------------------------------------------------------------------------------------------
# Real houses from the layout: L-shapes, real doors and windows, a hundred objects


@pytest.fixture(scope="module")
def real_houses() -> list[House]:
    return build_real_houses(2, "house-real")


def test_free_space_agrees_with_pybullet_in_real_houses(real_houses):
    rng = np.random.default_rng(7)
    for house in real_houses:
        space = free_space(house, CELL, RADIUS, HEIGHT, STEP_OVER)
        floor = np.argwhere(space.room_index >= 0)
        sample = floor[rng.choice(len(floor), size=min(160, len(floor)), replace=False)]
        compared = {True: 0, False: 0}
        with make_world(house) as world:
            probe = make_probe(world)
            for i, j in sample:
                x, z = space.origin_x + i * CELL, space.origin_z + j * CELL
                d = clearance(world, probe, x, z)
                if abs(d) < 0.03:
                    continue
                assert space.free[i, j] == (d > 0), (house.house_id, x, z, d)
                compared[d > 0] += 1
        assert compared[True] > 30 and compared[False] > 10, compared


def test_real_house_frames_show_their_objects(real_houses):
    house = real_houses[0]
    grid, _ = compute_grid(house, CELL, RADIUS, HEIGHT, STEP_OVER)
    rng = np.random.default_rng(3)
    cells = grid.cells()
    seen: set[str] = set()
    with make_world(house) as world:
        camera = Camera(world)
        for k in rng.choice(len(cells), 6, replace=False):
            x, z = grid.position_of(*cells[k])
            pose = Pose(x=x, z=z, rotation=int(rng.choice([0, 90, 180, 270])))
            frame = camera.render(pose, with_segmentation=True)
            visible = camera.visible_objects(frame, pose)
            for oid in visible:
                assert camera.distance(oid, x, z) <= SIM.visibility_distance_m
            seen |= set(camera.object_pixels(frame))
    assert len(seen) >= 5  # frames of a furnished store show many objects
