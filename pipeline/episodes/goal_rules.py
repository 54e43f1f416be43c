"""The Done view's rules for one target (`goal_rules`) and the reason a target no candidate
pose shows well enough is rejected with (`no_goal_detail`)."""

from __future__ import annotations

from pipeline.config import EpisodesParams, SimParams
from pipeline.episodes.goal_cells import goal_poses
from pipeline.episodes.house_sim import HouseSim
from pipeline.episodes.sight import face_share, top_distance, view_side
from pipeline.episodes.targets import readable_sides, unrecognisable_models
from pipeline.episodes.view_rules import GoalSearch, GoalView
from schemas.house import HouseObject


def goal_rules(target: HouseObject, params: EpisodesParams, sim: SimParams | None = None
               ) -> GoalSearch:
    """The Done view's rules for this target: a target whose box's largest side is under
    `whole_in_frame_under_m`, and with `whole_in_frame_on_walls` a wall object, must be
    wholly inside the frame (as every target must with `whole_target_in_frame`); another whose
    box's top is above `top_in_frame_above_m` must show its top (with `sim`, sought only from
    cells far enough for the frame to: `top_distance`); one whose model reads as its name
    from some sides only (the list's `sides`) is seen from those."""
    largest = max(target.size.x, target.size.y, target.size.z)
    whole = (params.whole_target_in_frame or largest < params.whole_in_frame_under_m
             or (params.whole_in_frame_on_walls and target.support == "wall"))
    top_m = target.position.y + target.size.y / 2.0
    top = top_m > params.top_in_frame_above_m and not whole  # whole: its top shown anyway
    near = 0.0 if sim is None or not top else top_distance(top_m, sim.eye_height_m, sim.fov_deg,
                                                           sim.horizon_deg)
    sides = readable_sides(target, unrecognisable_models()) if (
        params.exclude_unrecognisable_models) else None
    return GoalSearch(params.min_target_pixels, params.min_target_share, whole,
                      params.min_target_side_px, params.min_face_share,
                      params.min_target_contrast, top, sides, near,
                      params.dark_target_lightness, params.dark_target_min_pixels,
                      params.edge_clearance_px, params.edge_clearance_required)


def no_goal_detail(house_sim: HouseSim, target: HouseObject, params: EpisodesParams,
                   seen: GoalView | None, rules: GoalSearch | None = None) -> tuple[str, str]:
    """The reason and detail of a target no candidate pose shows well enough: every pose
    sees it edge-on (`target_edge_on`), too few pixels (`no_visible_goal`), never enough of
    its silhouette (`target_partly_visible`), only cut by the frame's edge where it must be
    whole (`target_cut_by_frame`), only with its top cut where it must show it
    (`target_top_cut`), only from sides its model does not read from
    (`target_side_unreadable`), only dark and small (`target_dark_and_small`), only
    smaller than `min_target_side_px` (`target_too_small`) or only against a ground its
    outline does not stand out from (`target_low_contrast`)."""
    rules = rules if rules is not None else goal_rules(target, params)
    distance = house_sim.sim.visibility_distance_m
    poses = goal_poses(house_sim.grid, target, distance, params.goal_candidates,
                       rules.min_distance)
    if not poses and goal_poses(house_sim.grid, target, distance, params.goal_candidates):
        return "target_top_cut", (
            f"{target.name!r}: its top at {target.position.y + target.size.y / 2:.2f} m shows "
            f"only from {rules.min_distance:.2f} m away or more, and no reachable cell that "
            f"far is within {distance} m")
    n_cells = len({cell for cell, _ in poses})
    where = (f"{target.name!r}: none of the {n_cells} nearest reachable cells within "
             f"{distance} m")
    faces = [face_share(target, house_sim.grid.position_of(*cell)) for cell, _ in poses]
    if poses and max(faces) < rules.min_face:
        return "target_edge_on", (f"{where} sees {rules.min_face:.0%} of its widest side "
                                  f"(the most: {max(faces):.0%}; a flat thing edge-on)")
    seen_from = {view_side(target, house_sim.grid.position_of(*cell))
                 for (cell, _), face in zip(poses, faces, strict=True) if face >= rules.min_face}
    if poses and rules.sides is not None and not seen_from & set(rules.sides):
        return "target_side_unreadable", (
            f"{where} sees its {' or '.join(rules.sides)}, the sides its model "
            f"{target.asset_id} reads as its name from (seen: {', '.join(sorted(seen_from))})")
    if seen is not None and seen.contrast < rules.min_contrast:
        return "target_low_contrast", (
            f"{where} shows it with {rules.min_contrast:.0%} of its outline standing out from "
            f"what lies round it (the best: {seen.contrast:.0%}, on {seen.pixels} pixels and "
            f"{seen.share:.0%} of its silhouette)")
    if (seen is not None and seen.lightness < rules.dark_lightness
            and seen.pixels < rules.dark_min_pixels):
        return "target_dark_and_small", (
            f"{where} shows it on {rules.dark_min_pixels} pixels where it is darker than "
            f"lightness {rules.dark_lightness:g} (the best: {seen.pixels} pixels of lightness "
            f"{seen.lightness:g}, {seen.share:.0%} of its silhouette)")
    if seen is None or seen.pixels < params.min_target_pixels:
        most = 0 if seen is None else seen.pixels
        return "no_visible_goal", (f"{where} shows {params.min_target_pixels} of its pixels "
                                   f"(the most any showed: {most})")
    if (seen.share >= params.min_target_share and seen.side < rules.min_side
            and (seen.inside or not rules.whole_in_frame)):
        return "target_too_small", (
            f"{where} shows it at least {rules.min_side} pixels high and wide (the best: "
            f"{seen.side} on its shorter side, {seen.pixels} pixels)")
    if seen.share >= params.min_target_share and rules.top_in_frame and seen.top_cut:
        return "target_top_cut", (
            f"{where} shows its top (at {target.position.y + target.size.y / 2:.2f} m, above "
            f"{params.top_in_frame_above_m} m) inside the frame on {params.min_target_pixels} "
            f"pixels and {params.min_target_share:.0%} of its silhouette (the best: "
            f"{seen.share:.0%} on {seen.pixels}, its top cut by the frame's top edge)")
    if (seen.share >= params.min_target_share and seen.inside and not seen.clear
            and rules.whole_in_frame and rules.clear_required):
        return "target_cut_by_frame", (
            f"{where} shows it wholly inside the frame and {rules.clearance} pixels clear of "
            f"its edges on {params.min_target_pixels} pixels and "
            f"{params.min_target_share:.0%} of its silhouette (the best: {seen.share:.0%} on "
            f"{seen.pixels}, wholly inside but within {rules.clearance} pixels of an edge)")
    if seen.share >= params.min_target_share and not seen.inside:
        return "target_cut_by_frame", (
            f"{where} shows it wholly inside the frame on {params.min_target_pixels} pixels "
            f"and {params.min_target_share:.0%} of its silhouette (the best: "
            f"{seen.share:.0%} on {seen.pixels}, cut by the frame's edge)")
    return "target_partly_visible", (
        f"{where} shows {params.min_target_share:.0%} of its silhouette on "
        f"{params.min_target_pixels} pixels (the best: {seen.share:.0%} on {seen.pixels})")
