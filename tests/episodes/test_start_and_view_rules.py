"""Issue 23's rules on starts and Done views: a start out of range of every object of the
target's class, flat things not seen edge-on, small things wholly inside the frame, and a
least apparent size of the target's silhouette."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from pipeline.episodes.goal import find_goal
from pipeline.episodes.goal_rules import goal_rules, no_goal_detail
from pipeline.episodes.house import house_episodes
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.sight import cells_beyond_range, face_share
from pipeline.episodes.view_rules import GoalSearch, GoalView
from pipeline.geometry import object_footprint
from pipeline.grid import compute_grid
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from tests.grid.test_grid import box_object, two_room_house


@pytest.fixture(scope="module")
def results(houses, params):
    return [house_episodes(house, grid, params) for house, grid in houses]


def test_starts_are_out_of_range_of_every_object_of_the_class(houses, results, params):
    """From the records alone: the start's floor distance to every object of the episode's
    class (its footprint's nearest point) is more than the visibility distance, so no turn at
    the start can succeed."""
    assert params.episodes.start_beyond_class_range
    n = 0
    for (house, _), result in zip(houses, results, strict=True):
        objects = {o.id: o for o in house.objects}
        for episode in result.episodes:
            start = shapely.Point(episode.start.x, episode.start.z)
            for object_id in episode.target_object_ids:
                distance = shapely.distance(start, object_footprint(objects[object_id]))
                assert distance > params.sim.visibility_distance_m, (episode.episode_id,
                                                                     object_id, distance)
            n += 1
    assert n > 0


def test_cells_beyond_range_keep_only_cells_out_of_range():
    table = box_object("table-0", "room-a", 2.0, 2.0, (1.0, 0.7, 0.6))
    house = two_room_house([table])
    grid = compute_grid(house, 0.25, 0.2, 1.8, 0.05)[0]
    cells = grid.cells()
    kept = cells_beyond_range(grid, cells, [object_footprint(table)], 1.5)
    assert 0 < len(kept) < len(cells)
    footprint = object_footprint(table)
    far = {tuple(c) for c in kept}
    for c in map(tuple, cells):
        distance = shapely.distance(shapely.Point(*grid.position_of(*c)), footprint)
        assert (c in far) == (round(distance, 4) > 1.5)
    # two objects: out of range of both
    lamp = box_object("lamp-0", "room-b", 6.0, 2.0, (0.4, 1.2, 0.4))
    both = cells_beyond_range(grid, cells, [footprint, object_footprint(lamp)], 1.5)
    assert {tuple(c) for c in both} < far


def test_face_share_is_low_only_for_a_flat_thing_seen_edge_on():
    shelf = box_object("shelf-0", "r", 0.0, 0.0, (1.2, 1.8, 0.3))  # front faces +z
    assert face_share(shelf, (0.0, 2.0)) == pytest.approx(1.0)  # in front of it
    assert face_share(shelf, (0.0, -2.0)) == pytest.approx(1.0)  # behind
    assert face_share(shelf, (2.0, 0.0)) == pytest.approx(0.25)  # from its end
    diagonal = face_share(shelf, (2.0, 2.0))
    assert diagonal == pytest.approx((1.2 + 0.3) * math.sqrt(0.5) / 1.2, abs=1e-4)
    turned = box_object("shelf-1", "r", 0.0, 0.0, (1.2, 1.8, 0.3), yaw=90)  # front faces +x
    assert face_share(turned, (2.0, 0.0)) == pytest.approx(1.0)
    assert face_share(turned, (0.0, 2.0)) == pytest.approx(0.25)
    cube = box_object("crate-0", "r", 0.0, 0.0, (0.4, 0.4, 0.4))
    assert min(face_share(cube, (math.cos(a), math.sin(a)))
               for a in np.linspace(0, 2 * math.pi, 37)) >= 1.0 - 1e-4


def test_small_targets_must_be_whole_in_the_frame(params):
    ep = params.episodes
    assert ep.whole_in_frame_under_m > 0
    small = box_object("stapler-0", "r", 0.0, 0.0, (0.15, 0.06, 0.04), bottom=0.75,
                       support="desk-0")
    big = box_object("desk-0", "r", 0.0, 0.0, (1.2, 0.75, 0.6))
    assert goal_rules(small, ep).whole_in_frame
    assert not goal_rules(big, ep).whole_in_frame
    cut = GoalView(5000, 0.95, False, 2, 80)
    assert not goal_rules(small, ep).accepts(cut)
    assert goal_rules(big, ep).accepts(cut)


def test_the_silhouette_must_be_large_enough_on_its_shorter_side():
    rules = GoalSearch(450, 0.6, min_side=24)
    assert rules.accepts(GoalView(600, 1.0, True, 0, 24))
    assert not rules.accepts(GoalView(600, 1.0, True, 0, 23))  # a thin sliver of 600 pixels


def test_the_goal_search_leaves_out_edge_on_poses_and_says_so(params):
    """A bookcase against the west wall, facing east (+x), 0.3 m deep: goal cells beside it
    along the wall see it from its end."""
    case = box_object("bookcase-0", "room-a", 0.25, 2.0, (1.2, 1.8, 0.3), yaw=90)
    house = two_room_house([case])
    grid = compute_grid(house, 0.25, 0.2, 1.8, 0.05)[0]
    sim = params.sim
    with World(house, sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        loose, _ = find_goal(house_sim, case, 30, GoalSearch(82, 0.6))
        strict, _ = find_goal(house_sim, case, 30, GoalSearch(82, 0.6, min_face=0.7))
        assert loose is not None and strict is not None
        assert face_share(case, grid.position_of(*strict.cell)) >= 0.7
        ep = params.episodes.model_copy(update={"min_face_share": 1.5})
        goal, seen = find_goal(house_sim, case, 30, goal_rules(case, ep))
        assert goal is None
        reason, detail = no_goal_detail(house_sim, case, ep, seen)
        assert reason == "target_edge_on", detail
