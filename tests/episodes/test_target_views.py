"""Issue 23's look rules from the 48-frame sheets: a tall target shows its top in its Done
frame (`episodes.top_in_frame_above_m`), a dark target shows more pixels
(`dark_target_lightness`, `dark_target_min_pixels`), and a model that reads as its name from
some sides only is a target seen from those (`sides` in
prompts/episodes/unrecognisable_targets.yaml)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from pipeline.episodes.goal import find_goal
from pipeline.episodes.goal_rules import goal_rules, no_goal_detail
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.sight import mean_lightness, top_distance, view_side
from pipeline.episodes.targets import (
    UnrecognisableListError,
    readable_sides,
    unrecognisable,
    unrecognisable_models,
)
from pipeline.episodes.view_rules import GoalSearch, GoalView
from pipeline.grid import compute_grid
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from tests.grid.test_grid import box_object, two_room_house


def test_view_side_names_the_side_a_cell_sees():
    case = box_object("bookcase-0", "r", 2.0, 2.0, (1.2, 1.8, 0.3))  # its front faces +z
    assert view_side(case, (2.0, 3.0)) == "front"
    assert view_side(case, (3.0, 3.0)) == "front"  # the corner, 45 degrees off
    assert view_side(case, (3.0, 2.5)) == "side"
    assert view_side(case, (1.0, 2.0)) == "side"
    assert view_side(case, (2.0, 1.0)) == "back"
    turned = case.model_copy(update={"yaw_deg": 90})  # its front faces +x
    assert view_side(turned, (3.0, 2.0)) == "front"
    assert view_side(turned, (2.0, 3.0)) == "side"


def test_the_list_gives_the_sides_a_model_reads_from(tmp_path):
    path = tmp_path / "list.yaml"
    path.write_text("models:\n  a.case:\n    names: [bookcase]\n    sides: [front]\n"
                    "    seen: its back is plain white\n")
    models = unrecognisable_models(path)
    case = box_object("c-0", "r", 0.0, 0.0, (1.2, 1.8, 0.3)).model_copy(
        update={"asset_id": "a.case", "name": "double sided bookcase"})
    assert readable_sides(case, models) == ("front",)
    assert unrecognisable(case, models) is None  # a target still, seen from its front
    assert readable_sides(case.model_copy(update={"name": "shelf"}), models) is None
    for k, bad in enumerate(("[front, side, back]", "[top]", "[]")):
        path = tmp_path / f"bad-{k}.yaml"  # a path is read once (cached)
        path.write_text(f"models:\n  a.case:\n    names: all\n    sides: {bad}\n    seen: x\n")
        with pytest.raises(UnrecognisableListError, match=r"models.a.case.sides"):
            unrecognisable_models(path)


def test_the_default_list_holds_side_rules_for_models_of_the_sheet():
    sides = {a: r.sides for a, r in unrecognisable_models().items() if r.sides is not None}
    assert sides, "no model of the list reads from some sides only"
    assert all(set(s) < {"front", "side", "back"} for s in sides.values())


def test_the_rules_refuse_a_cut_top_and_an_unreadable_side():
    case = box_object("bookcase-0", "r", 2.0, 2.0, (1.2, 1.8, 0.3))
    view = GoalView(5000, 0.9, False, 1, 80, 1.0, top_cut=True)
    assert GoalSearch(450, 0.8).accepts(view)
    assert not GoalSearch(450, 0.8, top_in_frame=True).accepts(view)
    assert GoalSearch(450, 0.8, top_in_frame=True).accepts(replace(view, top_cut=False))
    front = GoalSearch(450, 0.8, sides=("front",))
    assert front.admits(case, (2.0, 3.0)) and not front.admits(case, (2.0, 1.0))
    assert GoalSearch(450, 0.8).admits(case, (2.0, 1.0))


def test_a_target_whose_top_is_above_the_eye_must_show_it(params):
    ep = params.episodes
    assert 0 < ep.top_in_frame_above_m <= params.sim.eye_height_m
    fridge = box_object("fridge-0", "r", 0.0, 0.0, (0.7, 1.85, 0.7))
    cabinet = box_object("cabinet-0", "r", 0.0, 0.0, (0.8, 0.9, 0.5))
    lamp = box_object("lamp-0", "r", 0.0, 0.0, (0.3, 0.45, 0.3), bottom=1.6, support="case-0")
    bottle = box_object("bottle-0", "r", 0.0, 0.0, (0.08, 0.25, 0.08), bottom=1.6,
                        support="case-0")
    assert goal_rules(fridge, ep).top_in_frame and goal_rules(lamp, ep).top_in_frame
    assert not goal_rules(cabinet, ep).top_in_frame
    # a small thing must be wholly inside the frame, so its top is shown: no cells left out
    assert goal_rules(bottle, ep).whole_in_frame and not goal_rules(bottle, ep).top_in_frame
    assert goal_rules(bottle, ep, params.sim).min_distance == 0.0


def _house_sim(objects, params):
    house = two_room_house(objects)
    grid = compute_grid(house, 0.25, 0.2, 1.8, 0.05)[0]
    world = World(house, params.sim)
    return world, HouseSim(world, grid, Camera(world))


def test_top_distance_is_where_the_frames_top_edge_clears_the_top():
    assert top_distance(1.4, 1.5, 90, 30) == 0.0
    assert top_distance(1.8, 1.5, 90, 30) == pytest.approx(0.3 / math.tan(math.radians(15)),
                                                           abs=1e-4)
    assert top_distance(1.8, 1.5, 60, 30) == math.inf  # the top ray is level


def test_the_goal_search_shows_a_tall_targets_top_or_says_why(params):
    """A cupboard 1.8 m tall against room A's north wall: the nearest cells' frames cut its
    top, so the search without the rule (and 60% of the silhouette) ends there; with it the
    Done view is from 1.12 m or farther and shows the top. One 1.95 m tall shows its top only
    from 1.68 m, beyond the visibility distance: no Done view, and the reason is
    `target_top_cut`."""
    ep, sim = params.episodes, params.sim
    tall = box_object("cupboard-0", "room-a", 2.0, 3.7, (1.0, 1.8, 0.5), yaw=180)
    world, house_sim = _house_sim([tall], params)
    body = world.object_to_body[tall.id]
    with world:
        loose = replace(goal_rules(tall, ep), top_in_frame=False, min_share=0.6)
        for rules, cut in ((loose, True), (goal_rules(tall, ep, sim), False)):
            goal, _ = find_goal(house_sim, tall, ep.goal_candidates, rules)
            assert goal is not None
            frame = house_sim.camera.render(house_sim.pose_of(*goal.cell, goal.heading),
                                            with_segmentation=True)
            assert (frame.segmentation[0] == body).any() == cut
        assert goal_rules(tall, ep, sim).min_distance > 1.1
    taller = box_object("cupboard-0", "room-a", 2.0, 3.7, (1.0, 1.95, 0.5), yaw=180)
    world, house_sim = _house_sim([taller], params)
    with world:
        rules = goal_rules(taller, ep, sim)
        goal, seen = find_goal(house_sim, taller, ep.goal_candidates, rules)
        assert goal is None
        reason, detail = no_goal_detail(house_sim, taller, ep, seen, rules)
        assert reason == "target_top_cut", detail
        # without the distance, the same reason from the frames' cut tops
        near = replace(rules, min_distance=0.0, min_share=0.5)
        goal, seen = find_goal(house_sim, taller, ep.goal_candidates, near)
        assert goal is None and seen.top_cut
        assert no_goal_detail(house_sim, taller, ep.model_copy(update={
            "min_target_share": 0.5}), seen, near)[0] == "target_top_cut"


def test_the_goal_search_sees_a_model_only_from_its_readable_sides(params):
    """A bookcase in the middle of room A, its front to the north: with the rule `front` the
    Done view's cell is north of it; with `back` south; a bookcase against the south wall,
    its back to the wall, seen only from its back: no Done view, `target_side_unreadable`."""
    case = box_object("bookcase-0", "room-a", 2.0, 2.0, (1.0, 1.2, 0.35))
    ep = params.episodes
    world, house_sim = _house_sim([case], params)
    with world:
        for side in ("front", "back"):
            rules = replace(goal_rules(case, ep), sides=(side,))
            goal, _ = find_goal(house_sim, case, 30, rules)
            assert goal is not None
            assert view_side(case, house_sim.grid.position_of(*goal.cell)) == side
    walled = box_object("bookcase-0", "room-a", 2.0, 0.3, (1.0, 1.2, 0.35))
    world, house_sim = _house_sim([walled], params)
    with world:
        rules = replace(goal_rules(walled, ep), sides=("back",))
        goal, seen = find_goal(house_sim, walled, 30, rules)
        assert goal is None
        reason, detail = no_goal_detail(house_sim, walled, ep, seen, rules)
        assert reason == "target_side_unreadable", detail


def test_mean_lightness_of_black_white_and_grey():
    rgb = np.zeros((4, 4, 3), np.uint8)
    rgb[:, 2:] = 255
    left = np.zeros((4, 4), bool)
    left[:, :2] = True
    assert mean_lightness(rgb, left) == 0.0
    assert mean_lightness(rgb, ~left) == 100.0
    assert mean_lightness(rgb, np.ones((4, 4), bool)) == 50.0
    assert mean_lightness(np.full((2, 2, 3), 119, np.uint8), np.ones((2, 2), bool)) == (
        pytest.approx(50.0, abs=0.3))  # sRGB 119 is about L* 50


def test_a_dark_target_must_show_more_pixels():
    rules = GoalSearch(450, 0.8, dark_lightness=40, dark_min_pixels=700)
    assert rules.measures_frame()
    assert rules.accepts(GoalView(650, 1.0, True, lightness=45.0))  # lit: the floor holds
    assert not rules.accepts(GoalView(650, 1.0, True, lightness=21.0))  # the dark radio
    assert rules.accepts(GoalView(700, 1.0, True, lightness=21.0))
    assert not GoalSearch(450, 0.8).measures_frame()


def test_a_target_only_dark_and_small_is_rejected_with_the_reason(params):
    """A small black box on the floor of room A: seen whole and well, but dark; asked for
    more pixels than any view has, when dark, it has no Done view (`target_dark_and_small`),
    and with a lighter threshold below its lightness it has one."""
    box = box_object("box-0", "room-a", 2.0, 2.0, (0.25, 0.25, 0.25), rgb=(0.02, 0.02, 0.02))
    ep = params.episodes.model_copy(update={"min_target_contrast": 0.0, "min_target_side_px": 0,
                                            "dark_target_lightness": 60.0,
                                            "dark_target_min_pixels": 100_000})
    world, house_sim = _house_sim([box], params)
    with world:
        rules = goal_rules(box, ep, params.sim)
        goal, seen = find_goal(house_sim, box, ep.goal_candidates, rules)
        assert goal is None and seen is not None and seen.lightness < 60.0
        reason, detail = no_goal_detail(house_sim, box, ep, seen, rules)
        assert reason == "target_dark_and_small", detail
        lit = replace(rules, dark_lightness=seen.lightness / 2)
        assert find_goal(house_sim, box, ep.goal_candidates, lit)[0] is not None



def test_a_view_clear_of_the_frames_edges_comes_before_one_inside_them():
    """Of two views with the target wholly inside, the one `clearance` pixels clear of every
    edge ranks first, whatever their shares and pixels; a cut view ranks after both."""
    rules = GoalSearch(450, 0.8, clearance=8)
    clear = GoalView(600, 0.85, True, clear=True)
    near_edge = GoalView(3000, 1.0, True)
    cut = GoalView(5000, 1.0, False)
    assert rules.key(clear, 5) < rules.key(near_edge, 0) < rules.key(cut, 0)
    assert rules.accepts(near_edge)  # preferred against, not refused for it unless required
    required = replace(rules, whole_in_frame=True, clear_required=True)
    assert required.accepts(clear) and not required.accepts(near_edge)
    assert replace(rules, clear_required=True).accepts(near_edge)  # a target that may be cut




def test_the_done_view_keeps_clear_of_the_frames_edges_when_a_view_can(params):
    """A small box on room A's floor: its Done view's silhouette (drawn alone, by the camera)
    keeps `edge_clearance_px` from each edge of the frame; asked for a clearance no view
    can keep, the box has no Done view (`edge_clearance_required`) and is rejected as cut
    by the frame, or, when the clearance is only preferred, the view the search gives with
    none."""
    box = box_object("box-0", "room-a", 2.0, 2.0, (0.25, 0.25, 0.25), rgb=(0.8, 0.3, 0.2))
    ep = params.episodes.model_copy(update={  # on 128 x 128 frames: the pixel rules off
        "min_target_contrast": 0.0, "min_target_side_px": 0, "dark_target_min_pixels": 0})
    world, house_sim = _house_sim([box], params)
    with world:
        rules = goal_rules(box, ep, params.sim)
        assert rules.whole_in_frame and rules.clearance == ep.edge_clearance_px > 1
        goal, seen = find_goal(house_sim, box, ep.goal_candidates, rules)
        assert goal is not None and seen.clear
        pose = house_sim.pose_of(*goal.cell, goal.heading)
        rows, cols = np.nonzero(house_sim.camera.silhouette(box.id, pose))
        height, width = house_sim.camera.height, house_sim.camera.width
        margin = ep.edge_clearance_px
        assert rows.min() >= margin and rows.max() < height - margin
        assert cols.min() >= margin and cols.max() < width - margin
        assert rules.clear_required == ep.edge_clearance_required
        unkept = replace(rules, clearance=height // 2, clear_required=True)  # none keeps it
        refused, best = find_goal(house_sim, box, ep.goal_candidates, unkept)
        assert refused is None and best.inside and not best.clear
        reason, detail = no_goal_detail(house_sim, box, ep, best, unkept)
        assert reason == "target_cut_by_frame" and "pixels clear of its edges" in detail, detail
        wide = find_goal(house_sim, box, ep.goal_candidates,
                         replace(unkept, clear_required=False))
        plain = find_goal(house_sim, box, ep.goal_candidates, replace(rules, clearance=1))
        assert wide[0] is not None and not wide[1].clear
        assert (wide[0].cell, wide[0].heading) == (plain[0].cell, plain[0].heading)
