"""Episodes: a target, a goal pose it is visible from, a start, the exact shortest plan, and the
plan replayed in the simulator with one egocentric frame per step.

Per house (one `World`, built once; randomness from `item_rng(seed, "episodes", house_id)`):
- targets are drawn as the DivScene release draws them, uniformly among the eligible objects
  (the box's vertical extent overlaps [target_min_height_m, target_max_height_m]; walls are not
  objects; with a library, drawn with a model: `targets_with_model_only`), types already used
  in the house tried last, and a target the Done view rejects is drawn again among the objects
  of its kind and size (`TargetDraw`), so the episodes keep the pool's shares; each episode
  records the target's
  class, the objects a viewer cannot tell apart from it (its name or library model, connected:
  `alike_classes`, `schemas/episode.py` `TARGET_RULE`), any of which counts as found;
- the goal is, of the `goal_candidates` reachable cells nearest the target's footprint (within
  the visibility distance), the pose (facing the target's bearing quantised to 90 degrees, or
  the other heading within 90 degrees of it: `candidate_headings`)
  whose frame shows the target wholly inside it, then the largest share of its whole
  silhouette, then the most pixels; it must show at least `min_target_pixels` and
  `min_target_share` of its silhouette, a silhouette at least `min_target_side_px` high and
  wide, a target smaller than `whole_in_frame_under_m` (and a wall object, with
  `whole_in_frame_on_walls`) wholly inside the frame, from a cell
  that sees at least `min_face_share` of the target's widest side (`face_share`), else the
  target is rejected;
- the start is a reachable cell of the target's room `min_steps`..`max_steps` grid steps from
  the goal and, with `start_beyond_class_range`, farther than the visibility distance from
  every object of the target's class (`cells_beyond_range`); the plan is
  `plan_explained_path` (as the DivScene release: every step toward the goal, the agent facing
  its first step, a turn only where the cell ahead is unreachable or the difference on the
  current axis is zero, at most one turn at the goal, and as short as the exact shortest plan
  from that pose), at most `max_actions` actions with Done; the episode is replayed by the
  simulator's `Agent` (every MoveAhead must succeed, the target visible and in range at Done);
  a failure is a `Rejection` and the start is drawn again, up to `max_retries` times. So is a
  start from which the target is already visible and within range (an agent saying Done at
  once would succeed).
"""
