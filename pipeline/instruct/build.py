"""One sample per step of an episode: the four-part instruction and the CoT response.

The history window: the user turn lists the `history_steps` steps before the current one (their
position, rotation and action), then the current state, which closes the history and whose action
is the one to predict. Frames go with the last `history_images` states of that list, the current
one included, each where its "Current View" placeholder stands.

Every response is built only from facts that hold in the grid and the poses, as the DivScene
release's `add_cot` does: MoveAhead needs a positive difference in the facing direction; a turn
is a view adjustment only on the goal cell as the last action before Done, a zero-difference
turn only when the difference on the current axis is zero, an obstacle turn only when the cell
ahead is not reachable (and the goal lies ahead); the direction turned to must have the goal
ahead. Any other step raises `UnexplainableStep` (the release's "Wrong rotation") instead of
writing a false sentence; the episodes stage only writes plans that pass.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass

from pipeline.grid import ReachableGrid
from pipeline.instruct.templates import Templates, load_templates
from schemas.base import Image
from schemas.episode import Episode, Step
from schemas.sample import ContentPart, Message, Sample
from schemas.vocab import DONE, HEADING_STEP, MOVE_AHEAD, ROTATE_RIGHT, ROTATIONS

EPS = 1e-6


class InstructError(ValueError):
    """An episode's steps do not fit together (gaps, wrong order, bad actions)."""


class UnexplainableStep(InstructError):
    """A step no response template states truly (the release's "Wrong rotation")."""


def fmt_num(value: float) -> str:
    text = f"{value:.2f}"
    return "0.00" if text == "-0.00" else text


def fmt_pos(x: float, z: float) -> str:
    return f"({fmt_num(x)}, {fmt_num(z)})"


@dataclass(frozen=True)
class AxisDiff:
    """The signed distance still to go along a heading, and the two coordinates behind it."""

    value: float
    minuend: float
    subtrahend: float


def axis_diff(heading: int, agent: tuple[float, float], goal: tuple[float, float]) -> AxisDiff:
    ux, uz = HEADING_STEP[heading]
    if ux:
        a, g = agent[0], goal[0]
    else:
        a, g = agent[1], goal[1]
    forward = ux + uz > 0  # north or east: the coordinate grows as the agent moves
    minuend, subtrahend = (g, a) if forward else (a, g)
    return AxisDiff(round(minuend - subtrahend, 6), minuend, subtrahend)


def heading_after_turns(steps: Sequence[Step], index: int) -> int:
    """The heading the agent has when the run of rotations starting at `index` is over."""
    heading = steps[index].rotation
    k = index
    while k < len(steps) and steps[k].action in ROTATIONS:
        heading = (heading + (90 if steps[k].action == ROTATE_RIGHT else -90)) % 360
        k += 1
    return heading


def blocked_ahead(grid: ReachableGrid, x: float, z: float, heading: int) -> bool:
    """Whether the cell one step ahead of (x, z) is not in the reachable set."""
    i, j = grid.cell_of(x, z)
    di, dj = HEADING_STEP[heading]
    return not grid.is_reachable(i + int(di), j + int(dj))


def classify(episode: Episode, steps: Sequence[Step], index: int,
             grid: ReachableGrid) -> str:
    """Which response template the step at `index` gets; raises `UnexplainableStep` when none
    states it truly."""
    step = steps[index]
    goal = (episode.goal.x, episode.goal.z)
    here = (step.x, step.z)
    diff = axis_diff(step.rotation, here, goal).value
    where = (f"episode {episode.episode_id} step {step.step} ({step.action} at "
             f"{fmt_pos(*here)} facing {step.rotation})")
    at_goal = abs(step.x - goal[0]) < EPS and abs(step.z - goal[1]) < EPS
    if step.action == MOVE_AHEAD:
        if diff <= EPS:
            raise UnexplainableStep(f"{where}: the difference ahead is {fmt_num(diff)}m")
        return "move"
    if step.action == DONE:
        if not (at_goal and step.rotation == episode.goal.rotation and step.target_visible):
            raise UnexplainableStep(f"{where}: not on the goal pose seeing the target")
        return "done"
    if step.action not in ROTATIONS:
        raise InstructError(f"step {step.step}: unknown action {step.action!r}")
    if at_goal:
        if index == len(steps) - 2 and steps[-1].action == DONE:
            return "rotate_view"
        raise UnexplainableStep(f"{where}: Wrong rotation: a turn on the goal cell that is not "
                                "the last before Done")
    other = axis_diff(heading_after_turns(steps, index), here, goal).value
    if other <= EPS:
        raise UnexplainableStep(f"{where}: Wrong rotation: the difference in the direction "
                                f"turned to is {fmt_num(other)}m")
    if abs(diff) < EPS:
        return "rotate_zero_diff"
    if diff > EPS and blocked_ahead(grid, step.x, step.z, step.rotation):
        return "rotate_obstacle"
    raise UnexplainableStep(f"{where}: Wrong rotation: the difference ahead is "
                            f"{fmt_num(diff)}m and the cell ahead is reachable")


class SampleBuilder:
    def __init__(self, variant: str, history_steps: int, history_images: int,
                 step_m: float, templates: Templates | None = None) -> None:
        self.variant = variant
        self.history_steps = history_steps
        self.history_images = history_images
        self.step_m = step_m
        self.t = templates or load_templates()

    def diff_text(self, diff: AxisDiff) -> str:
        value = fmt_num(diff.value)
        if self.variant == "diff_equation":
            return self.t.diff_equation.format(
                minuend=fmt_num(diff.minuend), subtrahend=fmt_num(diff.subtrahend),
                position_diff=value,
            )
        return value

    def response(self, episode: Episode, steps: Sequence[Step], index: int,
                 grid: ReachableGrid) -> tuple[str, str]:
        """(scenario, assistant text) for the step at `index`."""
        step = steps[index]
        goal = (episode.goal.x, episode.goal.z)
        here = (step.x, step.z)
        diff = axis_diff(step.rotation, here, goal)
        scenario = classify(episode, steps, index, grid)
        if self.variant == "no_cot":
            return scenario, self.t.responses.no_cot.format(action=step.action)
        cardinal = self.t.cardinal_directions[step.rotation]
        if scenario == "move":
            text = self.t.responses.move.format(
                agent_rotation=step.rotation, cardinal_direction=cardinal,
                position_diff=self.diff_text(diff),
            )
        elif scenario == "done":
            text = self.t.responses.done.format(obj_type=episode.target_type)
        elif scenario == "rotate_view":
            text = self.t.responses.rotate_view.format(
                grid_obj_pos=fmt_pos(*goal), agent_rotation=step.rotation,
                cardinal_direction=cardinal, action=step.action,
            )
        else:
            other = heading_after_turns(steps, index)
            template = getattr(self.t.responses, scenario)
            text = template.format(
                agent_rotation=step.rotation, cardinal_direction=cardinal,
                position_diff=self.diff_text(diff),
                other_position_diff=self.diff_text(axis_diff(other, here, goal)),
                other_agent_rotation=other, action=step.action,
            )
        return scenario, text

    def user_turn(self, episode: Episode, steps: Sequence[Step], index: int
                  ) -> tuple[list[ContentPart], list[Image]]:
        step = steps[index]
        t = self.t
        info = t.episode_information.format(
            obj_type=episode.target_type,
            obj_pos=fmt_pos(episode.target_position.x, episode.target_position.z),
            grid_obj_pos=fmt_pos(episode.goal.x, episode.goal.z),
            grid_obj_rotation=episode.goal.rotation,
            agent_pos=fmt_pos(step.x, step.z), agent_rotation=step.rotation,
        )
        if self.variant == "gold_diff":
            diff = axis_diff(step.rotation, (step.x, step.z), (episode.goal.x, episode.goal.z))
            info += "\n" + t.gold_diff_sentence.format(position_diff=self.diff_text(diff))
        intro = t.introduction.format(step_m=self.step_m, rotation_deg=90)
        prediction = t.prediction_steps_no_cot if self.variant == "no_cot" else t.prediction_steps
        window = list(steps[max(0, index - self.history_steps): index + 1])
        n_images = min(self.history_images, len(window))
        with_image = {s.step for s in window[len(window) - n_images:]}
        lines = [t.history_header]
        for s in window:
            current = s.step == step.step
            if s.step in with_image:
                template = t.current_line_with_image if current else t.history_line_with_image
            else:
                template = t.current_line if current else t.history_line
            lines.append(template.format(pos=fmt_pos(s.x, s.z), rotation=s.rotation,
                                         action=s.action, image=t.image_placeholder))
        text = t.part_separator.join([intro, info, "\n".join(lines), prediction])
        images = [s.image for s in window if s.step in with_image]
        return _split_on_placeholder(text, t.image_placeholder, len(images)), images

    def samples(self, episode: Episode, steps: Sequence[Step], scene_type: str,
                grid: ReachableGrid) -> list[Sample]:
        """One sample per step; `grid` is the house's reachable grid (the obstacle facts).

        The samples' images are references to the steps' frames (their paths, no bytes);
        `input_hash` is taken over the frames' bytes."""
        check_steps(episode, steps)
        digests = {s.image.path: frame_digest(s.image) for s in steps}  # each frame hashed once
        out = []
        for index, step in enumerate(steps):
            parts, images = self.user_turn(episode, steps, index)
            scenario, answer = self.response(episode, steps, index, grid)
            out.append(Sample(
                sample_id=f"{episode.episode_id}-s{step.step:03d}",
                episode_id=episode.episode_id, house_id=episode.house_id,
                scene_type=scene_type, split=episode.split, step=step.step,
                action=step.action, scenario=scenario, variant=self.variant,
                messages=[
                    Message(role="user", content=parts),
                    Message(role="assistant", content=[ContentPart(type="text", text=answer)]),
                ],
                images=[image.reference() for image in images],
                input_hash=input_hash(parts, [digests[image.path] for image in images]),
            ))
        return out


def _split_on_placeholder(text: str, placeholder: str, n_images: int) -> list[ContentPart]:
    pieces = text.split(placeholder)
    if len(pieces) - 1 != n_images:
        raise InstructError(f"template gives {len(pieces) - 1} image placeholders, "
                            f"expected {n_images}")
    parts: list[ContentPart] = []
    for k, piece in enumerate(pieces):
        if piece:
            parts.append(ContentPart(type="text", text=piece))
        if k < n_images:
            parts.append(ContentPart(type="image"))
    return parts


def frame_digest(image: Image) -> bytes:
    """The sha256 of a frame's bytes, as `input_hash` takes it."""
    return hashlib.sha256(image.bytes or b"").digest()


def input_hash(parts: Sequence[ContentPart], frame_digests: Sequence[bytes]) -> str:
    """A hash of everything the model sees: the text in order, then the frames' bytes (each by
    its `frame_digest`, in the order shown)."""
    digest = hashlib.sha256()
    for part in parts:
        digest.update(b"T" if part.type == "text" else b"I")
        digest.update((part.text or "").encode())
    for frame in frame_digests:
        digest.update(frame)
    return digest.hexdigest()


def check_steps(episode: Episode, steps: Sequence[Step]) -> None:
    numbers = [s.step for s in steps]
    if numbers != list(range(len(steps))):
        raise InstructError(f"episode {episode.episode_id}: steps must be 0..n-1 in order, "
                            f"got {numbers[:10]}")
    if [s.action for s in steps] != list(episode.actions):
        raise InstructError(f"episode {episode.episode_id}: step actions differ from the "
                            "episode's action list")
    unnamed = next((s.step for s in steps if not s.image.path), None)
    if unnamed is not None:
        raise InstructError(f"episode {episode.episode_id}: step {unnamed}'s frame has no path "
                            "(a sample refers to its frames by path)")
    first: dict[str | None, int] = {}
    for s in steps:
        if first.setdefault(s.image.path, s.step) != s.step:
            raise InstructError(f"episode {episode.episode_id}: steps {first[s.image.path]} and "
                                f"{s.step} have the same frame path {s.image.path}")
