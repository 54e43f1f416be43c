"""The episodes stage on small houses built by the real layout code: every episode replays in the
simulator, actions follow the path, targets and splits follow the params, steps agree with their
episodes, and the stage's outputs are byte-identical on a rerun and with two workers."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import cv2
import numpy as np
import pytest

from pipeline.config import Params
from pipeline.episodes.base import Goal, HouseEpisodes, ReplayFailure
from pipeline.episodes.goal import candidate_bound, find_goal
from pipeline.episodes.goal_cells import candidate_headings, goal_candidate_cells
from pipeline.episodes.house import house_episodes, targets_models_only
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.replay import check_moves, encode_frame, record_steps, stored_colour_stats
from pipeline.episodes.sight import face_share, outline_contrast
from pipeline.episodes.strata_plan import StrataPlan, fit_stratum_weights, wave_bounds
from pipeline.episodes.targets import (
    TargetDraw,
    alike_classes,
    next_target,
    object_overlaps_heights,
    target_candidates,
    target_order,
    target_stratum,
)
from pipeline.episodes.view_rules import GoalSearch, GoalView
from pipeline.grid import ReachableGrid, compute_grid
from pipeline.hf_shards import iter_sharded_records
from pipeline.layout.body import Body
from pipeline.layout.house import build_house
from pipeline.parquet import read_records, write_records
from pipeline.paths import Artifacts
from pipeline.pictures.show import show_episode
from pipeline.planning import DONE, LEFT, MOVE, RIGHT, derive_actions, simulate_actions
from pipeline.planning import Pose as GridPose
from pipeline.reference.planning import bfs_reference
from pipeline.scene.catalogue import load_catalogue
from pipeline.seeding import item_rng
from pipeline.sim.agent import Agent
from pipeline.sim.camera import Camera, Frame
from pipeline.sim.world import World
from schemas.description import Attribute, Description
from schemas.episode import Episode, Pose, Step
from schemas.grid import GridRecord
from schemas.house import House, HouseObject, HouseRow
from schemas.rejection import Rejection
from schemas.vocab import SPLITS
from stages.episodes import run
from tests.support.tiny import make_params

# Small frames keep the renders cheap; visibility still needs min_visible_pixels of the target.
PARAMS = {
    "seed": 5,
    "sim": {"width": 128, "height": 128},
    # 0.5% of the frame, as 450 pixels of 300 x 300
    "episodes": {"per_train_house": 3, "per_eval_house": 2, "n_pictures": 1,
                 "min_target_pixels": 82},
    "execution": {"workers": 1},
}
SPECS = [  # scene type, split, attributes
    ("bedroom", "train", [("Number of Rooms", "single room"), ("Room Size", "cozy")]),
    ("gym", "train", [("Number of Rooms", "two connected rooms"), ("Room Size", "small")]),
    ("kitchen", "validation", [("Number of Rooms", "single room"), ("Room Size", "small")]),
    ("bakery", "test", [("Number of Rooms", "single room"), ("Room Size", "small")]),
]


def build_houses(params: Params) -> list[House]:
    catalogue = load_catalogue()
    houses = []
    for k, (scene_type, split, attrs) in enumerate(SPECS):
        description = Description(
            description_id=f"desc-{k:06d}", scene_type=scene_type,
            category=catalogue.category_of(scene_type),
            attributes=[Attribute(name=n, value=v) for n, v in attrs],
            text=f"a small {scene_type}", backend="test", model="test", raw_output="",
        )
        house, _ = build_house(description, split, params.layout, params.seed, catalogue,
                               house_id=f"house-{k:06d}", body=Body.from_params(params))
        assert house is not None, f"the layout code built no {scene_type}"
        houses.append(house)
    return houses


def grid_for(house: House, params: Params) -> ReachableGrid:
    return compute_grid(house, params.grid.cell_size_m, params.sim.agent_radius_m,
                        params.sim.agent_height_m, params.grid.step_over_m)[0]


@pytest.fixture(scope="module")
def results(houses, params) -> list[HouseEpisodes]:
    return [house_episodes(house, grid, params) for house, grid in houses]


def all_episodes(results):
    for result in results:
        steps = {}
        for step in result.steps:
            steps.setdefault(step.episode_id, []).append(step)
        for episode in result.episodes:
            yield result, episode, steps.get(episode.episode_id, [])


def canonical(actions: list[str]) -> list[str]:
    """180-degree turns as RotateRight twice: consecutive turns only come from one 180."""
    out = list(actions)
    for n in range(len(out) - 1):
        if out[n] == LEFT and out[n + 1] == LEFT:
            out[n] = out[n + 1] = RIGHT
    return out


# ---------------------------------------------------------------------------------------------
# Per-house episodes


def test_houses_give_episodes(results):
    assert sum(len(r.episodes) for r in results) >= 6
    assert all(r.frames_rendered >= len(r.steps) - len(r.episodes) for r in results)


def test_every_episode_replays_in_the_simulator(houses, results, params):
    """A fresh world and agent: every MoveAhead succeeds, the agent ends on the goal, and the
    target is visible and within range there."""
    for (house, grid), result in zip(houses, results, strict=True):
        with World(house, params.sim) as world:
            camera = Camera(world)
            for episode in result.episodes:
                agent = Agent(world, grid, episode.start, camera)
                for action in episode.actions:
                    assert agent.step(action).success, f"{episode.episode_id}: {action} failed"
                assert agent.pose == episode.goal
                goal = episode.goal
                assert camera.distance(episode.target_object_id, goal.x, goal.z) <= 1.5
                assert camera.is_visible(episode.target_object_id, goal), episode.episode_id


def test_actions_follow_the_path_and_are_shortest(houses, results):
    for (_, grid), result in zip(houses, results, strict=True):
        for episode in result.episodes:
            cells = [(c.i, c.j) for c in episode.path]
            derived = derive_actions(cells, episode.start.rotation, episode.goal.rotation)
            assert canonical(episode.actions) == derived, episode.episode_id
            start_cell = grid.cell_of(episode.start.x, episode.start.z)
            start = GridPose(*start_cell, episode.start.rotation)
            goal_cell = grid.cell_of(episode.goal.x, episode.goal.z)
            best = bfs_reference(grid.reachable, start, goal_cell, episode.goal.rotation)
            assert episode.n_actions == len(episode.actions) == best + 1
            assert episode.actions[-1] == DONE and DONE not in episode.actions[:-1]
            replay = simulate_actions(grid.reachable, start, episode.actions)
            assert replay.failed == []
            assert replay.poses[-1] == GridPose(*goal_cell, episode.goal.rotation)
            moves = episode.actions.count(MOVE)
            assert episode.shortest_path_length_m == pytest.approx(moves * grid.cell_size)
            assert len(cells) == moves + 1


def test_every_action_is_explained_and_episodes_open_with_a_move(houses, results, params):
    from tests.instruct.test_explained_plans import _falsehoods

    for (_, grid), result in zip(houses, results, strict=True):
        for episode in result.episodes:
            start = GridPose(*grid.cell_of(episode.start.x, episode.start.z),
                             episode.start.rotation)
            goal = grid.cell_of(episode.goal.x, episode.goal.z)
            replay = simulate_actions(grid.reachable, start, episode.actions)
            poses = [start, *replay.poses[:-1]]
            assert _falsehoods(grid.reachable, poses, episode.actions, goal) == []
            assert episode.actions[0] == MOVE
            assert len(episode.actions) <= params.episodes.max_actions


def rules_of(params: Params) -> GoalSearch:
    return GoalSearch(params.episodes.min_target_pixels, params.episodes.min_target_share)


def whole_frame_views(house_sim: HouseSim, target, params: Params) -> list:
    """Every goal candidate's (cell, view) from its whole frame: the target's pixels in the
    segmentation, and its whole silhouette from a frame 3x wider at the same focal length;
    clear: inside, the silhouette at least `episodes.edge_clearance_px` from each edge."""
    grid, camera = house_sim.grid, house_sim.camera
    views = []
    cells = goal_candidate_cells(grid, target, 1.5, params.episodes.goal_candidates)
    poses = [(a, b, h) for a, b in cells for h in candidate_headings(
        grid.position_of(a, b), (target.position.x, target.position.z))]
    for i, j, heading in poses:
        pose = house_sim.pose_of(i, j, heading)
        frame, pixels, edges = house_sim.target_view(target.id, pose)
        silhouette = camera.silhouette(target.id, pose)
        whole, beyond = camera.whole_silhouette(target.id, pose)
        share = 0.0 if beyond or not whole else min(1.0, pixels / whole)
        rows, cols = np.nonzero(silhouette)
        inside = len(rows) > 0 and not (silhouette[0].any() or silhouette[-1].any()
                                        or silhouette[:, 0].any() or silhouette[:, -1].any())
        margin = params.episodes.edge_clearance_px  # clear: this far from each edge
        clear = inside and bool(
            rows.min() >= margin and rows.max() < silhouette.shape[0] - margin
            and cols.min() >= margin and cols.max() < silhouette.shape[1] - margin)
        side = int(min(np.ptp(rows) + 1, np.ptp(cols) + 1)) if len(rows) else 0
        mask = frame.segmentation == house_sim.world.object_to_body[target.id]
        contrast = outline_contrast(frame.rgb, mask) if pixels else 0.0
        views.append(((i, j, heading), GoalView(pixels, share, inside and pixels > 0, edges,
                                                side, contrast, bool(silhouette[0].any()),
                                                clear=clear and pixels > 0)))
    return views


def target_rules(params: Params, target) -> GoalSearch:
    """The Done view's rules for this target, from the params (not `goal_rules`): whole in
    the frame when small or on a wall (and then, with edge_clearance_required, clear of its
    edges), the least silhouette side, its top inside the frame when above
    top_in_frame_above_m."""
    ep = params.episodes
    whole = (ep.whole_target_in_frame or target.support == "wall" and ep.whole_in_frame_on_walls
             or max(target.size.x, target.size.y, target.size.z) < ep.whole_in_frame_under_m)
    top = target.position.y + target.size.y / 2 > ep.top_in_frame_above_m and not whole
    return GoalSearch(ep.min_target_pixels, ep.min_target_share, whole, ep.min_target_side_px,
                      0.0, ep.min_target_contrast, top, clearance=ep.edge_clearance_px,
                      clear_required=ep.edge_clearance_required)


def test_done_frames_are_the_best_view(houses, results, params):
    """The Done pose is, among the candidates showing episodes.min_target_pixels and
    min_target_share of the target's whole silhouette (and the rules on small, wall and
    edge-on targets, and the outline standing out from its ground), one with the target
    wholly inside the frame when any has it (first one clear of every edge by
    `edge_clearance_px`), then the largest share (in 5% steps), then the most pixels."""
    house, grid = houses[0]
    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        assert results[0].episodes
        for k, episode in enumerate(results[0].episodes):
            target = next(o for o in house.objects if o.id == episode.target_object_id)
            rules = target_rules(params, target)
            views = [(c, v) for c, v in whole_frame_views(house_sim, target, params)
                     if face_share(target, grid.position_of(*c[:2]))
                     >= params.episodes.min_face_share]
            chosen = next(v for c, v in views if c == (*grid.cell_of(episode.goal.x,
                                                                      episode.goal.z),
                                                      episode.goal.rotation))
            assert rules.accepts(chosen)
            assert chosen.pixels == results[0].done_target_pixels[k]
            assert abs(chosen.share - results[0].done_target_share[k]) < 1e-9
            eligible = [v for _, v in views if rules.accepts(v)]
            assert rules.key(chosen, 0)[:3] == min(rules.key(v, 0)[:3] for v in eligible)


def test_the_whole_silhouette_holds_the_frames_silhouette(houses, params):
    """The widened frame's silhouette (3x the frame at the same focal length) counts at least
    the frame's silhouette, exactly it when the frame cuts nothing, and more when it does."""
    house, grid = houses[0]
    ep = params.episodes
    cut = 0
    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        for target in target_candidates(house, ep)[:12]:
            for i, j in goal_candidate_cells(grid, target, 1.5, ep.goal_candidates)[:3]:
                for heading in (0, 90, 180, 270):
                    pose = house_sim.pose_of(i, j, heading)
                    silhouette = house_sim.camera.silhouette(target.id, pose)
                    whole, _ = house_sim.camera.whole_silhouette(target.id, pose)
                    n = int(silhouette.sum())
                    touches = (silhouette[0].any() or silhouette[-1].any()
                               or silhouette[:, 0].any() or silhouette[:, -1].any())
                    if n and not touches:
                        assert abs(whole - n) <= max(2, n // 100)
                    else:
                        assert whole >= n
                        cut += whole > n
    assert cut > 0


def test_the_goal_search_skips_only_candidates_that_cannot_win(houses, params):
    """Every target's silhouette covers its pixels in the frame, and the search that renders
    only the candidates whose bound can win chooses what evaluating them all chooses."""
    from pipeline.episodes.goal import GoalCandidate, candidate_view, refine_bound

    house, grid = houses[0]
    ep = params.episodes
    rules = rules_of(params)
    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        targets = target_candidates(house, ep)[:12]
        for target in targets:
            for i, j in goal_candidate_cells(grid, target, 1.5, ep.goal_candidates)[:3]:
                pose = house_sim.pose_of(i, j, 90)
                silhouette = house_sim.camera.silhouette(target.id, pose)
                frame = house_sim.camera.render(pose, with_segmentation=True)
                mask = frame.segmentation == world.object_to_body[target.id]
                assert not (mask & ~silhouette).any()
        found = 0
        for target in targets:
            before = house_sim.frames_rendered
            goal, _ = find_goal(house_sim, target, ep.goal_candidates, rules)
            pruned_frames = house_sim.frames_rendered - before
            before = house_sim.frames_rendered
            every = []
            poses = [((a, b), h) for a, b in goal_candidate_cells(grid, target, 1.5,
                                                                   ep.goal_candidates)
                     for h in candidate_headings(grid.position_of(a, b),
                                                 (target.position.x, target.position.z))]
            for order, ((i, j), heading) in enumerate(poses):
                pose = house_sim.pose_of(i, j, heading)
                c = GoalCandidate(order, (i, j), heading, pose,
                                  *candidate_bound(house_sim, target, pose))
                if not c.refined:
                    refine_bound(house_sim, target, c)
                bound = c.bound
                view = candidate_view(house_sim, target, c)[1]
                assert view.pixels <= bound.pixels and view.share <= bound.share + 1e-9
                if rules.accepts(view):
                    every.append((rules.key(view, order), (i, j), heading, view))
            assert pruned_frames <= house_sim.frames_rendered - before
            assert (goal is None) == (not every)
            if goal is not None:
                found += 1
                _, cell, heading, view = min(every)
                assert (goal.cell, goal.heading, goal.target_pixels, goal.cut_edges) == (
                    cell, heading, view.pixels, view.edges)
    assert found > 0


def test_a_rejections_view_draws_only_candidates_that_can_be_the_best_seen(houses, params):
    """A rejection's detail reads `best_seen` of every candidate's view; `undrawn_views`
    draws only those whose bound reaches the best so far, and the pick is the one drawing
    them all gives (the same view, every field), on fewer frames."""
    from pipeline.episodes.goal import (
        GoalCandidate,
        best_seen,
        candidate_view,
        refine_bound,
        undrawn_views,
    )

    house, grid = houses[0]
    ep = params.episodes
    rules = rules_of(params)
    drawn_pruned = drawn_all = 0
    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))

        def candidates(target) -> list[GoalCandidate]:
            poses = [((a, b), h) for a, b in goal_candidate_cells(grid, target, 1.5,
                                                                   ep.goal_candidates)
                     for h in candidate_headings(grid.position_of(a, b),
                                                 (target.position.x, target.position.z))]
            return [GoalCandidate(order, cell, heading, pose := house_sim.pose_of(*cell, heading),
                                  *candidate_bound(house_sim, target, pose, rules.min_pixels))
                    for order, (cell, heading) in enumerate(poses)]

        for target in target_candidates(house, ep)[:12]:
            before = house_sim.frames_rendered
            pruned = best_seen(undrawn_views(house_sim, target, rules, [], candidates(target)),
                               rules.min_pixels)
            drawn_pruned += house_sim.frames_rendered - before
            before = house_sim.frames_rendered
            every = []
            for c in candidates(target):
                if c.bound.pixels >= rules.min_pixels:
                    if not c.refined:
                        refine_bound(house_sim, target, c)
                    every.append(candidate_view(house_sim, target, c)[1])
            drawn_all += house_sim.frames_rendered - before
            assert pruned == best_seen(every, rules.min_pixels), target.name
            # never measured, so never dull: a rejection's dull views are the search's own
            assert all((v.contrast, v.lightness) == (1.0, 100.0) for v in every)
    assert drawn_pruned < drawn_all


def test_the_scissored_goal_search_chooses_what_whole_frames_choose(houses, params,
                                                                   monkeypatch):
    """Counting each candidate's target pixels and cut edges in its frame drawn only inside
    the target's silhouette rectangle chooses the goal (pose, pixels, edges, the Done frame's
    rgb) and the most pixels seen that whole frames give, with as many frames rendered."""
    house, grid = houses[0]
    ep = params.episodes
    scissored_views = []
    count = HouseSim.target_count

    def counting(self, object_id, pose, rect):
        scissored_views.append((rect[1] - rect[0]) * (rect[3] - rect[2]))
        return count(self, object_id, pose, rect)

    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        targets = target_candidates(house, ep)[:12]
        monkeypatch.setattr(HouseSim, "target_count", counting)
        scissored = [find_goal(house_sim, t, ep.goal_candidates, rules_of(params))
                     for t in targets]
        rendered_scissored = house_sim.frames_rendered
        monkeypatch.setattr(HouseSim, "target_count",
                            lambda self, object_id, pose, rect: self.target_view(object_id,
                                                                                 pose)[1:])
        whole = [find_goal(house_sim, t, ep.goal_candidates, rules_of(params))
                 for t in targets]
        # a Done frame is drawn when first read, in its world
        rgbs = [(a.rgb, b.rgb) for (a, _), (b, _) in zip(scissored, whole, strict=True) if a and b]
    assert house_sim.frames_rendered == 2 * rendered_scissored
    frame = params.sim.width * params.sim.height
    assert len(scissored_views) > 10 and min(scissored_views) < frame  # the scissor was used
    assert any(goal is not None for goal, _ in scissored)
    for (a, most_a), (b, most_b) in zip(scissored, whole, strict=True):
        assert most_a == most_b
        assert (a is None) == (b is None)
        if a is not None:
            assert (a.cell, a.heading, a.target_pixels, a.cut_edges) == (
                b.cell, b.heading, b.target_pixels, b.cut_edges)
    assert rgbs and all(np.array_equal(a, b) for a, b in rgbs)


def test_starts_lie_in_the_step_window(houses, results, params):
    from pipeline.planning import grid_distances

    for (_, grid), result in zip(houses, results, strict=True):
        for episode in result.episodes:
            goal = grid.cell_of(episode.goal.x, episode.goal.z)
            dist = grid_distances(grid.reachable, goal, params.episodes.max_steps)
            d = dist[grid.cell_of(episode.start.x, episode.start.z)]
            assert params.episodes.min_steps <= d <= params.episodes.max_steps


def test_a_target_type_repeats_only_when_its_stratum_has_no_other_type_left(houses, results,
                                                                          params):
    """The draw takes a type not yet used in the house first (TargetDraw): an episode repeats
    a type only once every candidate of its stratum whose type was still unused was tried and
    refused, each refusal kept as a rejection naming the object. Every target is in the
    height band and named as its object."""
    ep = params.episodes
    for (house, _), result in zip(houses, results, strict=True):
        objects = {o.id: o for o in house.objects}
        candidates = target_candidates(house, ep, targets_models_only(params))
        prefix = f"{house.house_id}/"
        refused = {r.item_id[len(prefix):].split("/try")[0] for r in result.rejections
                   if r.item_id.startswith(prefix)}
        used: set[str] = set()
        for episode in result.episodes:
            target = objects[episode.target_object_id]
            if episode.target_type in used:
                left = [o.id for o in candidates if o.name not in used
                        and target_stratum(o) == target_stratum(target)]
                assert set(left) <= refused, (house.house_id, episode.target_type, left)
            used.add(episode.target_type)
        for episode in result.episodes:
            target = objects[episode.target_object_id]
            assert episode.target_type == target.name
            assert episode.target_base_type == target.object_type
            bottom = target.position.y - target.size.y / 2
            top = target.position.y + target.size.y / 2
            assert bottom <= ep.target_max_height_m and top >= ep.target_min_height_m
            assert episode.target_position.x == target.position.x


def test_splits_get_their_counts_or_say_why(houses, results, params):
    for (house, _), result in zip(houses, results, strict=True):
        wanted = 3 if house.split == "train" else 2
        assert result.wanted == wanted
        short = [r for r in result.rejections if r.reason == "no_target"]
        assert len(result.episodes) + len(short) == wanted
        assert [e.episode_id for e in result.episodes] == [
            f"{house.house_id}-ep{k}" for k in range(len(result.episodes))]
        assert all(e.split == house.split for e in result.episodes)
    assert sum(len(r.episodes) == r.wanted for r in results) >= 3


def test_steps_agree_with_their_episodes(results, params):
    for _, episode, steps in all_episodes(results):
        assert [s.step for s in steps] == list(range(episode.n_actions))
        assert [s.action for s in steps] == episode.actions
        first, last = steps[0], steps[-1]
        assert Pose(x=first.x, z=first.z, rotation=first.rotation) == episode.start
        assert Pose(x=last.x, z=last.z, rotation=last.rotation) == episode.goal
        assert last.target_visible and all(s.action_success for s in steps)
        assert last.target_pixels >= params.episodes.min_target_pixels
        assert all(s.target_pixels is not None for s in steps if s.target_visible)
        for step in steps:
            assert step.image.path == f"{episode.episode_id}/{step.step:03d}.png"
            frame = cv2.imdecode(np.frombuffer(step.image.bytes, np.uint8), cv2.IMREAD_COLOR)
            assert frame.shape == (params.sim.height, params.sim.width, 3)
    # the steps of a house are in episode then step order
    for result in results:
        order = [(s.episode_id, s.step) for s in result.steps]
        assert order == sorted(order, key=lambda k: (int(k[0].rsplit("ep", 1)[1]), k[1]))


def test_step_visibility_matches_a_fresh_render(houses, results, params):
    house, grid = houses[0]
    result = results[0]
    with World(house, params.sim) as world:
        camera = Camera(world)
        for _, episode, steps in all_episodes([result]):
            for step in steps[::3]:
                pose = Pose(x=step.x, z=step.z, rotation=step.rotation)
                assert camera.is_visible(episode.target_object_id, pose) == step.target_visible
                frame = camera.render(pose)
                stored = cv2.imdecode(np.frombuffer(step.image.bytes, np.uint8), cv2.IMREAD_COLOR)
                assert np.array_equal(cv2.cvtColor(stored, cv2.COLOR_BGR2RGB), frame.rgb)


def test_same_house_same_bytes(houses, results, params):
    house, grid = houses[0]
    again = house_episodes(house, grid, params)
    assert again.episodes == results[0].episodes
    assert [s.image.bytes for s in again.steps] == [s.image.bytes for s in results[0].steps]


# ---------------------------------------------------------------------------------------------
# The parts


def test_target_order_is_uniform_over_objects_and_tries_unused_types_first(houses):
    house, _ = houses[0]
    candidates = target_candidates(house, make_params(PARAMS).episodes)
    order = target_order(candidates, item_rng(0, "t"))
    assert order == target_order(candidates, item_rng(0, "t"))
    assert sorted(o.id for o in order) == sorted(o.id for o in candidates)
    assert next_target(order, set(), set()) == order[0]
    used = {order[0].name}
    chosen = next_target(order, used, {order[0].id})
    assert chosen is not None and chosen.name not in used
    # a type already used is tried only when no unused one is left
    twin = order[1].model_copy(update={"id": "twin", "name": order[0].name})
    assert next_target([twin, *order[1:]], used, {order[0].id}).id == order[1].id
    assert next_target([twin], used, set()).id == "twin"
    assert next_target([twin], used, {"twin"}) is None


def test_a_uniform_draw_follows_the_pool_not_the_kinds():
    """Over many seeds, each object is drawn first about equally often, whatever its kind."""
    from tests.grid.test_grid import box_object

    objects = [box_object(f"o-{k}", "r", k, 0, (0.3 + k, 0.5, 0.3)) for k in range(4)]
    objects = [o.model_copy(update={"name": f"thing {k}", "object_type": f"thing {k}"})
               for k, o in enumerate(objects)]
    firsts = [target_order(objects, item_rng(seed, "uniform"))[0].id for seed in range(800)]
    counts = [firsts.count(o.id) for o in objects]
    assert min(counts) > 150 and max(counts) < 250, counts


def test_each_episode_records_the_targets_class(houses, results, params):
    """From the house records alone: an episode's class holds the target and every object
    sharing its name or library model, and no object outside the class shares a name or a
    model with one inside it; every episode says which rule applies."""
    n_siblings = 0
    for (house, _), result in zip(houses, results, strict=True):
        by_id = {o.id: o for o in house.objects}
        for episode in result.episodes:
            members = [by_id[i] for i in episode.target_object_ids]
            assert episode.target_object_id in episode.target_object_ids
            assert episode.target_object_ids == sorted(episode.target_object_ids)
            names = {o.name for o in members}
            models = {o.asset_id for o in members} - {None}
            outside = [o for o in house.objects if o.id not in episode.target_object_ids]
            assert all(o.name not in names and o.asset_id not in models for o in outside)
            assert episode.target_rule == "alike"
            n_siblings += len(members) > 1
    assert n_siblings > 0  # the check above ran on classes of more than one object


def test_alike_classes_join_names_and_models():
    """"water bottle" and "plastic bottle" drawn by one model are one class, and so is a third
    object named "plastic bottle" drawn by another model; an unrelated object is alone."""
    from tests.grid.test_grid import box_object, two_room_house

    def obj(i: str, name: str, model: str | None):
        return box_object(i, "r", 0, 0, (0.3, 0.5, 0.3)).model_copy(
            update={"name": name, "object_type": name, "asset_id": model})

    objects = [obj("a", "water bottle", "m1"), obj("b", "plastic bottle", "m1"),
               obj("c", "plastic bottle", "m2"), obj("d", "lamp", "m3"), obj("e", "vase", None),
               obj("f", "vase", None)]
    classes = alike_classes(two_room_house(objects))
    assert classes["a"] == classes["b"] == classes["c"] == ("a", "b", "c")
    assert classes["d"] == ("d",)
    assert classes["e"] == classes["f"] == ("e", "f")


def test_starts_lie_in_the_targets_room(houses, results):
    n = 0
    for (house, grid), result in zip(houses, results, strict=True):
        rooms = {o.id: o.room_id for o in house.objects}
        for episode in result.episodes:
            i, j = grid.cell_of(episode.start.x, episode.start.z)
            assert grid.room_of[i, j] == rooms[episode.target_object_id]
            n += 1
    assert n > 0


def test_height_overlap():
    from tests.grid.test_grid import box_object

    low = box_object("rug-0", "r", 0, 0, (1, 0.01, 1))
    shelf = box_object("shelf-0", "r", 0, 0, (1, 1.8, 0.4))
    high = box_object("lamp-0", "r", 0, 0, (0.3, 0.3, 0.3), bottom=2.1)
    assert not object_overlaps_heights(low, 0.3, 2.0)
    assert object_overlaps_heights(shelf, 0.3, 2.0)
    assert not object_overlaps_heights(high, 0.3, 2.0)


def test_goal_candidates_prefer_the_targets_room():
    """A picture on the shared wall: the nearest cells are behind the wall, in the other room."""
    from tests.grid.test_grid import box_object, two_room_house

    # on the shared wall x = 4 facing west into room A, 2 cm off the wall
    picture = box_object("picture-0", "room-a", 3.93, 3.2, (0.8, 0.5, 0.04), yaw=270,
                         bottom=1.0, support="wall")
    house = two_room_house([picture])
    grid = compute_grid(house, 0.25, 0.2, 1.8, 0.05)[0]
    cells = goal_candidate_cells(grid, picture, 1.5, 10)
    assert len(cells) == 10
    assert all(grid.room_of[c] == "room-a" for c in cells)
    assert all(grid.position_of(*c)[0] <= 4.0 for c in cells)  # x = 4: the door's cells
    # without the room rule the nearest cells would be behind the wall, in room B
    behind = [c for c in map(tuple, grid.cells()) if grid.room_of[c] == "room-b"]
    nearest_behind = min(abs(grid.position_of(*c)[0] - 3.93) + abs(grid.position_of(*c)[1] - 3.2)
                         for c in behind)
    farthest_chosen = max(abs(grid.position_of(*c)[0] - 3.93) + abs(grid.position_of(*c)[1] - 3.2)
                          for c in cells)
    assert nearest_behind < farthest_chosen


def test_replay_failures_are_named(houses, params):
    house, grid = houses[0]
    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        # walk off the grid: some MoveAhead of a long straight run must fail
        i, j = map(int, grid.cells()[0])
        start = house_sim.pose_of(i, j, 180)
        goal = Goal((i, j), 180, Frame(np.zeros((1, 1, 3), np.uint8)))
        with pytest.raises(ReplayFailure) as failure:
            check_moves(house_sim, start, [MOVE] * 60 + [DONE], goal)
        assert failure.value.reason == "replay_move_failed"
        # Done off the goal facing away from a target far off: not visible
        target = max(house.objects, key=lambda o: house_sim.camera.distance(o.id, start.x,
                                                                             start.z))
        assert not house_sim.in_range(target.id, start)
        far = Goal((-1, -1), 0, goal.frame)
        with pytest.raises(ReplayFailure) as failure:
            record_steps(house_sim, house, "x-ep0", target, start, [DONE], far, params.episodes)
        assert failure.value.reason == "replay_not_visible"


def test_a_replay_stopped_at_its_start_shades_no_frame(houses, results, params, monkeypatch):
    """A start that already sees its target stops the replay (start_sees_target) before any
    step is kept: its frame is drawn for the check (with its mask) but never shaded (fails
    on 4751e6b, where the replay shaded each frame as it rendered it)."""
    from pipeline.sim.raster.render import Rasterizer

    episode = next(e for r in results for e in r.episodes)
    house, grid = next((h, g) for h, g in houses if h.house_id == episode.house_id)
    shaded = []
    shade = Rasterizer._shade
    monkeypatch.setattr(Rasterizer, "_shade",
                        lambda self, *args: shaded.append(1) or shade(self, *args))
    with World(house, params.sim) as world:
        house_sim = HouseSim(world, grid, Camera(world))
        target = next(o for o in house.objects if o.id == episode.target_object_id)
        at_goal = episode.goal  # the Done pose: the target is visible from there
        goal = Goal(grid.cell_of(at_goal.x, at_goal.z), at_goal.rotation,
                    Frame(np.zeros((1, 1, 3), np.uint8)))
        with pytest.raises(ReplayFailure) as failure:
            record_steps(house_sim, house, "x-ep0", target, at_goal, [LEFT, RIGHT, DONE], goal,
                         params.episodes)
        assert failure.value.reason == "start_sees_target"
        assert house_sim.frames_rendered == 1 and not shaded
        frame, visible, pixels = house_sim.observe(target.id, at_goal)
        assert visible and pixels >= params.sim.min_visible_pixels and not shaded
        assert frame.rgb.shape == (params.sim.height, params.sim.width, 3) and shaded == [1]


def test_encode_frame_png_and_jpeg():
    rgb = np.zeros((20, 30, 3), np.uint8)
    rgb[..., 0] = 200  # red
    png = encode_frame(rgb, "png", 90)
    assert png == encode_frame(rgb.copy(), "png", 90)
    back = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)
    assert np.array_equal(back[..., ::-1], rgb)
    rgb[3, 4] = 255
    png = encode_frame(rgb, "png", 90)
    assert stored_colour_stats(rgb, png, "png") == stored_colour_stats(rgb, png, "jpeg") == (
        2, 1 / 600)
    jpeg = encode_frame(rgb, "jpeg", 80)
    assert jpeg[:2] == b"\xff\xd8" and jpeg == encode_frame(rgb, "jpeg", 80)
    with pytest.raises(ValueError, match="image_format"):
        encode_frame(rgb, "gif", 80)


# ---------------------------------------------------------------------------------------------
# The stage


def write_inputs(root: Path, houses, params: Params) -> None:
    """houses.parquet with every house; grids.parquet without the last one's grid."""
    artifacts = Artifacts(root)
    write_records(artifacts.houses / "houses.parquet", HouseRow,
                  [HouseRow.from_house(h) for h, _ in houses])
    records = []
    for house, _ in houses[:-1]:
        grid, stats = compute_grid(house, params.grid.cell_size_m, params.sim.agent_radius_m,
                                   params.sim.agent_height_m, params.grid.step_over_m)
        records.append(grid.to_record(house.house_id, house.split, stats))
    write_records(artifacts.grid / "grids.parquet", GridRecord, records)


def outputs(root: Path) -> dict[str, bytes]:
    out = root / "episodes"
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def stage_runs(tmp_path_factory, houses):
    small = houses[:1] + houses[2:3] + houses[3:]  # bedroom (train), kitchen (valid), bakery
    roots = [tmp_path_factory.mktemp(name) for name in ("one", "two")]
    metrics = []
    for root, workers in zip(roots, (1, 2), strict=True):
        params = make_params(PARAMS, execution={"workers": workers})
        write_inputs(root, small, params)
        metrics.append(run(params, Artifacts(root)))
    return roots, metrics


@pytest.mark.slow
def test_stage_outputs_identical_for_workers_and_reruns(stage_runs):
    (one, two), (m1, m2) = stage_runs
    assert m1 == m2
    first = outputs(one)
    assert first == outputs(two)
    assert any(name.startswith("steps/train-00000-of-") for name in first)
    run(make_params(PARAMS), Artifacts(one))
    assert outputs(one) == first


@pytest.mark.slow
def test_stage_tables_and_metrics(stage_runs):
    (root, _), (metrics, _) = stage_runs
    out = root / "episodes"
    episodes = read_records(out / "episodes.parquet", Episode)
    steps = list(iter_sharded_records(out / "steps", Step))
    rejected = read_records(out / "rejected.parquet", Rejection)
    for split in SPLITS:  # one file set per split, each in the episodes' order
        assert [s.episode_id for s in steps if s.step == 0 and s.split == split] == \
            [e.episode_id for e in episodes if e.split == split]
    assert len(steps) == sum(e.n_actions for e in episodes) == metrics["steps"]
    assert metrics["episodes"] == len(episodes)
    assert metrics["frame_colours"]["frames"] == len(steps)
    assert metrics["frame_colours"]["distinct_colours_median"] > 50
    assert metrics["episodes_per_split"]["train"] == sum(e.split == "train" for e in episodes)
    assert metrics["houses_skipped_no_grid"] == 1
    assert [r.item_id for r in rejected if r.reason == "no_grid"] == ["house-000003"]
    reasons = {r.reason for r in rejected}
    assert metrics["rejects_by_reason"] == {
        reason: sum(r.reason == reason for r in rejected) for reason in reasons}
    shares = metrics["action_distribution"]
    assert sum(a["count"] for a in shares.values()) == len(steps)
    assert "paper_share_pct" not in shares["MoveAhead"]  # a constant, not a metric
    assert metrics["actions_per_episode"]["mean"] == pytest.approx(
        np.mean([e.n_actions for e in episodes]), abs=1e-4)
    assert metrics["distinct_target_types"] == len({e.target_type for e in episodes})
    assert metrics["frames_rendered"] >= len(steps) - len(episodes)
    waves = metrics["target_pool"]["strata_draw_weights"]  # 2 houses with grids: a wave each
    assert list(waves) == ["wave1", "wave2"], waves
    assert all(sum(w.values()) == pytest.approx(1.0, abs=1e-3) for w in waves.values())
    assert json.loads((out / "metrics.json").read_text()) == metrics
    assert sorted(p.name for p in (out / "pictures").iterdir()) == [f"{episodes[0].episode_id}.png"]


@pytest.mark.slow
def test_show_episode(stage_runs, tmp_path):
    (root, _), _ = stage_runs
    episode = read_records(root / "episodes" / "episodes.parquet", Episode)[-1]
    paths = show_episode(episode.episode_id, Artifacts(root), tmp_path)
    assert [p.name for p in paths] == [f"{episode.episode_id}.png"]
    picture = cv2.imread(str(paths[0]))
    assert picture.shape[0] > 300 and picture.shape[1] > 800
    with pytest.raises(Exception, match="no episode"):
        show_episode("house-999999-ep0", Artifacts(root), tmp_path)


def test_a_failed_replay_is_resampled_and_kept(houses, params, monkeypatch):
    import pipeline.episodes.house as episodes

    house, grid = houses[0]
    real = episodes.check_moves
    calls = []

    def fails_first(*args, **kwargs):
        calls.append(args[1])
        if len(calls) == 1:
            raise ReplayFailure("replay_move_failed", "blocked on purpose")
        return real(*args, **kwargs)

    monkeypatch.setattr(episodes, "check_moves", fails_first)
    result = house_episodes(house, grid, params)
    failed = [r for r in result.rejections if r.reason == "replay_move_failed"]
    assert len(failed) == 1 and failed[0].related_id == f"{house.house_id}-ep0"
    assert failed[0].item_id.endswith("/try0")
    assert len(result.episodes) == result.wanted
    # the episode starts where a retry started (a retry's replay may fail in turn, e.g. when its
    # start already sees the target, so not necessarily the first retry)
    assert result.episodes[0].start in calls[1:]


def test_nothing_that_fails_replay_reaches_the_dataset(houses, monkeypatch):
    import pipeline.episodes.house as episodes

    params = make_params(PARAMS, episodes={"max_retries": 1})
    house, grid = houses[0]

    def always_fails(*args, **kwargs):
        raise ReplayFailure("replay_move_failed", "blocked on purpose")

    monkeypatch.setattr(episodes, "check_moves", always_fails)
    result = house_episodes(house, grid, params)
    assert result.episodes == [] and result.steps == []
    reasons = [r.reason for r in result.rejections]
    # two attempts per target; an attempt may fail a check before its replay (not_monotone,
    # unexplained_turn), so not every attempt is a replay failure
    attempts = Counter(r.item_id.rsplit("/", 1)[0] for r in result.rejections
                       if "/try" in r.item_id)
    assert attempts and set(attempts.values()) == {2}
    assert 0 < reasons.count("replay_move_failed") <= 2 * len(attempts)
    assert reasons.count("no_target") == result.wanted


@pytest.mark.slow
def test_show_frames_outlines_each_done_frames_target(stage_runs, tmp_path):
    from pipeline.pictures.frames import OUTLINE_RGB, show_frames

    (root, _), _ = stage_runs
    episodes = read_records(root / "episodes" / "episodes.parquet", Episode)
    [path] = show_frames(Artifacts(root), tmp_path, make_params(PARAMS).sim, n=4, columns=2)
    sheet = cv2.imread(str(path))[..., ::-1]
    size = make_params(PARAMS).sim.height
    assert sheet.shape[1] == 2 * (size + 6)
    tiles = [sheet[r * (size + 40):r * (size + 40) + size, c * (size + 6):c * (size + 6) + size]
             for r in range(2) for c in range(2)][:min(4, len(episodes))]
    for tile in tiles:  # every Done frame shows its target, so every tile has an outline
        assert (tile == OUTLINE_RGB).all(axis=2).sum() > 20


def test_the_done_view_rules_rank_inside_then_share_then_pixels():
    rules = GoalSearch(450, 0.6)
    inside_small = GoalView(500, 0.7, True)
    cut_whole = GoalView(9000, 0.95, False)
    assert rules.key(inside_small, 5) < rules.key(cut_whole, 0)  # wholly inside first
    assert rules.key(GoalView(500, 0.96, True), 3) < rules.key(GoalView(9000, 0.9, True), 0)
    # shares within one 5% step tie, and the pixels decide
    assert rules.key(GoalView(9000, 0.91, True), 3) < rules.key(GoalView(500, 0.94, True), 0)
    assert not rules.accepts(GoalView(449, 1.0, True))
    assert not rules.accepts(GoalView(5000, 0.59, True))
    assert rules.accepts(cut_whole)
    assert not GoalSearch(450, 0.6, whole_in_frame=True).accepts(cut_whole)


def _stratified_pool() -> list[HouseObject]:
    """12 objects: 6 big on the floor, 3 small on top of one, 3 on a wall (distinct names)."""
    from tests.grid.test_grid import box_object

    objects = [box_object(f"floor-{k}", "r", k, 0, (0.6, 0.8, 0.6)) for k in range(6)]
    objects += [box_object(f"cup-{k}", "r", k, 1, (0.1, 0.1, 0.1), bottom=0.8,
                           support="floor-0") for k in range(3)]
    objects += [box_object(f"sign-{k}", "r", k, 2, (0.5, 0.4, 0.05), bottom=1.2,
                           support="wall") for k in range(3)]
    return objects


def test_target_strata_are_kind_and_size():
    objects = {o.id: o for o in _stratified_pool()}
    assert target_stratum(objects["floor-0"]) == ("floor", False)
    assert target_stratum(objects["cup-1"]) == ("on top", True)
    assert target_stratum(objects["sign-2"]) == ("wall", False)


def test_the_draw_keeps_the_pools_strata_whatever_the_done_view_rejects():
    """Small things on top fail twice as often as not here (only cup-0 gives an episode, as a
    Done view rejecting small objects would), yet over many seeds the first episode's target
    is of each stratum as often as the pool holds it (6 / 3 / 3 of 12); the unstratified draw
    (the next object in the order, whatever its stratum) gives small things a quarter less."""
    pool = _stratified_pool()
    gives = {o.id for o in pool} - {"cup-1", "cup-2"}
    stratified, plain = Counter(), Counter()
    for seed in range(600):
        draw = TargetDraw(pool, item_rng(seed, "strata"))
        target = draw.next()
        while target.id not in gives:
            assert target_stratum(target) == ("on top", True)  # drawn again in its stratum
            target = draw.next()
        stratified[target_stratum(target)[0]] += 1
        draw.gave_episode(target)
        order = target_order(pool, item_rng(seed, "strata"))
        plain[target_stratum(next(o for o in order if o.id in gives))[0]] += 1
    assert abs(stratified["on top"] / 600 - 0.25) < 0.05, stratified
    assert abs(stratified["floor"] / 600 - 0.5) < 0.05, stratified
    assert plain["on top"] / 600 < 0.2, plain  # 1 of 10 giving objects: about 0.1


def test_an_exhausted_stratum_is_counted_and_drawn_again():
    pool = _stratified_pool()
    draw = TargetDraw(pool, item_rng(0, "strata"))
    seen = []
    target = draw.next()
    while target is not None and target_stratum(target) != ("floor", False):
        seen.append(target.id)  # every object of the first strata fails
        target = draw.next()
    assert target is not None
    assert len(draw.exhausted) == len({target_stratum(o) for o in pool
                                       if o.id in seen})
    # each exhausted stratum was tried whole before the draw moved on
    for stratum in draw.exhausted:
        assert {o.id for o in pool if target_stratum(o) == stratum} <= set(seen)


def test_targets_with_model_only_leave_procedural_stand_ins_out(houses):
    house, _ = houses[0]
    ep = make_params(PARAMS).episodes
    objects = list(house.objects)
    modelled = {o.id for o in objects[::2]}
    house = house.model_copy(update={"objects": [
        o.model_copy(update={"asset_id": "lib.model"}) if o.id in modelled else o
        for o in objects]})
    every = target_candidates(house, ep)
    only = target_candidates(house, ep, models_only=True)
    assert only and {o.id for o in only} == {o.id for o in every if o.id in modelled}
    bare = house.model_copy(update={"objects": objects})  # no model: all are candidates
    assert [o.id for o in target_candidates(bare, ep, models_only=True)] == [o.id for o in every]
    assert targets_models_only(make_params(PARAMS)) and not targets_models_only(make_params(
        {**PARAMS, "episodes": {**PARAMS["episodes"], "targets_with_model_only": False}}))


def test_goal_cells_may_face_the_target_two_ways():
    assert candidate_headings((0, 0), (0.0, 2.0)) == [0]  # on an axis: one heading
    assert candidate_headings((0, 0), (0.5, 2.0)) == [0, 90]
    assert candidate_headings((0, 0), (-2.0, -0.5)) == [270, 180]
    assert candidate_headings((0, 0), (1.0, 1.0)) == [0, 90]  # the diagonal: z first


def test_the_draw_weights_give_the_pools_shares_over_houses():
    """Houses that lack a stratum draw the others more; the fitted weights make up for it, so
    the expected episodes per stratum over the houses are the pool's shares."""
    a, b = ("floor", False), ("on top", True)
    counts = {a: 60, b: 40}
    houses = [(4, frozenset({a})), (4, frozenset({a, b}))]  # one house has only floor things
    w = fit_stratum_weights(counts, houses)
    expected_b = 4 * w[b] / (w[a] + w[b])
    assert abs(expected_b / 8 - 0.4) < 1e-6, w  # the pool's share, not 0.2 (its own share)
    assert fit_stratum_weights(counts, houses) == w


def test_waves_split_the_houses_in_order_without_an_empty_one():
    assert wave_bounds(10, 3) == [(0, 3), (3, 6), (6, 10)]
    assert wave_bounds(2, 5) == [(0, 1), (1, 2)]
    assert wave_bounds(7, 1) == [(0, 7)]
    assert wave_bounds(0, 4) == []


def test_a_wave_asks_for_what_the_houses_before_it_left_short():
    """Two strata of equal pools: the first wave draws them alike; its houses' small things
    failed half their draws (exhausted), so the next wave weights them above the floor
    things, by their shortfall over their success; a stratum already past its due is still
    asked for a little (never a weight of 0)."""
    a, b = ("floor", False), ("on top", True)
    plan = StrataPlan({a: 50, b: 50}, [(4, frozenset({a, b}))] * 4)
    first = plan.weights(0)
    assert first[a] == first[b]
    plan.add(HouseEpisodes("h0", "train", 4, strata_drawn=[a, b, b, a, b, a],
                           strata_exhausted=[b, b]))
    plan.add(HouseEpisodes("h1", "train", 4, strata_drawn=[a, a, b, b], strata_exhausted=[]))
    second = plan.weights(2)
    assert second[b] > 2 * second[a], second  # b gave 3 of its 8 due, a 5 of 8
    plan.add(HouseEpisodes("h2", "train", 4, strata_drawn=[a] * 8))
    third = plan.weights(3)
    assert 0 < third[a] < third[b], third  # a gave 13 of its 8 due: asked for a little
    assert plan.weights_used == [first, second, third]  # for the metrics
