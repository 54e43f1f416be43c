"""Issue 23's last bound, every Done target can be named: a Done frame in which the target's
outline stands out from what lies round it (`outline_contrast`, `episodes.min_target_contrast`),
enough of its silhouette seen (`min_target_share`), and no target among objects whose model does
not read as their name (prompts/episodes/unrecognisable_targets.yaml)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pipeline.config import load_params
from pipeline.episodes.goal import find_goal
from pipeline.episodes.goal_rules import goal_rules, no_goal_detail
from pipeline.episodes.house import house_episodes
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.sight import outline_contrast, srgb_to_lab
from pipeline.episodes.targets import (
    UnrecognisableListError,
    target_candidates,
    unrecognisable,
    unrecognisable_models,
)
from pipeline.episodes.view_rules import GoalSearch, GoalView
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from tests.grid.test_grid import box_object

REPO = Path(__file__).resolve().parents[2]


def square(ground: tuple[int, int, int], target: tuple[int, int, int], size: int = 60
           ) -> tuple[np.ndarray, np.ndarray]:
    rgb = np.empty((120, 120, 3), np.uint8)
    rgb[:] = ground
    mask = np.zeros((120, 120), bool)
    mask[30:30 + size, 30:30 + size] = True
    rgb[mask] = target
    return rgb, mask


def test_outline_contrast_tells_a_dark_slab_on_a_dark_shelf_from_a_chair_on_a_floor():
    assert outline_contrast(*square((20, 20, 22), (28, 27, 30))) == 0.0  # the smart speaker
    assert outline_contrast(*square((200, 190, 170), (90, 60, 40))) == 1.0
    rgb, mask = square((20, 20, 22), (28, 27, 30))
    right = np.zeros_like(mask)
    right[:, 60:] = True
    rgb[right & ~mask] = (230, 230, 230)  # the ground right of the middle is light: half
    share = outline_contrast(rgb, mask)
    assert 0.4 < share < 0.6
    # the frame's edge is not the target's outline: a target cut by it keeps its share
    rgb, mask = square((200, 190, 170), (90, 60, 40))
    assert outline_contrast(rgb[:, 50:], mask[:, 50:]) == 1.0
    assert outline_contrast(rgb, np.zeros_like(mask)) == 0.0


def test_srgb_to_lab_matches_the_reference_white_and_black():
    lab = srgb_to_lab(np.array([[[255, 255, 255], [0, 0, 0], [255, 0, 0]]], np.uint8))[0]
    assert lab[0] == pytest.approx([100.0, 0.0, 0.0], abs=0.01)
    assert lab[1] == pytest.approx([0.0, 0.0, 0.0], abs=0.01)
    assert lab[2] == pytest.approx([53.24, 80.09, 67.20], abs=0.05)  # sRGB red, D65


def test_the_view_rules_refuse_a_view_whose_outline_does_not_stand_out():
    rules = GoalSearch(10, 0.6, min_contrast=0.3)
    assert rules.accepts(GoalView(500, 1.0, True, 0, 40, 0.31))
    assert not rules.accepts(GoalView(500, 1.0, True, 0, 40, 0.29))


def test_done_frames_show_the_target_against_its_ground(houses, params):
    """The Done frame of every episode shows at least min_target_contrast of the target's
    outline standing out, counted again from the stored frame and a fresh segmentation; and
    the metrics' contrast is that frame's."""
    ep = params.episodes
    assert ep.min_target_contrast > 0
    n = 0
    for house, grid in houses:
        result = house_episodes(house, grid, params)
        with World(house, params.sim) as world:
            camera = Camera(world)
            for k, episode in enumerate(result.episodes):
                frame = camera.render(episode.goal, with_segmentation=True)
                mask = frame.segmentation == world.object_to_body[episode.target_object_id]
                contrast = outline_contrast(frame.rgb, mask)
                assert contrast >= ep.min_target_contrast, episode.episode_id
                assert contrast == result.done_target_contrast[k]
                n += 1
    assert n > 0


def test_a_target_never_seen_against_its_ground_is_rejected_with_the_reason(houses, params):
    """With a contrast no view reaches (every outline pixel standing out, on a target some
    view shows otherwise well enough), the search finds no Done view and the rejection says
    `target_low_contrast`, naming the best share seen."""
    ep = params.episodes.model_copy(update={"min_target_contrast": 1.0})
    house, grid = houses[0]
    found = 0
    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        for target in target_candidates(house, ep)[:10]:
            rules = goal_rules(target, ep)
            loose = GoalSearch(rules.min_pixels, rules.min_share, rules.whole_in_frame,
                               rules.min_side, rules.min_face)
            if find_goal(house_sim, target, ep.goal_candidates, loose)[0] is None:
                continue  # shown too little anyway: another reason
            goal, seen = find_goal(house_sim, target, ep.goal_candidates, rules)
            if goal is not None:
                continue  # its outline stands out everywhere: possible, rare
            reason, detail = no_goal_detail(house_sim, target, ep, seen, rules)
            assert reason == "target_low_contrast", detail
            assert "of its outline standing out" in detail and seen.contrast < 1.0
            found += 1
    assert found > 0


def test_min_target_share_is_above_the_issues_floor():
    """The default asks 80% of the silhouette (the issue's floor is 60%: a soda cup half
    hidden behind a chair passed it)."""
    assert load_params(REPO / "params.yaml").episodes.min_target_share == 0.8


def test_models_that_do_not_read_as_their_name_are_not_targets(houses, params):
    models = unrecognisable_models()
    cabinet = box_object("c-0", "r", 0.0, 0.0, (0.32, 0.77, 0.32)).model_copy(
        update={"asset_id": "blendswap_cc_0.highcabinet", "name": "rack unit cabinet"})
    assert "plain narrow pale cabinet" in unrecognisable(cabinet, models)
    pantry = cabinet.model_copy(update={"name": "tall pantry cabinet"})
    assert unrecognisable(pantry, models) is None  # the model reads as that one
    racked = cabinet.model_copy(update={"name": "Rack-Unit cabinet"})  # words, any case
    assert unrecognisable(racked, models) is not None
    ashtray = cabinet.model_copy(update={"asset_id": "scopia.cendrier", "name": "x"})
    assert unrecognisable(ashtray, models) is not None  # names: all
    # in a house: not a candidate, counted with the reason; stays an object of the house
    house, grid = houses[0]
    victim = target_candidates(house, params.episodes)[0]  # the tiny houses: no library
    renamed = victim.model_copy(update={"asset_id": "blendswap_cc_0.highcabinet",
                                        "name": "arcade cabinet"})
    changed = house.model_copy(update={"objects": [renamed if o.id == victim.id else o
                                                   for o in house.objects]})
    assert renamed.id not in {o.id for o in target_candidates(changed, params.episodes)}
    with World(house, params.sim) as world:  # drawn as before: only the record renamed
        result = house_episodes(changed, grid, params, world=world)
    rejected = [r for r in result.rejections if r.reason == "unrecognisable_model"]
    assert [r.item_id for r in rejected] == [f"{house.house_id}/{victim.id}"]
    assert "arcade cabinet" in rejected[0].detail
    assert all(e.target_object_id != victim.id for e in result.episodes)
    off = params.episodes.model_copy(update={"exclude_unrecognisable_models": False})
    assert renamed.id in {o.id for o in target_candidates(changed, off)}


def test_every_listed_model_is_in_the_default_library():
    """Each asset_id of the list names a model the default build's assets index holds (a
    typo would leave a model in the pool silently)."""
    import pyarrow.parquet as pq

    index = REPO / "artifacts" / "assets" / "index.parquet"
    if not index.exists():
        pytest.skip("the default build's assets index is not built here")
    ids = set(pq.read_table(index, columns=["asset_id"]).column("asset_id").to_pylist())
    assert set(unrecognisable_models()) <= ids, set(unrecognisable_models()) - ids


def test_a_malformed_list_names_the_file_and_key(tmp_path):
    bad = tmp_path / "list.yaml"
    bad.write_text("models:\n  scopia.cendrier:\n    names: []\n    seen: x\n")
    with pytest.raises(UnrecognisableListError, match=r"list.yaml: models.scopia.cendrier.names"):
        unrecognisable_models(bad)
    bad.write_text("models:\n  scopia.cendrier:\n    names: all\n")
    with pytest.raises(UnrecognisableListError, match="needs 'names'.*and 'seen'"):
        unrecognisable_models(bad)
