"""The instruction and response templates against the paper's worked examples (appendix B)."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from pipeline.config import load_params
from pipeline.grid import ReachableGrid
from pipeline.instruct.build import InstructError, SampleBuilder, UnexplainableStep, axis_diff
from schemas.base import Image
from schemas.episode import Cell, Episode, Pose, Step
from schemas.house import Vec3

PAPER_MOVE = (
    "1) In the direction of my rotation, 90 degrees (east), the difference to the target object "
    "is 0.5m. I need to move further east.\n"
    "2) There is no obstacle in front of me in recent images.\n"
    "3) MoveAhead"
)
PAPER_DONE = (
    "1) My position and rotation are equal to the recommended one.\n"
    "2) I can see the target label marker in the image of the current state.\n"
    "3) Done"
)
PAPER_ROTATE_ZERO = (
    "1) In the direction of my rotation, 180 degrees (south), the difference to the recommended "
    "position is 0.00m. Thus, I need to move in another direction, where the difference is "
    "1.25m, and the rotation is 90 degrees.\n"
    "2) Obstacles don't affect rotation.\n"
    "3) RotateLeft"
)
PAPER_ROTATE_OBSTACLE = (
    "1) In the direction of my rotation, 180 degrees (south), the difference compared to the "
    "target object is 1.50m.\n"
    "2) There are obstacles in front of me, as shown in current images. I need to rotate in "
    "another direction. In the other direction, the difference is 1.25m, and the rotation is "
    "270 degrees.\n"
    "3) RotateRight"
)
PAPER_ROTATE_VIEW = (
    "1) My position is the same as the recommended one: (0.50, 1.25). However, my rotation is 90 "
    "degrees, facing east. I need to adjust the rotation to center the target within its field "
    "of view.\n"
    "2) Obstacles don't affect rotation.\n"
    "3) RotateRight"
)

STEP = {0: (0, 0.25), 90: (0.25, 0), 180: (0, -0.25), 270: (-0.25, 0)}


def open_grid(blocked: tuple[tuple[float, float], ...] = ()) -> ReachableGrid:
    """Open floor from (-2, -2) to (7.75, 7.75) m, but for the cells at the `blocked` points."""
    reachable = np.ones((40, 40), dtype=bool)
    grid = ReachableGrid(-2.0, -2.0, 0.25, reachable, np.full((40, 40), "room-a"))
    for x, z in blocked:
        reachable[grid.cell_of(x, z)] = False
    return grid


OPEN = open_grid()


def make_episode(start: tuple[float, float, int], actions: list[str], goal_rotation: int,
                 target: str = "label marker") -> tuple[Episode, list[Step]]:
    x, z, r = start
    steps = []
    for k, action in enumerate(actions):
        steps.append(Step(episode_id="house-000001-ep0", house_id="house-000001", split="train",
                          step=k, x=x, z=z, rotation=r, action=action, action_success=True,
                          target_visible=action == "Done",
                          image=Image(bytes=f"frame{k}".encode(), path=f"ep/{k:03d}.png")))
        if action == "MoveAhead":
            x, z = round(x + STEP[r][0], 2), round(z + STEP[r][1], 2)
        elif action == "RotateRight":
            r = (r + 90) % 360
        elif action == "RotateLeft":
            r = (r - 90) % 360
    assert r == goal_rotation
    episode = Episode(
        episode_id="house-000001-ep0", house_id="house-000001", scene_type="office",
        category="working place", split="train", target_object_id="obj-3",
        target_object_ids=["obj-3"], target_type=target, target_base_type=target,
        target_position=Vec3(x=x + 0.4, y=1.0, z=z + 0.3),
        start=Pose(x=start[0], z=start[1], rotation=start[2]),
        goal=Pose(x=x, z=z, rotation=r), actions=actions, path=[Cell(i=0, j=0)],
        shortest_path_length_m=0.25 * actions.count("MoveAhead"), n_actions=len(actions),
    )
    return episode, steps


def answer(sample) -> str:
    return sample.messages[1].content[0].text


def builder(variant: str = "cot") -> SampleBuilder:
    return SampleBuilder(variant=variant, history_steps=8, history_images=4,
                         step_m=load_params().sim.step_m)


def test_move_and_done_reproduce_the_paper() -> None:
    episode, steps = make_episode((0.0, 0.0, 90), ["MoveAhead", "MoveAhead", "Done"], 90)
    samples = builder().samples(episode, steps, "office", OPEN)
    # The paper prints this one example as "0.5m"; its template and every other example use two
    # decimals, which we follow.
    assert answer(samples[0]) == PAPER_MOVE.replace("0.5m", "0.50m")
    assert answer(samples[2]) == PAPER_DONE
    assert [s.scenario for s in samples] == ["move", "move", "done"]


def test_rotation_scenarios_reproduce_the_paper() -> None:
    episode, steps = make_episode((0.0, 1.0, 180), ["RotateLeft"] + ["MoveAhead"] * 5 + ["Done"],
                                  90)
    assert answer(builder().samples(episode, steps, "office", OPEN)[0]) == PAPER_ROTATE_ZERO

    episode, steps = make_episode(
        (1.25, 1.5, 180), ["RotateRight"] + ["MoveAhead"] * 5 + ["RotateLeft"] + ["MoveAhead"] * 6
        + ["Done"], 180)
    first = builder().samples(episode, steps, "office", open_grid(blocked=((1.25, 1.25),)))[0]
    assert first.scenario == "rotate_obstacle"
    assert answer(first) == PAPER_ROTATE_OBSTACLE

    episode, steps = make_episode((0.25, 1.25, 90), ["MoveAhead", "RotateRight", "Done"], 180)
    samples = builder().samples(episode, steps, "office", OPEN)
    assert samples[1].scenario == "rotate_view"
    assert answer(samples[1]) == PAPER_ROTATE_VIEW


def test_history_window_at_the_start_and_later() -> None:
    episode, steps = make_episode((0.0, 0.0, 0), ["MoveAhead"] * 11 + ["Done"], 0)
    samples = builder().samples(episode, steps, "office", OPEN)
    first_text = "".join(p.text or "" for p in samples[0].messages[0].content)
    assert "Action:" not in first_text.split("The history of recent states are:")[1]
    assert len(samples[0].images) == 1
    assert len(samples[2].images) == 3
    last = samples[11]
    text = "".join(p.text or "<IMG>" for p in last.messages[0].content)
    history = text.split("The history of recent states are:\n")[1].split("\n\n")[0]
    lines = history.split("\n")
    assert len(lines) == 9  # 8 previous steps and the current state
    assert lines[0].startswith("Position: (0.00, 0.75), Rotation: 0, Action: MoveAhead")
    assert lines[-1] == "Position: (0.00, 2.75), Rotation: 0, Current View: <IMG>"
    assert sum("Current View" in line for line in lines) == 4


def test_images_follow_placeholder_order() -> None:
    episode, steps = make_episode((0.0, 0.0, 0), ["MoveAhead"] * 6 + ["Done"], 0)
    sample = builder().samples(episode, steps, "office", OPEN)[6]
    assert [im.path for im in sample.images] == [f"ep/{k:03d}.png" for k in range(3, 7)]
    n_image_parts = sum(p.type == "image" for p in sample.messages[0].content)
    assert n_image_parts == len(sample.images)


def test_samples_refer_to_the_steps_frames_without_their_bytes() -> None:
    episode, steps = make_episode((0.0, 0.0, 0), ["MoveAhead"] * 6 + ["Done"], 0)
    samples = builder().samples(episode, steps, "office", OPEN)
    frames = {s.image.path: s.image.bytes for s in steps}
    assert all(im.bytes is None and im.path in frames for s in samples for im in s.images)
    # the user turn (what an agent is shown, pipeline/evaluate) keeps the bytes
    _, shown = builder().user_turn(episode, steps, 6)
    assert [im.bytes for im in shown] == [b"frame3", b"frame4", b"frame5", b"frame6"]


def test_input_hash_covers_the_frames_bytes_as_before() -> None:
    """The hash postprocess's conflict filter keys on: sha256 of the text parts in order, then
    of each frame's sha256, taken over the bytes the references name (values pinned from the
    code that still copied the frames into the samples)."""
    episode, steps = make_episode((0.0, 0.0, 0), ["MoveAhead"] * 6 + ["Done"], 0)
    samples = builder().samples(episode, steps, "office", OPEN)
    assert samples[0].input_hash == (
        "cb6baa7950273ff88babfd429d62e3ac85905b4a883c670af01b5a0f5721044b")
    assert samples[6].input_hash == (
        "fc112fd8c24b29d853e95c9de33f91387a5620cd74eaa90c3974b329843522af")
    frames = {s.image.path: s.image.bytes for s in steps}
    for sample in samples:
        digest = hashlib.sha256()
        for part in sample.messages[0].content:
            digest.update(b"T" if part.type == "text" else b"I")
            digest.update((part.text or "").encode())
        for image in sample.images:
            digest.update(hashlib.sha256(frames[image.path]).digest())
        assert sample.input_hash == digest.hexdigest()
    # other bytes at the same paths: another hash
    changed = [s.model_copy(update={"image": Image(bytes=s.image.bytes + b"!",
                                                   path=s.image.path)}) for s in steps]
    again = builder().samples(episode, changed, "office", OPEN)
    assert [s.input_hash for s in again] != [s.input_hash for s in samples]
    assert [s.images for s in again] == [s.images for s in samples]


def test_a_frame_without_a_path_cannot_be_referred_to() -> None:
    episode, steps = make_episode((0.0, 0.0, 90), ["MoveAhead", "Done"], 90)
    unnamed = steps[:1] + [steps[1].model_copy(update={"image": Image(bytes=b"frame1")})]
    with pytest.raises(InstructError, match="step 1's frame has no path"):
        builder().samples(episode, unnamed, "office", OPEN)
    same = steps[:1] + [steps[1].model_copy(update={"image": Image(bytes=b"frame1",
                                                                   path=steps[0].image.path)})]
    with pytest.raises(InstructError, match="steps 0 and 1 have the same frame path ep/000.png"):
        builder().samples(episode, same, "office", OPEN)


def test_variants() -> None:
    episode, steps = make_episode((0.0, 0.0, 90), ["MoveAhead", "MoveAhead", "Done"], 90)
    no_cot = builder("no_cot").samples(episode, steps, "office", OPEN)
    assert [answer(s) for s in no_cot] == ["MoveAhead", "MoveAhead", "Done"]
    user = no_cot[0].messages[0].content[-1].text
    assert user.endswith("Please generate the next step given the above states.")

    gold = builder("gold_diff").samples(episode, steps, "office", OPEN)[0]
    gold_text = "".join(p.text or "" for p in gold.messages[0].content)
    assert "with a rotation of 90.\nThe difference to the target object is 0.50m." in gold_text

    eq = builder("diff_equation").samples(episode, steps, "office", OPEN)[0]
    assert "the difference to the target object is 0.50 - 0.00 = 0.50m." in answer(eq)


@pytest.mark.parametrize(("heading", "expected"), [(0, 1.0), (90, 2.0), (180, -1.0), (270, -2.0)])
def test_axis_diff_signs(heading: int, expected: float) -> None:
    diff = axis_diff(heading, (1.0, 1.0), (3.0, 2.0))
    assert diff.value == expected
    assert round(diff.minuend - diff.subtrahend, 6) == expected


def test_same_input_gives_same_hash() -> None:
    episode, steps = make_episode((0.0, 0.0, 90), ["MoveAhead", "Done"], 90)
    a = builder().samples(episode, steps, "office", OPEN)
    b = builder().samples(episode, steps, "office", OPEN)
    assert a[0].input_hash == b[0].input_hash
    assert a[0].input_hash != a[1].input_hash


def test_a_turn_with_the_way_ahead_free_and_a_difference_left_raises() -> None:
    # The obstacle example without the obstacle: "obstacles in front of me" would be false.
    episode, steps = make_episode(
        (1.25, 1.5, 180), ["RotateRight"] + ["MoveAhead"] * 5 + ["RotateLeft"] + ["MoveAhead"] * 6
        + ["Done"], 180)
    with pytest.raises(UnexplainableStep, match="Wrong rotation.*cell ahead is reachable"):
        builder().samples(episode, steps, "office", OPEN)


def test_false_moves_and_turns_raise() -> None:
    # East twice then back west once: the second MoveAhead has no difference left ahead.
    episode, steps = make_episode((0.0, 0.0, 90), ["MoveAhead", "MoveAhead", "RotateRight",
                                                   "RotateRight", "MoveAhead", "Done"], 270)
    with pytest.raises(UnexplainableStep, match="difference ahead is 0.00m"):
        builder().samples(episode, steps, "office", OPEN)
    # Two turns on the goal cell: the first is not the last before Done.
    episode, steps = make_episode((0.0, 0.0, 90), ["MoveAhead", "RotateRight", "RotateRight",
                                                   "Done"], 270)
    with pytest.raises(UnexplainableStep, match="not the last before Done"):
        builder().samples(episode, steps, "office", OPEN)
    # A zero-difference turn toward a direction the goal is not in (east; the goal is west).
    episode, steps = make_episode((0.0, 0.0, 0), ["RotateRight", "MoveAhead", "RotateRight",
                                                  "RotateRight", "MoveAhead", "MoveAhead",
                                                  "Done"], 270)
    with pytest.raises(UnexplainableStep, match="direction turned to is -0.25m"):
        builder().samples(episode, steps, "office", OPEN)
