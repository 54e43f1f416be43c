"""Replay and frames: the plan replayed by the simulator's agent, one stored frame a step."""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from pipeline.config import EpisodesParams
from pipeline.episodes.base import (
    IMAGE_EXTENSIONS,
    Goal,
    ReplayFailure,
)
from pipeline.episodes.house_sim import HouseSim
from pipeline.planning import DONE, MOVE
from pipeline.png import encode_png
from pipeline.sim.agent import Agent
from pipeline.sim.shading import colour_stats
from schemas.base import Image
from schemas.episode import Pose, Step
from schemas.house import House, HouseObject


def encode_frame(rgb: np.ndarray, image_format: str, jpeg_quality: int) -> bytes:
    """An RGB frame as PNG (pipeline/png.py: libdeflate, no row filter) or JPEG (OpenCV) bytes;
    the same frame always gives the same bytes."""
    if image_format == "png":
        return encode_png(rgb)
    if image_format != "jpeg":
        raise ValueError(f"episodes.image_format: must be png or jpeg, got {image_format!r}")
    ok, data = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR),
                            [cv2.IMWRITE_JPEG_QUALITY, jpeg_quality])
    if not ok:
        raise RuntimeError(f"cv2.imencode failed for a {rgb.shape} frame as {image_format}")
    return data.tobytes()


def check_moves(house_sim: HouseSim, start: Pose, actions: Sequence[str], goal: Goal) -> None:
    """Replay the actions with the simulator's agent, no frames: every MoveAhead must succeed
    and the agent must end on the goal pose."""
    agent = Agent(house_sim.world, house_sim.grid, start, house_sim.camera)
    for n, action in enumerate(actions):
        result = agent.step(action)
        if action == MOVE and not result.success:
            raise ReplayFailure("replay_move_failed", f"MoveAhead at step {n} from "
                                f"({result.pose.x}, {result.pose.z}) was blocked")
    end = house_sim.grid.cell_of(agent.pose.x, agent.pose.z)
    if end != goal.cell or agent.pose.rotation != goal.heading:
        raise ReplayFailure("replay_wrong_goal", f"ended at {end} facing {agent.pose.rotation}, "
                            f"planned {goal.cell} facing {goal.heading}")


def record_steps(
    house_sim: HouseSim, house: House, episode_id: str, target: HouseObject, start: Pose,
    actions: Sequence[str], goal: Goal, params: EpisodesParams, alike: Sequence[str] = (),
) -> tuple[list[Step], list[tuple[int, float]]]:
    """Replay with frames: one Step per action, with the frame the agent saw before acting;
    and each stored frame's (distinct colours, pure-white share).

    At Done on the goal pose the frame is the one `find_goal` saw the target in from that very
    pose (same world, same camera), so it is not rendered twice."""
    agent = Agent(house_sim.world, house_sim.grid, start, house_sim.camera)
    extension = IMAGE_EXTENSIONS[params.image_format]
    steps, colours = [], []
    for n, action in enumerate(actions):
        pose = agent.pose
        at_goal = agent.cell == goal.cell and agent.rotation == goal.heading
        if action == DONE and at_goal:
            frame, visible, pixels = None, True, goal.target_pixels
        else:
            # the start's mask serves the check below (Camera.is_visible reads it)
            frame, visible, pixels = house_sim.observe(target.id, pose,
                                                       with_segmentation=n == 0 and bool(alike))
        if n == 0 and action != DONE:
            # An agent that said Done at once would succeed (on any object of the target's
            # class): not a navigation episode.
            seen = [target.id] if visible else [
                i for i in alike if i != target.id and house_sim.camera.is_visible(i, pose)]
            if seen:
                raise ReplayFailure("start_sees_target", f"{seen[0]} of target {target.id}'s "
                                    f"class is already visible and within range at the start "
                                    f"({pose.x}, {pose.z}) facing {pose.rotation}")
        if action == DONE and not visible:
            raise ReplayFailure("replay_not_visible", f"target {target.id} is not visible or not "
                                f"within range at Done from ({pose.x}, {pose.z}) facing "
                                f"{pose.rotation}")
        result = agent.step(action)
        if action == MOVE and not result.success:
            raise ReplayFailure("replay_move_failed", f"MoveAhead at step {n} was blocked")
        rgb = goal.rgb if frame is None else frame.rgb  # shaded once the step is kept
        image = Image(bytes=encode_frame(rgb, params.image_format, params.jpeg_quality),
                      path=f"{episode_id}/{n:03d}.{extension}")
        colours.append(stored_colour_stats(rgb, image.bytes, params.image_format))
        steps.append(Step(
            episode_id=episode_id, house_id=house.house_id, split=house.split, step=n,
            x=pose.x, z=pose.z, rotation=pose.rotation, action=action,
            action_success=result.success, target_visible=visible, image=image,
            target_pixels=pixels,
        ))
    return steps, colours


def stored_colour_stats(rgb: np.ndarray, image: bytes, image_format: str) -> tuple[int, float]:
    """(distinct colours, pure-white share) of a frame as stored: a PNG holds the rgb's very
    pixels (lossless), a JPEG is decoded (channel order matters to neither)."""
    if image_format == "png":
        return colour_stats(rgb)
    return colour_stats(cv2.imdecode(np.frombuffer(image, dtype=np.uint8), cv2.IMREAD_COLOR))
