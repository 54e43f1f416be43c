"""Episodes and their steps: the output of the `episodes` stage."""

from __future__ import annotations

from typing import Literal

from schemas.base import Image, Part, Record
from schemas.house import Vec3
from schemas.vocab import Split, StepAction


class Pose(Part):
    x: float
    z: float
    rotation: int  # 0 north (+z), 90 east (+x), 180 south, 270 west


class Cell(Part):
    i: int
    j: int


# Which rule makes the instruction name what a viewer can tell apart (`Episode.target_rule`):
# the target's class is every object of its house a viewer cannot tell apart from it, those
# sharing its display name or its library model, connected (the union of both relations, so
# "water bottle" and "plastic bottle" drawn by one model are one class); success (`divscene
# eval`, NavEnv) is any object of the class visible at the end. `Episode.target_object_ids`
# holds the class's ids, sorted (the target among them; `target_object_id` is the one the
# Done frame was chosen for).
TARGET_RULE = "alike"


class Episode(Record):
    SCHEMA_NAME = "episode"
    SCHEMA_VERSION = 3

    episode_id: str  # "<house_id>-ep<k>"
    house_id: str
    scene_type: str
    category: str
    split: Split
    target_object_id: str
    target_type: str  # the open-vocabulary name the agent is asked to find
    target_base_type: str  # the catalogue's base type
    target_position: Vec3
    target_rule: Literal["alike"] = TARGET_RULE  # see TARGET_RULE
    target_object_ids: list[str]  # the target's class, sorted ids (see TARGET_RULE)
    start: Pose
    goal: Pose
    actions: list[str]
    path: list[Cell]
    shortest_path_length_m: float
    n_actions: int


class Step(Record):
    SCHEMA_NAME = "step"
    SCHEMA_VERSION = 2

    episode_id: str
    house_id: str
    split: Split
    step: int
    x: float  # the agent's pose when it observed the frame and took the action
    z: float
    rotation: int
    action: StepAction
    action_success: bool
    target_visible: bool
    image: Image
    # the target's pixels in the frame's segmentation when it is within the visibility
    # distance (the only frames whose mask is rendered; at Done always), else None
    target_pixels: int | None = None
