"""The goal search's mechanics (issue 25, point 4): a Done view's contrast comes from the frame
drawn and shaded only round the target (the same contrast as from the whole frame), the Done
frame itself is drawn only when its step is stored, a target's distances from its candidate
cells are fetched at once and its candidate poses kept: the same values each time."""

from __future__ import annotations

import numpy as np

from pipeline.episodes import house_sim as house_sim_module
from pipeline.episodes.goal import find_goal
from pipeline.episodes.goal_rules import goal_rules
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.sight import mean_lightness, outline_contrast
from pipeline.episodes.targets import target_candidates
from pipeline.sim.camera import Camera
from pipeline.sim.raster.render import Rasterizer
from pipeline.sim.world import World


def whole_draws(monkeypatch) -> list[int]:
    """Counts the whole frames the rasteriser draws (z-buffers not cut to a rectangle)."""
    drawn: list[int] = []
    draw = Rasterizer._fill_and_draw

    def counting(self, camera, only=None, rect=None):
        drawn.append(only is None and rect is None)
        return draw(self, camera, only, rect)

    monkeypatch.setattr(Rasterizer, "_fill_and_draw", counting)
    return drawn


def test_the_contrast_from_the_targets_part_of_the_frame_is_the_whole_frames(
        houses, params, monkeypatch):
    """On every object's silhouette rectangle from poses near it, the outline contrast from
    the frame drawn and shaded only round the rectangle equals the one from the whole frame,
    and that whole frame is not drawn; past WHOLE_FRAME_SHARE the whole frame is drawn and
    given back."""
    checked = 0
    for house, grid in houses[:2]:
        with World(house, params.sim) as world:
            house_sim = HouseSim(world, grid, Camera(world))
            cells = grid.cells()
            spots = np.array([grid.position_of(i, j) for i, j in cells])
            for obj in house.objects:
                body = world.object_to_body[obj.id]
                gap = np.hypot(spots[:, 0] - obj.position.x, spots[:, 1] - obj.position.z)
                for i, j in cells[np.argsort(gap)[:2]]:
                    for heading in (0, 90, 180, 270):
                        pose = house_sim.pose_of(int(i), int(j), heading)
                        count, rect = house_sim.camera.silhouette_extent(obj.id, pose)
                        whole = house_sim.camera.render(pose, with_segmentation=True)
                        mask = whole.segmentation == body
                        if rect is None or not mask.any():
                            continue
                        expected = outline_contrast(whole.rgb, mask)
                        lightness = mean_lightness(whole.rgb, mask)
                        monkeypatch.setattr(house_sim_module, "WHOLE_FRAME_SHARE", 1.0)
                        drawn = whole_draws(monkeypatch)
                        frame, contrast, light = house_sim.contrast(obj.id, pose, rect)
                        assert frame is None and not any(drawn)
                        assert (contrast, light) == (expected, lightness), (house.house_id,
                                                                            obj.id, pose)
                        monkeypatch.setattr(house_sim_module, "WHOLE_FRAME_SHARE", 0.0)
                        frame, contrast, light = house_sim.contrast(obj.id, pose, rect)
                        assert (contrast, light) == (expected, lightness)
                        assert np.array_equal(frame.rgb, whole.rgb)
                        monkeypatch.undo()
                        checked += 1
    assert checked > 30


def test_the_done_frame_is_drawn_only_when_it_is_read(houses, params, monkeypatch):
    """With the contrast measured on the target's part of the frame, the goal search draws no
    whole frame: the Done frame is drawn when its rgb is first read (a goal whose episode
    fails costs none), and it is the frame a fresh render of the goal pose gives (fails
    where the search drew each winning candidate's whole frame for its contrast)."""
    monkeypatch.setattr(house_sim_module, "WHOLE_FRAME_SHARE", 1.0)
    ep = params.episodes
    found = 0
    for house, grid in houses[:2]:
        with World(house, params.sim) as world:
            house_sim = HouseSim(world, grid, Camera(world))
            for target in target_candidates(house, ep)[:8]:
                drawn = whole_draws(monkeypatch)
                goal, _ = find_goal(house_sim, target, ep.goal_candidates,
                                    goal_rules(target, ep))
                assert not any(drawn), target.id
                if goal is None:
                    continue
                rgb = goal.rgb
                assert sum(drawn) == 1
                pose = house_sim.pose_of(*goal.cell, goal.heading)
                assert np.array_equal(rgb, house_sim.camera.render(pose).rgb)
                found += 1
    assert found > 0


def test_distances_fetched_at_once_are_the_ones_asked_one_by_one(houses, params):
    """`Camera.prefetch_distances` (one vectorised GEOS call for a target's candidate cells)
    keeps for each point the very float a fresh camera's `distance` gives it alone."""
    house, grid = houses[0]
    points = [grid.position_of(int(i), int(j)) for i, j in grid.cells()]
    with World(house, params.sim) as world:
        fetched, fresh = Camera(world), Camera(world)
        for obj in house.objects[:6]:
            fetched.prefetch_distances(obj.id, points + points[:3])  # repeats asked once
            assert all((obj.id, x, z) in fetched._distances for x, z in points)
            got = [fetched.distance(obj.id, x, z) for x, z in points]
            assert got == [fresh.distance(obj.id, x, z) for x, z in points]


def test_goal_poses_are_kept_per_grid_and_target_and_stay_the_same(houses, params):
    """The candidate poses are computed once per grid and target (a rejection's detail asks
    again): the same list each time, a copy the caller may change."""
    from pipeline.episodes import goal_cells

    house, grid = houses[0]
    ep = params.episodes
    for target in target_candidates(house, ep)[:5]:
        first = goal_cells.goal_poses(grid, target, 1.5, ep.goal_candidates)
        assert first == goal_cells._goal_poses(grid, target, 1.5, ep.goal_candidates)
        first.clear()
        again = goal_cells.goal_poses(grid, target, 1.5, ep.goal_candidates)
        assert again == goal_cells._goal_poses(grid, target, 1.5, ep.goal_candidates)
        moved = target.model_copy(update={"room_id": "elsewhere"})
        assert goal_cells.goal_poses(grid, moved, 1.5, ep.goal_candidates) == \
            goal_cells._goal_poses(grid, moved, 1.5, ep.goal_candidates)
