"""One target, one house: an episode toward a target, and all episodes of one house."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence

import numpy as np

from pipeline.config import EpisodesParams, Params
from pipeline.episodes.base import (
    STAGE,
    EpisodeError,
    Goal,
    HouseEpisodes,
    ReplayFailure,
)
from pipeline.episodes.goal import (
    find_goal,
    sample_start_cell,
)
from pipeline.episodes.goal_rules import goal_rules, no_goal_detail
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.replay import check_moves, record_steps
from pipeline.episodes.sight import cells_beyond_range
from pipeline.episodes.strata_plan import StrataPlan
from pipeline.episodes.targets import (
    SMALL_TARGET_M,
    Stratum,
    TargetDraw,
    alike_classes,
    stratum_counts,
    target_candidates,
    target_stratum,
    unrecognisable_in_band,
)
from pipeline.grid import ReachableGrid
from pipeline.paths import RunAssets
from pipeline.planning import (
    ExplainedPlanFailure,
    Plan,
    cells_within_steps,
    plan_explained_path,
)
from pipeline.seeding import item_rng
from pipeline.sim.camera import Camera
from pipeline.sim.world import World, WorldError
from schemas.episode import Cell, Episode, Pose, Step
from schemas.grid import GridRecord
from schemas.house import House, HouseObject, HouseRow, Vec3
from schemas.rejection import Rejection


def _rejection(item_id: str, house: House, reason: str, detail: str,
               related_id: str | None = None) -> Rejection:
    return Rejection(stage=STAGE, item_id=item_id, house_id=house.house_id, reason=reason,
                     detail=detail, related_id=related_id)


def make_episode(house: House, episode_id: str, target: HouseObject, start: Pose, goal: Pose,
                 plan: Plan, alike: Sequence[str]) -> Episode:
    return Episode(
        episode_id=episode_id, house_id=house.house_id, scene_type=house.scene_type,
        category=house.category, split=house.split, target_object_id=target.id,
        target_object_ids=sorted(alike),
        target_type=target.name, target_base_type=target.object_type,
        target_position=Vec3(x=target.position.x, y=target.position.y, z=target.position.z),
        start=start, goal=goal, actions=list(plan.actions),
        path=[Cell(i=i, j=j) for i, j in plan.cells], shortest_path_length_m=plan.length_m,
        n_actions=len(plan.actions),
    )


def episode_for_target(
    house_sim: HouseSim, house: House, episode_id: str, target: HouseObject,
    params: EpisodesParams, rng: np.random.Generator, alike: Sequence[str],
) -> tuple[Episode | None, list[Step], list[tuple[int, float]], list[Rejection],
           Goal | None]:
    """An episode toward this target and its steps with their frames' colour stats, or None
    with the rejections that explain why; and the goal chosen, if any."""
    target_ref = f"{house.house_id}/{target.id}"
    rules = goal_rules(target, params, house_sim.sim)
    goal, seen = find_goal(house_sim, target, params.goal_candidates, rules)
    if goal is None:
        reason, detail = no_goal_detail(house_sim, target, params, seen, rules)
        return None, [], [], [_rejection(target_ref, house, reason, detail, episode_id)], None
    starts = start_cells(house_sim.grid, goal.cell, target.room_id, params)
    if len(starts) == 0:
        detail = (f"no reachable cell of the target's room {target.room_id} "
                  f"{params.min_steps}-{params.max_steps} steps from the goal {goal.cell}")
        return None, [], [], [_rejection(target_ref, house, "no_start", detail, episode_id)], goal
    if params.start_beyond_class_range:
        n_room = len(starts)
        starts = cells_beyond_range(house_sim.grid, starts, [
            house_sim.camera.footprint(i) for i in alike], house_sim.sim.visibility_distance_m)
        if len(starts) == 0:
            detail = (f"none of the {n_room} cells of the target's room {target.room_id} "
                      f"{params.min_steps}-{params.max_steps} steps from the goal {goal.cell} "
                      f"is farther than {house_sim.sim.visibility_distance_m} m from every one "
                      f"of the {len(alike)} objects of its class")
            return None, [], [], [_rejection(target_ref, house, "no_start_beyond_class", detail,
                                             episode_id)], goal
    reachable = house_sim.grid.reachable
    goal_pose = house_sim.pose_of(*goal.cell, goal.heading)
    rejections = []
    for attempt in range(params.max_retries + 1):
        start_cell = sample_start_cell(starts, rng)
        attempt_id = f"{target_ref}/try{attempt}"  # several targets may try one episode slot
        try:
            plan = plan_explained_path(reachable, start_cell, goal.cell, goal.heading,
                                       house_sim.grid.cell_size, rng)
        except ExplainedPlanFailure as failure:
            rejections.append(_rejection(attempt_id, house, failure.reason, failure.detail,
                                         episode_id))
            continue
        if len(plan.actions) > params.max_actions:
            rejections.append(_rejection(
                attempt_id, house, "too_many_actions", f"{len(plan.actions)} actions from "
                f"{start_cell} (episodes.max_actions: {params.max_actions})", episode_id))
            continue
        start = house_sim.pose_of(*plan.poses[0])
        try:
            check_moves(house_sim, start, plan.actions, goal)
            steps, colours = record_steps(house_sim, house, episode_id, target, start,
                                          plan.actions, goal, params, alike)
        except ReplayFailure as failure:
            rejections.append(_rejection(attempt_id, house, failure.reason, failure.detail,
                                         episode_id))
            continue
        episode = make_episode(house, episode_id, target, start, goal_pose, plan, alike)
        return episode, steps, colours, rejections, goal
    return None, [], [], rejections, goal


def start_cells(grid: ReachableGrid, goal_cell: tuple[int, int], room_id: str,
                params: EpisodesParams) -> np.ndarray:
    """The reachable cells of the target's room `min_steps`..`max_steps` grid steps from the
    goal (the release samples every start in the target's room), sorted by (i, j)."""
    cells = cells_within_steps(grid.reachable, goal_cell, params.min_steps, params.max_steps)
    if len(cells) == 0:
        return cells
    return cells[grid.room_of[cells[:, 0], cells[:, 1]] == room_id]


def episodes_wanted(split: str, params: EpisodesParams) -> int:
    return params.per_train_house if split == "train" else params.per_eval_house


def house_episodes(house: House, grid: ReachableGrid, params: Params,
                   world: World | None = None, assets: RunAssets | None = None,
                   stratum_weights: dict[Stratum, float] | None = None) -> HouseEpisodes:
    """All episodes of one house (the world is built here unless one is passed in); targets
    drawn by `TargetDraw` with `stratum_weights` (None: the house's own pool)."""
    ep = params.episodes
    rng = item_rng(params.seed, STAGE, house.house_id)
    result = HouseEpisodes(house.house_id, house.split, episodes_wanted(house.split, ep))
    own_world = world is None
    world = world if world is not None else World(house, params.sim, assets=assets)
    try:
        house_sim = HouseSim(world, grid, Camera(world))
        models_only = targets_models_only(params)
        candidates = target_candidates(house, ep, models_only)
        classes = alike_classes(house)
        result.rejections += [_rejection(f"{house.house_id}/{o.id}", house,
                                         "unrecognisable_model", why)
                              for o, why in unrecognisable_in_band(house, ep)]
        result.pool_in_band = len(candidates)
        result.pool_classes = len({classes[o.id] for o in candidates})
        draw = TargetDraw(candidates, rng, stratum_weights)
        while len(result.episodes) < result.wanted:
            target = draw.next()
            if target is None:
                break
            episode_id = f"{house.house_id}-ep{len(result.episodes)}"
            episode, steps, colours, rejections, goal = episode_for_target(
                house_sim, house, episode_id, target, ep, rng, classes[target.id])
            result.rejections += rejections
            if episode is not None and goal is not None:
                result.episodes.append(episode)
                result.steps += steps
                result.frame_colours += colours
                result.done_target_pixels.append(goal.target_pixels)
                result.done_target_cut.append(goal.cut_at_edge)
                result.done_target_share.append(goal.target_share)
                result.done_target_contrast.append(goal.target_contrast)
                result.library_targets += target.asset_id is not None
                draw.gave_episode(target)
        result.frames_rendered = house_sim.frames_rendered
    finally:
        if own_world:
            world.close()
    result.rejections += [stratum_rejection(house, k, s, draw)
                          for k, s in enumerate(draw.exhausted)]
    result.strata_drawn, result.strata_exhausted = list(draw.drawn), list(draw.exhausted)
    for k in range(len(result.episodes), result.wanted):
        result.rejections.append(_rejection(
            f"{house.house_id}-ep{k}", house, "no_target",
            f"all {len(draw.tried)} candidate targets were tried; {len(result.episodes)} of "
            f"{result.wanted} episodes made"))
    return result


def targets_models_only(params: Params) -> bool:
    """Whether targets are drawn only among objects drawn with a library model
    (`episodes.targets_with_model_only`; a house without any draws among all)."""
    return params.episodes.targets_with_model_only


def stratum_rejection(house: House, k: int, stratum: Stratum, draw: TargetDraw) -> Rejection:
    """The count of a stratum none of whose objects gave an episode (the draw was redone),
    the house's k-th."""
    kind, small = stratum
    size = f"under {SMALL_TARGET_M} m" if small else f"{SMALL_TARGET_M} m or more"
    n = sum(target_stratum(o) == stratum for o in draw.order)
    return _rejection(f"{house.house_id}/stratum{k}", house, "stratum_exhausted",
                      f"none of the {n} targets {kind} {size} left gave an episode; "
                      f"a stratum drawn again")


def build_strata_plan(houses: Iterable[House], params: Params) -> StrataPlan:
    """The build's target pool per stratum (every house's candidates) and each house's
    episodes wanted and strata, in order: what the draw's weights are fitted from
    (`StrataPlan.weights`)."""
    counts: Counter[Stratum] = Counter()
    houses_strata: list[tuple[int, frozenset[Stratum]]] = []
    models_only = targets_models_only(params)
    for house in houses:
        own = stratum_counts(target_candidates(house, params.episodes, models_only))
        counts.update(own)
        houses_strata.append((episodes_wanted(house.split, params.episodes), frozenset(own)))
    return StrataPlan(dict(counts), houses_strata)


def house_episodes_from_rows(item: tuple[HouseRow, GridRecord], params: Params,
                             assets: RunAssets | None = None,
                             stratum_weights: dict[Stratum, float] | None = None
                             ) -> HouseEpisodes:
    """`house_episodes` of one (houses.parquet row, grids.parquet row) pair: the pool's unit."""
    row, record = item
    if row.house_id != record.house_id:
        raise EpisodeError(f"house {row.house_id}: paired with the grid of {record.house_id}")
    if row.split != record.split:
        raise EpisodeError(f"house {row.house_id}: split {row.split!r} in houses.parquet but "
                           f"{record.split!r} in grids.parquet")
    house = row.house()
    try:
        return house_episodes(house, ReachableGrid.from_record(record), params, assets=assets,
                              stratum_weights=stratum_weights)
    except WorldError as exc:
        result = HouseEpisodes(house.house_id, house.split, episodes_wanted(house.split,
                                                                            params.episodes))
        result.rejections.append(_rejection(house.house_id, house, "world_error", str(exc)))
        return result
