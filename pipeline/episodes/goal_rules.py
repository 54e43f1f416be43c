"""The Done view's rules for one target (`goal_rules`) and the reason a target no candidate
pose shows well enough is rejected with (`no_goal_detail`)."""

from __future__ import annotations

from pipeline.config import EpisodesParams
from pipeline.episodes.goal import GoalSearch, GoalView, goal_poses
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.sight import face_share
from schemas.house import HouseObject


def goal_rules(target: HouseObject, params: EpisodesParams) -> GoalSearch:
    """The Done view's rules for this target: a target whose box's largest side is under
    `whole_in_frame_under_m`, and with `whole_in_frame_on_walls` a wall object, must be
    wholly inside the frame (as every target must with `whole_target_in_frame`)."""
    largest = max(target.size.x, target.size.y, target.size.z)
    whole = (params.whole_target_in_frame or largest < params.whole_in_frame_under_m
             or (params.whole_in_frame_on_walls and target.support == "wall"))
    return GoalSearch(params.min_target_pixels, params.min_target_share, whole,
                      params.min_target_side_px, params.min_face_share,
                      params.min_target_contrast)


def no_goal_detail(house_sim: HouseSim, target: HouseObject, params: EpisodesParams,
                   seen: GoalView | None, rules: GoalSearch | None = None) -> tuple[str, str]:
    """The reason and detail of a target no candidate pose shows well enough: every pose
    sees it edge-on (`target_edge_on`), too few pixels (`no_visible_goal`), never enough of
    its silhouette (`target_partly_visible`), only cut by the frame's edge where it must be
    whole (`target_cut_by_frame`), only smaller than `min_target_side_px`
    (`target_too_small`) or only against a ground its outline does not stand out from
    (`target_low_contrast`)."""
    rules = rules if rules is not None else goal_rules(target, params)
    distance = house_sim.sim.visibility_distance_m
    poses = goal_poses(house_sim.grid, target, distance, params.goal_candidates)
    n_cells = len({cell for cell, _ in poses})
    where = (f"{target.name!r}: none of the {n_cells} nearest reachable cells within "
             f"{distance} m")
    faces = [face_share(target, house_sim.grid.position_of(*cell)) for cell, _ in poses]
    if poses and max(faces) < rules.min_face:
        return "target_edge_on", (f"{where} sees {rules.min_face:.0%} of its widest side "
                                  f"(the most: {max(faces):.0%}; a flat thing edge-on)")
    if seen is not None and seen.contrast < rules.min_contrast:
        return "target_low_contrast", (
            f"{where} shows it with {rules.min_contrast:.0%} of its outline standing out from "
            f"what lies round it (the best: {seen.contrast:.0%}, on {seen.pixels} pixels and "
            f"{seen.share:.0%} of its silhouette)")
    if seen is None or seen.pixels < params.min_target_pixels:
        most = 0 if seen is None else seen.pixels
        return "no_visible_goal", (f"{where} shows {params.min_target_pixels} of its pixels "
                                   f"(the most any showed: {most})")
    if (seen.share >= params.min_target_share and seen.side < rules.min_side
            and (seen.inside or not rules.whole_in_frame)):
        return "target_too_small", (
            f"{where} shows it at least {rules.min_side} pixels high and wide (the best: "
            f"{seen.side} on its shorter side, {seen.pixels} pixels)")
    if seen.share >= params.min_target_share and not seen.inside:
        return "target_cut_by_frame", (
            f"{where} shows it wholly inside the frame on {params.min_target_pixels} pixels "
            f"and {params.min_target_share:.0%} of its silhouette (the best: "
            f"{seen.share:.0%} on {seen.pixels}, cut by the frame's edge)")
    return "target_partly_visible", (
        f"{where} shows {params.min_target_share:.0%} of its silhouette on "
        f"{params.min_target_pixels} pixels (the best: {seen.share:.0%} on {seen.pixels})")
