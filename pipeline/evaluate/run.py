"""One agent's attempt at one episode under the simulator's rules: the state both
`divscene eval` (pipeline/evaluate/harness.py, every episode of a house in lockstep) and the
step API (pipeline/env.py `NavEnv`, one episode at a time) step, so they are one loop.

The rules: MoveAhead, RotateLeft, RotateRight and Done as pipeline/sim/agent.py moves the agent
on the reachable grid (a blocked MoveAhead fails and leaves it in place); an answer with no
action (None) is a no-op that still counts as a step; the attempt ends on Done, after
`eval.max_steps` steps, or after `eval.unparsable_limit` no-ops in a row. Success: an object of
the target's class (`Episode.target_object_ids`, the objects a viewer cannot tell apart from the
target: schemas/episode.py `TARGET_RULE`) is visible in the final frame and within the
visibility distance (`Camera.is_visible`), and, with `eval.require_done`, the agent said Done.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from pipeline.config import Params
from pipeline.evaluate.agents import Observation
from pipeline.evaluate.metrics import sel, spl
from pipeline.instruct.build import SampleBuilder
from pipeline.planning import DONE, MOVE
from pipeline.sim.agent import Agent as SimAgent
from pipeline.sim.camera import Camera
from schemas.base import Image
from schemas.episode import Episode, Pose, Step
from schemas.eval import EvalEpisode

UNPARSABLE = "Unparsable"
ANSWER_CHARS = 300


class NavEpisode:
    """One attempt at one episode: the agent's pose, its actions and how the attempt ends.
    `encode` turns a frame's RGB into the image bytes an instruction carries."""

    def __init__(self, episode: Episode, sim_agent: SimAgent, params: Params,
                 encode: Callable[[np.ndarray], bytes]) -> None:
        self.episode = episode
        self.sim = sim_agent
        self.params = params
        self.encode = encode
        self.history: list[Step] = []  # the states the agent acted from, with its actions
        self.actions: list[str] = []
        self.trajectory: list[Pose] = [sim_agent.pose]
        self.start_visible = any(sim_agent.is_visible(i) for i in self.target_ids)
        self.unparsable_answers: list[str] = []
        self.unparsable_in_a_row = 0
        self.last_action: str | None = None
        self.last_success = True
        self.n_failed_moves = 0
        self.n_moves = 0
        self.end_reason: str | None = None
        self.rgb: np.ndarray | None = None  # the last frame observe rendered
        self._current: Step | None = None

    @property
    def target_ids(self) -> list[str]:
        """The target's class: any of these visible at the end is success."""
        return self.episode.target_object_ids or [self.episode.target_object_id]

    def class_visible(self, camera: Camera) -> bool:
        """Whether an object of the target's class is visible from the agent's pose."""
        return any(camera.is_visible(i, self.sim.pose) for i in self.target_ids)

    @property
    def finished(self) -> bool:
        return self.end_reason is not None

    def observe(self, builder: SampleBuilder | None) -> Observation:
        """The pose and last outcome; with a builder also the frame and the instruction the
        `instruct` stage would write for this state."""
        pose = self.sim.pose
        obs = Observation(step=len(self.actions), pose=pose, last_action=self.last_action,
                          last_success=self.last_success)
        if builder is None:
            return obs
        self.rgb = self.sim.observe(with_segmentation=True).rgb
        self._current = Step(
            episode_id=self.episode.episode_id, house_id=self.episode.house_id,
            split=self.episode.split, step=len(self.history), x=pose.x, z=pose.z,
            rotation=pose.rotation,
            action="",  # not decided yet; SampleBuilder.user_turn prints no current action
            action_success=True, target_visible=self.sim.is_visible(
                self.episode.target_object_id),
            image=Image(bytes=self.encode(self.rgb)),
        )
        steps = [*self.history, self._current]
        parts, images = builder.user_turn(self.episode, steps, len(steps) - 1)
        return Observation(step=obs.step, pose=pose, last_action=self.last_action,
                           last_success=self.last_success, parts=parts, images=images)

    def history_frame(self) -> bytes | None:
        """The encoded frame of the state `observe` last showed (None before it)."""
        return None if self._current is None else self._current.image.bytes

    def apply(self, action: str | None, answer: str | None = None) -> bool:
        """Take `action` (None: the answer named none, a no-op); whether it succeeded."""
        if self.finished:
            raise RuntimeError(f"episode {self.episode.episode_id}: the attempt is over "
                               f"({self.end_reason})")
        if action is None:
            self._no_op(answer)
        else:
            self._take(action)
        self.trajectory.append(self.sim.pose)
        if self.end_reason is None and len(self.actions) >= self.params.eval.max_steps:
            self.end_reason = "max_steps"
        return self.last_success

    def _no_op(self, answer: str | None) -> None:
        self.actions.append(UNPARSABLE)
        self.unparsable_answers.append((answer or "")[:ANSWER_CHARS])
        self.unparsable_in_a_row += 1
        self.last_action, self.last_success = None, False
        if self.unparsable_in_a_row >= self.params.eval.unparsable_limit:
            self.end_reason = "unparsable"

    def _take(self, action: str) -> None:
        result = self.sim.step(action)
        self.actions.append(action)
        self.unparsable_in_a_row = 0
        self.last_action, self.last_success = action, result.success
        if action == MOVE:
            self.n_moves += int(result.success)
            self.n_failed_moves += int(not result.success)
        if self._current is not None:
            self.history.append(self._current.model_copy(
                update={"action": action, "action_success": result.success}))
            self._forget_old_frames()
            self._current = None
        if action == DONE:
            self.end_reason = "done"

    def _forget_old_frames(self) -> None:
        """Only the last `history_images` states are shown with frames: drop older bytes."""
        old = len(self.history) - self.params.instruct.history_images - 1
        if old >= 0 and self.history[old].image.bytes is not None:
            self.history[old] = self.history[old].model_copy(update={"image": Image()})

    def success(self, camera: Camera) -> bool:
        """Whether the attempt succeeds if it ends now (the eval's rule)."""
        return self._succeeds(self.class_visible(camera))

    def _succeeds(self, visible: bool) -> bool:
        return visible and (self.end_reason == "done" or not self.params.eval.require_done)

    def result(self, agent: str, camera: Camera, category: str) -> EvalEpisode:
        ep = self.episode
        pose = self.sim.pose
        visible = self.class_visible(camera)
        success = self._succeeds(visible)
        agent_actions = sum(a != DONE for a in self.actions)
        gt_actions = sum(a != DONE for a in ep.actions)
        agent_path_m = self.n_moves * self.params.sim.step_m
        return EvalEpisode(
            agent=agent, episode_id=ep.episode_id, house_id=ep.house_id, split=ep.split,
            scene_type=ep.scene_type, category=category, target_object_id=ep.target_object_id,
            target_type=ep.target_type, success=success,
            spl=spl(success, ep.shortest_path_length_m, agent_path_m),
            sel=sel(success, gt_actions, agent_actions),
            agent_actions=agent_actions, gt_actions=gt_actions, agent_path_m=agent_path_m,
            shortest_path_length_m=ep.shortest_path_length_m,
            n_failed_moves=self.n_failed_moves, n_unparsable=len(self.unparsable_answers),
            final_pose=pose,
            final_distance_m=round(camera.distance(ep.target_object_id, pose.x, pose.z), 6),
            target_visible=visible, start_visible=self.start_visible,
            end_reason=self.end_reason or "max_steps", actions=self.actions,
            trajectory=self.trajectory, unparsable_answers=self.unparsable_answers,
        )
