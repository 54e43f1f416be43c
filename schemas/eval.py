"""Evaluation results: one row per (agent, episode), the output of `divscene eval`."""

from __future__ import annotations

from typing import Literal

from schemas.base import Record
from schemas.episode import Pose
from schemas.vocab import Split

EndReason = Literal["done", "max_steps", "unparsable"]


class EvalEpisode(Record):
    SCHEMA_NAME = "eval_episode"
    SCHEMA_VERSION = 1

    agent: str
    episode_id: str
    house_id: str
    split: Split
    scene_type: str
    category: str
    target_object_id: str
    target_type: str
    success: bool  # an object of the target's class visible at the end, within the distance
    spl: float  # success * shortest / max(shortest, agent path), both in metres
    sel: float  # success * gt actions / max(gt actions, agent actions)
    agent_actions: int  # decisions taken, Done excluded (failed moves and no-ops included)
    gt_actions: int  # the episode's actions, Done excluded
    agent_path_m: float  # successful MoveAheads * step length
    shortest_path_length_m: float
    n_failed_moves: int  # MoveAheads that were blocked
    n_unparsable: int  # answers with no action in them (each one a no-op step)
    final_pose: Pose
    final_distance_m: float  # floor distance from the final position to the target's footprint
    target_visible: bool  # an object of the target's class (Episode.target_object_ids)
    start_visible: bool  # one was already visible from the start pose (a trivial start)
    end_reason: EndReason
    actions: list[str]  # every decision in order; "Unparsable" for a no-op
    trajectory: list[Pose]  # the start pose, then the pose after each decision
    unparsable_answers: list[str]  # the raw answers that gave no action (truncated)
